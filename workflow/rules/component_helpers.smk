# Helpers of the component rules (workflow/rules/component.smk): input functions and settings.

import json
import math

from lunarwheel.component.cli import run_in_process
from lunarwheel.component.evaluate import batch_members, n_batches
from lunarwheel.component.evaluators import evaluator_for
from lunarwheel.component.progress import reference_point
from lunarwheel.component.seal import generation_dir, verified_generations
from lunarwheel.component.settings import (
    component_settings,
    defining_settings,
    fingerprint,
    n_generations,
    with_system_soil,
)

# the terramechanics ground's soil is the system level's (Table 4-5) of the same config
COMPONENT = component_settings(with_system_soil(config.get("component"), config["system"]["environment"]))
COMPONENT_FINGERPRINT = fingerprint(COMPONENT)
COMPONENT_EVALUATOR = evaluator_for(COMPONENT)

# The values the steps take from the config, in one place. Only what defines the
# optimisation goes into campaign.json; the rest is passed to each step that uses it, so a
# new budget, timeout or trade-off weight never rewrites campaign.json (which would make
# every later job out of date).
COMPONENT_DEFINING = json.dumps(defining_settings(COMPONENT), sort_keys=True)
COMPONENT_EVALUATIONS = COMPONENT["algorithm"]["evaluations"]
COMPONENT_TIMEOUT = COMPONENT["simulation"]["timeout"]
COMPONENT_HV_REFERENCE = [float(value) for value in reference_point(COMPONENT)]
COMPONENT_TRADEOFFS = json.dumps(COMPONENT["tradeoffs"], sort_keys=True)
COMPONENT_SOLVER = COMPONENT["solver"] if COMPONENT_EVALUATOR.uses_solver else ""
COMPONENT_EVALUATIONS_PER_JOB = COMPONENT["evaluations_per_job"]
# One solver process per thread; Snakemake lowers it to --cores locally, and
# profiles/slurm sets it (set-threads) to the CPUs a Slurm job asks for.
COMPONENT_BATCH_THREADS = COMPONENT_EVALUATIONS_PER_JOB


wildcard_constraints:
    gen=r"\d\d\d+",
    index=r"\d+",
    batch=r"\d+",
    scenario=r"[a-z]+",
    tradeoff=r"ML|MA|MT|TO-1|TO-2|TO-3",


def component_step(log, *argv):
    """Run the step ``lunarwheel component ARGV`` inside this Snakemake process, messages to ``log``.

    For the light steps (``run:`` rules, see component.smk): their packages are imported
    here already, so the step costs its own work only, not a new Python process.
    """
    run_in_process(argv, log)


def component_dir(wildcards):
    """The campaign's component results folder (it holds the gen_NNN folders)."""
    return f"results/{wildcards.campaign}/component"


def component_final_outputs(config):
    """What a finished component stage delivers (requested by rule all)."""
    base = f"results/{config['campaign']}/component"
    return [
        f"{base}/archive.parquet",
        f"{base}/pareto.parquet",
        f"{base}/tradeoffs.parquet",
        f"{base}/progress.csv",
        f"{base}/figures/objective_planes.png",
        f"{base}/figures/tradeoff_objectives.png",
        f"{base}/figures/hypervolume.png",
    ]


def _previous_generation(wildcards):
    """The previous generation's folder (None for generation 0)."""
    generation = int(wildcards.gen)
    return generation_dir(component_dir(wildcards), generation - 1) if generation > 0 else None


def _previous_is_verified(wildcards):
    generation = int(wildcards.gen)
    return verified_generations(component_dir(wildcards), COMPONENT_FINGERPRINT, limit=generation) >= generation


def component_ask_inputs(wildcards):
    """campaign.json, plus the previous state while that generation is not verified.

    A verified previous generation is not an input: the DAG never looks behind it (its
    algorithm.pkl is passed by name, component_previous_algorithm).
    """
    inputs = {"campaign": f"{component_dir(wildcards)}/campaign.json"}
    previous = _previous_generation(wildcards)
    if previous is not None and not _previous_is_verified(wildcards):
        inputs["previous"] = f"{previous}/state.json"
    return inputs


def component_tell_inputs(wildcards):
    """The generation's asked state and objectives, plus the previous seal while unverified."""
    generation = f"{component_dir(wildcards)}/gen_{wildcards.gen}"
    inputs = {
        "campaign": f"{component_dir(wildcards)}/campaign.json",
        "asked": f"{generation}/asked.pkl",
        "objectives": f"{generation}/objectives.parquet",
    }
    previous = _previous_generation(wildcards)
    if previous is not None and not _previous_is_verified(wildcards):
        inputs["previous_state"] = f"{previous}/state.json"
    return inputs


def component_previous_algorithm(wildcards):
    """The previous generation's algorithm.pkl ('' for generation 0)."""
    previous = _previous_generation(wildcards)
    return f"{previous}/algorithm.pkl" if previous is not None else ""


def component_previous_state(wildcards):
    """The previous generation's state.json, the link of the seal's chain ('' for generation 0)."""
    previous = _previous_generation(wildcards)
    return f"{previous}/state.json" if previous is not None else ""


def component_evaluate_inputs(wildcards):
    """Population and settings; for wheelsim also the mesh and the solver (ancient)."""
    inputs = {
        "campaign": f"{component_dir(wildcards)}/campaign.json",
        "population": f"{component_dir(wildcards)}/gen_{wildcards.gen}/population.parquet",
    }
    if COMPONENT_EVALUATOR.uses_solver:
        inputs["mesh"] = f"{component_dir(wildcards)}/mesh/mesh.inp"
        inputs["mesh_info"] = f"{component_dir(wildcards)}/mesh/mesh.json"
        inputs["solver"] = ancient(COMPONENT_SOLVER)
    return inputs


def component_mesh_option(wildcards, input):
    """mesh.inp of the evaluation ('' for an evaluator without the solver)."""
    return input.mesh if "mesh" in input.keys() else ""


def component_mesh_info_option(wildcards, input):
    """mesh.json of the evaluation ('' for an evaluator without the solver)."""
    return input.mesh_info if "mesh_info" in input.keys() else ""


def component_generation_records(wildcards):
    """Evaluation records of one generation: one file per batch of evaluations."""
    return expand(
        "results/{campaign}/component/gen_{gen}/evals/batch_{batch}.json",
        campaign=wildcards.campaign,
        gen=wildcards.gen,
        batch=range(n_batches(COMPONENT)),
    )


def component_batch_runtime(wildcards, threads):
    """Wall-clock limit of a batch job (min): its rounds of evaluations at the timeout each.

    Above the evaluator's own timeout, so that a slow design is recorded as a timeout
    instead of the scheduler killing the job; 10 min more for starting and caching.
    """
    members = len(batch_members(COMPONENT, int(wildcards.batch)))
    rounds = math.ceil(members / max(1, threads))
    return math.ceil(rounds * COMPONENT_TIMEOUT / 60.0) + 10


def component_last_state(wildcards):
    """The last generation's seal, once every generation before it is verified.

    Asks the checkpoint of the first unverified generation: Snakemake runs it and
    re-evaluates this function, one generation at a time.
    """
    total = n_generations(COMPONENT)
    done = verified_generations(component_dir(wildcards), COMPONENT_FINGERPRINT, limit=total)
    if done < total:
        checkpoints.tell_generation.get(campaign=wildcards.campaign, gen=f"{done:03d}")
        raise ValueError(
            f"{generation_dir(component_dir(wildcards), done)} exists but does not follow the "
            f"generation before it: delete it and the later generations to recompute them"
        )
    return f"{generation_dir(component_dir(wildcards), total - 1)}/state.json"


def component_geometry_inputs(wildcards):
    """campaign.json, and the system stage's targets when the geometry comes from there."""
    inputs = {"campaign": f"{component_dir(wildcards)}/campaign.json"}
    if COMPONENT["geometry"]["source"] == "system":
        inputs["targets"] = f"results/{wildcards.campaign}/system/targets.json"
    return inputs


def component_targets_option(wildcards, input):
    """The system targets.json of the mesh ('' when the geometry is the config's)."""
    return input.targets if "targets" in input.keys() else ""


def component_rerun_records(wildcards):
    """Strain re-runs of the trade-off designs (evaluators that run the solver only)."""
    if not COMPONENT_EVALUATOR.uses_solver:
        return []
    return expand(
        "results/{campaign}/component/tradeoffs/{tradeoff}_{scenario}.json",
        campaign=wildcards.campaign,
        tradeoff=COMPONENT_EVALUATOR.tradeoffs,
        scenario=COMPONENT_EVALUATOR.scenarios,
    )


def component_strain_histories(campaign):
    """The strain histories of the trade-off re-runs (the cell stage's inputs)."""
    if not COMPONENT_EVALUATOR.uses_solver:
        return []
    return expand(
        "results/{campaign}/component/tradeoffs/{tradeoff}_{scenario}.strains.bin",
        campaign=campaign,
        tradeoff=COMPONENT_EVALUATOR.tradeoffs,
        scenario=COMPONENT_EVALUATOR.scenarios,
    )
