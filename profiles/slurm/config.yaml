# Slurm profile: a campaign's jobs run as Slurm jobs (snakemake-executor-plugin-slurm).
#
#   snakemake --profile profiles/slurm --configfile config/thesis.yaml
#
# Run it from the project folder on a login node, with the project (virtualenv, solver and
# results/) on a filesystem every node mounts: each job starts `snakemake` again on its node
# and reads and writes the campaign's files there. Copy this file and edit it for your
# cluster (partition, account, runtimes); the README's "Cluster" section explains each key.
# tests/cluster/ runs campaigns through this very file on a private single-node Slurm.

executor: slurm
# Slurm jobs queued or running at once.
jobs: 100

# Resources of every job, in Slurm's units: runtime in minutes (sbatch -t), memory in MB
# (sbatch --mem), CPUs per task = the rule's threads. The partition and account are the
# cluster's defaults unless set here, e.g. `slurm_partition: compute` and
# `slurm_account: myproject` (without an account the plugin tries to guess one and prints a
# harmless error on clusters without accounting).
default-resources:
  runtime: 30
  mem_mb: 1000
  cpus_per_task: threads
# Per rule. An evaluation's runtime must exceed the campaign's `simulation.timeout` (default
# 7200 s = 120 min): the evaluator then records a slow design as `timeout` and the campaign
# goes on, instead of Slurm killing the job. Lower both together for short runs.
set-resources:
  evaluate_design:
    runtime: 130
  rerun_tradeoff:
    runtime: 130

# Each evaluation is its own Slurm job, so a generation's evaluations run side by side.
# To bundle them instead into one Slurm job per generation (fewer, longer jobs, for a
# scheduler that penalises many short ones), uncomment the block below and set
# `evaluations` (evaluations per Slurm job) to at least population x scenarios (20 for the
# thesis campaign). Inside a group job the plugin runs the members one after the other,
# on one CPU: the local cpus_per_task limit makes Snakemake ask for one CPU and the sum of
# the members' runtimes (without it: one CPU per member and only the longest runtime).
# Do not set `evaluations` below a generation's evaluations with Snakemake 9.27.1: it
# merges the groups again each time the DAG is updated, so a generation runs in larger,
# overlapping group jobs and some evaluations run twice at once (README, "Cluster").
# groups:
#   evaluate_design: evaluations
# group-components:
#   evaluations: 20
# resources:
#   cpus_per_task: 1
# set-resource-scopes:
#   cpus_per_task: local

# Job states. `squeue` works on clusters without accounting (there `sacct` exits 1, which
# the plugin takes for "still running": the campaign hangs although every job has ended).
# squeue only sees a job for MinJobAge seconds after it ends (`scontrol show config`,
# default 300): the plugin silently goes back to sacct when MinJobAge is below three times
# the initial wait. Rounds of checks start with the initial wait (plugin default 40 s) after
# a round that saw a job finish, and each round without one waits 10 s longer than the last:
# with 4 s, a short job (a Slurm job takes 8-14 s here: Snakemake starts twice on the node)
# is seen at 4 + 14 = 18 s; with 12 s it is seen at 12 s or, if it takes longer, at 34 s.
slurm-status-command: squeue
slurm-init-seconds-before-status-checks: 4
# Job names start with it: `squeue --me --format='%i %j' | grep lunarwheel_` lists a
# campaign's jobs (to wait for or cancel those of a killed Snakemake before restarting).
slurm-jobname-prefix: lunarwheel
# A finished job's outputs may take a moment to appear on a network filesystem.
latency-wait: 30

# Resume and failed-job logs, as in profiles/default/config.yaml (repeated so this file also works as
# --workflow-profile, which replaces the default profile instead of adding to it).
replace-workflow-config: true
rerun-incomplete: true
nolock: true
rerun-triggers: [mtime, params, input]
retries: 1
show-failed-logs: true
