# Helpers of the cells rules (workflow/rules/cells.smk): input functions and settings.


def cells_final_outputs(config):
    """The cell stage's deliverables for a campaign."""
    campaign = config["campaign"]
    return [
        f"results/{campaign}/cells/cells.parquet",
        f"results/{campaign}/cells/figures/cell_errors.png",
    ]


def cells_inputs(wildcards):
    """Trade-offs and system geometry for campaign targets; none for thesis Table 6-4."""
    if config["cells"]["targets"] == "thesis":
        return {}
    return {
        "tradeoffs": f"results/{wildcards.campaign}/component/tradeoffs.parquet",
        "system_targets": f"results/{wildcards.campaign}/system/targets.json",
    }
