"""The campaign's archive (every evaluation) and its Pareto set.

``archive.parquet``: one row per evaluated design, in evaluation order (generation, then
index): ids (``evaluation``, ``generation``, ``index``, ``design_id``), the normalised
design ``x_NN`` and the design in physical units, the objectives, the constraint values
``g_compliance`` and ``g_run``, ``status``, ``reason``, ``wall_time_s``, ``solver_version``,
``libraries`` and the deck hash of each scenario (``deck_hash_<scenario>``, the evaluation
key). Built only from verified generations; the figures that depend on timing
(``wall_time_s``) are the ones measured when each evaluation actually ran.

``pareto.parquet``: the archive rows that are feasible (``status == ok``) and not dominated
by any other feasible row in the minimised objectives ``F_k``, each design once.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from ..columns import write_table
from .seal import generation_dir, verified_generations
from .settings import fingerprint, n_generations

__all__ = ["build_archive", "pareto_set", "write_archive"]


def build_archive(generations_dir, settings: dict) -> pd.DataFrame:
    """Concatenate the objectives of every generation of the campaign.

    ``generations_dir`` holds the ``gen_NNN`` folders (``results/<campaign>/component``).

    Raises
    ------
    ValueError
        If a generation is missing or not verified.
    """
    total = n_generations(settings)
    done = verified_generations(generations_dir, fingerprint(settings), limit=total)
    if done < total:
        raise ValueError(
            f"{generation_dir(generations_dir, done)} is not complete and verified ({done}/{total} generations)"
        )
    frames = [pd.read_parquet(generation_dir(generations_dir, g) / "objectives.parquet") for g in range(total)]
    archive = pd.concat(frames, ignore_index=True)
    archive.insert(0, "evaluation", np.arange(len(archive), dtype=np.int64))
    return archive


def pareto_set(archive: pd.DataFrame) -> pd.DataFrame:
    """Feasible, non-dominated rows of the archive (first occurrence of each design)."""
    from pymoo.util.nds.non_dominated_sorting import NonDominatedSorting

    feasible = archive[archive["status"] == "ok"].drop_duplicates("design_id")
    if feasible.empty:
        return feasible.copy()
    f_columns = sorted(c for c in archive.columns if c.startswith("F_"))
    f = feasible[f_columns].to_numpy(dtype=float)
    front = NonDominatedSorting().do(f, only_non_dominated_front=True)
    return feasible.iloc[np.sort(front)].reset_index(drop=True)


def write_archive(generations_dir, settings: dict, archive_path, pareto_path) -> tuple[int, int]:
    """Write ``archive.parquet`` and ``pareto.parquet``; return their row counts."""
    archive = build_archive(generations_dir, settings)
    pareto = pareto_set(archive)
    write_table(archive_path, archive, "component/archive")
    write_table(pareto_path, pareto, "component/pareto")
    return len(archive), len(pareto)
