"""The page's Table 6-4 section: the thesis's six wheels through this solver beside Fig 6.4,
the static-stiffness evidence and the reading, every number taken from the record
(reference/table_6_4/objectives.json) and none typed in the code.

The page test reads the fixture campaign's page (conftest.py); the others build the section
from records with other numbers, as a regenerated record will have.
"""

from __future__ import annotations

import copy
import html
import json
import math
from html.parser import HTMLParser
from pathlib import Path

import pytest
from conftest import ROOT

from lunarwheel.report.campaign import Campaign
from lunarwheel.report.sections import section_table_6_4
from lunarwheel.report.tables import format_value

RECORD = ROOT / "reference" / "table_6_4" / "objectives.json"
# (record key, factor to the unit shown): lateral in mm, area in m^2, torsion in deg.
OBJECTIVES = (("max_lateral_deflection", 1e3), ("rms_contact_area", 1.0), ("max_torsional_deflection_deg", 1.0))


class _Tables(HTMLParser):
    """The body rows of every <table> in a fragment, as lists of cell texts."""

    def __init__(self):
        super().__init__()
        self.tables, self.row, self.cell = [], None, None

    def handle_starttag(self, tag, attrs):
        if tag == "table":
            self.tables.append([])
        elif tag == "tr":
            self.row = []
        elif tag == "td" and self.row is not None:
            self.cell = ""

    def handle_endtag(self, tag):
        if tag == "tr" and self.row:
            self.tables[-1].append(self.row)
            self.row = None
        elif tag == "td" and self.cell is not None:
            self.row.append(self.cell)
            self.cell = None

    def handle_data(self, data):
        if self.cell is not None:
            self.cell += data


def _tables(fragment: str) -> list[list[list[str]]]:
    parser = _Tables()
    parser.feed(fragment)
    return parser.tables


def _shown(value, factor=1.0) -> str:
    """The page's text of a record's number (a failed run's NaN or null as an en dash)."""
    if value is None or (isinstance(value, float) and math.isnan(value)):
        return format_value(None)
    return format_value(value, factor)


def _check_section(body: str, record: dict):
    """Every number of the section's tables is the record's, and every ratio ours / thesis."""
    tables = _tables(body)
    objectives, stiffness = tables[0], tables[1]
    assert [row[0] for row in objectives] == list(record["designs"])
    for row, (design, run) in zip(objectives, record["designs"].items()):
        assert row[1] == run["status"]
        thesis = record["thesis_fig_6_4"].get(design, {})
        for i, (key, factor) in enumerate(OBJECTIVES):
            ours_text, thesis_text, ratio_text = row[2 + 3 * i : 5 + 3 * i]
            assert ours_text == _shown(run[key], factor), (design, key)
            assert thesis_text == _shown(thesis.get(key), factor), (design, key)
            ours, theirs = run[key], thesis.get(key)
            ratio = None if ours is None or theirs is None or math.isnan(ours) else ours / theirs
            assert ratio_text == _shown(ratio), (design, key)
    evidence = record["evidence"]
    for row, keys in zip(
        stiffness,
        (("wheelsim_K_T", "calculix_K_T", "hand_K_T_exact"), ("wheelsim_K_L", "calculix_K_L", "hand_K_L_upper_bound")),
    ):
        assert row[2:5] == [_shown(evidence.get(key)) for key in keys]
        calculix = evidence.get(keys[1])
        assert row[6] == _shown(None if calculix is None else evidence[keys[0]] / calculix)
    assert html.escape(record["reading"]) in body


def _section(record) -> str:
    return section_table_6_4(Campaign(folder=Path("."), table_6_4=record)).body


def test_the_page_shows_the_record_beside_fig_6_4(campaign_dir):
    """The workflow copies the repository's record beside the results, and the page shows it."""
    copied = json.loads((campaign_dir / "reference" / "table_6_4.json").read_text())
    # NaN (a failed run) is not equal to itself: compare the records as JSON text.
    assert json.dumps(copied) == json.dumps(json.loads(RECORD.read_text()))
    page = (campaign_dir / "report.html").read_text()
    body = page.split('<section id="table-6-4">')[1].split("</section>")[0]
    _check_section(body, copied)
    mesh = copied["mesh"]
    assert f"mesh {mesh['radial']} x {mesh['circumferential']} x {mesh['axial']}" in body


def test_a_regenerated_record_with_other_numbers_is_shown_as_it_is():
    """Nothing depends on today's numbers: change every objective and stiffness, drop CalculiX."""
    record = json.loads(RECORD.read_text())
    other = copy.deepcopy(record)
    for n, run in enumerate(other["designs"].values(), start=2):
        run["status"], run["reason"] = "ok", None
        for key, _ in OBJECTIVES:
            run[key] = 0.001 * n + 0.0001 * len(key)
    other["thesis_fig_6_4"]["ML"]["rms_contact_area"] = 0.5
    other["evidence"]["wheelsim_K_T"] = 3.25e5
    del other["evidence"]["calculix_K_T"], other["evidence"]["calculix_K_L"]
    other["reading"] = "A reading written for other numbers."
    body = _section(other)
    _check_section(body, other)
    assert "A reading written for other numbers." in body
    # The original record's failed design says why, in the section.
    failed = [d for d, run in record["designs"].items() if run["status"] != "ok"]
    original = _section(record)
    _check_section(original, record)
    for design in failed:
        assert f"{design}: {record['designs'][design]['status']}:" in original


def test_no_record_says_not_run_and_a_broken_one_names_the_file_and_key():
    assert "not run: the Table 6-4 record" in _section(None)
    record = json.loads(RECORD.read_text())
    del record["designs"]
    with pytest.raises(ValueError, match=r"reference/table_6_4.json: no 'designs'"):
        _section(record)
