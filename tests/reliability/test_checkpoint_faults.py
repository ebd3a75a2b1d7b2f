"""A damaged checkpoint or cache never resumes silently: it is named and recomputed.

Each case damages a real ZDT1 campaign (the analytic evaluator: the solver is not the
point here) the way a disk or a user can, then runs the user's command once more. The
command must say which file was wrong, exit 0, and end with the archive of the
uninterrupted campaign, with no evaluation run twice (every real evaluation is one line
of ``evaluations.log``). The partial campaigns are made by the package's in-process
runner, which writes exactly the workflow's files.
"""

import json
import shutil

import pytest
from fault_campaign import (
    archive_target,
    assert_same_archive,
    component_of,
    flip_bit,
    journal_keys,
    leftover_temporaries,
    make_workflow,
    run,
    run_campaign_local,
    zdt1_config,
)

from lunarwheel.component.seal import file_sha256, verified_generations
from lunarwheel.component.settings import component_settings, fingerprint

CONFIG = zdt1_config("faults", population=4, evaluations=12, seed=5)


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    """The uninterrupted campaign (three generations)."""
    component = tmp_path_factory.mktemp("reference") / "component"
    run_campaign_local(component, CONFIG["component"])
    return component


def _campaign(tmp_path, generations):
    """A scratch workflow whose campaign has run ``generations`` generations."""
    folder = make_workflow(tmp_path / "wf", CONFIG)
    run_campaign_local(component_of(folder, CONFIG), CONFIG["component"], stop=generations)
    return folder, component_of(folder, CONFIG)


def _resume(folder, component, reference, every_key_logged=True):
    done = run(folder, archive_target(CONFIG))
    assert done.returncode == 0, done.stderr[-4000:]
    archive = assert_same_archive(component, reference)
    keys = journal_keys(component)
    assert len(keys) == len(set(keys)), "an evaluation was run twice"
    if every_key_logged:
        assert set(keys) == {f"key={k}" for k in archive["deck_hash_analytic"]}
    assert leftover_temporaries(folder / "results") == []
    return done


def test_flipped_bit_in_a_sealed_checkpoint_is_rebuilt(tmp_path, reference):
    folder, component = _campaign(tmp_path, 2)
    checkpoint = component / "gen_001" / "algorithm.pkl"
    sealed = file_sha256(checkpoint)
    flip_bit(checkpoint)
    # Same size: the seal's size check alone would take it; the hash does not.
    settings = component_settings(CONFIG["component"])
    assert verified_generations(component, fingerprint(settings)) == 1

    done = _resume(folder, component, reference)
    assert f"{checkpoint.relative_to(folder)}: SHA-256" in done.stderr, done.stderr[-3000:]
    assert "differs from the sealed" in done.stderr
    assert f"rewrote {checkpoint.relative_to(folder)} (recomputed, SHA-256 as sealed)" in done.stderr
    assert file_sha256(checkpoint) == sealed


@pytest.mark.parametrize(
    ("generations", "damaged", "damage"),
    [(3, "gen_002", "delete"), (2, "gen_001", "truncate"), (3, "gen_002", "remove-folder")],
    ids=["deleted-after-the-last-generation", "truncated-at-the-resume-point", "generation-removed-by-hand"],
)
def test_lost_seal_is_recomputed(tmp_path, reference, generations, damaged, damage):
    folder, component = _campaign(tmp_path, generations)
    state = component / damaged / "state.json"
    if damage == "delete":
        state.unlink()
    elif damage == "truncate":
        state.write_bytes(state.read_bytes()[:40])
    else:
        # What a dry run on a damaged seal advises: delete the generation (and later ones).
        shutil.rmtree(component / damaged)

    done = _resume(folder, component, reference)
    if damage == "remove-folder":
        archive = component.relative_to(folder) / "archive.parquet"
        assert f"removed {archive} (rebuilt from the generations)" in done.stderr, done.stderr[-3000:]
    else:
        what = "missing" if damage == "delete" else "truncated or corrupt"
        assert f"{state.relative_to(folder)}: {what}" in done.stderr, done.stderr[-3000:]
        assert f"rewrote {state.relative_to(folder)}" in done.stderr
    settings = component_settings(CONFIG["component"])
    assert verified_generations(component, fingerprint(settings)) == 3
    again = run(folder, archive_target(CONFIG), "-n")
    assert "Nothing to be done" in again.stdout + again.stderr


def test_truncated_cached_result_is_discarded_and_run_again(tmp_path, reference):
    """Every evaluation is in the cache but one, whose result.json lost its end."""
    folder = make_workflow(tmp_path / "wf", CONFIG)
    component = component_of(folder, CONFIG)
    shutil.copytree(reference / "evals", component / "evals")
    entries = sorted(p for p in (component / "evals").iterdir() if p.is_dir())
    damaged = entries[len(entries) // 2] / "result.json"
    damaged.write_bytes(damaged.read_bytes()[:25])

    _resume(folder, component, reference, every_key_logged=False)
    assert journal_keys(component) == [f"key={damaged.parent.name}"], "only the damaged one runs again"
    assert json.loads(damaged.read_text())["key"] == damaged.parent.name
    logs = [p.read_text() for p in (folder / "results" / "faults" / "logs" / "evaluate_batch").rglob("*.log")]
    named = [text for text in logs if f"{damaged.relative_to(folder)}: truncated or corrupt" in text]
    assert len(named) == 1 and "the evaluation runs again" in named[0]


def test_a_corrupt_asked_state_is_named_with_the_command_that_mends_it(tmp_path, reference):
    """``asked.pkl`` of the generation in progress is not sealed (its tell has not run): a
    truncated one stops the tell with one line naming it and the mend; following the line
    ends with the uninterrupted archive."""
    folder, component = _campaign(tmp_path, 2)
    asked = component / "gen_002" / "asked.pkl"
    done = run(folder, str((component / "gen_002" / "population.parquet").relative_to(folder)))
    assert done.returncode == 0, done.stderr[-3000:]
    asked.write_bytes(asked.read_bytes()[:40])

    failed = run(folder, archive_target(CONFIG), quiet=False)
    assert failed.returncode != 0
    named = [line for line in failed.stderr.splitlines() if "not a readable driver state" in line]
    assert named, failed.stderr[-3000:]
    assert str(asked.relative_to(folder)) in named[0] and f"rm {asked.relative_to(folder)}" in named[0]

    asked.unlink()
    _resume(folder, component, reference)
