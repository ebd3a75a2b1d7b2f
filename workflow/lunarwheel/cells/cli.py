"""Command line of the cell stage: ``python -m lunarwheel.cells.cli {optimise,plot} ...``.

``optimise`` reads a campaign config (YAML; validated, defaults filled), the trade-offs and
the system targets, and writes ``cells.parquet``; ``plot`` draws the error figure from it.
Errors on bad input are one line naming the file or key.
"""

from __future__ import annotations

import argparse
import logging
import sys

import pandas as pd

from lunarwheel.cells.campaign import cell_size_max, load_targets, run_cells, write_parquet
from lunarwheel.cells.plots import plot_cell_errors
from lunarwheel.config import ConfigError, load_config

__all__ = ["main", "optimise_cells", "plot_cells", "run_logged"]


def optimise_cells(cells_config, output, tradeoffs=None, system_targets=None, root=".", jobs=1):
    """Run the cell fits and write the table (temporary name, then rename)."""
    targets = load_targets(cells_config, tradeoffs)
    L_max = cell_size_max(cells_config, system_targets)
    table = run_cells(cells_config, targets, L_max, root=root, jobs=jobs)
    write_parquet(table, output)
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


def main(argv=None):
    parser = argparse.ArgumentParser(prog="python -m lunarwheel.cells.cli", description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="command", required=True)
    opt = sub.add_parser("optimise", help="fit cells to the trade-offs, write cells.parquet")
    opt.add_argument("--config", required=True, help="campaign config YAML")
    opt.add_argument("--output", required=True, help="cells.parquet to write")
    opt.add_argument("--tradeoffs", help="component/tradeoffs.parquet (targets: campaign)")
    opt.add_argument("--system-targets", help="system/targets.json (D_w, D_h)")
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
            config = load_config(args.config)
            cells = config["cells"]
            if args.targets:
                cells["targets"] = args.targets
            optimise_cells(cells, args.output, args.tradeoffs, args.system_targets, args.root, args.jobs)
        else:
            plot_cells(args.table, args.output)
    except (ConfigError, ValueError, OSError) as exc:
        print(f"lunarwheel.cells: {exc}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
