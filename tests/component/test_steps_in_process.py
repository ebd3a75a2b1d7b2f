"""The light steps run inside the calling process (lunarwheel.component.cli.run_in_process).

The workflow runs ask, collect, tell, the mesh, the progress table and the archive in the
Snakemake process itself, so that a generation does not pay three Python starts (a second
of imports each). What must hold:

- a generation's steps run in the process write what the commands write in their own
  processes: the very bytes of the population and the algorithm state (sealed by their
  SHA-256), the same objectives but for the measured wall times;
- its messages go to its log, after the command line, and the progress line of ``tell``
  also to the caller (the terminal), never to this process's ``sys.stdout``;
- a failure is the command's one line (``lunarwheel component COMMAND: what``), in the log
  and as the exception's message;
- the workflow profile makes Snakemake run ``run:`` rules in a thread of its own process
  (without ``force-use-threads`` each would start a whole new Snakemake).
"""

import subprocess

import pandas as pd
import pytest
import yaml
from campaign_helpers import BIN, MEASURED, PROFILE

from lunarwheel.component.cli import StepFailed, main, run_in_process
from lunarwheel.component.settings import component_settings, write_campaign_file

SETTINGS = {"evaluator": "zdt1", "algorithm": {"population": 6, "evaluations": 12, "seed": 3}}


@pytest.fixture
def campaign(tmp_path):
    path = tmp_path / "campaign.json"
    write_campaign_file(component_settings(SETTINGS), path)
    return path


def _ask(campaign, folder):
    return [
        "ask",
        "--campaign",
        str(campaign),
        "--generation",
        "0",
        "--previous=",
        "--population",
        str(folder / "population.parquet"),
        "--asked",
        str(folder / "asked.pkl"),
    ]


def _generation(campaign, folder):
    """The commands of generation 0 (ZDT1), each writing into ``folder``."""
    common = ["--campaign", str(campaign), "--population", str(folder / "population.parquet")]
    evals = ["--evals", str(folder / "evals"), "--journal", str(folder / "evaluations.log")]
    batch = str(folder / "batch_0.json")
    return [
        _ask(campaign, folder),
        ["batch", *common, "--batch", "0", "--evaluations-per-job", "6", *evals, "--output", batch],
        ["collect", *common, "--output", str(folder / "objectives.parquet"), batch],
        ["tell", "--campaign", str(campaign), "--generation", "0", "--asked", str(folder / "asked.pkl")]
        + ["--objectives", str(folder / "objectives.parquet"), "--previous-state="]
        + ["--algorithm", str(folder / "algorithm.pkl"), "--state", str(folder / "state.json")],
    ]


def test_steps_in_process_write_the_sealed_bytes_of_the_commands(tmp_path, campaign, capsys):
    alone, inside = tmp_path / "alone", tmp_path / "inside"
    alone.mkdir(), inside.mkdir()
    for argv in _generation(campaign, alone):
        done = subprocess.run([str(BIN / "lunarwheel"), "component", *argv], capture_output=True, text=True)
        assert done.returncode == 0, done.stderr
    said = []
    for argv in _generation(campaign, inside):
        run_in_process(argv, inside / f"{argv[0]}.log", say=said.append)
    for name in ("population.parquet", "algorithm.pkl"):
        assert (inside / name).read_bytes() == (alone / name).read_bytes(), name
    # The objectives hold the evaluations' measured wall times; all else is equal.
    tables = [pd.read_parquet(folder / "objectives.parquet").drop(columns=MEASURED) for folder in (inside, alone)]
    pd.testing.assert_frame_equal(*tables)
    log = (inside / "ask.log").read_text().splitlines()
    assert log[0].startswith("lunarwheel component ask --campaign ")
    assert log[1:] == ["generation 0: asked 6 designs"]
    assert len(said) == 1 and said[0].startswith("generation 0: evaluations 6/12 ")
    assert (inside / "tell.log").read_text().splitlines()[-1] == said[0]
    assert capsys.readouterr().out == ""  # the caller's stdout is left alone


def test_a_failing_step_is_one_line_in_the_log_and_the_exception(tmp_path, campaign):
    missing = tmp_path / "gen_001" / "algorithm.pkl"
    argv = _ask(campaign, tmp_path)
    argv[argv.index("--generation") + 1] = "1"
    argv[argv.index("--previous=")] = f"--previous={missing}"
    with pytest.raises(StepFailed) as failed:
        run_in_process(argv, tmp_path / "ask.log")
    line = str(failed.value)
    assert line.startswith("lunarwheel component ask: ") and str(missing) in line and "\n" not in line
    assert (tmp_path / "ask.log").read_text().splitlines()[-1] == line
    assert not (tmp_path / "population.parquet").exists()


def test_wrong_arguments_fail_the_step_without_ending_the_process(tmp_path, campaign):
    with pytest.raises(StepFailed, match="invalid arguments"):
        run_in_process(["ask", "--campaign", str(campaign)], tmp_path / "ask.log")


def test_the_workflow_profile_runs_run_rules_in_snakemakes_own_process():
    profile = yaml.safe_load((PROFILE / "config.yaml").read_text())
    assert profile.get("force-use-threads") is True


def test_the_local_runner_keeps_its_out_folder(tmp_path, capsys):
    """``local --out`` names a folder; the commands' message stream is another attribute."""
    config = tmp_path / "campaign.yaml"
    config.write_text(yaml.safe_dump({"campaign": "local", "component": SETTINGS}))
    assert main(["local", str(config), "--out", str(tmp_path / "component"), "--stop", "1"]) == 0
    assert (tmp_path / "component" / "gen_000" / "state.json").exists()
    assert capsys.readouterr().out.strip() == f"1 generations done in {tmp_path / 'component'}"
