"""Figures of the verification: lattice against homogeneous objectives, and Table 6-11."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from .coupling import OBJECTIVES  # noqa: E402

__all__ = ["wheel_objectives", "plot_objectives", "plot_system"]

_LABELS = {
    "max_lateral_deflection": "max lateral deflection (m)",
    "rms_contact_area": "RMS contact area (m$^2$)",
    "max_torsional_deflection": "max torsional deflection (rad)",
}


def wheel_objectives(table):
    """One row per verified wheel: each objective from the scenario that defines it (the
    other scenario's row holds NaN there), with its homogeneous value and system target."""
    keys = ["tradeoff", "cell", "material"]
    agg = {}
    for column, (_, symbol) in OBJECTIVES.items():
        for name in (column, f"homogeneous_{column}", f"sys_{symbol}", f"e_{symbol}", f"e_sys_{symbol}"):
            if name in table.columns:
                agg[name] = "max"  # NaN-skipping: the defining scenario's value
    return table.groupby(keys, sort=False).agg(agg).reset_index()


def _save(fig, path):
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(path.stem + ".tmp" + path.suffix)
    fig.savefig(tmp, dpi=120)
    plt.close(fig)
    tmp.replace(path)


def plot_objectives(table, path):
    """Per objective, the lattice wheel's value against its homogeneous trade-off's, one bar
    pair per verified wheel (Table 6-10 as a figure)."""
    wheels = wheel_objectives(table) if len(table) else table
    fig, axes = plt.subplots(1, 3, figsize=(13, 4.2))
    labels = [f"{r.tradeoff}\n{r.cell}/{r.material}" for r in wheels.itertuples()] if len(wheels) else []
    x = np.arange(len(labels))
    for ax, column in zip(axes, OBJECTIVES):
        if len(wheels):
            ax.bar(x - 0.2, wheels[f"homogeneous_{column}"], 0.4, label="homogeneous trade-off")
            ax.bar(x + 0.2, wheels[column], 0.4, label="lattice wheel")
        ax.set_xticks(x, labels, fontsize=7)
        ax.set_title(_LABELS[column], fontsize=9)
    axes[0].legend(fontsize=8)
    if not len(wheels):
        fig.suptitle("no feasible cell was verified")
    fig.tight_layout()
    _save(fig, path)


def plot_system(table, path):
    """Per objective, lattice and homogeneous wheels against the system target (Table 6-11),
    on a log scale (the thesis's errors span orders of magnitude)."""
    wheels = wheel_objectives(table) if len(table) else table
    fig, axes = plt.subplots(1, 3, figsize=(13, 4.2))
    labels = [f"{r.tradeoff}\n{r.cell}/{r.material}" for r in wheels.itertuples()] if len(wheels) else []
    x = np.arange(len(labels))
    for ax, (column, (_, symbol)) in zip(axes, OBJECTIVES.items()):
        if len(wheels):
            ax.bar(x - 0.2, wheels[f"homogeneous_{column}"].abs(), 0.4, label="homogeneous trade-off")
            ax.bar(x + 0.2, wheels[column].abs(), 0.4, label="lattice wheel")
            ax.axhline(float(wheels[f"sys_{symbol}"].iloc[0]), color="k", ls="--", label="system target (q_k)")
            ax.set_yscale("log")
        ax.set_xticks(x, labels, fontsize=7)
        ax.set_title(_LABELS[column], fontsize=9)
    axes[0].legend(fontsize=8)
    fig.tight_layout()
    _save(fig, path)
