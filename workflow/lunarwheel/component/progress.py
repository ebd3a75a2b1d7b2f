"""Progress of the component campaign: one line per generation and ``progress.csv``.

The line gives the generation, evaluations done / total, how many of the generation's
designs failed (solver failure or timeout) or were infeasible (never simulated), how many
of its solver runs came from the evaluation cache, the hypervolume of the current front
(pymoo's HV indicator of the feasible non-dominated designs of the population, against the
configured reference point), the best value of each objective so far, the wall time per
evaluation of the generation (ask to tell, over its designs: what the campaign costs per
design on this machine, cores included) and the estimated time left (mean wall time per
generation so far times the generations left). The seal (``state.json``) holds the running
figures; the counts come from the generation's ``objectives.parquet`` and evaluation
records. The tell step prints the line (the log of each generation), and ``progress.csv``
gathers one row per generation.

Columns of ``progress.csv``: ``generation``; ``evaluations_done`` and ``evaluations_total``
(designs, cumulative); ``evaluations_failed``, ``evaluations_infeasible`` (designs of the
generation); ``runs`` and ``runs_cached`` (scenario runs of the generation, and those
served from the cache); ``hypervolume`` (objective units); ``best_<objective>``
(objective units); ``seconds_per_evaluation`` (s); ``eta_s`` (s). The measured ones
(:data:`MEASURED_COLUMNS`) legitimately differ between a resumed and an uninterrupted run.
"""

from __future__ import annotations

import io
import json
from pathlib import Path

import numpy as np
import pandas as pd

from ..atomic_io import write_text_atomic
from .evaluators import evaluator_for
from .seal import generation_dir, read_state
from .settings import n_generations

__all__ = [
    "MEASURED_COLUMNS",
    "reference_point",
    "front_hypervolume",
    "generation_counts",
    "progress_row",
    "progress_line",
    "write_progress",
]

# Timing, and what the cache served (a resumed run finds its own earlier runs there).
MEASURED_COLUMNS = ("runs_cached", "seconds_per_evaluation", "eta_s")


def reference_point(settings: dict) -> np.ndarray:
    """Hypervolume reference point in objective units (config or the evaluator's default)."""
    if settings["hypervolume_reference"] is not None:
        return np.asarray(settings["hypervolume_reference"], dtype=float)
    return np.asarray(evaluator_for(settings).default_reference, dtype=float)


def front_hypervolume(algorithm, settings: dict) -> float:
    """Hypervolume of the algorithm's feasible non-dominated designs (objective units)."""
    from pymoo.indicators.hv import HV
    from pymoo.util.nds.non_dominated_sorting import NonDominatedSorting

    pop = algorithm.pop
    f = np.asarray(pop.get("F"), dtype=float)
    cv = (
        np.asarray(pop.get("CV"), dtype=float).reshape(len(pop), -1)[:, 0]
        if pop.get("CV") is not None
        else np.zeros(len(pop))
    )
    feasible = f[cv <= 0.0]
    ref = reference_point(settings)
    if len(feasible) == 0 or len(ref) != f.shape[1]:
        return 0.0
    front = feasible[NonDominatedSorting().do(feasible, only_non_dominated_front=True)]
    return float(HV(ref_point=ref)(front))


def generation_counts(folder) -> dict:
    """Failed and infeasible designs, runs and cached runs of one ``gen_NNN`` folder.

    From its ``objectives.parquet`` (a design's status) and ``evals/*.json`` (each scenario
    run's record, ``cached`` when the evaluation cache served it).
    """
    import pyarrow.parquet as pq

    folder = Path(folder)
    status = pq.read_table(folder / "objectives.parquet", columns=["status"]).column("status").to_pylist()
    records = []
    for path in sorted((folder / "evals").glob("*.json")):
        with open(path, encoding="utf-8") as stream:
            loaded = json.load(stream)
        # A batch job's file holds the list of its records.
        records.extend(loaded if isinstance(loaded, list) else [loaded])
    runs = [r for r in records if r.get("status") not in ("absent", "infeasible")]
    return {
        "designs": len(status),
        "evaluations_failed": sum(s in ("failed", "timeout") for s in status),
        "evaluations_infeasible": sum(s == "infeasible" for s in status),
        "runs": len(runs),
        "runs_cached": sum(bool(r.get("cached")) for r in runs),
    }


def progress_row(state: dict, settings: dict, objectives_path=None) -> dict:
    """The progress figures of one generation from its seal (``state.json``) and, for the
    counts of failures and cached runs, its ``objectives.parquet`` with the evaluation
    records beside it (``gen_NNN/evals/``; omitted: the counts are left empty)."""
    generation = state["generation"]
    total_generations = n_generations(settings)
    eta = state["elapsed_total_s"] / (generation + 1) * max(total_generations - generation - 1, 0)
    counts = generation_counts(Path(objectives_path).parent) if objectives_path is not None else {}
    designs = counts.get("designs") or settings["algorithm"]["population"]
    return {
        "generation": generation,
        "evaluations_done": state["evaluations_done"],
        "evaluations_total": total_generations * settings["algorithm"]["population"],
        "evaluations_failed": counts.get("evaluations_failed"),
        "evaluations_infeasible": counts.get("evaluations_infeasible"),
        "runs": counts.get("runs"),
        "runs_cached": counts.get("runs_cached"),
        "hypervolume": state["hypervolume"],
        **{f"best_{name}": state["best"][name] for name in evaluator_for(settings).objectives},
        "seconds_per_evaluation": state["elapsed_s"] / designs,
        "eta_s": eta,
    }


def progress_line(row: dict, names) -> str:
    """The human-readable progress line of one generation."""
    best = ", ".join(
        f"{name}={row[f'best_{name}']:.4g}" if row[f"best_{name}"] is not None else f"{name}=none" for name in names
    )
    eta = int(round(row["eta_s"]))
    counts = ""
    if row.get("runs") is not None:
        counts = (
            f" ({row['evaluations_failed']} failed, {row['evaluations_infeasible']} infeasible, "
            f"{row['runs_cached']} of {row['runs']} runs cached)"
        )
    return (
        f"generation {row['generation']}: evaluations {row['evaluations_done']}/{row['evaluations_total']}{counts}, "
        f"hypervolume {row['hypervolume']:.6g}, best {best}, "
        f"{row['seconds_per_evaluation']:.3g} s per evaluation, "
        f"time left {eta // 3600}:{eta % 3600 // 60:02d}:{eta % 60:02d}"
    )


def write_progress(generations_dir, settings: dict, generations: int, path) -> pd.DataFrame:
    """Write ``progress.csv``: one row per generation 0 .. ``generations`` - 1, from the seals."""
    rows = []
    for g in range(generations):
        folder = generation_dir(generations_dir, g)
        rows.append(progress_row(read_state(folder / "state.json")[0], settings, folder / "objectives.parquet"))
    frame = pd.DataFrame(rows)
    buffer = io.StringIO()
    frame.to_csv(buffer, index=False)
    write_text_atomic(path, buffer.getvalue())
    return frame
