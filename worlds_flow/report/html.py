"""Fill the report templates (``templates/``): CSS, JS and the collected data are inlined into one
HTML file, so a report opens from disk with no server and no network (its Content-Security-Policy
forbids any fetch)."""

from __future__ import annotations

import html
import json
import math
from importlib import resources
from pathlib import Path
from typing import Any

from worlds_flow.runfolder import _atomic_write


def _template(name: str) -> str:
    return (resources.files("worlds_flow.report") / "templates" / name).read_text(encoding="utf-8")


def _finite(v: Any) -> Any:
    """NaN and infinities (a metric over no episodes) become null: JSON.parse rejects them."""
    if isinstance(v, float):
        return v if math.isfinite(v) else None
    if isinstance(v, dict):
        return {k: _finite(x) for k, x in v.items()}
    if isinstance(v, list | tuple):
        return [_finite(x) for x in v]
    return v


def _script_json(data: Any) -> str:
    """JSON safe inside a <script> element (no '</script>', no HTML comment openers)."""
    s = json.dumps(_finite(data), separators=(",", ":"), default=str, allow_nan=False)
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


def write_run_report(run_id: str, out: str | Path | None = None) -> Path:
    """`worlds report RUN_ID`: the run's report (default ``<run folder>/report.html``)."""
    from worlds_flow.report.collect import collect_run

    data = collect_run(run_id)
    path = Path(out) if out else Path(data["run_dir"]) / "report.html"
    _atomic_write(path, render_page("run", f"worlds-flow run {run_id}", data))
    return path
