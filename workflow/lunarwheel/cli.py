"""The ``lunarwheel`` command: ``lunarwheel STAGE COMMAND ...``, one stage at a time.

Each stage has its own command line (``lunarwheel.<stage>.cli``); this one only picks the
stage, so a workflow step imports the stage it runs and nothing else. ``lunarwheel STAGE
--help`` lists the stage's commands.
"""

from __future__ import annotations

import importlib
import sys

__all__ = ["STAGES", "main"]

# stage -> (module with main(argv, prog), what it does)
STAGES = {
    "system": ("lunarwheel.system.cli", "system level: closed-form models, optima, fronts, sweeps (thesis ch. 4)"),
    "component": ("lunarwheel.component.cli", "component level: the NSGA-II campaign on wheelsim (thesis 6.1)"),
    "cells": ("lunarwheel.cells.cli", "cell optimisation: unit cells for the trade-off materials (thesis 6.2)"),
    "verify": (
        "lunarwheel.verification.cli",
        "verification: lattice wheels strut by strut, errors e_k and q_k (thesis 6.3)",
    ),
    "evaluate": (
        "lunarwheel.wheel_evaluation",
        "one wheel (geometry, material, optional cell) through the campaign's decks and solver",
    ),
    "report": ("lunarwheel.report.cli", "the campaign report: one self-contained HTML page"),
}


def _usage() -> str:
    width = max(len(name) for name in STAGES)
    lines = [
        "usage: lunarwheel STAGE [COMMAND] [OPTIONS ...]",
        "",
        "Multi-objective design of compliant lunar rover wheels, one stage at a time.",
        "",
        "stages:",
        *(f"  {name:<{width}}  {text}" for name, (_, text) in STAGES.items()),
        "",
        "lunarwheel STAGE --help shows a stage's commands and options.",
    ]
    return "\n".join(lines)


def main(argv=None) -> int:
    """Dispatch to the stage's command line; return its exit code."""
    argv = list(sys.argv[1:] if argv is None else argv)
    if not argv or argv[0] in ("-h", "--help"):
        print(_usage())
        return 0 if argv else 2
    stage, rest = argv[0], argv[1:]
    if stage not in STAGES:
        print(f"lunarwheel: unknown stage {stage!r} (stages: {', '.join(STAGES)})", file=sys.stderr)
        return 2
    module = importlib.import_module(STAGES[stage][0])
    return module.main(rest, prog=f"lunarwheel {stage}")


if __name__ == "__main__":
    sys.exit(main())
