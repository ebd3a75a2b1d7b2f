"""The evaluations of a generation: one design on one scenario, and batches of them.

The design is row ``index`` of ``population.parquet``; the evaluator the settings name
(:mod:`lunarwheel.component.evaluators`) runs it through the evaluation cache
(:mod:`lunarwheel.component.cache`), so a design already evaluated is not run again.

A generation's evaluations are numbered design by design, scenario by scenario (design 0
maneuver, design 0 obstacle, design 1 maneuver, ...) and cut into *batches* of
``evaluations_per_job`` consecutive ones: each batch is one evaluation job of the workflow
(one process, one Slurm job), so 2 with the wheelsim evaluator is one design's both
scenarios and 20 the thesis campaign's whole generation. A batch runs up to ``workers``
evaluations at once (one solver process each) and returns its records in its own order,
whatever order they finish in: the records, and so the archive, do not depend on the batch
size or the number of workers. With several workers the runs with the most simulated time
start first (the obstacle drive before the manoeuvre), so that a batch does not end with
one long run while the other workers idle. Each evaluation is cached on its own, so a
batch that is killed runs only its missing evaluations again.

Statuses: ``ok``; ``failed`` (wheelsim exit 2 or 3, or a crash signal, with the solver's
one-line reason); ``timeout`` (the run exceeded the configured wall-clock limit and was
killed); ``infeasible`` (compliance not positive definite, eq 6.1: never simulated);
``absent`` (pymoo asked fewer designs than the population size). A failure is a result:
the campaign goes on and the design counts as infeasible. What is not a result - the
solver missing, exit 1 (cannot write outputs), a kill from outside - raises, so the job
fails and Snakemake's ``--retries`` may run it again.
"""

from __future__ import annotations

import math
from concurrent.futures import FIRST_EXCEPTION, ThreadPoolExecutor, wait

import numpy as np

from .deck import scenario_motion
from .evaluators import evaluator_for

__all__ = ["evaluate_design", "evaluate_batch", "batch_members", "n_batches"]


def _evaluations(settings: dict) -> list[tuple[int, str]]:
    """Every (index, scenario) of a generation, in the order batches are cut from."""
    scenarios = evaluator_for(settings).scenarios
    return [(index, scenario) for index in range(settings["algorithm"]["population"]) for scenario in scenarios]


def n_batches(settings: dict) -> int:
    """Evaluation jobs of one generation: population x scenarios in batches of ``evaluations_per_job``."""
    return math.ceil(len(_evaluations(settings)) / settings["evaluations_per_job"])


def batch_members(settings: dict, batch: int) -> list[tuple[int, str]]:
    """The (index, scenario) pairs of batch ``batch`` of a generation.

    Raises
    ------
    ValueError
        If the generation has no such batch.
    """
    size, total = settings["evaluations_per_job"], n_batches(settings)
    if not 0 <= batch < total:
        raise ValueError(f"batch {batch} does not exist: a generation has batches 0 to {total - 1}")
    return _evaluations(settings)[batch * size : (batch + 1) * size]


def _read_population(population_path) -> list[dict]:
    # pyarrow alone, and ParquetFile rather than read_table: an evaluation job pays neither
    # for importing pandas nor for pyarrow.dataset (read_table's import, ~0.3 s of CPU).
    import pyarrow.parquet as pq

    return pq.ParquetFile(population_path).read().to_pylist()


def _evaluate_row(settings, population, index, scenario, cache, solver, mesh, mesh_info) -> dict:
    if index >= len(population):
        return {"index": index, "scenario": scenario, "status": "absent", "reason": "not asked"}
    row = population[index]
    x = np.array([row[c] for c in row if c.startswith("x_")], dtype=float)
    record = {"generation": int(row["generation"]), "index": index, "design_id": row["design_id"], "scenario": scenario}
    label = f"design={row['design_id']} scenario={scenario}"
    result = evaluator_for(settings).evaluate(x, scenario, cache, label, solver, mesh, mesh_info)
    return {**record, **result}


def evaluate_design(
    settings: dict, population_path, index: int, scenario: str, cache, solver=None, mesh=None, mesh_info=None
) -> dict:
    """Evaluate design ``index`` of a population on one scenario (cached).

    Parameters
    ----------
    settings : dict
        Validated component settings.
    population_path : path
        The generation's ``population.parquet``.
    cache : lunarwheel.component.cache.EvaluationCache
        The campaign's evaluation cache.
    solver, mesh, mesh_info : path, optional
        The wheelsim executable, ``mesh.inp`` and ``mesh.json`` (wheelsim evaluator only).

    Returns
    -------
    dict
        The evaluation record: ``generation``, ``index``, ``design_id``, ``scenario``,
        ``status``, ``reason``, ``key``, ``version``, ``wall_time_s`` (s), ``cached``,
        ``g_compliance`` (-) and the evaluator's figures.
    """
    population = _read_population(population_path)
    return _evaluate_row(settings, population, index, scenario, cache, solver, mesh, mesh_info)


def evaluate_batch(
    settings: dict, population_path, batch: int, cache, solver=None, mesh=None, mesh_info=None, workers: int = 1
) -> list[dict]:
    """Evaluate batch ``batch`` of a population, up to ``workers`` evaluations at once (cached).

    Returns the records of :func:`evaluate_design`, in the order of :func:`batch_members`.
    An evaluation that raises (the solver cannot be run) stops the batch: the evaluations
    already running finish and are cached, the others are not started, and the first
    error is raised.
    """
    if workers < 1:
        raise ValueError(f"workers: {workers} is below 1")
    members = batch_members(settings, batch)
    population = _read_population(population_path)

    def run(member):
        index, scenario = member
        return _evaluate_row(settings, population, index, scenario, cache, solver, mesh, mesh_info)

    if workers == 1 or len(members) == 1:
        return [run(member) for member in members]
    # Longest runs first (the scenario with the most simulated time), so that the batch
    # does not end with one long run on one worker while the others have nothing left.
    order = sorted(range(len(members)), key=lambda k: -_simulated_time(settings, members[k][1]))
    # Threads, not processes: each one waits on its own solver process (the GIL is free
    # meanwhile); the Python work per evaluation (deck text, reading the summary) is small.
    with ThreadPoolExecutor(max_workers=min(workers, len(members))) as pool:
        futures = {k: pool.submit(run, members[k]) for k in order}
        done, _ = wait(futures.values(), return_when=FIRST_EXCEPTION)
        failed = [futures[k] for k in order if futures[k] in done and futures[k].exception() is not None]
        if failed:
            for future in futures.values():
                future.cancel()
            raise failed[0].exception()
    return [futures[k].result() for k in range(len(members))]


def _simulated_time(settings: dict, scenario: str) -> float:
    """Simulated time of one run of ``scenario`` (s, settling and drive); 0 if not a drive."""
    drive = settings["scenarios"].get(scenario)
    if drive is None:
        return 0.0
    return settings["simulation"]["settle_time"] + scenario_motion(drive, settings["simulation"])["drive_time"]
