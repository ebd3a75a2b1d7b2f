"""One evaluation of the component campaign: a design on one scenario, cached by content.

An evaluation is identified by its *key*: the SHA-256 of the deck text and the evaluator's
version (``wheelsim --version``, or pymoo's for the analytic ZDT1 evaluator). Results live
in ``results/<campaign>/component/evals/<key>/`` (the deck, the solver's outputs and
``result.json``); an evaluation whose key is already there is never run again, whichever
generation, campaign restart or trade-off asks for it. The folder is built under a
temporary name and renamed when complete, so an interrupted run leaves no entry.

Statuses: ``ok``; ``failed`` (wheelsim exit 2 or 3, or a crash signal, with the solver's
one-line reason); ``timeout`` (the run exceeded the configured wall-clock limit and was
killed); ``infeasible`` (compliance not positive definite, eq 6.1: never simulated);
``absent`` (pymoo asked fewer designs than the population size). A timeout is not cached
(it depends on the limit, not on the deck). A failure is a result:
the campaign goes on and the design counts as infeasible. What is not a result - the
solver missing, exit 1 (cannot write outputs), a kill from outside - raises, so the job
fails and Snakemake's ``--retries`` may run it again.

Every real (not cached) evaluation appends one line to
``results/<campaign>/component/evaluations.log``.
"""

from __future__ import annotations

import argparse
import functools
import hashlib
import json
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from .atomic_io import write_json_atomic, write_text_atomic
from .component_config import add_override_options, component_settings, load_campaign
from .deck import deck_text
from .design_space import compliance_violation, layer_materials, to_physical, variable_names

__all__ = [
    "SUMMARY_FIELDS",
    "solver_version",
    "evaluation_key",
    "evaluate_design",
    "run_cached",
]

# summary.json fields carried into the campaign's records.
SUMMARY_FIELDS = (
    "max_lateral_deflection",
    "rms_contact_area",
    "max_torsional_deflection",
    "energy_error",
    "ke_ie_ratio",
    "added_mass_ratio",
    "dt_used",
    "steps",
)
# Signals that mean the solver itself crashed on this deck (deterministic), not that the
# machine or the user stopped it.
_CRASH_SIGNALS = {signal.SIGSEGV, signal.SIGABRT, signal.SIGFPE, signal.SIGBUS, signal.SIGILL}


@functools.cache
def solver_version(solver: str) -> str:
    """The one line ``wheelsim <semver> (<hash>)`` of ``solver --version``.

    Raises
    ------
    RuntimeError
        If the solver cannot be run or prints something else.
    """
    try:
        done = subprocess.run([solver, "--version"], capture_output=True, text=True, timeout=60)
    except OSError as exc:
        raise RuntimeError(f"cannot run the solver {solver}: {exc}") from None
    line = done.stdout.strip()
    if done.returncode != 0 or not line.startswith("wheelsim ") or "\n" in line:
        raise RuntimeError(f"{solver} --version gave exit {done.returncode} and {line!r}")
    return line


@functools.cache
def library_versions() -> str:
    """Versions of the Python libraries an evaluation record depends on."""
    from importlib.metadata import version

    return ", ".join(f"{name} {version(name)}" for name in ("numpy", "pandas", "pyarrow", "pymoo", "meshio"))


def zdt1_version() -> str:
    """Version string of the analytic evaluator."""
    import pymoo

    return f"zdt1 pymoo {pymoo.__version__}"


def evaluation_key(deck: str, version: str) -> str:
    """Content address of an evaluation: SHA-256 of deck text and version (24 hex)."""
    return hashlib.sha256((deck + "\0" + version).encode("utf-8")).hexdigest()[:24]


def _log_evaluation(component_dir: Path, key: str, label: str, status: str, wall: float) -> None:
    line = f"{time.strftime('%Y-%m-%dT%H:%M:%SZ', time.gmtime())} key={key} {label} status={status} wall_time_s={wall:.3f}\n"
    # One short write with O_APPEND: concurrent jobs never interleave within a line.
    fd = os.open(component_dir / "evaluations.log", os.O_WRONLY | os.O_APPEND | os.O_CREAT, 0o644)
    try:
        os.write(fd, line.encode("utf-8"))
    finally:
        os.close(fd)


def _run_zdt1(x: np.ndarray) -> dict:
    """ZDT1 (Zitzler, Deb, Thiele 2000) through pymoo's own implementation."""
    from pymoo.problems import get_problem

    f = get_problem("zdt1", n_var=x.size).evaluate(x[None, :])
    return {"status": "ok", "reason": None, "f1": float(f[0, 0]), "f2": float(f[0, 1])}


def _run_wheelsim(solver: str, workdir: Path, timeout: float) -> dict:
    """Run wheelsim on ``workdir/deck.inp``; the result's status, reason and summary."""
    stderr_path = workdir / "wheelsim.stderr"
    # The run's working folder is the evaluation folder: a relative solver path is the
    # project's, so resolve it first.
    solver = os.path.abspath(solver)
    with open(stderr_path, "wb") as stderr:
        try:
            process = subprocess.Popen(
                [solver, "deck.inp", "-o", "."], cwd=workdir, stdout=subprocess.DEVNULL, stderr=stderr
            )
        except OSError as exc:
            raise RuntimeError(f"cannot run the solver {solver}: {exc}") from None
        try:
            code = process.wait(timeout=timeout)
        except subprocess.TimeoutExpired:
            process.kill()
            process.wait()
            return {"status": "timeout", "reason": f"run exceeded the timeout of {timeout:g} s"}
    message = stderr_path.read_text(errors="replace").strip().splitlines()
    last = message[-1] if message else ""
    summary = {}
    if (workdir / "summary.json").exists():
        with open(workdir / "summary.json", encoding="utf-8") as stream:
            summary = json.load(stream)
    fields = {name: summary.get(name) for name in SUMMARY_FIELDS}
    if code == 0 and summary.get("status") == "ok":
        return {"status": "ok", "reason": None, **fields}
    if code in (2, 3):
        reason = summary.get("reason") if code == 3 and summary.get("reason") else last
        return {"status": "failed", "reason": reason or f"wheelsim exit {code}", **fields}
    if code < 0 and -code in _CRASH_SIGNALS:
        return {"status": "failed", "reason": f"wheelsim crashed ({signal.Signals(-code).name})", **fields}
    raise RuntimeError(f"wheelsim exit {code} in {workdir}: {last}")


def run_cached(component_dir, deck: str, version: str, run, label: str) -> dict:
    """Return the cached result of ``deck`` under ``version``, or run it once and cache it.

    ``run(workdir) -> dict`` does the evaluation inside a fresh folder holding ``deck.inp``.
    The returned dict has ``key``, ``version``, ``wall_time_s`` and ``cached``.
    """
    component_dir = Path(component_dir)
    key = evaluation_key(deck, version)
    evals = component_dir / "evals"
    final = evals / key
    if (final / "result.json").exists():
        with open(final / "result.json", encoding="utf-8") as stream:
            return {**json.load(stream), "cached": True}
    evals.mkdir(parents=True, exist_ok=True)
    # Same depth as the final folder, so the deck's relative include resolves in both.
    workdir = Path(tempfile.mkdtemp(prefix=f".tmp-{key}-", dir=evals))
    try:
        write_text_atomic(workdir / "deck.inp", deck)
        start = time.perf_counter()
        result = run(workdir)
        wall = time.perf_counter() - start
        result = {**result, "key": key, "version": version, "wall_time_s": wall, "libraries": library_versions()}
        if result["status"] == "timeout":
            # Not a property of the deck but of the limit: a later call may allow longer.
            shutil.rmtree(workdir, ignore_errors=True)
            _log_evaluation(component_dir, key, label, result["status"], wall)
            return {**result, "cached": False}
        write_json_atomic(workdir / "result.json", result)
        try:
            os.rename(workdir, final)
        except OSError:
            # Another job finished the same key first: its result is the same run's result.
            if not (final / "result.json").exists():
                raise
            shutil.rmtree(workdir, ignore_errors=True)
        _log_evaluation(component_dir, key, label, result["status"], wall)
    except BaseException:
        shutil.rmtree(workdir, ignore_errors=True)
        raise
    return {**result, "cached": False}


def evaluate_design(
    settings: dict, component_dir, population_path, index: int, scenario: str,
    solver: str | None = None, strain_interval: float | None = None,
) -> dict:
    """Evaluate design ``index`` of a population on one scenario (cached).

    Returns the evaluation record: ``design_id``, ``scenario``, ``status``, ``reason``,
    ``key``, ``version``, ``wall_time_s`` (s), ``cached``, ``g_compliance`` (-) and the
    evaluator's figures (``f1``, ``f2`` for zdt1; the summary fields for wheelsim).
    """
    # pyarrow alone: an evaluation job does not pay for importing pandas.
    import pyarrow.parquet as pq

    component_dir = Path(component_dir)
    population = pq.read_table(population_path).to_pylist()
    if index >= len(population):
        return {"index": index, "scenario": scenario, "status": "absent", "reason": "not asked"}
    row = population[index]
    x = np.array([row[c] for c in row if c.startswith("x_")], dtype=float)
    record = {"generation": int(row["generation"]), "index": index, "design_id": row["design_id"], "scenario": scenario}
    label = f"design={row['design_id']} scenario={scenario}"
    if settings["evaluator"] == "zdt1":
        canonical = "zdt1\n" + "\n".join(repr(float(v)) for v in x) + "\n"
        result = run_cached(component_dir, canonical, zdt1_version(), lambda _: _run_zdt1(x), label)
        return {**record, "g_compliance": None, **result}
    physical = to_physical(x, settings["design_space"], settings["layers"])
    g = compliance_violation(layer_materials(physical, settings["layers"]))
    if g >= 0.0:
        return {
            **record, "g_compliance": g, "status": "infeasible", "cached": False,
            "reason": "compliance matrix not positive definite (eq 6.1)", "key": None,
            "version": None, "wall_time_s": 0.0,
        }
    with open(component_dir / "mesh" / "mesh.json", encoding="utf-8") as stream:
        mesh_info = json.load(stream)
    deck = deck_text(settings, physical, scenario, "../../mesh/mesh.inp", mesh_info, strain_interval)
    version = solver_version(solver)
    timeout = settings["simulation"]["timeout"]
    result = run_cached(component_dir, deck, version, lambda wd: _run_wheelsim(solver, wd, timeout), label)
    return {**record, "g_compliance": g, **result}


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="python -m lunarwheel.evaluate", description="evaluate one design on one scenario")
    parser.add_argument("--campaign", required=True, help="campaign.json")
    parser.add_argument("--population", required=True, help="population.parquet of the generation")
    parser.add_argument("--index", type=int, required=True, help="row of the design")
    parser.add_argument("--scenario", required=True, help="maneuver, obstacle or analytic")
    parser.add_argument("--solver", help="wheelsim executable")
    parser.add_argument("--output", required=True, help="output evaluation record (.json)")
    add_override_options(parser)
    args = parser.parse_args(argv)
    try:
        settings = load_campaign(args.campaign, args)
        component_dir = Path(args.campaign).parent
        record = evaluate_design(settings, component_dir, args.population, args.index, args.scenario, args.solver)
    except (OSError, ValueError) as exc:
        print(f"lunarwheel.evaluate: {exc}", file=sys.stderr)
        return 2
    except RuntimeError as exc:
        print(f"lunarwheel.evaluate: {exc}", file=sys.stderr)
        return 1
    write_json_atomic(args.output, record)
    print(f"{record.get('design_id')} {args.scenario}: {record['status']}"
          f"{' (cached)' if record.get('cached') else ''} {record.get('reason') or ''}".rstrip())
    return 0


if __name__ == "__main__":
    sys.exit(main())
