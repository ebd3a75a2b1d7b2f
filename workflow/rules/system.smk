# System level (thesis chapter 4, Appendix A): closed-form models, the 14 optima, NSGA-II
# fronts, the parametric sweeps and their figures. Every rule calls lunarwheel.system.cli.


rule optimise_system:
    output:
        optima="results/{campaign}/system/optima.parquet",
        targets="results/{campaign}/system/targets.json",
    params:
        section=config.get("system", {}),
    log:
        "results/{campaign}/logs/optimise_system/optimise.log",
    run:
        from lunarwheel.system.cli import run_step

        run_step("optimise", params.section, f"results/{wildcards.campaign}/system", log[0])


rule compute_fronts:
    input:
        optima="results/{campaign}/system/optima.parquet",
    output:
        fronts="results/{campaign}/system/fronts.parquet",
    params:
        section=config.get("system", {}),
    log:
        "results/{campaign}/logs/compute_fronts/fronts.log",
    run:
        from lunarwheel.system.cli import run_step

        run_step("fronts", params.section, f"results/{wildcards.campaign}/system", log[0])


rule sweep_parameters:
    output:
        sweeps="results/{campaign}/system/sweeps.parquet",
    params:
        section=config.get("system", {}),
    log:
        "results/{campaign}/logs/sweep_parameters/sweep.log",
    run:
        from lunarwheel.system.cli import run_step

        run_step("sweep", params.section, f"results/{wildcards.campaign}/system", log[0])


rule plot_system:
    input:
        optima="results/{campaign}/system/optima.parquet",
        sweeps="results/{campaign}/system/sweeps.parquet",
    output:
        figures=[
            report(path, category="System level")
            for path in SYSTEM_FIGURES
        ],
    params:
        section=config.get("system", {}),
    log:
        "results/{campaign}/logs/plot_system/plot.log",
    run:
        from lunarwheel.system.cli import run_step

        run_step("plot", params.section, f"results/{wildcards.campaign}/system", log[0])
