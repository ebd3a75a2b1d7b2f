# Cell optimisation (thesis section 6.2, Appendix B): fit unit cells and base materials to
# the component campaign's trade-offs, with every strut checked for yield and buckling.


rule optimise_cells:
    input:
        unpack(cells_inputs),
    output:
        table="results/{campaign}/cells/cells.parquet",
    log:
        "results/{campaign}/logs/optimise_cells/optimise_cells.log",
    params:
        cells=config["cells"],
    threads: 2
    run:
        from lunarwheel.cells.cli import optimise_cells, run_logged

        run_logged(
            log[0],
            optimise_cells,
            params.cells,
            output.table,
            tradeoffs=input.get("tradeoffs"),
            system_targets=input.get("system_targets"),
            jobs=threads,
        )


rule plot_cells:
    input:
        table="results/{campaign}/cells/cells.parquet",
    output:
        figure=report("results/{campaign}/cells/figures/cell_errors.png", category="Cells"),
    log:
        "results/{campaign}/logs/plot_cells/plot_cells.log",
    shell:
        "python -m lunarwheel.cells.cli plot --table {input.table} --output {output.figure} > {log} 2>&1"
