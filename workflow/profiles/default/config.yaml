# Workflow profile, loaded by Snakemake for every run of this workflow.
#
# A campaign file given with --configfile replaces the embedded default (config/config.yaml)
# instead of being merged into it key by key: a named campaign is exactly what its file says,
# with the schema's defaults (the thesis values) for every key it leaves out.
replace-workflow-config: true
