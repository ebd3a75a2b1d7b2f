# Report: one self-contained HTML page per campaign, built from the results folder alone.
# The figures each stage marks with report(...) also feed `snakemake --report`.


rule write_report:
    input:
        stage_outputs=[
            *system_final_outputs(config),
            *component_final_outputs(config),
            *cells_final_outputs(config),
        ],
    output:
        "results/{campaign}/report.html",
    log:
        "results/{campaign}/logs/write_report/report.log",
    shell:
        "python -m lunarwheel.report results/{wildcards.campaign} {output} > {log} 2>&1"
