"""The default campaign's own results (`make run`, then optionally `make verify`): its page
under 2 MB and self-contained, every Parquet file with units and descriptions (pyarrow and
DuckDB), the answer verified or saying how to verify.

These read ``results/default/`` of the project folder, the run a user makes; they do not run
the campaign (about 4 minutes on 2 idle cores, tens under load; the suite's own small
campaign, conftest.py, is held to the same checks in test_campaign_report.py). Where no
default run is there (a fresh clone, CI) they are skipped, saying so.
"""

from __future__ import annotations

import re

import pytest
from conftest import ROOT
from parquet_units import CAMPAIGN_TABLES, check_campaign

DEFAULT = ROOT / "results" / "default"
needs_default_run = pytest.mark.skipif(
    not (DEFAULT / "report.html").is_file(), reason="no default run in results/default (make run makes one)"
)


@needs_default_run
def test_default_page_is_under_2_mb_and_self_contained():
    page = (DEFAULT / "report.html").read_bytes()
    assert len(page) < 2_000_000, f"report.html is {len(page) / 1e6:.2f} MB"
    text = page.decode()
    assert not re.search(r'(src|href)="(https?:)?//', text), "the page fetches from the network"
    answer = text.split('<section id="answer">')[1].split("</section>")[0]
    verified = (DEFAULT / "verify" / "errors.parquet").is_file()
    assert ("Verified: the " in answer) or ("Not verified:" in answer)
    if not verified:
        assert "Not verified:</b> the verification stage has not run" in answer


@needs_default_run
def test_default_run_parquet_files_carry_units_and_descriptions():
    checked = check_campaign(DEFAULT)
    expected = set(CAMPAIGN_TABLES) - ({"verify/errors.parquet"} if not (DEFAULT / "verify").is_dir() else set())
    assert expected <= set(checked)
