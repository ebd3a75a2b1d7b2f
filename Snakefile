# lunarwheel: multi-objective design of compliant lunar rover wheels.
# Table of contents of the workflow; each stage lives in workflow/rules/<stage>.smk.

from snakemake.utils import min_version

min_version("9.0")


configfile: "config/config.yaml"


report: "workflow/report/workflow.rst"


include: "workflow/rules/common.smk"
include: "workflow/rules/solver_helpers.smk"
include: "workflow/rules/system_helpers.smk"
include: "workflow/rules/component_helpers.smk"
include: "workflow/rules/cells_helpers.smk"
include: "workflow/rules/verify_helpers.smk"
include: "workflow/rules/report_helpers.smk"
include: "workflow/rules/solver.smk"
include: "workflow/rules/system.smk"
include: "workflow/rules/component.smk"
include: "workflow/rules/cells.smk"
include: "workflow/rules/verify.smk"
include: "workflow/rules/report.smk"


rule all:
    default_target: True
    input:
        final_outputs(config),
