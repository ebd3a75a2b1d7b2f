"""The report of a real (small) campaign: rendered by a real browser, every section and
figure there, the thesis tables equal to the comparison the tests assert, units in the
Parquet schemas, progress a person can watch, and Snakemake's own report.

The campaign is the session fixture of conftest.py (every stage through the workflow).
"""

from __future__ import annotations

import html
import json
import re
import shutil
import subprocess
from html.parser import HTMLParser

import pandas as pd
import pyarrow.parquet as pq
import pytest
import yaml
from conftest import BIN, CONFIG, ROOT, snakemake
from parquet_units import CAMPAIGN_TABLES, GENERATION_TABLES, check_campaign

from lunarwheel.columns import CATALOG
from lunarwheel.component.progress import progress_line
from lunarwheel.report.sections import SECTIONS
from lunarwheel.report.tables import format_value
from lunarwheel.system.parameters import model_parameters
from lunarwheel.thesis_comparison import comparison_table

SECTION_IDS = [
    "answer",
    "system",
    "sweeps",
    "component",
    "progress",
    "tradeoffs",
    "table-6-4",
    "cells",
    "verification",
    "thesis",
    "provenance",
]
CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
needs_chromium = pytest.mark.skipif(CHROMIUM is None, reason="Debian's chromium is not installed (.ci/run installs it)")

# Appended to a copy of the page: after load, write what the browser saw into the DOM.
_PROBE = """<script>
window.addEventListener("load", function () {
  const images = Array.from(document.images);
  const loaded = images.filter(function (i) { return i.complete && i.naturalWidth > 0; }).length;
  const sections = Array.from(document.querySelectorAll("section")).map(function (s) { return s.id; });
  document.body.setAttribute("data-probe", JSON.stringify({images: images.length, loaded: loaded, sections: sections}));
});
</script>"""


def _chromium(*arguments, timeout=180):
    return subprocess.run(
        [CHROMIUM, "--headless", "--no-sandbox", "--disable-gpu", "--virtual-time-budget=10000", *arguments],
        capture_output=True,
        text=True,
        timeout=timeout,
    )


@needs_chromium
def test_page_renders_in_a_browser_with_every_section_and_figure(campaign_dir, tmp_path):
    page = campaign_dir / "report.html"
    probed = tmp_path / "probed.html"
    probed.write_text(page.read_text().replace("</body>", _PROBE + "</body>"))
    dom = _chromium("--dump-dom", probed.as_uri()).stdout
    found = re.search(r'data-probe="([^"]*)"', dom)
    assert found, dom[-2000:]
    probe = json.loads(found.group(1).replace("&quot;", '"'))
    assert probe["sections"] == SECTION_IDS
    assert probe["images"] >= 14  # Figures 4.5, 4.6, A.1-A.8, the component's and the cells'
    assert probe["loaded"] == probe["images"], "a figure did not load"
    assert "Trade-off chosen:" in dom and "wheel diameter D_w" in dom
    assert "Thesis Table 6-4 wheels through this solver" in dom and "Which side is right" in dom
    screenshot = tmp_path / "report.png"
    _chromium(f"--screenshot={screenshot}", "--window-size=1200,2400", page.as_uri())
    assert screenshot.stat().st_size > 10_000  # a rendered page, not a blank one
    assert screenshot.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_page_is_self_contained_small_and_says_what_did_not_run(campaign_dir):
    text = (campaign_dir / "report.html").read_text()
    assert len(text.encode()) < 2_000_000
    assert not re.search(r'(src|href)="(https?:)?//', text), "the page fetches from the network"
    assert len(SECTIONS) == len(SECTION_IDS)
    # The ZDT1 fixture has no verification stage: one sentence says so, no empty heading.
    verification = text.split('<section id="verification">')[1].split("</section>")[0]
    assert "not run: verification" in verification
    # The answer names the system optimum's wheel and the chosen cell.
    answer = text.split('<section id="answer">')[1].split("</section>")[0]
    targets = json.loads((campaign_dir / "system" / "targets.json").read_text())
    assert format_value(targets["D_w"]) in answer and "cubic" in answer and "SS304" in answer
    # not verified: one line says so and how to verify it
    assert "Not verified:</b> the verification stage has not run" in answer
    assert "<code>snakemake --cores all verify</code>" in answer


class _ThesisTables(HTMLParser):
    """Rows of the page's thesis tables: {table: [[cell text, ...], ...]}."""

    def __init__(self):
        super().__init__()
        self.tables, self.current, self.row, self.cell = {}, None, None, None

    def handle_starttag(self, tag, attrs):
        attrs = dict(attrs)
        if tag == "details" and "thesis" in (attrs.get("class") or ""):
            self.current = self.tables.setdefault(attrs["data-table"], [])
        elif tag == "tr" and self.current is not None:
            self.row = []
        elif tag == "td" and self.row is not None:
            self.cell = ""

    def handle_endtag(self, tag):
        if tag == "details":
            self.current = None
        elif tag == "tr" and self.row:
            self.current.append(self.row)
            self.row = None
        elif tag == "td" and self.cell is not None:
            self.row.append(self.cell)
            self.cell = None

    def handle_data(self, data):
        if self.cell is not None:
            self.cell += data


def test_thesis_tables_carry_the_numbers_the_tests_assert(campaign_dir):
    """One source: every row of comparison_table() on the campaign's optima, as the page shows it."""
    optima = pd.read_parquet(campaign_dir / "system" / "optima.parquet")
    expected = comparison_table(optima, model_parameters(CONFIG["system"]))
    parser = _ThesisTables()
    parser.feed((campaign_dir / "report.html").read_text())
    assert set(parser.tables) == set(expected["table"])
    for table, rows in expected.groupby("table"):
        shown = parser.tables[table]
        assert len(shown) == len(rows)
        for cells, (_, row) in zip(shown, rows.iterrows()):
            quantity, unit, thesis, project, _, status = cells[:6]
            assert (quantity, unit, status) == (row["quantity"], row["unit"], row["status"])
            assert thesis == format_value(row["thesis"]) and project == format_value(row["project"])


def test_every_parquet_carries_units_and_descriptions(campaign_dir):
    """Each column of each Parquet file of the campaign has its unit and description, read
    by pyarrow and by DuckDB (parquet_units.py)."""
    checked = check_campaign(campaign_dir)
    expected = set(CAMPAIGN_TABLES) - {"verify/errors.parquet"}  # the verification stage is not run here
    assert {name for name in checked if "gen_" not in name} == expected
    assert {"component/gen_000/population.parquet", "component/gen_000/objectives.parquet"} <= set(checked)
    assert pq.read_schema(campaign_dir / "system/optima.parquet").field("K_V").metadata[b"unit"] == b"N/m"
    assert set(CATALOG) >= set(CAMPAIGN_TABLES.values()) | set(GENERATION_TABLES.values())


def test_progress_counts_and_the_line_of_each_generation(campaign_dir):
    progress = pd.read_csv(campaign_dir / "component" / "progress.csv")
    population, evaluations = (
        CONFIG["component"]["algorithm"]["population"],
        CONFIG["component"]["algorithm"]["evaluations"],
    )
    assert list(progress["generation"]) == list(range(evaluations // population))
    assert list(progress["evaluations_done"]) == [population * (g + 1) for g in progress["generation"]]
    assert (progress["evaluations_failed"] == 0).all() and (progress["runs"] == population).all()
    assert (progress["seconds_per_evaluation"] > 0).all()
    for row in progress.to_dict("records"):
        log = (campaign_dir / "logs" / "tell_generation" / f"gen_{row['generation']:03d}.log").read_text()
        assert progress_line(row, ("f1", "f2")).split(", hypervolume")[0] in log


def test_provenance_records_commit_config_versions_and_stage_times(campaign_dir):
    provenance = json.loads((campaign_dir / "provenance.json").read_text())
    assert re.fullmatch(r"[0-9a-f]{40}", provenance["git"]["commit"])
    assert (
        provenance["config"]["component"]["algorithm"]["population"] == CONFIG["component"]["algorithm"]["population"]
    )
    assert provenance["config"]["cells"]["targets"] == "thesis"
    assert provenance["libraries"]["pymoo"] and provenance["machine"]["cores"] >= 1
    stages = {job["stage"] for job in provenance["jobs"]}
    assert {"system", "component", "cells"} <= stages
    assert all(job["end"] >= job["start"] for job in provenance["jobs"])


def test_lunarwheel_report_rebuilds_the_page_from_the_folder_alone(campaign_dir, tmp_path):
    copy = tmp_path / "copied" / campaign_dir.name
    shutil.copytree(campaign_dir, copy)
    done = subprocess.run([str(BIN / "lunarwheel"), "report", str(copy)], capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    rebuilt, original = (copy / "report.html").read_text(), (campaign_dir / "report.html").read_text()
    stamp = re.compile(r"page built [^<]* from [^<]*\.")
    assert stamp.sub("", rebuilt) == stamp.sub("", original)


def test_snakemake_report_builds_with_every_figure_and_its_caption(workflow_folder):
    """`snakemake --report` of the same run holds every figure the stages drew, each with its
    caption (workflow/report/<figure>.rst, rendered into the report's page)."""
    snakemake(workflow_folder, "--report", "snakemake-report.zip")
    import zipfile

    with zipfile.ZipFile(workflow_folder / "snakemake-report.zip") as archive:
        names = archive.namelist()
        text = " ".join(
            archive.read(name).decode("utf-8", "replace") for name in names if name.endswith((".html", ".js", ".json"))
        )
    config = yaml.safe_load((workflow_folder / "config.yaml").read_text())
    figures = sorted((workflow_folder / "results" / config["campaign"]).rglob("figures/*.png"))
    assert len(figures) >= 14
    captions = ROOT / "workflow" / "report"
    for figure in figures:
        assert any(name.endswith(figure.name) for name in names), (figure.name, names[:40])
        stem = ("verify_" if figure.parent.parent.name == "verify" else "") + figure.stem
        caption = (captions / f"{stem}.rst").read_text()
        # The caption's first words as the report's HTML carries them (rst rendered, escaped).
        words = " ".join(caption.split()[:6])
        assert html.escape(words, quote=False) in text or words in text, (figure.name, words)
