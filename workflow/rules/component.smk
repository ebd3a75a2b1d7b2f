# Component level campaign (thesis section 6.1): NSGA-II over the homogeneous wheel's
# orthotropic material, one wheelsim run per design and scenario.
#
# The generation loop. Each generation g is: ask_population (gen_NNN/population.parquet)
# -> evaluate_design, one job per design x scenario (threads 1: --cores N runs N at once)
# -> collect_objectives (gen_NNN/objectives.parquet) -> tell_generation, a checkpoint
# (gen_NNN/algorithm.pkl, sealed by gen_NNN/state.json). The archive asks the checkpoint of
# the first generation that is not yet verified (lunarwheel.generation: a hash chain of
# states bound to the config's fingerprint), so the DAG reaches one generation past the last
# finished one, and ask_population does not list a verified previous generation as input:
# the DAG never looks behind it. It therefore stays about 25 jobs deep whatever the length
# of the campaign (600 generations for the graded wheel), builds in seconds and never
# recurses through finished generations.
#
# Reruns (profiles/default/config.yaml: rerun-triggers mtime, params, input;
# rerun-incomplete; nolock). What triggers a rerun: a missing output, a job killed while
# running (incomplete), an input newer than its outputs, a changed params value or set of
# inputs. What does not: editing the code of a rule or of the package, rebuilding the solver
# (it is an ancient() input; evaluations are keyed on `wheelsim --version` instead). What
# is never simulated twice: an evaluation whose key (deck text + solver version) is in
# results/<campaign>/component/evals/. Changing a setting that defines the optimisation
# (anything but the budget, the timeout, the trade-off weights and the hypervolume point)
# under the same campaign name stops with an error naming the folder: a results folder
# belongs to one campaign. A larger budget continues a finished campaign.
#
# Cluster grouping: the evaluations can be bundled per generation with
#   snakemake --groups evaluate_design=evaluations --group-components evaluations=10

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


rule write_campaign_settings:
    output:
        campaign="results/{campaign}/component/campaign.json",
    params:
        # Only what defines the optimisation: a new budget, timeout or trade-off weight
        # does not rewrite campaign.json (which would make every later job out of date);
        # the rules pass those to the CLIs as options instead.
        fingerprint=COMPONENT_FINGERPRINT,
    log:
        "results/{campaign}/logs/write_campaign_settings/campaign.log",
    run:
        from lunarwheel.component_config import write_campaign_file

        write_campaign_file(COMPONENT, output.campaign)


rule write_mesh:
    input:
        unpack(component_geometry_inputs),
    output:
        mesh="results/{campaign}/component/mesh/mesh.inp",
        info="results/{campaign}/component/mesh/mesh.json",
    params:
        targets=component_targets_option,
    log:
        "results/{campaign}/logs/write_mesh/mesh.log",
    shell:
        "{PYTHON} -m lunarwheel.mesh --campaign {input.campaign} {params.targets} "
        "--mesh {output.mesh} --info {output.info} > {log} 2>&1"


rule ask_population:
    input:
        unpack(component_ask_inputs),
    output:
        population="results/{campaign}/component/gen_{gen}/population.parquet",
        asked="results/{campaign}/component/gen_{gen}/asked.pkl",
    params:
        previous=component_previous_algorithm,
    log:
        "results/{campaign}/logs/ask_population/gen_{gen}.log",
    shell:
        "{PYTHON} -m lunarwheel.driver ask --campaign {input.campaign} --generation {wildcards.gen} "
        "{params.previous} --population {output.population} --asked {output.asked} > {log} 2>&1"


rule evaluate_design:
    input:
        unpack(component_evaluate_inputs),
    output:
        record="results/{campaign}/component/gen_{gen}/evals/{index}_{scenario}.json",
    params:
        solver=component_solver_option,
        options=override_arguments(COMPONENT, "timeout"),
    threads: 1
    log:
        "results/{campaign}/logs/evaluate_design/gen_{gen}/{index}_{scenario}.log",
    shell:
        "{PYTHON} -m lunarwheel.evaluate --campaign {input.campaign} --population {input.population} "
        "--index {wildcards.index} --scenario {wildcards.scenario} {params.solver} {params.options} "
        "--output {output.record} > {log} 2>&1"


rule collect_objectives:
    input:
        campaign="results/{campaign}/component/campaign.json",
        population="results/{campaign}/component/gen_{gen}/population.parquet",
        records=component_generation_records,
    output:
        objectives="results/{campaign}/component/gen_{gen}/objectives.parquet",
    log:
        "results/{campaign}/logs/collect_objectives/gen_{gen}.log",
    shell:
        "{PYTHON} -m lunarwheel.objectives --campaign {input.campaign} --population {input.population} "
        "--output {output.objectives} {input.records} > {log} 2>&1"


checkpoint tell_generation:
    input:
        campaign="results/{campaign}/component/campaign.json",
        asked="results/{campaign}/component/gen_{gen}/asked.pkl",
        objectives="results/{campaign}/component/gen_{gen}/objectives.parquet",
    output:
        algorithm="results/{campaign}/component/gen_{gen}/algorithm.pkl",
        state="results/{campaign}/component/gen_{gen}/state.json",
    params:
        options=override_arguments(COMPONENT, "evaluations", "hv_reference"),
    log:
        "results/{campaign}/logs/tell_generation/gen_{gen}.log",
    shell:
        "{PYTHON} -m lunarwheel.generation --campaign {input.campaign} --generation {wildcards.gen} "
        "{params.options} > {log} 2>&1 && tail -n 1 {log} >&2"


rule write_archive:
    input:
        campaign="results/{campaign}/component/campaign.json",
        state=component_last_state,
    output:
        archive="results/{campaign}/component/archive.parquet",
        pareto="results/{campaign}/component/pareto.parquet",
    params:
        options=override_arguments(COMPONENT, "evaluations"),
    log:
        "results/{campaign}/logs/write_archive/archive.log",
    shell:
        "{PYTHON} -m lunarwheel.archive --campaign {input.campaign} --archive {output.archive} "
        "--pareto {output.pareto} {params.options} > {log} 2>&1"


rule select_tradeoffs:
    input:
        campaign="results/{campaign}/component/campaign.json",
        archive="results/{campaign}/component/archive.parquet",
    output:
        selected="results/{campaign}/component/tradeoffs/selected.parquet",
    params:
        options=override_arguments(COMPONENT, "tradeoffs"),
    log:
        "results/{campaign}/logs/select_tradeoffs/select.log",
    shell:
        "{PYTHON} -m lunarwheel.tradeoff select --campaign {input.campaign} --archive {input.archive} "
        "{params.options} --output {output.selected} > {log} 2>&1"


rule rerun_tradeoff:
    input:
        campaign="results/{campaign}/component/campaign.json",
        selected="results/{campaign}/component/tradeoffs/selected.parquet",
        mesh="results/{campaign}/component/mesh/mesh.json",
        solver=ancient(COMPONENT["solver"]),
    output:
        record="results/{campaign}/component/tradeoffs/{tradeoff}_{scenario}.json",
    params:
        options=override_arguments(COMPONENT, "tradeoffs", "timeout"),
    threads: 1
    log:
        "results/{campaign}/logs/rerun_tradeoff/{tradeoff}_{scenario}.log",
    shell:
        "{PYTHON} -m lunarwheel.tradeoff rerun --campaign {input.campaign} --selected {input.selected} "
        "--tradeoff {wildcards.tradeoff} --scenario {wildcards.scenario} --solver {input.solver} "
        "{params.options} --output {output.record} > {log} 2>&1"


rule write_tradeoffs:
    input:
        campaign="results/{campaign}/component/campaign.json",
        selected="results/{campaign}/component/tradeoffs/selected.parquet",
        records=component_rerun_records,
    output:
        tradeoffs="results/{campaign}/component/tradeoffs.parquet",
    log:
        "results/{campaign}/logs/write_tradeoffs/tradeoffs.log",
    shell:
        "{PYTHON} -m lunarwheel.tradeoff write --campaign {input.campaign} --selected {input.selected} "
        "--output {output.tradeoffs} {input.records} > {log} 2>&1"


rule plot_component:
    input:
        campaign="results/{campaign}/component/campaign.json",
        archive="results/{campaign}/component/archive.parquet",
        pareto="results/{campaign}/component/pareto.parquet",
        tradeoffs="results/{campaign}/component/tradeoffs.parquet",
        state=component_last_state,
    output:
        planes=report(
            "results/{campaign}/component/figures/objective_planes.png",
            category="Component level",
        ),
        tradeoffs=report(
            "results/{campaign}/component/figures/tradeoff_objectives.png",
            category="Component level",
        ),
        hypervolume=report(
            "results/{campaign}/component/figures/hypervolume.png",
            category="Component level",
        ),
    log:
        "results/{campaign}/logs/plot_component/plots.log",
    shell:
        "{PYTHON} -m lunarwheel.component_plots --campaign {input.campaign} --archive {input.archive} "
        "--pareto {input.pareto} --tradeoffs {input.tradeoffs} "
        "--progress results/{wildcards.campaign}/component/progress.csv "
        "--planes {output.planes} --tradeoff-figure {output.tradeoffs} "
        "--hypervolume {output.hypervolume} > {log} 2>&1"
