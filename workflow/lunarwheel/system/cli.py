"""Command line of the system stage (runs without Snakemake).

Usage::

    python -m lunarwheel.system.cli --config config/config.yaml --out results/<campaign>/system
    python -m lunarwheel.system.cli --config config/config.yaml --out ... --step optimise

Steps: ``optimise`` (``optima.parquet``, ``targets.json``), ``fronts`` (``fronts.parquet``),
``sweep`` (``sweeps.parquet``), ``plot`` (``figures/*.png``, needs the optima and sweeps),
``all`` (default). Every file is written to a temporary name and renamed.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import pandas as pd

from ..atomic_io import write_json_atomic, write_parquet_atomic
from . import handoff, optimise, parametric, plots
from .parameters import model_parameters
from .problems import make_problem
from .readings import get_reading

__all__ = ["STEPS", "run_optimise", "run_fronts", "run_sweep", "run_plot", "run_step", "main"]

STEPS = ("optimise", "fronts", "sweep", "plot")


def _readings(params):
    names = list(params["section"]["readings_reported"])
    if params["section"]["reading"] not in names:
        names.append(params["section"]["reading"])
    return names


def run_optimise(params, out_dir, log=print):
    """Solve the 14 problems for every reported reading; write optima and targets."""
    start = time.perf_counter()
    optima = optimise.solve_all(params, _readings(params), params["budget"])
    write_parquet_atomic(Path(out_dir) / "optima.parquet", optima)
    write_json_atomic(Path(out_dir) / "targets.json", handoff.targets(optima, params))
    log(f"optimise: {len(optima)} optima in {time.perf_counter() - start:.1f} s")
    return optima


def run_fronts(params, out_dir, log=print):
    """NSGA-II fronts of both missions in the hand-off reading; write fronts.parquet.

    The single-objective optima in ``out_dir/optima.parquet``, when present, seed the
    initial populations.
    """
    budget = params["budget"]
    reading_name = params["section"]["reading"]
    optima_path = Path(out_dir) / "optima.parquet"
    optima = pd.read_parquet(optima_path) if optima_path.exists() else None
    frames = []
    for mission in ("prospecting", "berm"):
        problem = make_problem(mission, params, get_reading(reading_name))
        seeds = None
        if optima is not None:
            rows = optima[(optima["reading"] == reading_name) & (optima["mission"] == mission)]
            seeds = rows[list(optimise.DESIGN_COLUMNS)].to_dict("records")
        frame = optimise.nsga_front(problem, reading_name, budget["nsga_population"],
                                    budget["nsga_generations"], budget["seed"], seeds)
        log(f"fronts: {mission}: {len(frame)} non-dominated designs")
        frames.append(frame)
    fronts = pd.concat(frames, ignore_index=True)
    write_parquet_atomic(Path(out_dir) / "fronts.parquet", fronts)
    return fronts


def run_sweep(params, out_dir, log=print):
    """Appendix A sweeps; write sweeps.parquet."""
    sweeps = parametric.all_sweeps(params)
    write_parquet_atomic(Path(out_dir) / "sweeps.parquet", sweeps)
    log(f"sweep: {len(sweeps)} rows")
    return sweeps


def run_plot(params, out_dir, log=print):
    """Figures from the optima and sweeps already in ``out_dir``."""
    out_dir = Path(out_dir)
    for name in ("optima.parquet", "sweeps.parquet"):
        if not (out_dir / name).exists():
            raise FileNotFoundError(f"plot: {out_dir / name} is missing; run the optimise and sweep steps first")
    paths = plots.write_figures(pd.read_parquet(out_dir / "optima.parquet"),
                                pd.read_parquet(out_dir / "sweeps.parquet"), out_dir / "figures")
    log(f"plot: {len(paths)} figures")
    return paths


def run_step(step, section, out_dir, log_path=None):
    """Run one step (or ``all``) on a config ``system`` section; used by the Snakemake rules."""
    params = model_parameters(section)
    Path(out_dir).mkdir(parents=True, exist_ok=True)
    stream = open(log_path, "w", encoding="utf-8") if log_path else None

    def log(message):
        print(message, file=stream or sys.stdout, flush=True)

    try:
        runners = {"optimise": run_optimise, "fronts": run_fronts, "sweep": run_sweep,
                   "plot": run_plot}
        for name in (STEPS if step == "all" else (step,)):
            runners[name](params, out_dir, log)
    finally:
        if stream:
            stream.close()


def main(argv=None):
    """Entry point; returns the process exit code."""
    parser = argparse.ArgumentParser(prog="python -m lunarwheel.system.cli", description=__doc__.split("\n")[0])
    parser.add_argument("--config", required=True, help="campaign YAML file")
    parser.add_argument("--out", required=True, help="output folder, results/<campaign>/system")
    parser.add_argument("--step", default="all", choices=("all", *STEPS))
    args = parser.parse_args(argv)
    import yaml

    try:
        with open(args.config, encoding="utf-8") as stream:
            config = yaml.safe_load(stream) or {}
        if not isinstance(config, dict):
            raise ValueError(f"{args.config}: a campaign config must be a mapping of keys")
        run_step(args.step, config.get("system", {}), args.out)
    except (OSError, ValueError, RuntimeError) as exc:
        print(f"lunarwheel.system: {exc}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
