"""The component campaign in one process, without Snakemake.

The same steps, files and package functions as the Snakemake rules
(``workflow/rules/component.smk``), run one after the other: ask, every batch of
evaluations, collect, tell, generation by generation, then the progress table and the archive. It resumes from
the last verified generation like the workflow does. Useful on a machine without
Snakemake, to fabricate a long campaign for scale checks, and as the uninterrupted
reference the workflow's resumed runs are compared with.
"""

from __future__ import annotations

from pathlib import Path

import pandas as pd

from ..atomic_io import write_json_atomic
from ..columns import write_table
from .archive import write_archive
from .cache import EvaluationCache
from .driver import ask_step, tell_step
from .evaluate import evaluate_batch, n_batches
from .evaluators import evaluator_for
from .mesh import write_wheel_mesh
from .objectives import generation_objectives
from .progress import write_progress
from .seal import generation_dir, verified_generations
from .settings import component_settings, fingerprint, n_generations, write_campaign_file

__all__ = ["run_campaign_local"]


def run_campaign_local(
    component_dir,
    settings: dict,
    stop: int | None = None,
    solver: str | None = None,
    archive: bool = True,
    workers: int = 1,
) -> int:
    """Run generations up to ``stop`` (default: the whole budget); return generations done.

    Each batch of ``evaluations_per_job`` evaluations runs ``workers`` at once, as an
    evaluation job with that many threads does.

    Writes exactly the files of the workflow under ``component_dir``
    (``results/<campaign>/component``): ``progress.csv`` after every generation, and
    ``archive.parquet``/``pareto.parquet`` when the campaign is complete and ``archive``
    is true.
    """
    component_dir = Path(component_dir)
    settings = component_settings(settings)
    evaluator = evaluator_for(settings)
    total = n_generations(settings)
    stop = total if stop is None else min(stop, total)
    if not (component_dir / "campaign.json").exists():
        write_campaign_file(settings, component_dir / "campaign.json")
    mesh, mesh_info = component_dir / "mesh" / "mesh.inp", component_dir / "mesh" / "mesh.json"
    if evaluator.uses_solver and not mesh_info.exists():
        write_wheel_mesh(settings, mesh, mesh_info)
    solver = solver or settings["solver"]
    cache = EvaluationCache(component_dir / "evals", component_dir / "evaluations.log")
    start = verified_generations(component_dir, fingerprint(settings), limit=stop)
    for generation in range(start, stop):
        gdir = generation_dir(component_dir, generation)
        previous = generation_dir(component_dir, generation - 1) if generation else None
        ask_step(
            settings,
            generation,
            previous / "algorithm.pkl" if previous else None,
            gdir / "population.parquet",
            gdir / "asked.pkl",
        )
        records = []
        for batch in range(n_batches(settings)):
            batch_records = evaluate_batch(
                settings, gdir / "population.parquet", batch, cache, solver, mesh, mesh_info, workers
            )
            write_json_atomic(gdir / "evals" / f"batch_{batch}.json", batch_records)
            records += [record for record in batch_records if record["status"] != "absent"]
        population = pd.read_parquet(gdir / "population.parquet")
        write_table(
            gdir / "objectives.parquet", generation_objectives(settings, population, records), "component/objectives"
        )
        tell_step(
            settings,
            generation,
            gdir / "asked.pkl",
            gdir / "objectives.parquet",
            gdir / "algorithm.pkl",
            gdir / "state.json",
            previous / "state.json" if previous else None,
        )
        write_progress(component_dir, settings, generation + 1, component_dir / "progress.csv")
    if archive and stop == total:
        write_archive(component_dir, settings, component_dir / "archive.parquet", component_dir / "pareto.parquet")
    return stop
