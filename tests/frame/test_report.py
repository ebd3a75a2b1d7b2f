"""The report command: one-line errors on bad input, and a truthful page for a campaign
whose stages have not run yet (each section says "not run", none is an empty heading).
The report of a real campaign is tested in tests/report/."""

import re

from lunarwheel.cli import main as lunarwheel
from lunarwheel.report import build_report
from lunarwheel.report.sections import SECTIONS


def test_report_of_a_campaign_that_has_not_run_says_so_in_every_section(tmp_path):
    page = build_report(tmp_path / "fresh")
    sections = re.findall(r'<section id="([a-z0-9-]+)"><h2>[^<]+</h2>\n(.*?)\n</section>', page, re.S)
    assert len(sections) == len(SECTIONS)
    for anchor, body in sections:
        assert body.strip(), f"section {anchor} is an empty heading"
        assert "not run" in body, anchor
    assert page.count("<li><a href=") == len(SECTIONS)  # the table of contents


def test_report_cli_writes_the_page_and_refuses_a_missing_folder(tmp_path, capsys):
    campaign = tmp_path / "demo"
    campaign.mkdir()
    assert lunarwheel(["report", str(campaign)]) == 0
    assert (campaign / "report.html").read_text().startswith("<!DOCTYPE html>")
    assert not [p for p in campaign.iterdir() if p.name != "report.html"]  # no temporary left behind
    assert lunarwheel(["report", str(tmp_path / "nowhere")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert err == [f"lunarwheel report: {tmp_path / 'nowhere'}: no such campaign folder"]
