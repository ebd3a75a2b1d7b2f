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
        "python -m lunarwheel.mesh --campaign {input.campaign} {params.targets} "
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
        "python -m lunarwheel.driver ask --campaign {input.campaign} --generation {wildcards.gen} "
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
        "python -m lunarwheel.evaluate --campaign {input.campaign} --population {input.population} "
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
        "python -m lunarwheel.objectives --campaign {input.campaign} --population {input.population} "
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
        "python -m lunarwheel.generation --campaign {input.campaign} --generation {wildcards.gen} "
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
        "python -m lunarwheel.archive --campaign {input.campaign} --archive {output.archive} "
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
        "python -m lunarwheel.tradeoff select --campaign {input.campaign} --archive {input.archive} "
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
        "python -m lunarwheel.tradeoff rerun --campaign {input.campaign} --selected {input.selected} "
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
        "python -m lunarwheel.tradeoff write --campaign {input.campaign} --selected {input.selected} "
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
        "python -m lunarwheel.component_plots --campaign {input.campaign} --archive {input.archive} "
        "--pareto {input.pareto} --tradeoffs {input.tradeoffs} "
        "--progress results/{wildcards.campaign}/component/progress.csv "
        "--planes {output.planes} --tradeoff-figure {output.tradeoffs} "
        "--hypervolume {output.hypervolume} > {log} 2>&1"
