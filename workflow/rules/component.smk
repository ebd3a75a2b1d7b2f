# Component level campaign (thesis section 6.1): NSGA-II over the homogeneous wheel's
# orthotropic material, one wheelsim run per design and scenario.
#
# The generation loop. Each generation g is: ask_population (gen_NNN/population.parquet)
# -> evaluate_batch, one job per batch of evaluations (designs x scenarios, see below)
# -> collect_objectives (gen_NNN/objectives.parquet) -> tell_generation, a checkpoint
# (gen_NNN/algorithm.pkl, sealed by gen_NNN/state.json). The archive asks the checkpoint of
# the first generation that is not yet verified (lunarwheel.component.seal: a hash chain of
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
# Every step is a `lunarwheel component` command given each file it reads or writes by
# name. The light ones (write_mesh, ask, collect, tell, progress, archive: a few tenths of a
# second of work) run that command inside the Snakemake process itself (`run:` with the
# profile's force-use-threads, component_step): a new Python process would cost about a
# second of imports (pymoo, pandas, pyarrow) each, three per generation, which was most of
# the campaign's orchestration time; Snakemake has imported them already for the resume
# check (campaign_state.smk). The evaluations stay processes of their own (cluster jobs on
# Slurm).
#
# Two places are shared by all the evaluation jobs and so are not the output of any one job:
# the evaluation cache (evals/, content-keyed) and its journal (evaluations.log); the rules
# name them as parameters. A verified previous generation is passed by name as a
# parameter too, not as an input, so that the DAG never looks behind it.
#
# Job granularity: a generation's designs x scenarios are cut into batches of
# component.evaluations_per_job consecutive evaluations (lunarwheel.component.evaluate), one
# evaluate_batch job each, which runs as many at once as it has threads (capped by --cores
# locally; cpus_per_task on Slurm, profiles/slurm sets them). Every evaluation is still
# cached on its own in evals/, so a killed batch runs only its missing evaluations again,
# and the archive is the same whatever the batch size, the threads or the cores.
#
# The light steps run where the main Snakemake process runs, never as cluster jobs: a Slurm
# job costs several seconds before its step starts.


localrules:
    write_campaign_settings,
    write_mesh,
    ask_population,
    collect_objectives,
    tell_generation,
    write_progress,
    write_archive,
    select_tradeoffs,
    write_tradeoffs,
    plot_component,


rule write_campaign_settings:
    output:
        campaign="results/{campaign}/component/campaign.json",
    log:
        "results/{campaign}/logs/write_campaign_settings/campaign.log",
    params:
        # Only what defines the optimisation: a new budget, timeout or trade-off weight
        # does not rewrite campaign.json (which would make every later job out of date);
        # the rules pass those to the steps as options instead.
        settings=COMPONENT_DEFINING,
    shell:
        "lunarwheel component settings --settings {params.settings:q} --output {output.campaign} > {log} 2>&1"


rule write_mesh:
    input:
        unpack(component_geometry_inputs),
    output:
        mesh="results/{campaign}/component/mesh/mesh.inp",
        info="results/{campaign}/component/mesh/mesh.json",
    log:
        "results/{campaign}/logs/write_mesh/mesh.log",
    params:
        targets=component_targets_option,
    run:
        component_step(
            log[0],
            "mesh",
            "--campaign",
            input.campaign,
            f"--targets={params.targets}",
            "--mesh",
            output.mesh,
            "--info",
            output.info,
        )


rule ask_population:
    input:
        unpack(component_ask_inputs),
    output:
        population="results/{campaign}/component/gen_{gen}/population.parquet",
        asked="results/{campaign}/component/gen_{gen}/asked.pkl",
    log:
        "results/{campaign}/logs/ask_population/gen_{gen}.log",
    params:
        previous=component_previous_algorithm,
    run:
        component_step(
            log[0],
            "ask",
            "--campaign",
            input.campaign,
            "--generation",
            wildcards.gen,
            f"--previous={params.previous}",
            "--population",
            output.population,
            "--asked",
            output.asked,
        )


rule evaluate_batch:
    input:
        unpack(component_evaluate_inputs),
    output:
        records="results/{campaign}/component/gen_{gen}/evals/batch_{batch}.json",
    log:
        "results/{campaign}/logs/evaluate_batch/gen_{gen}/batch_{batch}.log",
    threads: COMPONENT_BATCH_THREADS
    resources:
        runtime=component_batch_runtime,
    params:
        evaluations_per_job=COMPONENT_EVALUATIONS_PER_JOB,
        evals="results/{campaign}/component/evals",
        journal="results/{campaign}/component/evaluations.log",
        solver=COMPONENT_SOLVER,
        mesh=component_mesh_option,
        mesh_info=component_mesh_info_option,
        timeout=COMPONENT_TIMEOUT,
    shell:
        "lunarwheel component batch --campaign {input.campaign} --population {input.population} "
        "--batch {wildcards.batch} --evaluations-per-job {params.evaluations_per_job} --workers {threads} "
        "--evals {params.evals} --journal {params.journal} --solver={params.solver:q} --mesh={params.mesh:q} "
        "--mesh-info={params.mesh_info:q} --timeout {params.timeout} --output {output.records} > {log} 2>&1"


rule collect_objectives:
    input:
        campaign="results/{campaign}/component/campaign.json",
        population="results/{campaign}/component/gen_{gen}/population.parquet",
        records=component_generation_records,
    output:
        objectives="results/{campaign}/component/gen_{gen}/objectives.parquet",
    log:
        "results/{campaign}/logs/collect_objectives/gen_{gen}.log",
    run:
        component_step(
            log[0],
            "collect",
            "--campaign",
            input.campaign,
            "--population",
            input.population,
            "--output",
            output.objectives,
            *input.records,
        )


checkpoint tell_generation:
    input:
        unpack(component_tell_inputs),
    output:
        algorithm="results/{campaign}/component/gen_{gen}/algorithm.pkl",
        state="results/{campaign}/component/gen_{gen}/state.json",
    log:
        "results/{campaign}/logs/tell_generation/gen_{gen}.log",
    params:
        previous_state=component_previous_state,
        evaluations=COMPONENT_EVALUATIONS,
        hv_reference=COMPONENT_HV_REFERENCE,
    run:
        component_step(
            log[0],
            "tell",
            "--campaign",
            input.campaign,
            "--generation",
            wildcards.gen,
            "--asked",
            input.asked,
            "--objectives",
            input.objectives,
            f"--previous-state={params.previous_state}",
            "--evaluations",
            params.evaluations,
            "--hv-reference",
            *params.hv_reference,
            "--algorithm",
            output.algorithm,
            "--state",
            output.state,
        )


rule write_progress:
    input:
        campaign="results/{campaign}/component/campaign.json",
        state=component_last_state,
    output:
        progress="results/{campaign}/component/progress.csv",
    log:
        "results/{campaign}/logs/write_progress/progress.log",
    params:
        generations=component_dir,
        evaluations=COMPONENT_EVALUATIONS,
    run:
        component_step(
            log[0],
            "progress",
            "--campaign",
            input.campaign,
            "--generations",
            params.generations,
            "--evaluations",
            params.evaluations,
            "--output",
            output.progress,
        )


rule write_archive:
    input:
        campaign="results/{campaign}/component/campaign.json",
        state=component_last_state,
    output:
        archive="results/{campaign}/component/archive.parquet",
        pareto="results/{campaign}/component/pareto.parquet",
    log:
        "results/{campaign}/logs/write_archive/archive.log",
    params:
        generations=component_dir,
        evaluations=COMPONENT_EVALUATIONS,
    run:
        component_step(
            log[0],
            "archive",
            "--campaign",
            input.campaign,
            "--generations",
            params.generations,
            "--evaluations",
            params.evaluations,
            "--archive",
            output.archive,
            "--pareto",
            output.pareto,
        )


rule select_tradeoffs:
    input:
        campaign="results/{campaign}/component/campaign.json",
        archive="results/{campaign}/component/archive.parquet",
    output:
        selected="results/{campaign}/component/tradeoffs/selected.parquet",
    log:
        "results/{campaign}/logs/select_tradeoffs/select.log",
    params:
        tradeoffs=COMPONENT_TRADEOFFS,
    shell:
        "lunarwheel component select --campaign {input.campaign} --archive {input.archive} "
        "--tradeoff-settings {params.tradeoffs:q} --output {output.selected} > {log} 2>&1"


rule rerun_tradeoff:
    input:
        campaign="results/{campaign}/component/campaign.json",
        selected="results/{campaign}/component/tradeoffs/selected.parquet",
        mesh="results/{campaign}/component/mesh/mesh.inp",
        mesh_info="results/{campaign}/component/mesh/mesh.json",
        solver=ancient(COMPONENT["solver"]),
    output:
        record="results/{campaign}/component/tradeoffs/{tradeoff}_{scenario}.json",
        strains="results/{campaign}/component/tradeoffs/{tradeoff}_{scenario}.strains.bin",
    log:
        "results/{campaign}/logs/rerun_tradeoff/{tradeoff}_{scenario}.log",
    threads: 1
    params:
        evals="results/{campaign}/component/evals",
        journal="results/{campaign}/component/evaluations.log",
        tradeoffs=COMPONENT_TRADEOFFS,
        timeout=COMPONENT_TIMEOUT,
    shell:
        "lunarwheel component rerun --campaign {input.campaign} --selected {input.selected} "
        "--tradeoff {wildcards.tradeoff} --scenario {wildcards.scenario} --solver {input.solver} "
        "--mesh {input.mesh} --mesh-info {input.mesh_info} --evals {params.evals} --journal {params.journal} "
        "--tradeoff-settings {params.tradeoffs:q} --timeout {params.timeout} --strains {output.strains} "
        "--output {output.record} > {log} 2>&1"


rule write_tradeoffs:
    input:
        campaign="results/{campaign}/component/campaign.json",
        selected="results/{campaign}/component/tradeoffs/selected.parquet",
        records=component_rerun_records,
    output:
        tradeoffs="results/{campaign}/component/tradeoffs.parquet",
    log:
        "results/{campaign}/logs/write_tradeoffs/tradeoffs.log",
    params:
        tradeoffs=COMPONENT_TRADEOFFS,
    shell:
        "lunarwheel component tradeoffs --campaign {input.campaign} --selected {input.selected} "
        "--tradeoff-settings {params.tradeoffs:q} --output {output.tradeoffs} {input.records} > {log} 2>&1"


rule plot_component:
    input:
        campaign="results/{campaign}/component/campaign.json",
        archive="results/{campaign}/component/archive.parquet",
        pareto="results/{campaign}/component/pareto.parquet",
        tradeoffs="results/{campaign}/component/tradeoffs.parquet",
        progress="results/{campaign}/component/progress.csv",
    output:
        planes=report(
            "results/{campaign}/component/figures/objective_planes.png",
            caption="../report/objective_planes.rst",
            category="Component level",
        ),
        tradeoffs=report(
            "results/{campaign}/component/figures/tradeoff_objectives.png",
            caption="../report/tradeoff_objectives.rst",
            category="Component level",
        ),
        hypervolume=report(
            "results/{campaign}/component/figures/hypervolume.png",
            caption="../report/hypervolume.rst",
            category="Component level",
        ),
    log:
        "results/{campaign}/logs/plot_component/plots.log",
    shell:
        "lunarwheel component plot --campaign {input.campaign} --archive {input.archive} "
        "--pareto {input.pareto} --tradeoffs {input.tradeoffs} --progress {input.progress} "
        "--planes {output.planes} --tradeoff-figure {output.tradeoffs} "
        "--hypervolume {output.hypervolume} > {log} 2>&1"
