"""Batches of evaluations: how a generation is cut into jobs, and what a batch job does.

- The batches of a generation cover each (design, scenario) exactly once, design by design;
  2 with the wheelsim evaluator is one design's both scenarios.
- A batch with two workers runs two solver processes at once: the stand-in solver here
  waits until its peer has started too, and gives up (exit 1, which the evaluator raises)
  when none comes, so the test cannot pass with the evaluations run one after the other.
  Its records equal those of the same batch run with one worker, in the same order.
  The runs with the most simulated time (the obstacle drive) start first.
- A batch stopped by an evaluation that raises (the solver cannot write its outputs) keeps
  what finished: run again, it runs only the missing evaluations (``evaluations.log``
  names every key once), with the records of an uninterrupted batch.
- The campaign's archive is the same for 1 and 5 evaluations per job (ZDT1 through the
  workflow; 6 and 2 evaluation jobs per generation).
"""

import json
import sys
from pathlib import Path

import pandas as pd
import pyarrow as pa
import pyarrow.parquet as pq
import pytest
from campaign_helpers import archive_target, comparable, make_workflow, run_snakemake, zdt1_config

from lunarwheel.component.cache import EvaluationCache
from lunarwheel.component.driver import design_columns
from lunarwheel.component.evaluate import batch_members, evaluate_batch, n_batches
from lunarwheel.component.local import run_campaign_local
from lunarwheel.component.mesh import write_wheel_mesh
from lunarwheel.component.settings import component_settings

FAKE = Path(__file__).with_name("fake_wheelsim.py")

# A stand-in wheelsim that starts, announces itself in RENDEZVOUS and waits there for as many
# solver processes as PEERS before behaving as fake_wheelsim.py; alone for 30 s, it exits 1
# (cannot write outputs), which is not a result: the evaluator raises.
RENDEZVOUS_SOLVER = """#!{python}
import os, runpy, sys, time
from pathlib import Path
if sys.argv[1:] != ["--version"]:
    meeting = Path({meeting!r})
    (meeting / str(os.getpid())).touch()
    deadline = time.monotonic() + 30
    while len(list(meeting.iterdir())) < {peers}:
        if time.monotonic() > deadline:
            print("wheelsim: cannot write outputs: no peer started", file=sys.stderr)
            sys.exit(1)
        time.sleep(0.02)
sys.argv[0] = {fake!r}
runpy.run_path({fake!r}, run_name="__main__")
"""


# A stand-in wheelsim that counts its runs in COUNT and cannot write its outputs (exit 1)
# from the third on; otherwise fake_wheelsim.py.
FAILING_SOLVER = """#!{python}
import runpy, sys
from pathlib import Path
if sys.argv[1:] != ["--version"]:
    count = Path({count!r})
    runs = int(count.read_text()) + 1 if count.exists() else 1
    count.write_text(str(runs))
    if runs >= 3:
        print("wheelsim: cannot write outputs", file=sys.stderr)
        sys.exit(1)
sys.argv[0] = {fake!r}
runpy.run_path({fake!r}, run_name="__main__")
"""


# A stand-in wheelsim that notes in STARTS, when it starts, whether its deck is the
# obstacle drive (it has a step); otherwise fake_wheelsim.py.
LOGGING_SOLVER = """#!{python}
import os, runpy, sys
if sys.argv[1:] != ["--version"]:
    with open(sys.argv[1]) as deck:
        kind = "obstacle" if "*OBSTACLE" in deck.read() else "maneuver"
    fd = os.open({starts!r}, os.O_WRONLY | os.O_APPEND | os.O_CREAT, 0o644)
    os.write(fd, (kind + "\\n").encode())
    os.close(fd)
sys.argv[0] = {fake!r}
runpy.run_path({fake!r}, run_name="__main__")
"""


def _solver(tmp_path: Path, name: str, peers: int) -> str:
    meeting = tmp_path / f"{name}-meeting"
    meeting.mkdir()
    path = tmp_path / name
    path.write_text(RENDEZVOUS_SOLVER.format(python=sys.executable, meeting=str(meeting), peers=peers, fake=str(FAKE)))
    path.chmod(0o755)
    return str(path)


def _wheelsim_generation(tmp_path: Path, population: int, evaluations_per_job: int):
    """Settings, a population.parquet of admissible designs the fake solver accepts, the mesh."""
    settings = component_settings(
        {
            "evaluator": "wheelsim",
            "mesh": {"radial": 1, "circumferential": 8, "axial": 1},
            "algorithm": {"population": population, "evaluations": population},
            "evaluations_per_job": evaluations_per_job,
        }
    )
    # Moduli a third of the way up their bounds (below the fake solver's failure limits),
    # Poisson's ratios zero: the compliance is positive definite.
    columns = design_columns(settings)
    rows = [[0.2 + 0.05 * i, *[0.3 + 0.01 * i] * 6, 0.5, 0.5, 0.5] for i in range(population)]
    table = {"generation": [0] * population, "index": list(range(population))}
    table["design_id"] = [f"design{i}" for i in range(population)]
    for k, name in enumerate(columns):
        table[name] = [row[k] for row in rows]
    population_path = tmp_path / "population.parquet"
    pq.write_table(pa.table(table), population_path)
    mesh, mesh_info = tmp_path / "mesh.inp", tmp_path / "mesh.json"
    write_wheel_mesh(settings, mesh, mesh_info)
    return settings, population_path, mesh, mesh_info


def _cache(folder: Path) -> EvaluationCache:
    return EvaluationCache(folder / "evals", folder / "evaluations.log")


def _journal_keys(cache: EvaluationCache) -> list[str]:
    return [line.split()[1] for line in cache.journal.read_text().splitlines()]


def _without_measured(records):
    return [{k: v for k, v in r.items() if k not in ("wall_time_s", "cached")} for r in records]


def test_batches_cover_a_generation_once_design_by_design():
    settings = component_settings({"algorithm": {"population": 7, "evaluations": 7}, "evaluations_per_job": 3})
    assert n_batches(settings) == 5  # 14 evaluations in 3 + 3 + 3 + 3 + 2
    members = [member for batch in range(5) for member in batch_members(settings, batch)]
    assert members == [(i, s) for i in range(7) for s in ("maneuver", "obstacle")]
    assert batch_members(settings, 4) == [(6, "maneuver"), (6, "obstacle")]
    with pytest.raises(ValueError, match="batch 5 does not exist: a generation has batches 0 to 4"):
        batch_members(settings, 5)
    per_design = {**settings, "evaluations_per_job": 2}
    assert [batch_members(per_design, b) for b in (0, 6)] == [
        [(0, "maneuver"), (0, "obstacle")],
        [(6, "maneuver"), (6, "obstacle")],
    ]


def test_two_workers_run_two_solvers_at_once_with_the_records_of_one(tmp_path):
    settings, population, mesh, mesh_info = _wheelsim_generation(tmp_path, population=2, evaluations_per_job=4)
    paired = evaluate_batch(
        settings, population, 0, _cache(tmp_path / "two"), _solver(tmp_path, "paired", 2), mesh, mesh_info, workers=2
    )
    alone = evaluate_batch(
        settings, population, 0, _cache(tmp_path / "one"), _solver(tmp_path, "alone", 1), mesh, mesh_info, workers=1
    )
    assert [(r["index"], r["scenario"]) for r in paired] == batch_members(settings, 0)
    assert all(r["status"] == "ok" and not r["cached"] for r in paired)
    assert _without_measured(paired) == _without_measured(alone)
    assert len(set(_journal_keys(_cache(tmp_path / "two")))) == 4


def test_the_longest_runs_start_first(tmp_path):
    """The obstacle drive (2.3 s simulated) before the manoeuvre (0.8 s), records in batch order."""
    settings, population, mesh, mesh_info = _wheelsim_generation(tmp_path, population=3, evaluations_per_job=6)
    starts = tmp_path / "starts.log"
    solver = tmp_path / "logging-wheelsim"
    solver.write_text(LOGGING_SOLVER.format(python=sys.executable, starts=str(starts), fake=str(FAKE)))
    solver.chmod(0o755)
    records = evaluate_batch(settings, population, 0, _cache(tmp_path), str(solver), mesh, mesh_info, workers=2)
    assert [(r["index"], r["scenario"]) for r in records] == batch_members(settings, 0)
    # A maneuver is taken only once two runs have finished, and each run notes its start
    # before it finishes: the first two notes are obstacles (in batch order: maneuver first).
    started = starts.read_text().split()
    assert started[:2] == ["obstacle"] * 2 and sorted(started) == ["maneuver"] * 3 + ["obstacle"] * 3


def test_a_stopped_batch_runs_only_its_missing_evaluations_again(tmp_path):
    settings, population, mesh, mesh_info = _wheelsim_generation(tmp_path, population=3, evaluations_per_job=6)
    # Caches at the same depth below the mesh: the decks name it by the same relative path.
    cache = _cache(tmp_path / "resumed")
    # The third run cannot write its outputs (exit 1): the batch stops there.
    failing = tmp_path / "failing-wheelsim"
    failing.write_text(FAILING_SOLVER.format(python=sys.executable, count=str(tmp_path / "runs"), fake=str(FAKE)))
    failing.chmod(0o755)
    with pytest.raises(RuntimeError, match="wheelsim exit 1"):
        evaluate_batch(settings, population, 0, cache, str(failing), mesh, mesh_info, workers=1)
    assert len(_journal_keys(cache)) == 2
    resumed = evaluate_batch(settings, population, 0, cache, str(FAKE), mesh, mesh_info, workers=2)
    assert [r["cached"] for r in resumed] == [True, True, False, False, False, False]
    keys = _journal_keys(cache)
    assert len(keys) == len(set(keys)) == 6
    fresh = evaluate_batch(settings, population, 0, _cache(tmp_path / "fresh"), str(FAKE), mesh, mesh_info)
    assert _without_measured(resumed) == _without_measured(fresh)


def test_archive_is_independent_of_evaluations_per_job(tmp_path):
    config = zdt1_config("batches", population=6, evaluations=12, seed=11)
    archives = {}
    for per_job in (1, 5):
        config["component"]["evaluations_per_job"] = per_job
        folder = make_workflow(tmp_path / f"per{per_job}", config)
        run_snakemake(folder, 2, archive_target(config))
        component = folder / "results" / "batches" / "component"
        batch_files = sorted(p.name for p in (component / "gen_001" / "evals").glob("batch_*.json"))
        assert batch_files == [f"batch_{b}.json" for b in range(6 if per_job == 1 else 2)]
        last = json.loads((component / "gen_001" / "evals" / batch_files[-1]).read_text())
        assert [(r["index"], r["scenario"]) for r in last] == [(5, "analytic")]  # 6 = 5 + 1
        archives[per_job] = comparable(pd.read_parquet(component / "archive.parquet"))
    assert len(archives[1]) == 12
    pd.testing.assert_frame_equal(archives[1], archives[5])
    reference = tmp_path / "reference" / "component"
    run_campaign_local(reference, config["component"], workers=2)
    pd.testing.assert_frame_equal(archives[5], comparable(pd.read_parquet(reference / "archive.parquet")))
