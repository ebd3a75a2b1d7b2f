"""Command line of the cell stage: ``lunarwheel cells {optimise,plot} ...``.

``optimise`` reads the cells settings (a campaign config YAML with ``--config``, or the
``cells`` section as JSON with ``--settings``; validated, defaults filled), the trade-offs,
their strain histories (``--strains``: every file the trade-off table names must be one of
them) and the system targets, and writes ``cells.parquet``; ``plot`` draws the error figure
from it. Errors on bad input are one line naming the file or key.
"""

from __future__ import annotations

import argparse
import json
import logging
import sys
from pathlib import Path

import pandas as pd

from lunarwheel.cells.campaign import cell_size_max, load_targets, run_cells
from lunarwheel.cells.plots import plot_cell_errors
from lunarwheel.columns import write_table
from lunarwheel.config import ConfigError, load_config, validate_section

__all__ = ["main", "optimise_cells", "plot_cells", "run_logged"]


def _check_strain_histories(cells_config, targets, strains, root):
    """Before any fit: a campaign's trade-offs each name two strain histories that exist, and
    (when ``strains`` lists the caller's files) only files from that list."""
    declared = None if strains is None else {Path(path).resolve() for path in strains}
    for column in ("strains_maneuver", "strains_obstacle"):
        for tradeoff, path in zip(targets["tradeoff"], targets[column]):
            named = isinstance(path, str) and bool(path)
            if cells_config["targets"] == "campaign" and not named:
                raise ValueError(f"trade-off {tradeoff} has no strain history ({column} is empty)")
            if not named:
                continue
            if not (Path(root) / path).is_file():
                raise ValueError(f"trade-off {tradeoff}: strain history {Path(root) / path} is missing")
            if declared is not None and (Path(root) / path).resolve() not in declared:
                raise ValueError(f"trade-off {tradeoff}: {column} {path} is not among the --strains files")


def optimise_cells(cells_config, output, tradeoffs=None, system_targets=None, root=".", jobs=1, strains=None):
    """Run the cell fits and write the table (temporary name, then rename).

    ``strains``, when given, lists the strain histories the caller provides; the trade-off
    table may name no other.
    """
    targets = load_targets(cells_config, tradeoffs)
    _check_strain_histories(cells_config, targets, strains, root)
    L_max = cell_size_max(cells_config, system_targets)
    table = run_cells(cells_config, targets, L_max, root=root, jobs=jobs)
    write_table(output, table, "cells/cells")
    return table


def run_logged(log_path, function, *args, **kwargs):
    """Call ``function`` with the package's log records written to ``log_path``.

    Used by the Snakemake ``run:`` blocks, whose jobs have no stderr redirection.
    """
    handler = logging.FileHandler(log_path, mode="w", encoding="utf-8")
    handler.setFormatter(logging.Formatter("%(asctime)s %(levelname)s %(message)s"))
    root = logging.getLogger("lunarwheel")
    root.addHandler(handler)
    previous = root.level
    root.setLevel(logging.INFO)
    try:
        return function(*args, **kwargs)
    except Exception as exc:
        logging.getLogger(__name__).error("%s", exc)
        raise
    finally:
        root.removeHandler(handler)
        root.setLevel(previous)
        handler.close()


def plot_cells(table_path, figure):
    """Draw the error figure of a cells table."""
    plot_cell_errors(pd.read_parquet(table_path), figure)


def main(argv=None, prog="lunarwheel cells"):
    parser = argparse.ArgumentParser(prog=prog, description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="command", required=True)
    opt = sub.add_parser("optimise", help="fit cells to the trade-offs, write cells.parquet")
    source = opt.add_mutually_exclusive_group(required=True)
    source.add_argument("--config", help="campaign config YAML")
    source.add_argument("--settings", type=json.loads, metavar="JSON", help="the config's cells section (JSON)")
    opt.add_argument("--output", required=True, help="cells.parquet to write")
    opt.add_argument("--tradeoffs", help="component/tradeoffs.parquet (targets: campaign; empty: none)")
    opt.add_argument("--system-targets", help="system/targets.json (D_w, D_h; empty: none)")
    opt.add_argument("--strains", nargs="*", help="the strain histories the trade-off table names")
    opt.add_argument("--targets", choices=["campaign", "thesis"], help="override config cells.targets")
    opt.add_argument("--root", default=".", help="project root of the strain-history paths")
    opt.add_argument("--jobs", type=int, default=1, help="worker processes")
    plot = sub.add_parser("plot", help="draw the cell error figure")
    plot.add_argument("--table", required=True)
    plot.add_argument("--output", required=True)
    args = parser.parse_args(argv)
    logging.basicConfig(level=logging.INFO, format="%(asctime)s %(levelname)s %(message)s")
    try:
        if args.command == "optimise":
            cells = load_config(args.config)["cells"] if args.config else validate_section(args.settings, "cells")
            if args.targets:
                cells["targets"] = args.targets
            optimise_cells(
                cells,
                args.output,
                args.tradeoffs or None,
                args.system_targets or None,
                args.root,
                args.jobs,
                args.strains,
            )
        else:
            plot_cells(args.table, args.output)
    except (ConfigError, ValueError, OSError) as exc:
        print(f"{prog}: {exc}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
