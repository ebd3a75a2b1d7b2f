# Workflow profile, loaded by Snakemake for every run of this workflow.
#
# A campaign file given with --configfile replaces the embedded default (config/config.yaml)
# instead of being merged into it key by key: a named campaign is exactly what its file says,
# with the schema's defaults (the thesis values) for every key it leaves out.
replace-workflow-config: true
# Restart after a kill or a power loss with the very same command:
# - a job that was running when Snakemake died is run again (its outputs are written
#   through temporary names, and evaluations are cached by content, so nothing finished
#   is lost or simulated twice);
# - no Snakemake lock directory: a killed Snakemake leaves it behind, which would refuse
#   the restart. The workflow takes its own lock instead (results/<campaign>/.lock,
#   workflow/rules/campaign_state.smk), which the kernel drops when its holder dies.
rerun-incomplete: true
nolock: true
# What makes a finished job run again: its outputs missing or older than an input (mtime),
# a changed params value or a changed set of inputs. Not the rule's code: editing a rule or
# the package does not rerun a finished campaign (see workflow/rules/component.smk).
rerun-triggers: [mtime, params, input]
# Infrastructure failures (a job killed by the machine, a full disk) get one more try;
# a solver failure is a result, not a job failure.
retries: 1
# A failed job's log is printed with its error: the one line that names the file and the
# cause (a full disk, a missing permission) reaches the terminal, not only the log.
show-failed-logs: true
# The light steps of the component campaign (`run:` rules: ask, collect, tell, ...) run in a
# thread of this Snakemake process instead of a new Snakemake process each: without it, each
# would start Python and parse the workflow again (seconds per generation).
force-use-threads: true
