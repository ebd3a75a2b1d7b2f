"""Twenty random SIGKILLs across one default-like campaign: the archive is the uninterrupted one's.

Kills of Snakemake alone, of a running solver and of the whole process group, each
followed by the same command (``random_kills.py``, which also runs as a script and prints
its figures). Checked: the archive equals the uninterrupted campaign's, no evaluation is
run twice (``evaluations.log``), no temporary folder or file is left. It takes several
minutes (about 60 solver runs, twice: the killed campaign and its reference), so it is
marked slow and runs with LUNARWHEEL_SLOW=1 (or as the script).
"""

import os

import pytest
from random_kills import default_like_config, make_workflow, random_kills


@pytest.mark.slow
@pytest.mark.skipif(os.environ.get("LUNARWHEEL_SLOW") != "1", reason="slow: run with LUNARWHEEL_SLOW=1")
def test_twenty_random_kills(tmp_path):
    config = default_like_config()
    folder = make_workflow(tmp_path / "wf", config)
    figures = random_kills(folder, config, kills=20, seed=1)
    assert figures["kills"] == 20, figures
    assert all(figures["by_kind"].values()), figures
