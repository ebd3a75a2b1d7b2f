# Helpers of the verification rules (workflow/rules/verify.smk): settings and outputs.

import json

# The sections the step reads (validated, defaults filled by common.smk).
VERIFY_SETTINGS = json.dumps(config["verification"], sort_keys=True)
VERIFY_COMPONENT_SETTINGS = json.dumps(config["component"], sort_keys=True)


def verify_final_outputs(config):
    """The verification stage's deliverables for a campaign. They are not among the default
    targets: each verified wheel costs two strut-by-strut runs, minutes each at the
    thesis's size; ask for them by name."""
    campaign = config["campaign"]
    return [
        f"results/{campaign}/verify/errors.parquet",
        f"results/{campaign}/verify/figures/objectives.png",
        f"results/{campaign}/verify/figures/system.png",
    ]
