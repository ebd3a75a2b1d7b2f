# Report: the thesis comparison, the provenance record and one self-contained HTML page per
# campaign, built from the results folder alone (`lunarwheel report results/<campaign>`
# rebuilds it). The figures each stage marks with report(...) also feed `snakemake --report`.


rule compare_thesis:
    input:
        unpack(report_comparison_inputs),
    output:
        comparison="results/{campaign}/thesis_comparison.parquet",
    log:
        "results/{campaign}/logs/compare_thesis/compare.log",
    params:
        settings=SYSTEM_SETTINGS,
        tradeoffs=report_tradeoffs_option,
    shell:
        "lunarwheel report compare --settings {params.settings:q} --optima {input.optima} "
        "--tradeoffs={params.tradeoffs:q} --output {output.comparison} > {log} 2>&1"


rule write_provenance:
    input:
        comparison="results/{campaign}/thesis_comparison.parquet",
        stage_outputs=report_stage_outputs(config),
    output:
        provenance="results/{campaign}/provenance.json",
    log:
        "results/{campaign}/logs/write_provenance/provenance.log",
    params:
        campaign_dir=campaign_dir,
        config=REPORT_CONFIG,
        solver=COMPONENT_SOLVER,
    shell:
        "lunarwheel report provenance {params.campaign_dir} --config {params.config:q} "
        "--solver={params.solver:q} --output {output.provenance} > {log} 2>&1"


# The page is built from the results folder alone: the Table 6-4 record goes in beside it.
localrules:
    copy_table_6_4_record,


rule copy_table_6_4_record:
    input:
        record=TABLE_6_4_RECORD,
    output:
        record="results/{campaign}/reference/table_6_4.json",
    log:
        "results/{campaign}/logs/copy_table_6_4_record/copy.log",
    shell:
        # copied beside and renamed, so an interrupted copy never stands as the record
        "cp {input.record:q} {output.record:q}.tmp 2> {log:q} && mv {output.record:q}.tmp {output.record:q}"


rule write_report:
    input:
        provenance="results/{campaign}/provenance.json",
        table_6_4="results/{campaign}/reference/table_6_4.json",
        comparison="results/{campaign}/thesis_comparison.parquet",
        stage_outputs=report_stage_outputs(config),
    output:
        page="results/{campaign}/report.html",
    log:
        "results/{campaign}/logs/write_report/report.log",
    params:
        campaign_dir=campaign_dir,
    shell:
        "lunarwheel report {params.campaign_dir} {output.page} > {log} 2>&1"
