"""The campaign report: one self-contained HTML page, built from the results folder alone.

Modules, one concern each: :mod:`.campaign` (what the results folder holds),
:mod:`.recommend` (the recommended wheel), :mod:`.tables` (units, rounding, collapsing),
:mod:`.figures` (embedded PNGs, the interactive 3-D front), :mod:`.sections` (what each part
of the page says), :mod:`.provenance` (commit, config, versions, machine, stage times),
:mod:`.page` (the HTML around them) and :mod:`.cli` (``lunarwheel report``).
"""

from .campaign import read_campaign
from .page import render_page
from .sections import build_sections

__all__ = ["build_report"]


def build_report(campaign_dir) -> str:
    """The report page of ``results/<campaign>`` as an HTML string."""
    campaign = read_campaign(campaign_dir)
    return render_page(campaign.name, build_sections(campaign), str(campaign_dir))
