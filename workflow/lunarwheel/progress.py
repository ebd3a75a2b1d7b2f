"""Progress of the component campaign: one line per generation and ``progress.csv``.

The line gives the generation, evaluations done / total, the hypervolume of the current
front (pymoo's HV indicator of the feasible non-dominated designs of the population,
against the configured reference point), the best value of each objective so far and the
estimated time left (mean wall time per generation so far times the generations left).
``progress.csv`` gets one row per generation; re-telling a generation after an interruption
replaces its row instead of duplicating it.
"""

from __future__ import annotations

import io
from pathlib import Path

import numpy as np
import pandas as pd

from .atomic_io import write_text_atomic

__all__ = ["reference_point", "front_hypervolume", "append_progress", "progress_line"]


def reference_point(settings: dict) -> np.ndarray:
    """Hypervolume reference point in objective units (config or the documented default)."""
    if settings["hypervolume_reference"] is not None:
        return np.asarray(settings["hypervolume_reference"], dtype=float)
    if settings["evaluator"] == "zdt1":
        return np.array([1.1, 1.1])
    return np.array([0.2, 1000.0, 0.2])


def front_hypervolume(algorithm, settings: dict) -> float:
    """Hypervolume of the algorithm's feasible non-dominated designs (objective units)."""
    from pymoo.indicators.hv import HV
    from pymoo.util.nds.non_dominated_sorting import NonDominatedSorting

    pop = algorithm.pop
    f = np.asarray(pop.get("F"), dtype=float)
    cv = np.asarray(pop.get("CV"), dtype=float).reshape(len(pop), -1)[:, 0] if pop.get("CV") is not None else np.zeros(len(pop))
    feasible = f[cv <= 0.0]
    ref = reference_point(settings)
    if len(feasible) == 0 or len(ref) != f.shape[1]:
        return 0.0
    front = feasible[NonDominatedSorting().do(feasible, only_non_dominated_front=True)]
    return float(HV(ref_point=ref)(front))


def append_progress(path, row: dict) -> None:
    """Add (or replace) the row of ``row['generation']`` in ``progress.csv``, atomically."""
    path = Path(path)
    new = pd.DataFrame([row])
    if path.exists():
        old = pd.read_csv(path)
        old = old[old["generation"] != row["generation"]]
        new = pd.concat([old, new], ignore_index=True).sort_values("generation")
    buffer = io.StringIO()
    new.to_csv(buffer, index=False)
    write_text_atomic(path, buffer.getvalue())


def progress_line(row: dict, names: list[str]) -> str:
    """The human-readable progress line of one generation."""
    best = ", ".join(
        f"{name}={row[f'best_{name}']:.4g}" if row[f"best_{name}"] is not None else f"{name}=none"
        for name in names
    )
    eta = int(round(row["eta_s"]))
    return (
        f"generation {row['generation']}: evaluations {row['evaluations_done']}/{row['evaluations_total']}, "
        f"hypervolume {row['hypervolume']:.6g}, best {best}, "
        f"time left {eta // 3600}:{eta % 3600 // 60:02d}:{eta % 60:02d}"
    )
