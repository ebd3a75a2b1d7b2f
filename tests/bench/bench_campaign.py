"""Benchmarks of the component campaign's orchestration (run by hand, not in CI).

    .venv/bin/python tests/bench/bench_campaign.py [--campaigns default thesis] [--per-job 1 20]
        [--cores 1 2] [--generations 2] [--skip-campaigns] [--skip-overhead] [--skip-scale] [--full]

1. campaigns: the first generations of config/config.yaml ("default") and config/thesis.yaml
   ("thesis") on the real solver, run by Snakemake from a fresh folder (empty evaluation
   cache) to their archive, for each evaluations_per_job and each --cores. Prints per run the
   campaign's wall time W, the solver time S (the sum of the evaluations' own wall times,
   from their records), evaluations per hour, and the orchestration overhead: the core time
   not spent in the solver, cores x W - S, per evaluation and as a share of S. It holds
   Snakemake's start and DAG updates, the ask, collect and tell jobs, the Python start of
   each evaluation job and the cores idle at the end of a generation. Each configuration
   runs --repeats times (default 3) and the median is printed, with the CPU share of each
   run. On a shared machine quote the CPU share: the wall one counts waiting for others.
2. overhead: one generation of 20 ZDT1 evaluations with --cores 1 (an analytic evaluation
   takes microseconds), for each evaluations_per_job: the wall time per evaluation is the
   orchestration overhead of the evaluation jobs alone.
3. scale: dry run of a 600-generation, 60-variable campaign after 599 verified generations.
4. --full: the embedded default campaign on the real solver, end to end (the slow test of
   tests/component/test_campaign_wheelsim.py), wall time.

Measured (``--per-job 20 --cores 2``, CPU overhead as a share of the solver's CPU time, 2
cores at a load average of 8 to 15 from other work) before and after the light steps (ask,
collect, tell, mesh, progress, archive) moved into the Snakemake process; before is one
run, for the 2- and 1-generation rows timed by a Python wrapper around the solver that
added 0.036 s of CPU per evaluation (this shell one: 0.003 s):

==========================================  ===============  ========================
campaign                                    before           after (median of 3)
==========================================  ===============  ========================
default, ``--generations 2`` (40 evals)     46.1 %           19.7 % (19.4 to 19.8)
default, ``--generations 4`` (80 evals)     33.8 %           10.5 % (10.3 to 11.0)
thesis, ``--generations 1`` (20 evals)      10.1 %           4.6 % (4.5 to 4.8)
==========================================  ===============  ========================
"""

from __future__ import annotations

import argparse
import contextlib
import io
import json
import os
import resource
import shlex
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent / "component"))

from campaign_helpers import ROOT, environment, make_workflow, snakemake_command  # noqa: E402

SOLVER = ROOT / "solver" / "build" / "wheelsim"


def _cpu() -> float:
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def _timed(folder: Path, cores: int, *targets: str, cpu: dict | None = None) -> float:
    start, cpu_start = time.perf_counter(), _cpu()
    done = subprocess.run(
        snakemake_command(cores, *targets), cwd=folder, env=environment(), capture_output=True, text=True
    )
    if done.returncode != 0:
        raise SystemExit(f"snakemake failed in {folder}:\n{done.stderr[-3000:]}")
    if cpu is not None:
        cpu["cpu"] = _cpu() - cpu_start
    return time.perf_counter() - start


def _records(folder: Path) -> list[dict]:
    """Every evaluation record of a campaign folder (the batch files of every generation)."""
    records = []
    for path in sorted(folder.glob("results/*/component/gen_*/evals/batch_*.json")):
        records += json.loads(path.read_text())
    return [r for r in records if r["status"] != "absent"]


def _campaign_config(name: str, generations: int, per_job: int) -> dict:
    """The campaign's own config file, cut to its first ``generations``, with absolute solver path."""
    import yaml

    with open(ROOT / "config" / CAMPAIGNS[name], encoding="utf-8") as stream:
        config = yaml.safe_load(stream)
    component = config["component"]
    component["solver"] = str(SOLVER)
    component["evaluations_per_job"] = per_job
    population = component.get("algorithm", {}).get("population", 10)
    component.setdefault("algorithm", {})["evaluations"] = population * generations
    return {"campaign": name, "component": component}


CAMPAIGNS = {"default": "config.yaml", "thesis": "thesis.yaml"}

# wheelsim behind a wrapper that appends the CPU time (user + system, s) of each run to
# CPU_LOG: the solver's own CPU time, apart from the campaign's. A shell script, so that the
# wrapper itself costs a few milliseconds (a Python one cost ~30 ms a run, counted as
# orchestration); bash's `times` prints the user and system time of its finished children.
TIMING_SOLVER = """#!/bin/bash
{solver} "$@"
code=$?
if [ "$*" != "--version" ]; then
    # Not in a pipeline: a subshell would not see this shell's children's times.
    times > {log}.$$
    awk 'NR == 2 {{split($1, u, /[ms]/); split($2, s, /[ms]/); printf "%.6f\\n", 60 * (u[1] + s[1]) + u[2] + s[2]}}' \\
        {log}.$$ >> {log}
    rm -f {log}.$$
fi
exit $code
"""


def _timing_solver(folder: Path) -> tuple[Path, Path]:
    """The wrapper around wheelsim (same --version, so the same evaluation keys) and its log."""
    folder.mkdir(parents=True, exist_ok=True)
    wrapper, log = folder / "wheelsim-timed", folder / "solver-cpu.log"
    wrapper.write_text(TIMING_SOLVER.format(solver=shlex.quote(str(SOLVER)), log=shlex.quote(str(log))))
    wrapper.chmod(0o755)
    return wrapper, log


def _campaign_run(root: Path, name: str, generations: int, per_job: int, cores: int) -> dict:
    """One campaign run from a fresh folder: its wall time, solver time and CPU figures."""
    config = _campaign_config(name, generations, per_job)
    run = root / f"{name}-{per_job}-{cores}"
    solver, cpu_log = _timing_solver(run / "timing")
    config["component"]["solver"] = str(solver)
    folder = make_workflow(run / "wf", config)
    used = {}
    wall = _timed(folder, cores, f"results/{name}/component/archive.parquet", cpu=used)
    records = _records(folder)
    solver_cpu = sum(float(line) for line in cpu_log.read_text().split()) if cpu_log.exists() else 0.0
    shutil.rmtree(run)
    return {
        "evals": len(records),
        "wall": wall,
        "solver_wall": sum(r.get("wall_time_s") or 0.0 for r in records if not r.get("cached")),
        "cpu": used["cpu"],
        "solver_cpu": solver_cpu,
        "load": os.getloadavg()[0],
    }


def bench_campaigns(root: Path, names, per_jobs, cores_list, generations: int, repeats: int) -> None:
    print(
        f"campaigns: first {generations} generations on wheelsim, fresh evaluation cache each run, "
        f"median of {repeats} runs"
    )
    print("  wall: overhead = cores x campaign wall - sum of the evaluations' wall times (S)")
    print("  CPU:  overhead = CPU of the campaign's processes - CPU of the solver runs (the figure to")
    print("        quote on a shared machine: it does not count time spent waiting for other users)")
    print(
        f"{'campaign':<8} {'per job':>7} {'cores':>5} {'evals':>5} {'wall s':>7} {'S s':>7} {'evals/h':>7} "
        f"{'wall overhead s/eval':>20} {'share':>6} {'solver CPU s':>12} {'CPU overhead s/eval':>19} {'share':>6}"
        f"  {'shares of the runs':<18} load"
    )
    for name in names:
        for per_job in per_jobs:
            for cores in cores_list:
                runs = [_campaign_run(root, name, generations, per_job, cores) for _ in range(repeats)]
                for run in runs:
                    run["wall_overhead"] = cores * run["wall"] - run["solver_wall"]
                    run["cpu_overhead"] = run["cpu"] - run["solver_cpu"]
                    run["cpu_share"] = run["cpu_overhead"] / run["solver_cpu"]
                med = {key: statistics.median(run[key] for run in runs) for key in runs[0]}
                n = runs[0]["evals"]
                shares = " ".join(f"{run['cpu_share']:.1%}" for run in runs)
                print(
                    f"{name:<8} {per_job:>7} {cores:>5} {n:>5} {med['wall']:>7.1f} {med['solver_wall']:>7.1f} "
                    f"{n / med['wall'] * 3600:>7.0f} {med['wall_overhead'] / n:>20.3f} "
                    f"{med['wall_overhead'] / med['solver_wall']:>6.1%} {med['solver_cpu']:>12.1f} "
                    f"{med['cpu_overhead'] / n:>19.3f} {med['cpu_share']:>6.1%}  {shares:<18} {med['load']:.1f}",
                    flush=True,
                )


def bench_overhead(root: Path, per_jobs) -> None:
    for per_job in per_jobs:
        component = {
            "evaluator": "zdt1",
            "evaluations_per_job": per_job,
            "algorithm": {"population": 20, "evaluations": 20, "seed": 1},
        }
        folder = make_workflow(root / f"overhead{per_job}", {"campaign": "bench", "component": component})
        base = "results/bench/component/gen_000"
        _timed(folder, 1, f"{base}/population.parquet")
        used = {}
        wall = _timed(folder, 1, f"{base}/objectives.parquet", cpu=used)
        print(
            f"overhead: 20 ZDT1 evaluations, {per_job} per job, --cores 1: {wall:.1f} s wall, "
            f"{wall / 20:.3f} s wall and {used['cpu'] / 20:.3f} s CPU per evaluation (with the collect job); "
            f"load average {os.getloadavg()[0]:.1f}",
            flush=True,
        )


def bench_scale(root: Path) -> None:
    sys.path.insert(0, str(HERE.parent / "component"))
    from test_campaign_scale import _fabricate

    import lunarwheel.atomic_io as atomic_io
    from lunarwheel.component.settings import component_settings

    config = {
        "campaign": "long",
        "component": {
            "evaluator": "zdt1",
            "layers": 6,
            "mesh": {"radial": 6},
            "algorithm": {"population": 10, "evaluations": 6000, "seed": 1},
        },
    }
    folder = make_workflow(root / "scale", config)
    fsync, atomic_io.os.fsync = atomic_io.os.fsync, lambda fd: None
    try:
        with contextlib.redirect_stderr(io.StringIO()):
            start = time.perf_counter()
            _fabricate(folder / "results" / "long" / "component", component_settings(config["component"]), 599)
            fabricated = time.perf_counter() - start
    finally:
        atomic_io.os.fsync = fsync
    elapsed = _timed(folder, 2, "results/long/component/archive.parquet", "-n")
    print(f"scale: 599 generations fabricated in-process in {fabricated:.1f} s; dry run of the 600th: {elapsed:.2f} s")


def bench_full(root: Path) -> None:
    import yaml
    from test_campaign_wheelsim import DEFAULT_COMPONENT

    with open(ROOT / "config" / "config.yaml") as stream:
        config = yaml.safe_load(stream) or {}
    component = dict(config.get("component") or DEFAULT_COMPONENT)
    component["solver"] = str(SOLVER)
    folder = make_workflow(root / "full", {"campaign": "default", "component": component})
    elapsed = _timed(folder, 2)
    print(f"full: default component campaign on wheelsim, --cores 2: {elapsed:.0f} s")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--campaigns", nargs="+", choices=sorted(CAMPAIGNS), default=["default", "thesis"])
    parser.add_argument("--per-job", nargs="+", type=int, default=[1, 20], help="evaluations_per_job values")
    parser.add_argument("--cores", nargs="+", type=int, default=[1, 2])
    parser.add_argument("--generations", type=int, default=2)
    parser.add_argument("--repeats", type=int, default=3, help="runs of each campaign; their median is printed")
    parser.add_argument("--skip-campaigns", action="store_true")
    parser.add_argument("--skip-overhead", action="store_true")
    parser.add_argument("--skip-scale", action="store_true")
    parser.add_argument("--full", action="store_true")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory(prefix="bench_campaign_") as tmp:
        root = Path(tmp)
        if not args.skip_campaigns:
            bench_campaigns(root, args.campaigns, args.per_job, args.cores, args.generations, args.repeats)
        if not args.skip_overhead:
            bench_overhead(root, args.per_job)
        if not args.skip_scale:
            bench_scale(root)
        if args.full:
            bench_full(root)


if __name__ == "__main__":
    main()
