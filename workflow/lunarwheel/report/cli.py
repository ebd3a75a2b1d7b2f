"""Command line of the report: ``lunarwheel report ...``.

================================================ ==============================================
``lunarwheel report DIR [OUTPUT]``               (re)build ``DIR/report.html`` (or OUTPUT) from
                                                 the results folder ``DIR`` alone
``lunarwheel report compare --settings JSON      the thesis comparison of the campaign
--optima P [--tradeoffs P] --output P``          (``thesis_comparison.parquet``)
``lunarwheel report provenance DIR --config      ``provenance.json``: commit, config, versions,
JSON --solver P --output P``                     machine, Snakemake's job times
================================================ ==============================================

Exit 0 on success; 2 with one line naming the file on bad input.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

__all__ = ["main"]


def _build(argv, prog):
    parser = argparse.ArgumentParser(
        prog=prog,
        description="(re)build a campaign's report page from its results folder alone",
        epilog="other commands: compare (the thesis comparison table), provenance (provenance.json); "
        f"{prog} COMMAND --help for their options",
    )
    parser.add_argument("campaign_dir", help="results/<campaign>")
    parser.add_argument("output", nargs="?", help="the HTML file to write (default: CAMPAIGN_DIR/report.html)")
    args = parser.parse_args(argv)
    from ..atomic_io import write_text_atomic
    from . import build_report

    if not Path(args.campaign_dir).is_dir():
        raise FileNotFoundError(f"{args.campaign_dir}: no such campaign folder")
    output = args.output or str(Path(args.campaign_dir) / "report.html")
    page = build_report(args.campaign_dir)
    write_text_atomic(output, page)
    print(f"report: {output} ({len(page.encode()) / 1e6:.2f} MB)")


def _compare(argv, prog):
    parser = argparse.ArgumentParser(prog=f"{prog} compare", description="write the thesis comparison table")
    parser.add_argument(
        "--settings", required=True, type=json.loads, metavar="JSON", help="the config's system section"
    )
    parser.add_argument("--optima", required=True, help="system/optima.parquet")
    parser.add_argument("--tradeoffs", default="", help="component/tradeoffs.parquet (empty: no Table 6-4 rows)")
    parser.add_argument("--output", required=True, help="thesis_comparison.parquet to write")
    args = parser.parse_args(argv)
    import pandas as pd

    from ..columns import write_table
    from ..system.parameters import model_parameters
    from ..thesis_comparison import comparison_table

    tradeoffs = pd.read_parquet(args.tradeoffs) if args.tradeoffs else None
    table = comparison_table(pd.read_parquet(args.optima), model_parameters(args.settings), tradeoffs)
    write_table(args.output, table, "thesis_comparison")
    counts = table["status"].value_counts().to_dict()
    print(f"thesis comparison: {len(table)} values, " + ", ".join(f"{n} {s}" for s, n in sorted(counts.items())))


def _provenance(argv, prog):
    parser = argparse.ArgumentParser(prog=f"{prog} provenance", description="record the campaign's provenance")
    parser.add_argument("campaign_dir", help="results/<campaign>")
    parser.add_argument("--config", required=True, type=json.loads, metavar="JSON", help="the resolved config")
    parser.add_argument("--solver", default="", help="the wheelsim executable (for its version)")
    parser.add_argument("--output", required=True, help="provenance.json to write")
    args = parser.parse_args(argv)
    from ..atomic_io import write_json_atomic
    from .provenance import collect_provenance

    record = collect_provenance(args.campaign_dir, args.config, args.solver or None)
    write_json_atomic(args.output, record)
    print(f"provenance: commit {record['git'].get('commit')}, {len(record['jobs'])} jobs recorded")


COMMANDS = {"compare": _compare, "provenance": _provenance}


def main(argv=None, prog: str = "lunarwheel report") -> int:
    """Run one report command; return the exit code."""
    argv = list(sys.argv[1:] if argv is None else argv)
    command = COMMANDS.get(argv[0]) if argv else None
    try:
        if command is not None:
            command(argv[1:], prog)
        else:
            _build(argv, prog)
    except (OSError, ValueError, KeyError) as exc:
        print(f"{prog}: {exc}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
