"""Figures of the report: the stages' PNGs embedded with captions, and the component
Pareto front as an interactive 3-D scatter drawn in the page itself.

The PNGs are embedded as ``data:`` URIs, so the page needs no other file. The 3-D front is
an inline SVG redrawn by a few lines of JavaScript (drag to turn it, hover a point for its
values): no library and no network fetch, so it works offline and in any browser; the
same points are listed in the front's table below it.
"""

from __future__ import annotations

import base64
import html
import json
from pathlib import Path

import numpy as np

__all__ = ["CAPTIONS", "caption_of", "embedded_figure", "pareto_3d"]

# File name -> caption: what the figure shows and where the thesis shows the same.
CAPTIONS = {
    "fig_4_5_prospecting_optima.png": "Prospecting objectives f1-f6, each normalised by its largest value, at each "
    "single-objective optimum (thesis Figure 4.5).",
    "fig_4_6_berm_optima.png": "Berm-building objectives f7-f14 at each single-objective optimum (thesis Figure 4.6).",
    "fig_A1_prospecting_power_energy.png": "Prospecting power and energy against the swept wheel and rover "
    "parameters (thesis Figure A.1).",
    "fig_A2_prospecting_energy.png": "Prospecting energy per scenario (thesis Figure A.2).",
    "fig_A3_berm_power.png": "Berm-building power, bucket empty and full, and excavation (thesis Figure A.3).",
    "fig_A4_berm_energy.png": "Berm-building energy per trip (thesis Figure A.4).",
    "fig_A5_berm_distance_time.png": "Berm-building distance and duration against the rover coefficients "
    "(thesis Figure A.5).",
    "fig_A6_trafficability.png": "Trafficability: rolling resistance, drawbar pull and tractive efficiency "
    "(thesis Figure A.6).",
    "fig_A7_maneuverability.png": "Maneuverability: skid-steer resistance and steering efficiency (thesis Figure A.7).",
    "fig_A8_dynamic_terrainability.png": "Dynamic terrainability: ride comfort and road holding of the quarter car "
    "(thesis Figure A.8).",
    "objective_planes.png": "Every feasible evaluated design in each pair of objective planes, the Pareto set and "
    "the trade-offs, axes normalised by each objective's largest value (thesis Figure 6.3).",
    "tradeoff_objectives.png": "Objectives of the trade-off designs ML, MA, MT, TO-1..3 (thesis Figure 6.4).",
    "hypervolume.png": "Hypervolume of the front after each generation (progress.csv).",
    "cell_errors.png": "Property errors of the fitted unit cells per trade-off and cell type (thesis Tables 6-6 to 6-9).",
}


def caption_of(path: Path) -> str:
    """The figure's caption (its file name, if it has none)."""
    return CAPTIONS.get(path.name, path.stem.replace("_", " "))


def embedded_figure(path: Path) -> str:
    """A ``<figure>`` with the PNG embedded and its caption."""
    encoded = base64.b64encode(Path(path).read_bytes()).decode("ascii")
    caption = html.escape(caption_of(Path(path)))
    return (
        f'<figure><img src="data:image/png;base64,{encoded}" alt="{caption}">'
        f"<figcaption>{caption} <span class='path'>{html.escape(Path(path).name)}</span></figcaption></figure>"
    )


_SCRIPT = """
(function () {
  const svg = document.getElementById(__ID__), data = __DATA__, size = 420, c = size / 2;
  let yaw = -0.7, pitch = 0.45, drag = null;
  const ns = "http://www.w3.org/2000/svg", tip = svg.parentNode.querySelector(".tip");
  function project(p) {
    const x = p[0] - 0.5, y = p[1] - 0.5, z = p[2] - 0.5;
    const x1 = Math.cos(yaw) * x - Math.sin(yaw) * y, y1 = Math.sin(yaw) * x + Math.cos(yaw) * y;
    const y2 = Math.cos(pitch) * y1 - Math.sin(pitch) * z, z2 = Math.sin(pitch) * y1 + Math.cos(pitch) * z;
    return [c + 230 * x1, c - 230 * z2, y2];
  }
  function el(name, attrs) {
    const e = document.createElementNS(ns, name);
    for (const k in attrs) e.setAttribute(k, attrs[k]);
    return e;
  }
  function draw() {
    while (svg.firstChild) svg.removeChild(svg.firstChild);
    const o = project([0, 0, 0]);
    data.axes.forEach(function (label, k) {
      const end = [0, 0, 0]; end[k] = 1; const e = project(end);
      svg.appendChild(el("line", {x1: o[0], y1: o[1], x2: e[0], y2: e[1], stroke: "#888"}));
      const t = el("text", {x: e[0], y: e[1], "font-size": 11, fill: "#444"}); t.textContent = label;
      svg.appendChild(t);
    });
    const pts = data.points.map(function (p) { return [project(p.u), p]; });
    pts.sort(function (a, b) { return b[0][2] - a[0][2]; });
    pts.forEach(function (item) {
      const q = item[0], p = item[1];
      const dot = el("circle", {cx: q[0], cy: q[1], r: p.kind === "tradeoff" ? 6 : 4,
        fill: p.kind === "tradeoff" ? "#d62728" : (p.kind === "pareto" ? "#1f77b4" : "#bbb"),
        stroke: "#222", "stroke-width": 0.5, class: "point"});
      dot.addEventListener("mouseenter", function () { tip.textContent = p.label; });
      svg.appendChild(dot);
    });
  }
  svg.addEventListener("mousedown", function (e) { drag = [e.clientX, e.clientY]; });
  window.addEventListener("mouseup", function () { drag = null; });
  window.addEventListener("mousemove", function (e) {
    if (!drag) return;
    yaw += (e.clientX - drag[0]) * 0.01; pitch += (e.clientY - drag[1]) * 0.01; drag = [e.clientX, e.clientY];
    draw();
  });
  draw();
})();
"""


def pareto_3d(points, axes, element_id="pareto3d") -> str:
    """An interactive 3-D scatter of objective vectors, as inline SVG and JavaScript.

    Parameters
    ----------
    points : list of (values, kind, label)
        ``values`` the three objectives (any units), ``kind`` one of ``archive``,
        ``pareto``, ``tradeoff`` (grey, blue, red), ``label`` the text shown on hover.
    axes : list of str
        The three axis labels (with units).
    """
    values = np.asarray([p[0] for p in points], dtype=float)
    low, high = values.min(axis=0), values.max(axis=0)
    span = np.where(high > low, high - low, 1.0)
    data = {
        "axes": list(axes),
        "points": [
            {"u": [round(float(v), 4) for v in (np.asarray(p[0]) - low) / span], "kind": p[1], "label": p[2]}
            for p in points
        ],
    }
    # "</" would end the script element early inside a label.
    script = _SCRIPT.replace("__ID__", json.dumps(element_id)).replace(
        "__DATA__", json.dumps(data).replace("</", "<\\/")
    )
    return (
        f'<div class="plot3d"><svg id="{element_id}" width="420" height="420" role="img" '
        f'aria-label="Pareto front in 3-D"></svg><p class="tip note">drag to turn; hover a point for its values</p>'
        f"<script>{script}</script></div>"
    )
