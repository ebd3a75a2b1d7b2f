"""Command line of the verification stage: ``lunarwheel verify {run,plot} ...``.

``run`` reads the verification and component settings (a campaign config YAML with
``--config``, or both sections as JSON), the trade-offs, the cells, the system targets and
the component mesh's ``mesh.json`` (for the geometry), runs every verified lattice wheel in
both scenarios and writes ``errors.parquet``; ``plot`` draws the figures from it. Errors on
bad input are one line naming the file or key.
"""

from __future__ import annotations

import argparse
import json
import logging
import sys

import pandas as pd

from lunarwheel.columns import write_table
from lunarwheel.config import ConfigError, load_config, validate_section
from lunarwheel.verification.plots import plot_objectives, plot_system
from lunarwheel.verification.stage import verify_campaign

__all__ = ["main"]


def _read_json(path, what):
    try:
        with open(path, encoding="utf-8") as stream:
            return json.load(stream)
    except json.JSONDecodeError as exc:
        raise ValueError(f"{path}: not a JSON {what}: {exc}") from None


def run(args):
    if args.config:
        config = load_config(args.config)
        settings, component = config["verification"], config["component"]
    else:
        settings = validate_section(args.settings, "verification")
        component = validate_section(args.component_settings, "component")
    targets = _read_json(args.targets, "targets file")
    for key in ("D_w", "b_w", "W_w", "K_L", "K_T", "y_targets"):
        if key not in targets:
            raise ValueError(f"{args.targets}: key '{key}' is missing")
    geometry = _read_json(args.mesh_info, "mesh description").get("geometry")
    if not isinstance(geometry, dict):
        raise ValueError(f"{args.mesh_info}: key 'geometry' is missing")
    table = verify_campaign(
        settings,
        component,
        pd.read_parquet(args.tradeoffs),
        pd.read_parquet(args.cells),
        targets,
        geometry,
        args.solver,
        args.workdir,
    )
    write_table(args.output, table, "verify/errors")


def main(argv=None, prog="lunarwheel verify"):
    parser = argparse.ArgumentParser(prog=prog, description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="command", required=True)
    r = sub.add_parser("run", help="simulate the lattice wheels, write errors.parquet")
    source = r.add_mutually_exclusive_group(required=True)
    source.add_argument("--config", help="campaign config YAML")
    source.add_argument("--settings", type=json.loads, metavar="JSON", help="the config's verification section")
    r.add_argument("--component-settings", type=json.loads, metavar="JSON", help="the config's component section")
    r.add_argument("--tradeoffs", required=True, help="component/tradeoffs.parquet")
    r.add_argument("--cells", required=True, help="cells/cells.parquet")
    r.add_argument("--targets", required=True, help="system/targets.json")
    r.add_argument("--mesh-info", required=True, help="component/mesh/mesh.json (the wheel geometry)")
    r.add_argument("--solver", required=True, help="the wheelsim executable")
    r.add_argument("--workdir", required=True, help="folder of the lattice runs")
    r.add_argument("--output", required=True, help="errors.parquet to write")
    p = sub.add_parser("plot", help="draw the verification figures")
    p.add_argument("--errors", required=True)
    p.add_argument("--objectives", required=True, help="lattice vs homogeneous objectives figure")
    p.add_argument("--system", required=True, help="Table 6-11 comparison figure")
    args = parser.parse_args(argv)
    logging.basicConfig(level=logging.INFO, format="%(asctime)s %(levelname)s %(message)s")
    try:
        if args.command == "run":
            if args.settings is not None and args.component_settings is None:
                raise ValueError("--settings needs --component-settings too")
            run(args)
        else:
            table = pd.read_parquet(args.errors)
            plot_objectives(table, args.objectives)
            plot_system(table, args.system)
    except (ConfigError, ValueError, OSError, KeyError) as exc:
        print(f"{prog}: {exc}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
