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
# Per rule. An evaluate_batch job asks for its own runtime (workflow/rules/
# component_helpers.smk): its rounds of evaluations (evaluations / threads, rounded up) at
# the campaign's `simulation.timeout` each (default 7200 s), plus 10 min, so that a slow
# design is recorded as `timeout` and the campaign goes on instead of Slurm killing the
# job. A trade-off re-run is one solver run: the timeout plus 10 min. Lower the timeout for
# short runs and both follow.
set-resources:
  rerun_tradeoff:
    runtime: 130

# Job granularity. The evaluations per Slurm job are the campaign's
# `component.evaluations_per_job` (config file; default 20 = a thesis generation in one
# job); here, the CPUs each such job asks for: it runs that many solver processes at once.
# A Slurm job costs about 10 s before its first evaluation starts (Snakemake starts twice
# on the node), on every CPU it holds, so CPUs idle per evaluation ~ 10 s x threads /
# evaluations_per_job: 4 CPUs and 20 evaluations is a generation in one job in 5 rounds.
# More threads give a shorter generation for more idle CPU time (README, "Cluster").
set-threads:
  evaluate_batch: 4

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
# The light steps (`run:` rules) run in a thread of the main Snakemake process, on the
# login node, instead of a new Snakemake each.
force-use-threads: true
