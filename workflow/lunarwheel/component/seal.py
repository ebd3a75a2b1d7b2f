"""Generation seals of the component campaign: the hash chain of ``state.json``.

After ``tell``, generation g is *sealed* by ``gen_NNN/state.json`` (written last): it
names the campaign fingerprint, the SHA-256 and size of ``algorithm.pkl``, the SHA-256 of
``objectives.parquet`` and of ``population.parquet``, the SHA-256 of the previous
generation's ``state.json`` (a hash chain) and the running figures of the progress line.
A generation is *verified* when its state parses, names the same fingerprint, links to the
verified previous state and every file it records has the recorded SHA-256 (a seal
written before the population was recorded is checked for the files it names). The
rules never look behind a verified generation, which keeps Snakemake's DAG one
generation deep however long the campaign (see ``workflow/rules/component.smk``).

:func:`inspect_generation` says what is wrong with a generation that does not verify
(each problem names its file); :mod:`lunarwheel.component.recovery` mends it.
"""

from __future__ import annotations

import hashlib
import json
import os
from dataclasses import dataclass
from pathlib import Path

from ..atomic_io import write_json_atomic
from .settings import fingerprint

__all__ = [
    "SEALED_FILES",
    "CampaignMismatch",
    "SealProblem",
    "generation_dir",
    "file_sha256",
    "inspect_generation",
    "verified_generations",
    "read_state",
    "generation_state",
    "write_seal",
]

# File of a generation -> the state.json field that records its SHA-256.
SEALED_FILES = {
    "population.parquet": "population_sha256",
    "objectives.parquet": "objectives_sha256",
    "algorithm.pkl": "algorithm_sha256",
}


class CampaignMismatch(RuntimeError):
    """A results folder made by other component settings than the current config."""


@dataclass(frozen=True)
class SealProblem:
    """Why a generation does not verify: the file at fault and what is wrong with it."""

    path: Path
    what: str

    def __str__(self) -> str:
        return f"{self.path}: {self.what}"


def generation_dir(generations_dir, generation: int) -> Path:
    """``<generations_dir>/gen_NNN``: the folder of one generation."""
    return Path(generations_dir) / f"gen_{generation:03d}"


# SHA-256 of files already hashed by this process, keyed by what changes when a file is
# written (a resume, a DAG update and every input function ask for the same seals again).
_HASHES: dict[tuple, str] = {}


def file_sha256(path) -> str:
    """SHA-256 (hex) of a file's bytes, hashed once per process while it is unchanged."""
    info = os.stat(path)
    stamp = (os.fspath(path), info.st_ino, info.st_size, info.st_mtime_ns, info.st_ctime_ns)
    if stamp not in _HASHES:
        digest = hashlib.sha256()
        with open(path, "rb") as stream:
            for block in iter(lambda: stream.read(1 << 20), b""):
                digest.update(block)
        _HASHES[stamp] = digest.hexdigest()
    return _HASHES[stamp]


def inspect_generation(gdir, generation: int, campaign_fingerprint: str, parent):
    """Check one generation's seal against its files and the previous seal.

    Parameters
    ----------
    parent : str or None
        SHA-256 of the verified previous ``state.json`` (None for generation 0).

    Returns
    -------
    state : dict or None
        The parsed ``state.json`` (None when it is missing or does not parse).
    digest : str or None
        The SHA-256 of its bytes (the next generation's ``parent``).
    problems : list of SealProblem
        Empty when the generation is verified.

    Raises
    ------
    CampaignMismatch
        If the seal names another fingerprint.
    """
    gdir = Path(gdir)
    state_path = gdir / "state.json"
    try:
        raw = state_path.read_bytes()
    except FileNotFoundError:
        return None, None, [SealProblem(state_path, "missing")]
    try:
        state = json.loads(raw)
        if not isinstance(state, dict):
            raise ValueError("not a JSON object")
    except (ValueError, UnicodeDecodeError) as exc:
        return None, None, [SealProblem(state_path, f"truncated or corrupt ({exc})")]
    if state.get("fingerprint") != campaign_fingerprint:
        raise CampaignMismatch(
            f"{state_path} was made with other component settings (fingerprint "
            f"{str(state.get('fingerprint'))[:12]}, config {campaign_fingerprint[:12]}): "
            f"give the campaign a new name or delete {gdir.parent}"
        )
    digest = hashlib.sha256(raw).hexdigest()
    problems = []
    if state.get("generation") != generation:
        problems.append(SealProblem(state_path, f"seals generation {state.get('generation')}, not {generation}"))
    if state.get("parent") != parent:
        problems.append(SealProblem(state_path, "does not follow the previous generation's state.json"))
    for name, field in SEALED_FILES.items():
        recorded = state.get(field)
        if field not in state and name == "population.parquet":
            continue  # a seal written before the population was recorded
        path = gdir / name
        try:
            actual = file_sha256(path)
        except FileNotFoundError:
            problems.append(SealProblem(path, "missing"))
            continue
        if actual != recorded:
            problems.append(SealProblem(path, f"SHA-256 {actual[:12]} differs from the sealed {str(recorded)[:12]}"))
    return state, digest, problems


def verified_generations(generations_dir, campaign_fingerprint: str, limit: int | None = None) -> int:
    """Number of consecutive verified generations from generation 0 (stops at ``limit``).

    Raises
    ------
    CampaignMismatch
        If a sealed generation names another fingerprint.
    """
    generations_dir = Path(generations_dir)
    parent = None
    count = 0
    while limit is None or count < limit:
        _, digest, problems = inspect_generation(
            generation_dir(generations_dir, count), count, campaign_fingerprint, parent
        )
        if problems:
            break
        parent = digest
        count += 1
    return count


def read_state(path) -> tuple[dict, str]:
    """A ``state.json`` and the SHA-256 of its bytes (the next generation's ``parent``)."""
    raw = Path(path).read_bytes()
    return json.loads(raw), hashlib.sha256(raw).hexdigest()


def generation_state(
    generation: int,
    settings: dict,
    objectives,
    algorithm_path,
    objectives_path,
    previous_state_path,
    names,
    hypervolume: float,
    elapsed: float,
    population_path=None,
) -> dict:
    """The seal of ``generation``: hashes, the chain link and the running figures.

    Parameters
    ----------
    objectives : pandas.DataFrame
        The generation's ``objectives.parquet`` (its ``status`` and ``F_k`` columns).
    previous_state_path : path or None
        The previous generation's ``state.json`` (None for generation 0).
    names : sequence of str
        Objective names, in F order.
    hypervolume : float
        Hypervolume of the front after this generation (objective units).
    elapsed : float
        Wall time of this generation from its ask to its tell (s).
    population_path : path, optional
        The generation's ``population.parquet`` (default: beside ``objectives_path``).
    """
    population_path = (
        Path(objectives_path).with_name("population.parquet") if population_path is None else population_path
    )
    if generation > 0:
        previous, parent = read_state(previous_state_path)
    else:
        previous, parent = None, None
    ok = objectives[objectives["status"] == "ok"]
    best = dict(previous["best"]) if previous else {name: None for name in names}
    for k, name in enumerate(names):
        if len(ok):
            value = float(ok[f"F_{k}"].min())
            best[name] = value if best[name] is None else min(best[name], value)
    return {
        "generation": generation,
        "fingerprint": fingerprint(settings),
        "parent": parent,
        "algorithm_sha256": file_sha256(algorithm_path),
        "algorithm_size": Path(algorithm_path).stat().st_size,
        "objectives_sha256": file_sha256(objectives_path),
        "population_sha256": file_sha256(population_path),
        "evaluations_done": (previous["evaluations_done"] if previous else 0) + int(len(objectives)),
        "feasible": int(len(ok)),
        "best": best,
        "hypervolume": hypervolume,
        "elapsed_s": elapsed,
        "elapsed_total_s": (previous["elapsed_total_s"] if previous else 0.0) + elapsed,
    }


def write_seal(state_path, state: dict) -> None:
    """Write ``state.json`` (atomically): the last file of a generation."""
    write_json_atomic(state_path, state)
