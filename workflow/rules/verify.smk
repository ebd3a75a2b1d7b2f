# Verification (thesis section 6.3): each trade-off's best feasible cells built as lattice
# wheels, simulated strut by strut in both drive scenarios, and compared with the
# homogeneous trade-offs (Table 6-10) and the system targets through q_k (Table 6-11).


rule verify_wheels:
    input:
        tradeoffs="results/{campaign}/component/tradeoffs.parquet",
        cells="results/{campaign}/cells/cells.parquet",
        targets="results/{campaign}/system/targets.json",
        mesh_info="results/{campaign}/component/mesh/mesh.json",
        solver=ancient(COMPONENT["solver"]),
    output:
        errors="results/{campaign}/verify/errors.parquet",
    log:
        "results/{campaign}/logs/verify_wheels/verify_wheels.log",
    params:
        settings=VERIFY_SETTINGS,
        component=VERIFY_COMPONENT_SETTINGS,
        runs="results/{campaign}/verify/runs",
    shell:
        "lunarwheel verify run --settings {params.settings:q} --component-settings {params.component:q} "
        "--tradeoffs {input.tradeoffs} --cells {input.cells} --targets {input.targets} "
        "--mesh-info {input.mesh_info} --solver {input.solver} --workdir {params.runs} "
        "--output {output.errors} > {log} 2>&1"


rule plot_verification:
    input:
        errors="results/{campaign}/verify/errors.parquet",
    output:
        objectives=report(
            "results/{campaign}/verify/figures/objectives.png",
            caption="../report/verify_objectives.rst",
            category="Verification",
        ),
        system=report(
            "results/{campaign}/verify/figures/system.png",
            caption="../report/verify_system.rst",
            category="Verification",
        ),
    log:
        "results/{campaign}/logs/plot_verification/plot_verification.log",
    shell:
        "lunarwheel verify plot --errors {input.errors} --objectives {output.objectives} "
        "--system {output.system} > {log} 2>&1"


# `snakemake --cores all verify` (`make verify`): the verification stage of the campaign, then
# the page rebuilt with its section and the recommended wheel's verified objectives. Not in
# the default targets (verify_helpers.smk): minutes per wheel.
rule verify:
    input:
        verify_final_outputs(config),
        page=f"results/{config['campaign']}/report.html",
    log:
        f"results/{config['campaign']}/logs/verify/report.log",
    params:
        # the page's folder is the campaign's
        campaign_dir=lambda wildcards, input: os.path.dirname(input.page),
    shell:
        "lunarwheel report {params.campaign_dir} {input.page} > {log} 2>&1"
