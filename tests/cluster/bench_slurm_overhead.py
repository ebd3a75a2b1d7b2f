"""Orchestration overhead per evaluation on Slurm, with the evaluations batched and not.

Runs a ZDT1 campaign (the analytic evaluator: an evaluation itself takes a fraction of a
second, so what is measured is the orchestration) through profiles/slurm on the private
single-node Slurm of slurm_cluster.py (8 announced CPUs), once with one Slurm job per
evaluation (``component.evaluations_per_job: 1``) and once batched (the default 20: a
generation in one Slurm job, on the profile's 4 threads); and once locally (``--cores 2``,
no Slurm) for scale.

For each evaluation: latency = the mtime of its batch's record file - its generation's
population.parquet mtime, less the evaluation's own wall time. Printed per mode: the
median of that over each generation's evaluations (then the median over generations), the
generation's span (population written -> last record file written) per evaluation, and the
whole campaign's time.

    .venv/bin/python tests/cluster/bench_slurm_overhead.py [--population 10] [--generations 2]

Needs root and Debian's slurmctld, slurmd, slurm-client and munge; takes about 10 minutes.
"""

from __future__ import annotations

import argparse
import json
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
sys.path.insert(0, str(HERE.parent / "component"))

from campaign_helpers import archive_target, environment, make_workflow, snakemake_command, zdt1_config  # noqa: E402
from slurm_campaign import run_campaign, slurm_command  # noqa: E402
from slurm_cluster import SingleNodeSlurm, unavailable_reason  # noqa: E402


def generation_overheads(component: Path) -> list[tuple[float, float]]:
    """Per generation: (median overhead per evaluation, span per evaluation), in seconds."""
    rows = []
    for generation in sorted(component.glob("gen_*")):
        written = (generation / "population.parquet").stat().st_mtime
        overheads, finished = [], []
        for batch in sorted((generation / "evals").glob("batch_*.json")):
            stamp = batch.stat().st_mtime
            for record in json.loads(batch.read_text()):
                overheads.append(stamp - written - (record.get("wall_time_s") or 0.0))
            finished.append(stamp)
        rows.append((statistics.median(overheads), (max(finished) - written) / len(overheads)))
    return rows


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--population", type=int, default=10)
    parser.add_argument("--generations", type=int, default=2)
    args = parser.parse_args()
    reason = unavailable_reason()
    if reason:
        print(f"bench_slurm_overhead: cannot run: {reason}", file=sys.stderr)
        return 2

    work = Path(tempfile.mkdtemp(prefix="bench-slurm-"))
    config = zdt1_config("bench", population=args.population, evaluations=args.population * args.generations, seed=3)
    results = {}
    with SingleNodeSlurm(cpus=8) as cluster:
        for mode, per_job in (("one job per evaluation", 1), ("batched per generation", 20)):
            config["component"]["evaluations_per_job"] = per_job
            folder = make_workflow(work / mode.split()[0], config)
            seconds = run_campaign(cluster, folder, slurm_command(archive_target(config)), timeout=1800)
            results[mode] = (generation_overheads(folder / "results" / "bench" / "component"), seconds)
    folder = make_workflow(work / "local", config)
    start = time.monotonic()
    done = subprocess.run(
        snakemake_command(2, archive_target(config)), cwd=folder, env=environment(), capture_output=True, text=True
    )
    assert done.returncode == 0, done.stderr[-3000:]
    results["local --cores 2"] = (
        generation_overheads(folder / "results" / "bench" / "component"),
        time.monotonic() - start,
    )

    print(f"ZDT1, population {args.population}, {args.generations} generations; seconds")
    print(f"{'mode':<24} {'median overhead/eval':>21} {'span/eval':>10}  per generation (overhead, span)  campaign")
    for mode, (rows, seconds) in results.items():
        medians = statistics.median(r[0] for r in rows)
        spans = statistics.median(r[1] for r in rows)
        detail = " ".join(f"({a:.1f}, {b:.1f})" for a, b in rows)
        print(f"{mode:<24} {medians:>21.1f} {spans:>10.1f}  {detail}  {seconds:.0f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
