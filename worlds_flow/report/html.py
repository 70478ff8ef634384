"""Fill the report templates (``templates/``): CSS, JS and the collected data are inlined into one
HTML file, so a report opens from disk with no server and no network (its Content-Security-Policy
forbids any fetch)."""

from __future__ import annotations

import html
from importlib import resources
from pathlib import Path
from typing import Any

from worlds_flow.fileio import atomic_write_text, dumps_json


def _template(name: str) -> str:
    return (resources.files("worlds_flow.report") / "templates" / name).read_text(encoding="utf-8")


def _script_json(data: Any) -> str:
    """Finite JSON safe inside a <script> element (no '</script>', no HTML comment openers)."""
    s = dumps_json(data, separators=(",", ":"))
    return s.replace("<", "\\u003c").replace(">", "\\u003e").replace("&", "\\u0026")


def render_page(page: str, title: str, data: Any) -> str:
    """``page`` names ``<page>.html`` and ``<page>.js`` in templates/."""
    js = _template("common.js") + "\n" + _template(f"{page}.js")
    return (
        _template(f"{page}.html")
        .replace("{{TITLE}}", html.escape(title))
        .replace("{{CSS}}", _template("report.css"))
        .replace("{{DATA}}", _script_json(data))
        .replace("{{JS}}", js)
    )


def write_run_report(
    run_id: str, out: str | Path | None = None, *, image_px: int | None = None
) -> Path:
    """`worlds report RUN_ID`: the run's report (default ``<run folder>/report.html``);
    ``image_px``: longest side of the embedded observation images."""
    from worlds_flow.report.collect import IMAGE_PX, collect_run

    data = collect_run(run_id, image_px=image_px or IMAGE_PX)
    path = Path(out) if out else Path(data["run_dir"]) / "report.html"
    atomic_write_text(path, render_page("run", f"worlds-flow run {run_id}", data))
    return path
