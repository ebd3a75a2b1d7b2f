"""Generation states of the component campaign: seal, verify, and the tell step.

After ``tell``, generation g is *sealed* by ``gen_NNN/state.json`` (written last): it
names the campaign fingerprint, the SHA-256 and size of ``algorithm.pkl``, the SHA-256 of
the previous generation's ``state.json`` (a hash chain) and the running figures of the
progress line. A generation is *verified* when its state parses, names the same
fingerprint, links to the verified previous state and its ``algorithm.pkl`` has the recorded
size. The rules never look behind a verified generation, which keeps Snakemake's DAG one
generation deep however long the campaign (see ``workflow/rules/component.smk``).
"""

from __future__ import annotations

import argparse
import hashlib
import json
import pickle
import sys
import time
from pathlib import Path

import numpy as np
import pandas as pd

from .atomic_io import write_json_atomic, write_pickle_atomic
from .component_config import add_override_options, component_settings, load_campaign, fingerprint, n_generations, objective_names
from .driver import tell_objectives
from .progress import append_progress, front_hypervolume, progress_line

__all__ = [
    "CampaignMismatch",
    "generation_dir",
    "verified_generations",
    "tell_generation",
]


class CampaignMismatch(RuntimeError):
    """A results folder made by other component settings than the current config."""


def generation_dir(component_dir, generation: int) -> Path:
    """``<component_dir>/gen_NNN``."""
    return Path(component_dir) / f"gen_{generation:03d}"


def _sha256(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def verified_generations(component_dir, campaign_fingerprint: str, limit: int | None = None) -> int:
    """Number of consecutive verified generations from generation 0 (stops at ``limit``).

    Raises
    ------
    CampaignMismatch
        If a sealed generation names another fingerprint.
    """
    component_dir = Path(component_dir)
    parent = None
    count = 0
    while limit is None or count < limit:
        state_path = generation_dir(component_dir, count) / "state.json"
        try:
            raw = state_path.read_bytes()
            state = json.loads(raw)
        except (OSError, ValueError):
            break
        if state.get("fingerprint") != campaign_fingerprint:
            raise CampaignMismatch(
                f"{state_path} was made with other component settings (fingerprint "
                f"{str(state.get('fingerprint'))[:12]}, config {campaign_fingerprint[:12]}): "
                f"give the campaign a new name or delete {component_dir}"
            )
        algorithm_path = state_path.parent / "algorithm.pkl"
        if state.get("generation") != count or state.get("parent") != parent:
            break
        if not algorithm_path.exists() or algorithm_path.stat().st_size != state.get("algorithm_size"):
            break
        parent = hashlib.sha256(raw).hexdigest()
        count += 1
    return count


def _previous_state(component_dir: Path, generation: int):
    if generation == 0:
        return None, None
    path = generation_dir(component_dir, generation - 1) / "state.json"
    raw = path.read_bytes()
    return json.loads(raw), hashlib.sha256(raw).hexdigest()


def tell_generation(component_dir, generation: int, settings: dict) -> dict:
    """Tell generation ``generation`` its objectives; write ``algorithm.pkl`` and the seal.

    Also prints the progress line and appends it to ``progress.csv`` (idempotent).
    Returns the new state.
    """
    component_dir = Path(component_dir)
    gdir = generation_dir(component_dir, generation)
    with open(gdir / "asked.pkl", "rb") as stream:
        asked = pickle.load(stream)
    objectives = pd.read_parquet(gdir / "objectives.parquet")
    algorithm = tell_objectives(asked, objectives, settings)
    write_pickle_atomic(gdir / "algorithm.pkl", algorithm)

    previous, parent = _previous_state(component_dir, generation)
    names = objective_names(settings)
    ok = objectives[objectives["status"] == "ok"]
    best = dict(previous["best"]) if previous else {name: None for name in names}
    for k, name in enumerate(names):
        if len(ok):
            value = float(ok[f"F_{k}"].min())
            best[name] = value if best[name] is None else min(best[name], value)
    elapsed = time.time() - asked["asked_at"]
    total_elapsed = (previous["elapsed_total_s"] if previous else 0.0) + elapsed
    total_generations = n_generations(settings)
    done = (previous["evaluations_done"] if previous else 0) + int(len(objectives))
    state = {
        "generation": generation,
        "fingerprint": fingerprint(settings),
        "parent": parent,
        "algorithm_sha256": _sha256(gdir / "algorithm.pkl"),
        "algorithm_size": (gdir / "algorithm.pkl").stat().st_size,
        "objectives_sha256": _sha256(gdir / "objectives.parquet"),
        "evaluations_done": done,
        "feasible": int(len(ok)),
        "best": best,
        "hypervolume": front_hypervolume(algorithm, settings),
        "elapsed_s": elapsed,
        "elapsed_total_s": total_elapsed,
    }
    eta = total_elapsed / (generation + 1) * max(total_generations - generation - 1, 0)
    row = {
        "generation": generation,
        "evaluations_done": done,
        "evaluations_total": total_generations * settings["algorithm"]["population"],
        "hypervolume": state["hypervolume"],
        **{f"best_{name}": best[name] for name in names},
        "eta_s": eta,
    }
    append_progress(component_dir / "progress.csv", row)
    print(progress_line(row, names), file=sys.stderr)
    write_json_atomic(gdir / "state.json", state)
    return state


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="python -m lunarwheel.generation", description="tell one generation")
    parser.add_argument("--campaign", required=True, help="campaign.json")
    parser.add_argument("--generation", type=int, required=True)
    add_override_options(parser)
    args = parser.parse_args(argv)
    try:
        settings = load_campaign(args.campaign, args)
        tell_generation(Path(args.campaign).parent, args.generation, settings)
    except (OSError, ValueError) as exc:
        print(f"lunarwheel.generation: {exc}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
