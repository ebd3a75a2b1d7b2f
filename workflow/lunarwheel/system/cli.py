"""Command line of the system stage (runs without Snakemake).

Usage::

    lunarwheel system all --config config/config.yaml --out results/<campaign>/system
    lunarwheel system optimise --settings JSON --optima optima.parquet --targets targets.json
    lunarwheel system fronts --settings JSON --optima optima.parquet --fronts fronts.parquet
    lunarwheel system sweep --settings JSON --sweeps sweeps.parquet
    lunarwheel system plot --settings JSON --optima ... --sweeps ... --figures FIGURE ...

``all`` runs every step into one folder (``--step`` picks one; ``all`` is also the command
when none is given). The others are the workflow's steps, each given the config's
``system`` section as JSON and every file by name: ``optimise`` (``optima.parquet``,
``targets.json``), ``fronts`` (``fronts.parquet``, seeded by the optima), ``sweep``
(``sweeps.parquet``), ``plot`` (the figures of ``plots.FIGURE_FILES``). Every file is
written to a temporary name and renamed.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import pandas as pd

from ..atomic_io import write_json_atomic
from ..columns import write_table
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


def run_optimise(params, out_dir, log=print, optima_path=None, targets_path=None):
    """Solve the 14 problems for every reported reading; write optima and targets.

    Into ``out_dir``, or to ``optima_path`` and ``targets_path`` when given.
    """
    start = time.perf_counter()
    optima = optimise.solve_all(params, _readings(params), params["budget"])
    write_table(optima_path or Path(out_dir) / "optima.parquet", optima, "system/optima")
    write_json_atomic(targets_path or Path(out_dir) / "targets.json", handoff.targets(optima, params))
    log(f"optimise: {len(optima)} optima in {time.perf_counter() - start:.1f} s")
    return optima


def run_fronts(params, out_dir, log=print, optima_path=None, fronts_path=None):
    """NSGA-II fronts of both missions in the hand-off reading; write fronts.parquet.

    The single-objective optima in ``out_dir/optima.parquet`` (or ``optima_path``), when
    present, seed the initial populations.
    """
    budget = params["budget"]
    reading_name = params["section"]["reading"]
    optima_path = Path(optima_path or Path(out_dir) / "optima.parquet")
    optima = pd.read_parquet(optima_path) if optima_path.exists() else None
    frames = []
    for mission in ("prospecting", "berm"):
        problem = make_problem(mission, params, get_reading(reading_name))
        seeds = None
        if optima is not None:
            rows = optima[(optima["reading"] == reading_name) & (optima["mission"] == mission)]
            seeds = rows[list(optimise.DESIGN_COLUMNS)].to_dict("records")
        frame = optimise.nsga_front(
            problem, reading_name, budget["nsga_population"], budget["nsga_generations"], budget["seed"], seeds
        )
        log(f"fronts: {mission}: {len(frame)} non-dominated designs")
        frames.append(frame)
    fronts = pd.concat(frames, ignore_index=True)
    write_table(fronts_path or Path(out_dir) / "fronts.parquet", fronts, "system/fronts")
    return fronts


def run_sweep(params, out_dir, log=print, sweeps_path=None):
    """Appendix A sweeps; write sweeps.parquet."""
    sweeps = parametric.all_sweeps(params)
    write_table(sweeps_path or Path(out_dir) / "sweeps.parquet", sweeps, "system/sweeps")
    log(f"sweep: {len(sweeps)} rows")
    return sweeps


def run_plot(params, out_dir, log=print, optima_path=None, sweeps_path=None, figures_dir=None):
    """Figures from the optima and sweeps already in ``out_dir`` (or the paths given)."""
    out_dir = Path(out_dir)
    optima_path = Path(optima_path or out_dir / "optima.parquet")
    sweeps_path = Path(sweeps_path or out_dir / "sweeps.parquet")
    for path in (optima_path, sweeps_path):
        if not path.exists():
            raise FileNotFoundError(f"plot: {path} is missing; run the optimise and sweep steps first")
    paths = plots.write_figures(
        pd.read_parquet(optima_path), pd.read_parquet(sweeps_path), figures_dir or out_dir / "figures"
    )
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
        runners = {"optimise": run_optimise, "fronts": run_fronts, "sweep": run_sweep, "plot": run_plot}
        for name in STEPS if step == "all" else (step,):
            runners[name](params, out_dir, log)
    finally:
        if stream:
            stream.close()


def _figures_dir(figures):
    """The one folder of the figure files a rule names; they must be exactly plots.FIGURE_FILES."""
    folders = {Path(path).parent for path in figures}
    names = sorted(Path(path).name for path in figures)
    if len(folders) != 1 or names != sorted(plots.FIGURE_FILES.values()):
        raise ValueError(f"plot: --figures must name the files {sorted(plots.FIGURE_FILES.values())} in one folder")
    return folders.pop()


def _run_named_step(args):
    """One workflow step on the ``system`` section given as JSON, every file by name."""
    params = model_parameters(args.settings)
    if args.command == "optimise":
        run_optimise(params, None, print, args.optima, args.targets)
    elif args.command == "fronts":
        run_fronts(params, None, print, args.optima, args.fronts)
    elif args.command == "sweep":
        run_sweep(params, None, print, args.sweeps)
    else:
        run_plot(params, Path("."), print, args.optima, args.sweeps, _figures_dir(args.figures))


def _parser(prog):
    parser = argparse.ArgumentParser(prog=prog, description=__doc__.split("\n")[0])
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")
    everything = sub.add_parser("all", help="every step (or --step) into one folder")
    everything.add_argument("--config", required=True, help="campaign YAML file")
    everything.add_argument("--out", required=True, help="output folder, results/<campaign>/system")
    everything.add_argument("--step", default="all", choices=("all", *STEPS))
    outputs = {
        "optimise": (("--optima", "optima.parquet to write"), ("--targets", "targets.json to write")),
        "fronts": (("--optima", "optima.parquet (seeds)"), ("--fronts", "fronts.parquet to write")),
        "sweep": (("--sweeps", "sweeps.parquet to write"),),
        "plot": (("--optima", "optima.parquet"), ("--sweeps", "sweeps.parquet")),
    }
    for name, files in outputs.items():
        step = sub.add_parser(name, help=f"the {name} step, every file by name")
        step.add_argument(
            "--settings", required=True, type=json.loads, metavar="JSON", help="the config's system section (JSON)"
        )
        for option, help in files:
            step.add_argument(option, required=True, help=help)
        if name == "plot":
            step.add_argument("--figures", required=True, nargs="+", help="the figure files to write")
    return parser


def main(argv=None, prog="lunarwheel system"):
    """Entry point; returns the process exit code."""
    argv = list(sys.argv[1:] if argv is None else argv)
    if argv and argv[0].startswith("-") and argv[0] not in ("-h", "--help"):
        argv = ["all", *argv]  # the whole stage is the default command
    args = _parser(prog).parse_args(argv)
    import yaml

    try:
        if args.command != "all":
            _run_named_step(args)
            return 0
        with open(args.config, encoding="utf-8") as stream:
            config = yaml.safe_load(stream) or {}
        if not isinstance(config, dict):
            raise ValueError(f"{args.config}: a campaign config must be a mapping of keys")
        run_step(args.step, config.get("system", {}), args.out)
    except (OSError, ValueError, RuntimeError) as exc:
        print(f"lunarwheel system: {exc}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
