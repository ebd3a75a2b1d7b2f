# System level (thesis chapter 4, Appendix A): closed-form models, the 14 optima, NSGA-II
# fronts, the parametric sweeps and their figures. Every rule calls `lunarwheel system`
# with the config's system section (JSON) and each file by name.


rule optimise_system:
    output:
        optima="results/{campaign}/system/optima.parquet",
        targets="results/{campaign}/system/targets.json",
    log:
        "results/{campaign}/logs/optimise_system/optimise.log",
    params:
        settings=SYSTEM_SETTINGS,
    shell:
        "lunarwheel system optimise --settings {params.settings:q} --optima {output.optima} "
        "--targets {output.targets} > {log} 2>&1"


rule compute_fronts:
    input:
        optima="results/{campaign}/system/optima.parquet",
    output:
        fronts="results/{campaign}/system/fronts.parquet",
    log:
        "results/{campaign}/logs/compute_fronts/fronts.log",
    params:
        settings=SYSTEM_SETTINGS,
    shell:
        "lunarwheel system fronts --settings {params.settings:q} --optima {input.optima} "
        "--fronts {output.fronts} > {log} 2>&1"


rule sweep_parameters:
    output:
        sweeps="results/{campaign}/system/sweeps.parquet",
    log:
        "results/{campaign}/logs/sweep_parameters/sweep.log",
    params:
        settings=SYSTEM_SETTINGS,
    shell:
        "lunarwheel system sweep --settings {params.settings:q} --sweeps {output.sweeps} > {log} 2>&1"


rule plot_system:
    input:
        optima="results/{campaign}/system/optima.parquet",
        sweeps="results/{campaign}/system/sweeps.parquet",
    output:
        figures=[
            report(path, caption=f"../report/{path.rsplit('/', 1)[1][:-4]}.rst", category="System level")
            for path in SYSTEM_FIGURES
        ],
    log:
        "results/{campaign}/logs/plot_system/plot.log",
    params:
        settings=SYSTEM_SETTINGS,
    shell:
        "lunarwheel system plot --settings {params.settings:q} --optima {input.optima} "
        "--sweeps {input.sweeps} --figures {output.figures} > {log} 2>&1"
