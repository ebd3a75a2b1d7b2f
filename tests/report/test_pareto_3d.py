"""The interactive 3-D front draws every point in a real browser, with no network fetch."""

from __future__ import annotations

import re
import shutil
import subprocess

import numpy as np
import pytest

from lunarwheel.report.figures import pareto_3d

CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")


@pytest.mark.skipif(CHROMIUM is None, reason="Debian's chromium is not installed (.ci/run installs it)")
def test_pareto_front_draws_one_circle_per_design_and_three_axes(tmp_path):
    rng = np.random.default_rng(1)
    points = [
        (rng.random(3) * [1e-3, 40.0, 1e-4], kind, f"design {k} </script>")
        for k, kind in enumerate(["archive"] * 7 + ["pareto"] * 4 + ["tradeoff"] * 2)
    ]
    page = tmp_path / "front.html"
    page.write_text(
        "<!DOCTYPE html><html><body>" + pareto_3d(points, ["a (m)", "b (1/m^2)", "c (rad)"]) + "</body></html>"
    )
    assert not re.search(r"(src|href)=", page.read_text())
    done = subprocess.run(
        [
            CHROMIUM,
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--virtual-time-budget=5000",
            "--dump-dom",
            page.as_uri(),
        ],
        capture_output=True,
        text=True,
        timeout=180,
    )
    circles = re.findall(r'<circle [^>]*fill="(#[0-9a-f]+)"', done.stdout)
    assert len(circles) == len(points), done.stdout[-1500:]
    assert circles.count("#d62728") == 2 and circles.count("#1f77b4") == 4  # trade-offs red, front blue
    assert len(re.findall(r"<line ", done.stdout)) == 3
    assert "b (1/m^2)" in done.stdout
