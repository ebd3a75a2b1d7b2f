"""The page: title, table of contents, the sections, one stylesheet; nothing fetched.

Everything the page shows is inside the file (figures as data URIs, the 3-D front as
inline SVG and script), so it can be mailed, archived or opened offline.
"""

from __future__ import annotations

import html
from datetime import UTC, datetime

__all__ = ["STYLE", "render_page"]

STYLE = """
body { font-family: sans-serif; max-width: 1150px; margin: 2em auto; padding: 0 1em; color: #222; line-height: 1.4; }
h1 { border-bottom: 2px solid #444; } h2 { margin-top: 2.2em; border-bottom: 1px solid #aaa; }
nav.toc { background: #f6f6f6; padding: 0.5em 1.5em; border: 1px solid #ddd; display: inline-block; }
table { border-collapse: collapse; font-size: 0.82em; margin: 0.5em 0 1.2em; }
td, th { border: 1px solid #ccc; padding: 2px 6px; text-align: right; vertical-align: top; }
td.text { text-align: left; } th { background: #eee; } th[title] { cursor: help; }
table.kv th { text-align: left; background: #f3f3f3; } table.kv td { text-align: left; }
caption { text-align: left; font-size: 0.9em; color: #555; }
figure { display: inline-block; margin: 0.5em; max-width: 540px; vertical-align: top; }
img { max-width: 540px; border: 1px solid #ddd; } figcaption { font-size: 0.82em; }
.path { color: #777; font-family: monospace; } .note { color: #555; font-size: 0.88em; }
.notrun { color: #8a4b00; font-style: italic; } .notverified { color: #8a4b00; }
.warning { color: #a00; font-weight: bold; } details { margin: 0.4em 0; } summary { cursor: pointer; }
pre { background: #f8f8f8; padding: 0.6em; font-size: 0.78em; max-height: 30em; overflow: auto; }
.plot3d svg { border: 1px solid #ddd; cursor: grab; background: #fff; }
"""


def render_page(campaign_name: str, sections, source: str) -> str:
    """The HTML page of a campaign from its sections."""
    toc = "".join(f'<li><a href="#{html.escape(s.anchor)}">{html.escape(s.title)}</a></li>' for s in sections)
    body = "\n".join(
        f'<section id="{html.escape(s.anchor)}"><h2>{html.escape(s.title)}</h2>\n{s.body}\n</section>' for s in sections
    )
    stamp = f"{datetime.now(UTC):%Y-%m-%d %H:%M UTC}"
    return (
        "<!DOCTYPE html>\n<html lang='en'><head><meta charset='utf-8'>"
        f"<title>lunarwheel campaign {html.escape(campaign_name)}</title><style>{STYLE}</style></head><body>"
        f"<h1>lunarwheel campaign <code>{html.escape(campaign_name)}</code></h1>"
        f'<p class="note">Compliant lunar wheel designed by the method of the thesis; page built {stamp} from '
        f"{html.escape(source)}. Hover a column header for its description.</p>"
        f'<nav class="toc"><b>Contents</b><ol>{toc}</ol></nav>\n{body}\n</body></html>\n'
    )
