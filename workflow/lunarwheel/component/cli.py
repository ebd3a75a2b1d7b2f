"""Command line of the component stage: ``lunarwheel component COMMAND ...``.

One command per workflow step (``workflow/rules/component.smk``), each reading and writing
the files it is given by name, plus ``local``, the whole campaign in one process:

=========== ==================================================================
settings    write ``campaign.json`` from the component settings (JSON)
mesh        write the wheel mesh ``mesh.inp`` and ``mesh.json``
ask         ask one generation: ``population.parquet``, ``asked.pkl``
evaluate    evaluate one design on one scenario (an evaluation record, JSON)
batch       evaluate one batch of a generation (its records, a JSON list)
collect     a generation's records -> ``objectives.parquet``
tell        tell one generation: ``algorithm.pkl`` and its seal ``state.json``
progress    ``progress.csv`` from the seals of every generation
archive     ``archive.parquet`` and ``pareto.parquet``
select      choose the trade-off designs: ``selected.parquet``
rerun       re-run one trade-off on one scenario with strains on
tradeoffs   ``tradeoffs.parquet`` from the selection and the re-runs
plot        the stage's figures
local       the whole campaign in one process, without Snakemake
=========== ==================================================================

Exit 0 on success; 2 with one line naming the file or key on bad input; 1 when the solver
cannot be run (not a property of the design: the job may be retried).

:func:`run_in_process` runs one command inside the calling process instead (the workflow's
light steps, run in Snakemake's own process: a new Python process costs a second of imports
of pymoo, pandas and pyarrow, more than the step's own work), its messages to a log file and
a failure raised as :class:`StepFailed` with the same one line.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

__all__ = ["StepFailed", "main", "run_in_process"]


def _optional(value):
    """An option the rules always pass, empty when it does not apply (e.g. no previous generation)."""
    return value or None


def _settings_of(args):
    from .settings import load_campaign

    return load_campaign(args.campaign, args)


def _cache(args):
    from .cache import EvaluationCache

    return EvaluationCache(args.evals, args.journal)


def _settings(args):
    from .settings import component_settings, write_campaign_file

    write_campaign_file(component_settings(args.settings), args.output)
    print(f"campaign settings: {args.output}", file=args.stream)


def _mesh(args):
    from .mesh import write_wheel_mesh

    info = write_wheel_mesh(_settings_of(args), args.mesh, args.info, _optional(args.targets))
    print(
        f"mesh: {info['n_nodes']} nodes, {info['n_hexahedra']} hexahedra, {info['n_shells']} shells", file=args.stream
    )


def _ask(args):
    from .driver import ask_step

    frame = ask_step(_settings_of(args), args.generation, _optional(args.previous), args.population, args.asked)
    print(f"generation {args.generation}: asked {len(frame)} designs", file=args.stream)


def _evaluate(args):
    from ..atomic_io import write_json_atomic
    from .evaluate import evaluate_design

    record = evaluate_design(
        _settings_of(args),
        args.population,
        args.index,
        args.scenario,
        _cache(args),
        _optional(args.solver),
        _optional(args.mesh),
        _optional(args.mesh_info),
    )
    write_json_atomic(args.output, record)
    cached = " (cached)" if record.get("cached") else ""
    print(
        f"{record.get('design_id')} {args.scenario}: {record['status']}{cached} {record.get('reason') or ''}".rstrip(),
        file=args.stream,
    )


def _batch(args):
    from ..atomic_io import write_json_atomic
    from .evaluate import evaluate_batch

    if args.evaluations_per_job < 1:
        raise ValueError(f"--evaluations-per-job: {args.evaluations_per_job} is below 1")
    settings = _settings_of(args)
    settings["evaluations_per_job"] = args.evaluations_per_job
    records = evaluate_batch(
        settings,
        args.population,
        args.batch,
        _cache(args),
        _optional(args.solver),
        _optional(args.mesh),
        _optional(args.mesh_info),
        args.workers,
    )
    write_json_atomic(args.output, records)
    for record in records:
        cached = " (cached)" if record.get("cached") else ""
        print(
            f"{record['index']} {record.get('design_id')} {record['scenario']}: "
            f"{record['status']}{cached} {record.get('reason') or ''}".rstrip(),
            file=args.stream,
        )


def _collect(args):
    import pandas as pd

    from ..columns import write_table
    from .objectives import generation_objectives, read_records

    records = [r for r in read_records(args.records) if r["status"] != "absent"]
    frame = generation_objectives(_settings_of(args), pd.read_parquet(args.population), records)
    write_table(args.output, frame, "component/objectives")
    counts = frame["status"].value_counts().to_dict()
    print(
        f"objectives: {len(frame)} designs, " + ", ".join(f"{k} {v}" for k, v in sorted(counts.items())),
        file=args.stream,
    )


def _tell(args):
    from .driver import tell_step

    tell_step(
        _settings_of(args),
        args.generation,
        args.asked,
        args.objectives,
        args.algorithm,
        args.state,
        _optional(args.previous_state),
        say=args.say,
    )


def _progress(args):
    from .progress import write_progress
    from .seal import verified_generations
    from .settings import fingerprint, n_generations

    settings = _settings_of(args)
    total = n_generations(settings)
    done = verified_generations(args.generations, fingerprint(settings), limit=total)
    if done < total:
        raise ValueError(f"{args.generations}: {done} of {total} generations are complete and verified")
    frame = write_progress(args.generations, settings, total, args.output)
    print(f"progress: {len(frame)} generations", file=args.stream)


def _archive(args):
    from .archive import write_archive

    n_archive, n_pareto = write_archive(args.generations, _settings_of(args), args.archive, args.pareto)
    print(f"archive: {n_archive} evaluations, {n_pareto} non-dominated designs", file=args.stream)


def _select(args):
    import pandas as pd

    from ..columns import write_table
    from .tradeoffs import select_tradeoffs

    selected = select_tradeoffs(pd.read_parquet(args.archive), _settings_of(args))
    write_table(args.output, selected, "component/selected")
    print(selected[["tradeoff", "design_id", "score"]].to_string(index=False), file=args.stream)


def _rerun(args):
    import pandas as pd

    from ..atomic_io import write_json_atomic
    from .tradeoffs import rerun_tradeoff

    record = rerun_tradeoff(
        _settings_of(args),
        pd.read_parquet(args.selected),
        args.tradeoff,
        args.scenario,
        _cache(args),
        args.solver,
        args.mesh,
        args.mesh_info,
        args.strains,
    )
    write_json_atomic(args.output, record)
    print(
        f"{args.tradeoff} {args.scenario}: {record['status']} {record.get('reason') or ''}".rstrip(), file=args.stream
    )


def _tradeoffs(args):
    import pandas as pd

    from ..columns import write_table
    from .objectives import read_records
    from .tradeoffs import tradeoff_table

    table = tradeoff_table(pd.read_parquet(args.selected), read_records(args.records), _settings_of(args))
    write_table(args.output, table, "component/tradeoffs")
    print(table.to_string(index=False), file=args.stream)


def _plot(args):
    import pandas as pd

    from .plots import plot_hypervolume, plot_objective_planes, plot_tradeoff_objectives

    settings = _settings_of(args)
    archive, pareto = pd.read_parquet(args.archive), pd.read_parquet(args.pareto)
    tradeoffs, progress = pd.read_parquet(args.tradeoffs), pd.read_csv(args.progress)
    plot_objective_planes(archive, pareto, tradeoffs, settings, args.planes)
    plot_tradeoff_objectives(tradeoffs, archive, settings, args.tradeoff_figure)
    plot_hypervolume(progress, args.hypervolume)


def _local(args):
    import yaml

    from .local import run_campaign_local

    with open(args.config, encoding="utf-8") as stream:
        config = yaml.safe_load(stream) or {}
    if not isinstance(config, dict):
        raise ValueError(f"{args.config}: a campaign config must be a mapping of keys")
    component_dir = Path(args.out) if args.out else Path("results") / config.get("campaign", "default") / "component"
    done = run_campaign_local(component_dir, config.get("component") or {}, args.stop)
    print(f"{done} generations done in {component_dir}", file=args.stream)


def _parser(prog: str) -> argparse.ArgumentParser:
    from .settings import add_override_options

    parser = argparse.ArgumentParser(
        prog=prog, description=__doc__.splitlines()[0], formatter_class=argparse.RawDescriptionHelpFormatter
    )
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")

    def command(name, run, help):
        step = sub.add_parser(name, help=help, description=help)
        step.set_defaults(run=run)
        return step

    def campaign(step):
        step.add_argument("--campaign", required=True, help="campaign.json (the component settings)")
        add_override_options(step)

    def cache(step):
        step.add_argument("--evals", required=True, help="the evaluation cache folder (component/evals)")
        step.add_argument("--journal", required=True, help="the cache's journal (component/evaluations.log)")

    step = command("settings", _settings, "write campaign.json from the component settings")
    step.add_argument(
        "--settings",
        required=True,
        type=json.loads,
        metavar="JSON",
        help="the component section (JSON), defaults filled for missing keys",
    )
    step.add_argument("--output", required=True, help="campaign.json to write")

    step = command("mesh", _mesh, "write the wheel mesh (Abaqus .inp) and its description")
    campaign(step)
    step.add_argument("--targets", default="", help="system stage targets.json (geometry source 'system'; empty: none)")
    step.add_argument("--mesh", required=True, help="mesh.inp to write")
    step.add_argument("--info", required=True, help="mesh.json to write")

    step = command("ask", _ask, "ask one generation's designs")
    campaign(step)
    step.add_argument("--generation", type=int, required=True)
    step.add_argument("--previous", default="", help="previous generation's algorithm.pkl (empty for generation 0)")
    step.add_argument("--population", required=True, help="population.parquet to write")
    step.add_argument("--asked", required=True, help="asked.pkl to write")

    step = command("evaluate", _evaluate, "evaluate one design on one scenario")
    campaign(step)
    cache(step)
    step.add_argument("--population", required=True, help="population.parquet of the generation")
    step.add_argument("--index", type=int, required=True, help="row of the design")
    step.add_argument("--scenario", required=True, help="maneuver, obstacle or analytic")
    step.add_argument("--solver", default="", help="wheelsim executable (wheelsim evaluator)")
    step.add_argument("--mesh", default="", help="mesh.inp (wheelsim evaluator)")
    step.add_argument("--mesh-info", default="", help="mesh.json (wheelsim evaluator)")
    step.add_argument("--output", required=True, help="evaluation record (.json) to write")

    step = command("batch", _batch, "evaluate one batch of a generation's designs x scenarios")
    campaign(step)
    cache(step)
    step.add_argument("--population", required=True, help="population.parquet of the generation")
    step.add_argument("--batch", type=int, required=True, help="number of the batch (0, 1, ...)")
    step.add_argument(
        "--evaluations-per-job", type=int, required=True, help="evaluations of each batch (-), the config's key"
    )
    step.add_argument("--workers", type=int, default=1, help="evaluations run at once (-), the job's threads")
    step.add_argument("--solver", default="", help="wheelsim executable (wheelsim evaluator)")
    step.add_argument("--mesh", default="", help="mesh.inp (wheelsim evaluator)")
    step.add_argument("--mesh-info", default="", help="mesh.json (wheelsim evaluator)")
    step.add_argument("--output", required=True, help="the batch's records (.json list) to write")

    step = command("collect", _collect, "collect a generation's objectives")
    campaign(step)
    step.add_argument("--population", required=True, help="population.parquet")
    step.add_argument("--output", required=True, help="objectives.parquet to write")
    step.add_argument("records", nargs="+", help="evaluation records (.json: one record, or a batch's list)")

    step = command("tell", _tell, "tell one generation and seal it")
    campaign(step)
    step.add_argument("--generation", type=int, required=True)
    step.add_argument("--asked", required=True, help="asked.pkl of the generation")
    step.add_argument("--objectives", required=True, help="objectives.parquet of the generation")
    step.add_argument("--previous-state", default="", help="previous generation's state.json (empty for generation 0)")
    step.add_argument("--algorithm", required=True, help="algorithm.pkl to write")
    step.add_argument("--state", required=True, help="state.json to write (the seal)")

    step = command("progress", _progress, "write progress.csv from the generation seals")
    campaign(step)
    step.add_argument("--generations", required=True, help="folder of the gen_NNN folders")
    step.add_argument("--output", required=True, help="progress.csv to write")

    step = command("archive", _archive, "write the archive and the Pareto set")
    campaign(step)
    step.add_argument("--generations", required=True, help="folder of the gen_NNN folders")
    step.add_argument("--archive", required=True, help="archive.parquet to write")
    step.add_argument("--pareto", required=True, help="pareto.parquet to write")

    step = command("select", _select, "choose the trade-off designs")
    campaign(step)
    step.add_argument("--archive", required=True, help="archive.parquet")
    step.add_argument("--output", required=True, help="selected.parquet to write")

    step = command("rerun", _rerun, "re-run one trade-off design with strains on")
    campaign(step)
    cache(step)
    step.add_argument("--selected", required=True, help="selected.parquet")
    step.add_argument("--tradeoff", required=True, help="ML, MA, MT, TO-1, TO-2 or TO-3")
    step.add_argument("--scenario", required=True, help="maneuver or obstacle")
    step.add_argument("--solver", required=True, help="wheelsim executable")
    step.add_argument("--mesh", required=True, help="mesh.inp")
    step.add_argument("--mesh-info", required=True, help="mesh.json")
    step.add_argument("--strains", required=True, help="strains.bin to write (the run's strain history)")
    step.add_argument("--output", required=True, help="re-run record (.json) to write")

    step = command("tradeoffs", _tradeoffs, "write tradeoffs.parquet")
    campaign(step)
    step.add_argument("--selected", required=True, help="selected.parquet")
    step.add_argument("--output", required=True, help="tradeoffs.parquet to write")
    step.add_argument("records", nargs="*", help="re-run records (.json)")

    step = command("plot", _plot, "draw the stage's figures")
    campaign(step)
    for name, help in (
        ("--archive", "archive.parquet"),
        ("--pareto", "pareto.parquet"),
        ("--tradeoffs", "tradeoffs.parquet"),
        ("--progress", "progress.csv"),
        ("--planes", "objective_planes.png to write"),
        ("--tradeoff-figure", "tradeoff_objectives.png to write"),
        ("--hypervolume", "hypervolume.png to write"),
    ):
        step.add_argument(name, required=True, help=help)

    step = command("local", _local, "run the whole campaign in one process, without Snakemake")
    step.add_argument("config", help="campaign YAML file (keys campaign, component)")
    step.add_argument("--out", help="component results folder (default results/<campaign>/component)")
    step.add_argument("--stop", type=int, help="stop after this many generations")
    return parser


def _say_on_stderr(line: str) -> None:
    print(line, file=sys.stderr)


def main(argv=None, prog: str = "lunarwheel component") -> int:
    """Run one command; return the exit code."""
    args = _parser(prog).parse_args(argv)
    args.stream, args.say = sys.stdout, _say_on_stderr
    try:
        args.run(args)
    except RuntimeError as exc:
        # The solver could not be run, or a re-run gave no strains: not bad input.
        print(f"{prog} {args.command}: {exc}", file=sys.stderr)
        return 1
    except (OSError, ValueError, KeyError) as exc:
        print(f"{prog} {args.command}: {exc}", file=sys.stderr)
        return 2
    return 0


class StepFailed(Exception):
    """A command run by :func:`run_in_process` failed; the message is its one line."""


def run_in_process(argv, log, say=_say_on_stderr, prog: str = "lunarwheel component") -> None:
    """Run one command in this process, as ``lunarwheel component ARGV > LOG 2>&1`` would.

    The command line goes first in ``log``, then the command's messages (``say`` also gets
    the progress line of ``tell``, which the terminal shows). Only the command's own
    messages are redirected, never this process's ``sys.stdout``: the caller's other threads
    (Snakemake's scheduler) go on printing where they did.

    Raises
    ------
    StepFailed
        With the line ``main`` prints (``lunarwheel component COMMAND: what``), also
        written to ``log``, when the command fails or its arguments are wrong.
    """
    import shlex

    argv = [str(word) for word in argv]
    with open(log, "w", encoding="utf-8") as stream:
        print(f"{prog} {shlex.join(argv)}", file=stream, flush=True)

        def both(line):
            print(line, file=stream, flush=True)
            say(line)

        try:
            args = _parser(prog).parse_args(argv)
        except SystemExit as exc:
            # argparse already said what is wrong, on stderr; the job fails with the words.
            raise StepFailed(f"{prog}: invalid arguments {shlex.join(argv)} (exit {exc.code})") from None
        args.stream, args.say = stream, both
        try:
            args.run(args)
        except (RuntimeError, OSError, ValueError, KeyError) as exc:
            line = f"{prog} {args.command}: {exc}"
            print(line, file=stream, flush=True)
            raise StepFailed(line) from None


if __name__ == "__main__":
    sys.exit(main())
