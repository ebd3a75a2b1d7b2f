"""HTML tables of the report: units in every header, numbers rounded, long tables collapsed.

Headers take their unit and description (shown on hover) from the column catalog
(:mod:`lunarwheel.columns`), converted to the units an engineer reads (MPa, kN/m, kJ, mm,
degrees: :data:`DISPLAY`); values are rounded to four significant digits, enough for every
figure the project computes (the solver's objectives are reproducible to a few 1e-4 in
the mesh and step studies of the README). Rows beyond ``shown`` go into a ``<details>``
element that the reader opens.
"""

from __future__ import annotations

import html
import math

import numpy as np
import pandas as pd

from ..columns import column_info

__all__ = ["DISPLAY", "Column", "format_value", "html_table", "key_value_table"]

# Stored (SI) unit -> (unit shown, factor).
DISPLAY = {
    "Pa": ("MPa", 1e-6),
    "N/m": ("kN/m", 1e-3),
    "J": ("kJ", 1e-3),
}


class Column:
    """A column to show: its name in the frame, its header label, and optionally a display
    unit and factor (else the catalog's unit through :data:`DISPLAY`)."""

    def __init__(self, name, label=None, unit=None, factor=None, digits=4):
        self.name, self.label, self.unit, self.factor, self.digits = name, label or name, unit, factor, digits

    def resolve(self, table: str | None):
        """(label, unit, factor, description) for ``table``'s catalog."""
        unit, description = None, ""
        if table is not None:
            info = column_info(table, self.name)
            if info is not None:
                unit, description = info
        factor = 1.0
        if self.unit is not None:
            unit, factor = self.unit, self.factor if self.factor is not None else 1.0
        elif unit in DISPLAY:
            unit, factor = DISPLAY[unit]
        return self.label, unit, factor, description


def format_value(value, factor=1.0, digits=4) -> str:
    """A cell's text: numbers to ``digits`` significant digits, missing as an en dash."""
    if value is None or (isinstance(value, float) and math.isnan(value)):
        return "–"
    if isinstance(value, bool | np.bool_):
        return "yes" if value else "no"
    if isinstance(value, int | np.integer) and factor == 1.0:
        return f"{int(value):,}"
    if isinstance(value, float | np.floating | int | np.integer):
        scaled = float(value) * factor
        if scaled == 0.0:
            return "0"
        if 1e-3 <= abs(scaled) < 1e6:
            text = f"{scaled:.{digits}g}"
            return text
        return f"{scaled:.{digits - 1}e}"
    return str(value)


def _header(label, unit, description) -> str:
    shown = html.escape(label) + (f" ({html.escape(unit)})" if unit and unit != "text" else "")
    title = f' title="{html.escape(description)}"' if description else ""
    return f"<th{title}>{shown}</th>"


def _rows_html(frame, resolved, columns) -> str:
    lines = []
    for _, row in frame.iterrows():
        cells = []
        for column, (_, unit, factor, _) in zip(columns, resolved):
            value = row[column.name]
            text = format_value(value, factor if unit != "text" else 1.0, column.digits)
            cls = ' class="text"' if isinstance(value, str) else ""
            cells.append(f"<td{cls}>{html.escape(text)}</td>")
        lines.append("<tr>" + "".join(cells) + "</tr>")
    return "\n".join(lines)


def html_table(frame: pd.DataFrame, columns, table: str | None = None, shown: int = 12, caption: str = "") -> str:
    """An HTML table of ``frame``'s ``columns`` (names or :class:`Column`).

    ``table`` names the catalog entry of the frame (e.g. ``"cells/cells"``) for units and
    descriptions. The first ``shown`` rows are visible; the rest are collapsed under a
    ``<details>`` that says how many rows it holds.
    """
    columns = [c if isinstance(c, Column) else Column(c) for c in columns]
    columns = [c for c in columns if c.name in frame.columns]
    resolved = [c.resolve(table) for c in columns]
    head = "<tr>" + "".join(_header(label, unit, text) for label, unit, _, text in resolved) + "</tr>"
    cap = f"<caption>{html.escape(caption)}</caption>" if caption else ""
    visible = (
        f"<table>{cap}<thead>{head}</thead><tbody>{_rows_html(frame.head(shown), resolved, columns)}</tbody></table>"
    )
    if len(frame) <= shown:
        return visible
    rest = frame.iloc[shown:]
    return (
        visible + f"<details><summary>{len(rest)} more rows</summary>"
        f"<table><thead>{head}</thead><tbody>{_rows_html(rest, resolved, columns)}</tbody></table></details>"
    )


def key_value_table(rows) -> str:
    """A two-column table of (label, value text, unit) rows (the value already formatted)."""
    body = "".join(
        f"<tr><th>{html.escape(label)}{f' ({html.escape(unit)})' if unit else ''}</th>"
        f"<td>{html.escape(value)}</td></tr>"
        for label, value, unit in rows
    )
    return f'<table class="kv"><tbody>{body}</tbody></table>'
