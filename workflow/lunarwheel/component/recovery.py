"""Check a component campaign's saved state before a run writes to it, and mend it.

Run by the process that holds the campaign's lock (``lunarwheel.campaign_lock``), before
Snakemake builds its DAG, so that a resumed campaign never starts from a file that is not
what was sealed. Everything a generation holds can be recomputed from the previous
verified generation: the driver is seeded (the ask is deterministic), the evaluations are
in the content-keyed cache, and collect and tell are pure functions of their inputs
(pymoo's pickled state comes out byte for byte the same). So, generation by generation
from the first:

1. A generation that verifies (:func:`lunarwheel.component.seal.inspect_generation`) is
   kept; after a mended one, its population is also asked again and compared, since it
   was asked from the mended generation's state.
2. One that does not (a file whose SHA-256 differs from the seal, a missing, truncated or
   unchained ``state.json``) is recomputed in this process: its designs asked again from
   the previous ``algorithm.pkl`` (or the seed), its objectives collected again from its
   evaluation records, told again. Where the seal survives, each rebuilt file must have
   the sealed SHA-256; a file that differs is rewritten (and named), a missing or
   unchained seal is written again. The later generations are then checked against it.
3. Where that cannot be done (an evaluation record lost or corrupt, a rebuilt file that
   does not match its seal), the generation and every later one are removed: Snakemake
   recomputes them from the previous generation, and every evaluation comes from the
   cache.
4. While fewer generations are sealed than the budget asks, the campaign's archive,
   Pareto set and progress table are removed (they are built from the generations, and
   Snakemake would otherwise take the campaign for finished).

The generation being evaluated (asked, not yet sealed) is what a resume continues; in it,
an evaluation record that does not parse is removed (its job runs again, from the cache).
The build folders of killed evaluations are removed first. Every change is reported in
one line naming the file.
"""

from __future__ import annotations

import hashlib
import json
import pickle
import shutil
import sys
from pathlib import Path

import pandas as pd

from ..atomic_io import pickle_bytes, write_bytes_atomic
from ..columns import table_bytes
from .cache import EvaluationCache
from .driver import ask_population, tell_objectives
from .evaluators import evaluator_for
from .objectives import generation_objectives
from .progress import front_hypervolume
from .seal import generation_dir, generation_state, inspect_generation, write_seal
from .settings import fingerprint, n_generations

__all__ = ["recover_component_state"]

# What a complete campaign builds from its generations (removed with a generation).
_CAMPAIGN_PRODUCTS = ("archive.parquet", "pareto.parquet", "progress.csv")


class _CannotMend(Exception):
    """The generation cannot be rebuilt in place: it is recomputed by the workflow."""


def _say(line: str) -> None:
    print(f"lunarwheel: {line}", file=sys.stderr)


def recover_component_state(component_dir, settings: dict, say=_say) -> list[str]:
    """Mend the saved state of the campaign in ``component_dir``; return what was done.

    ``settings`` are the validated component settings. Only for the holder of the
    campaign's lock: no other process may write the folder meanwhile.

    Raises
    ------
    lunarwheel.component.seal.CampaignMismatch
        If a seal names other component settings.
    """
    component_dir = Path(component_dir)
    done = []

    def report(line):
        done.append(line)
        say(line)

    if not component_dir.is_dir():
        return done
    cache = EvaluationCache(component_dir / "evals", component_dir / "evaluations.log")
    for path in cache.remove_leftovers():
        report(f"removed {path} (the build folder of a killed evaluation)")
    sealed = _mend_generations(component_dir, settings, report)
    if sealed < n_generations(settings):
        # Built from generations that are not all there (removed by hand, or a larger
        # budget): Snakemake would take them for finished and never ask for the rest.
        _discard_products(component_dir, report)
    return done


def _mend_generations(component_dir: Path, settings: dict, report) -> int:
    """Check and mend the generations in order; return how many are sealed and verified."""
    campaign = fingerprint(settings)
    parent, previous, mended = None, None, False
    generation = 0
    while generation_dir(component_dir, generation).is_dir():
        gdir = generation_dir(component_dir, generation)
        state, digest, problems = inspect_generation(gdir, generation, campaign, parent)
        unsealed = state is None and not (gdir / "algorithm.pkl").exists()
        try:
            if mended:
                _check_population(gdir, generation, settings, previous)
            if unsealed:
                # The generation a resume continues: asked, perhaps partly evaluated.
                _discard_corrupt_records(gdir, report)
                return generation
            if not problems:
                parent, previous, mended = digest, gdir, False
                generation += 1
                continue
            for problem in problems:
                report(f"{problem}: recomputing generation {generation} from the cached evaluations")
            digest = _rebuild(gdir, generation, settings, state, previous, report)
        except _CannotMend as reason:
            report(f"{reason}: generation {generation} and later are removed and recomputed by the workflow")
            _discard_from(component_dir, generation, report)
            return generation
        parent, previous, mended = digest, gdir, True
        generation += 1
    return generation


def _previous_algorithm(previous: Path | None):
    return previous / "algorithm.pkl" if previous is not None else None


def _ask_again(gdir: Path, generation: int, settings: dict, previous: Path | None):
    try:
        return ask_population(settings, generation, _previous_algorithm(previous))
    except Exception as exc:  # a previous state that loads but cannot ask is not mendable here
        raise _CannotMend(f"{gdir}: asking its designs again failed ({exc})") from exc


def _check_population(gdir: Path, generation: int, settings: dict, previous: Path | None) -> None:
    """The population on disk is the one the (mended) previous generation asks."""
    path = gdir / "population.parquet"
    if not path.exists():
        return
    frame, _ = _ask_again(gdir, generation, settings, previous)
    if path.read_bytes() != table_bytes(frame, "component/population"):
        raise _CannotMend(f"{path}: not the designs generation {generation - 1} asks")


def _read_records(gdir: Path, settings: dict, population: pd.DataFrame) -> list[dict]:
    """The generation's evaluation records, from its batch files (``batch_<b>.json``, a list
    each) or single-evaluation files (``<index>_<scenario>.json``), in design order."""
    evaluator = evaluator_for(settings)
    found = {}
    for path in sorted((gdir / "evals").glob("*.json")):
        try:
            loaded = json.loads(path.read_text(encoding="utf-8"))
        except (ValueError, UnicodeDecodeError) as exc:
            raise _CannotMend(f"{path}: truncated or corrupt ({exc})") from None
        for record in loaded if isinstance(loaded, list) else [loaded]:
            found[(record.get("index"), record.get("scenario"))] = (path, record)
    records = []
    for index in range(settings["algorithm"]["population"]):
        for scenario in evaluator.scenarios:
            if (index, scenario) not in found:
                raise _CannotMend(f"{gdir / 'evals'}: no record of design {index}, scenario {scenario}")
            path, record = found[(index, scenario)]
            if record.get("status") == "absent":
                continue
            if index >= len(population) or record.get("design_id") != population["design_id"].iloc[index]:
                raise _CannotMend(f"{path}: not the evaluation of design {index} of {gdir / 'population.parquet'}")
            records.append(record)
    return records


def _restore(path: Path, data: bytes, state: dict | None, field: str, report) -> None:
    """Put the rebuilt ``data`` at ``path``; with a seal, only if it has the sealed SHA-256."""
    sealed = state.get(field) if state is not None else None
    if sealed is not None and hashlib.sha256(data).hexdigest() != sealed:
        raise _CannotMend(f"{path}: the recomputed file differs from the sealed one")
    if path.exists() and path.read_bytes() == data:
        return
    write_bytes_atomic(path, data)
    report(f"rewrote {path} (recomputed" + (", SHA-256 as sealed)" if sealed is not None else ")"))


def _rebuild(gdir: Path, generation: int, settings: dict, state, previous: Path | None, report) -> str:
    """Recompute one generation from the previous verified one; return its seal's SHA-256."""
    if state is not None and state.get("generation") != generation:
        state = None  # another generation's seal: its hashes say nothing of this one
    frame, asked = _ask_again(gdir, generation, settings, previous)
    # Through a pickle, as between the ask and the tell jobs: pymoo's state pickles to the
    # same bytes only after the same round trip.
    asked = pickle.loads(pickle_bytes(asked))
    _restore(
        gdir / "population.parquet", table_bytes(frame, "component/population"), state, "population_sha256", report
    )
    population = pd.read_parquet(gdir / "population.parquet")
    objectives = generation_objectives(settings, population, _read_records(gdir, settings, population))
    _restore(
        gdir / "objectives.parquet", table_bytes(objectives, "component/objectives"), state, "objectives_sha256", report
    )
    algorithm = tell_objectives(asked, pd.read_parquet(gdir / "objectives.parquet"), settings)
    _restore(gdir / "algorithm.pkl", pickle_bytes(algorithm), state, "algorithm_sha256", report)
    state_path = gdir / "state.json"
    _, digest, problems = inspect_generation(gdir, generation, fingerprint(settings), _parent(previous))
    if problems:
        # The seal itself is lost or does not follow the previous one: seal again. Its
        # wall time is the one recorded, when the old seal still says it.
        elapsed = float(state.get("elapsed_s", 0.0)) if state else 0.0
        names = evaluator_for(settings).objectives
        new_state = generation_state(
            generation,
            settings,
            pd.read_parquet(gdir / "objectives.parquet"),
            gdir / "algorithm.pkl",
            gdir / "objectives.parquet",
            previous / "state.json" if previous is not None else None,
            names,
            front_hypervolume(algorithm, settings),
            elapsed,
        )
        write_seal(state_path, new_state)
        report(f"rewrote {state_path} (the seal of generation {generation}, from its recomputed files)")
        _, digest, problems = inspect_generation(gdir, generation, fingerprint(settings), _parent(previous))
        if problems:
            raise _CannotMend(str(problems[0]))
    return digest


def _parent(previous: Path | None):
    if previous is None:
        return None
    return hashlib.sha256((previous / "state.json").read_bytes()).hexdigest()


def _discard_corrupt_records(gdir: Path, report) -> None:
    for path in sorted((gdir / "evals").glob("*.json")):
        try:
            json.loads(path.read_text(encoding="utf-8"))
        except (ValueError, UnicodeDecodeError) as exc:
            path.unlink()
            report(f"{path}: truncated or corrupt ({exc}): removed, its evaluation runs again (from the cache)")


def _discard_from(component_dir: Path, generation: int, report) -> None:
    later = generation
    while generation_dir(component_dir, later).is_dir():
        shutil.rmtree(generation_dir(component_dir, later))
        later += 1
    report(f"removed {generation_dir(component_dir, generation)} to gen_{later - 1:03d}")


def _discard_products(component_dir: Path, report) -> None:
    for name in _CAMPAIGN_PRODUCTS:
        path = component_dir / name
        if path.exists():
            path.unlink()
            report(f"removed {path} (rebuilt from the generations)")
