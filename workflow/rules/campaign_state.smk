# One campaign, one writer, and a resume that starts from what was sealed.
#
# The Snakemake process that runs a campaign's jobs takes the campaign's lock
# (results/<campaign>/.lock, lunarwheel.campaign_lock) as it loads the workflow, before the
# DAG is built: a second one is refused at once, naming the holder; a killed holder's lock
# is taken over. Holding it, it clears the temporaries killed writers left behind and
# checks every sealed generation against its recorded hashes, recomputing what does not
# match from the cached evaluations (lunarwheel.component.recovery), so the DAG is built on
# verified files only. Dry runs, lints, reports and the Snakemake of a Slurm job read the
# campaign and take no lock.

import sys

from lunarwheel.atomic_io import remove_leftover_temporaries
from lunarwheel.campaign_lock import CampaignLocked, hold_campaign_lock, runs_jobs
from lunarwheel.component.recovery import recover_component_state
from lunarwheel.component.seal import CampaignMismatch


def _say(line):
    print(f"lunarwheel: {line}", file=sys.stderr)


if workflow.is_main_process and runs_jobs(sys.argv[1:]):
    _campaign_results = f"results/{config['campaign']}"
    try:
        hold_campaign_lock(_campaign_results, say=_say)
        for _path in remove_leftover_temporaries(_campaign_results, skip=[f"{_campaign_results}/component/evals"]):
            _say(f"removed {_path} (a killed writer's temporary file)")
        recover_component_state(f"{_campaign_results}/component", COMPONENT, say=_say)
    except (CampaignLocked, CampaignMismatch, OSError) as error:
        sys.exit(f"lunarwheel: {error}")
