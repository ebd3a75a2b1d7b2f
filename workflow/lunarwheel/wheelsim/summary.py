"""``summary.json``: the figures of one wheelsim run that a campaign keeps (solver/DECK.md).

The solver writes it into its output folder on success (exit 0) and on a failed run
(exit 3, with ``status`` and ``reason``); a run stopped by bad input (exit 2) or killed
leaves none.
"""

from __future__ import annotations

import json
from pathlib import Path

__all__ = ["SUMMARY_FIELDS", "read_summary", "summary_fields"]

# summary.json fields carried into the campaign's records.
SUMMARY_FIELDS = (
    "max_lateral_deflection",
    "rms_contact_area",
    "max_torsional_deflection",
    "energy_error",
    "ke_ie_ratio",
    "added_mass_ratio",
    "dt_used",
    "steps",
    "failure",
    "failed_checks",
)


def read_summary(path) -> dict:
    """The parsed ``summary.json`` at ``path``, or ``{}`` when the run wrote none."""
    path = Path(path)
    if not path.exists():
        return {}
    with open(path, encoding="utf-8") as stream:
        return json.load(stream)


def summary_fields(summary: dict) -> dict:
    """The :data:`SUMMARY_FIELDS` of a summary (None for the ones it lacks)."""
    return {name: summary.get(name) for name in SUMMARY_FIELDS}
