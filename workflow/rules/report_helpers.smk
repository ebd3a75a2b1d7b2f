# Helpers of the report rules (workflow/rules/report.smk): input functions and settings.

import json
import os

# The thesis's Table 6-4 wheels run through this solver (solver/bench/table_6_4.py writes it).
# Named from this rules folder, so a campaign run from another folder still finds it.
TABLE_6_4_RECORD = os.path.join(workflow.current_basedir, "..", "..", "reference", "table_6_4", "objectives.json")

# The full resolved config (schema defaults filled by common.smk), recorded with the results.
REPORT_CONFIG = json.dumps(config, sort_keys=True)


def report_stage_outputs(config):
    """Every stage's deliverables: the page and the provenance record come after them.

    Not the verification stage's: each verified wheel is two strut-by-strut runs of minutes
    (verify_helpers.smk), so it runs only when its outputs are asked for by name. The page
    shows its section from verify/errors.parquet when that file exists ("not run"
    otherwise); `lunarwheel report results/<campaign>` rebuilds the page after it."""
    return [
        *system_final_outputs(config),
        *component_final_outputs(config),
        *cells_final_outputs(config),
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
