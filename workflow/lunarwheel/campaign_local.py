"""The component campaign in one process, without Snakemake.

The same steps, files and package functions as the Snakemake rules
(``workflow/rules/component.smk``), run one after the other: ask, every evaluation, collect,
tell, generation by generation, then the archive. It resumes from the last verified
generation like the workflow does. Useful on a machine without Snakemake, to fabricate a
long campaign for scale checks, and as the uninterrupted reference the workflow's resumed
runs are compared with.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import pandas as pd

from .archive import write_archive
from .atomic_io import write_json_atomic, write_parquet_atomic, write_pickle_atomic
from .component_config import (
    component_settings, fingerprint, n_generations, scenario_names, write_campaign_file,
)
from .driver import ask_population
from .evaluate import evaluate_design
from .generation import generation_dir, tell_generation, verified_generations
from .mesh import write_wheel_mesh
from .objectives import generation_objectives

__all__ = ["run_campaign_local"]


def run_campaign_local(component_dir, settings: dict, stop: int | None = None, solver: str | None = None,
                       archive: bool = True) -> int:
    """Run generations up to ``stop`` (default: the whole budget); return generations done.

    Writes exactly the files of the workflow under ``component_dir``
    (``results/<campaign>/component``), and ``archive.parquet``/``pareto.parquet`` when the
    campaign is complete and ``archive`` is true.
    """
    component_dir = Path(component_dir)
    settings = component_settings(settings)
    total = n_generations(settings)
    stop = total if stop is None else min(stop, total)
    if not (component_dir / "campaign.json").exists():
        write_campaign_file(settings, component_dir / "campaign.json")
    if settings["evaluator"] == "wheelsim" and not (component_dir / "mesh" / "mesh.json").exists():
        write_wheel_mesh(settings, component_dir / "mesh" / "mesh.inp", component_dir / "mesh" / "mesh.json")
    solver = solver or settings["solver"]
    start = verified_generations(component_dir, fingerprint(settings), limit=stop)
    for generation in range(start, stop):
        gdir = generation_dir(component_dir, generation)
        previous = generation_dir(component_dir, generation - 1) / "algorithm.pkl" if generation else None
        frame, asked = ask_population(settings, generation, previous)
        write_pickle_atomic(gdir / "asked.pkl", asked)
        write_parquet_atomic(gdir / "population.parquet", frame)
        records = []
        for index in range(settings["algorithm"]["population"]):
            for scenario in scenario_names(settings):
                record = evaluate_design(settings, component_dir, gdir / "population.parquet", index, scenario, solver)
                write_json_atomic(gdir / "evals" / f"{index}_{scenario}.json", record)
                if record["status"] != "absent":
                    records.append(record)
        population = pd.read_parquet(gdir / "population.parquet")
        write_parquet_atomic(gdir / "objectives.parquet", generation_objectives(settings, population, records))
        tell_generation(component_dir, generation, settings)
    if archive and stop == total:
        write_archive(component_dir, settings, component_dir / "archive.parquet", component_dir / "pareto.parquet")
    return stop


def main(argv=None) -> int:
    import yaml

    parser = argparse.ArgumentParser(prog="python -m lunarwheel.campaign_local", description=__doc__.splitlines()[0])
    parser.add_argument("config", help="campaign YAML file (keys campaign, component)")
    parser.add_argument("--stop", type=int, help="stop after this many generations")
    args = parser.parse_args(argv)
    try:
        with open(args.config, encoding="utf-8") as stream:
            config = yaml.safe_load(stream) or {}
        component_dir = Path("results") / config.get("campaign", "default") / "component"
        done = run_campaign_local(component_dir, config.get("component") or {}, args.stop)
    except (OSError, ValueError) as exc:
        print(f"lunarwheel.campaign_local: {exc}", file=sys.stderr)
        return 2
    print(f"{done} generations done in {component_dir}")
    return 0


if __name__ == "__main__":
    from lunarwheel.campaign_local import main as package_main

    sys.exit(package_main())
