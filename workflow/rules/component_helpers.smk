# Helpers of the component rules (workflow/rules/component.smk): input functions and settings.

from lunarwheel.component_config import (
    component_settings,
    fingerprint,
    n_generations,
    override_arguments,
    scenario_names,
)
from lunarwheel.generation import generation_dir, verified_generations
from lunarwheel.tradeoff import tradeoff_names

COMPONENT = component_settings(config.get("component"))
COMPONENT_FINGERPRINT = fingerprint(COMPONENT)
COMPONENT_WHEELSIM = COMPONENT["evaluator"] == "wheelsim"


wildcard_constraints:
    gen=r"\d\d\d+",
    index=r"\d+",
    scenario=r"[a-z]+",
    tradeoff=r"ML|MA|MT|TO-1|TO-2|TO-3",


def component_dir(wildcards):
    """The campaign's component results folder."""
    return f"results/{wildcards.campaign}/component"


def component_final_outputs(config):
    """What a finished component stage delivers (requested by rule all)."""
    base = f"results/{config['campaign']}/component"
    return [
        f"{base}/archive.parquet",
        f"{base}/pareto.parquet",
        f"{base}/tradeoffs.parquet",
        f"{base}/figures/objective_planes.png",
        f"{base}/figures/tradeoff_objectives.png",
        f"{base}/figures/hypervolume.png",
    ]


def component_ask_inputs(wildcards):
    """campaign.json, plus the previous state while that generation is not verified."""
    inputs = {"campaign": f"{component_dir(wildcards)}/campaign.json"}
    generation = int(wildcards.gen)
    if generation > 0:
        done = verified_generations(component_dir(wildcards), COMPONENT_FINGERPRINT, limit=generation)
        if done < generation:
            inputs["previous"] = f"{generation_dir(component_dir(wildcards), generation - 1)}/state.json"
    return inputs


def component_previous_algorithm(wildcards):
    """Path of the previous generation's algorithm.pkl ('' for generation 0)."""
    generation = int(wildcards.gen)
    if generation == 0:
        return ""
    return f"--previous {generation_dir(component_dir(wildcards), generation - 1)}/algorithm.pkl"


def component_evaluate_inputs(wildcards):
    """Population and settings; for wheelsim also the mesh and the solver (ancient)."""
    inputs = {
        "campaign": f"{component_dir(wildcards)}/campaign.json",
        "population": f"{component_dir(wildcards)}/gen_{wildcards.gen}/population.parquet",
    }
    if COMPONENT_WHEELSIM:
        inputs["mesh"] = f"{component_dir(wildcards)}/mesh/mesh.json"
        inputs["solver"] = ancient(COMPONENT["solver"])
    return inputs


def component_solver_option(wildcards):
    """The --solver option of the evaluation CLIs (wheelsim only)."""
    return f"--solver {COMPONENT['solver']}" if COMPONENT_WHEELSIM else ""


def component_generation_records(wildcards):
    """Evaluation records of one generation: every design x scenario."""
    return expand(
        "results/{campaign}/component/gen_{gen}/evals/{index}_{scenario}.json",
        campaign=wildcards.campaign,
        gen=wildcards.gen,
        index=range(COMPONENT["algorithm"]["population"]),
        scenario=scenario_names(COMPONENT),
    )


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
    """The --targets option of the mesh CLI."""
    return f"--targets {input.targets}" if "targets" in input.keys() else ""


def component_rerun_records(wildcards):
    """Strain re-runs of the trade-off designs (wheelsim only)."""
    if not COMPONENT_WHEELSIM:
        return []
    return expand(
        "results/{campaign}/component/tradeoffs/{tradeoff}_{scenario}.json",
        campaign=wildcards.campaign,
        tradeoff=tradeoff_names(COMPONENT),
        scenario=scenario_names(COMPONENT),
    )
