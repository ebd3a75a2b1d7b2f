# Helpers of the report rules (workflow/rules/report.smk): input functions and settings.

import json

# The full resolved config (schema defaults filled by common.smk), recorded with the results.
REPORT_CONFIG = json.dumps(config, sort_keys=True)


def report_stage_outputs(config):
    """Every stage's deliverables: the page and the provenance record come after them.
    The verification stage's outputs are included when the workflow has that stage."""
    verify = globals().get("verify_final_outputs")
    return [
        *system_final_outputs(config),
        *component_final_outputs(config),
        *cells_final_outputs(config),
        *(verify(config) if verify else []),
    ]


def report_comparison_inputs(wildcards):
    """The system optima, and the trade-offs for Table 6-4 (homogeneous wheels on the solver)."""
    inputs = {"optima": f"results/{wildcards.campaign}/system/optima.parquet"}
    if COMPONENT_EVALUATOR.uses_solver and COMPONENT["layers"] == 1:
        inputs["tradeoffs"] = f"results/{wildcards.campaign}/component/tradeoffs.parquet"
    return inputs


def report_tradeoffs_option(wildcards, input):
    """tradeoffs.parquet of the comparison ('' when Table 6-4 does not apply)."""
    return input.tradeoffs if "tradeoffs" in input.keys() else ""
