# Cell optimisation (thesis section 6.2, Appendix B): fit unit cells and base materials to
# the component campaign's trade-offs, with every strut checked for yield and buckling
# against the trade-offs' strain histories.


rule optimise_cells:
    input:
        unpack(cells_inputs),
    output:
        table="results/{campaign}/cells/cells.parquet",
    log:
        "results/{campaign}/logs/optimise_cells/optimise_cells.log",
    threads: 2
    params:
        settings=CELLS_SETTINGS,
        tradeoffs=cells_tradeoffs_option,
        system_targets=cells_system_targets_option,
        strains=cells_strains_option,
    shell:
        "lunarwheel cells optimise --settings {params.settings:q} --tradeoffs={params.tradeoffs:q} "
        "--system-targets={params.system_targets:q} --strains {params.strains} --jobs {threads} "
        "--output {output.table} > {log} 2>&1"


rule plot_cells:
    input:
        table="results/{campaign}/cells/cells.parquet",
    output:
        figure=report(
            "results/{campaign}/cells/figures/cell_errors.png",
            caption="../report/cell_errors.rst",
            category="Cells",
        ),
    log:
        "results/{campaign}/logs/plot_cells/plot_cells.log",
    shell:
        "lunarwheel cells plot --table {input.table} --output {output.figure} > {log} 2>&1"
