"""`worlds eval report RESULTS --html`: the benchmark report as one HTML page, with report.md's
tables (parsed from the markdown that `worlds_flow.eval.report` writes, so the numbers have one
source), its plots embedded, and one row per episode linking to that episode's run report.

Run reports are written beside each run (``runs/<run_id>/report.html``) for the arms that ran the
flow graph; the baseline arms (nearest-match, commit-first) keep no checkpointed run to show.
"""

from __future__ import annotations

import base64
import os
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any

from worlds_flow.errors import WorldsError


def markdown_blocks(md: str) -> list[dict[str, Any]]:
    """Headings, paragraphs and pipe tables of report.md (the only markdown it writes)."""
    blocks: list[dict[str, Any]] = []
    para: list[str] = []
    table: list[list[str]] = []

    def flush() -> None:
        if para:
            blocks.append({"kind": "p", "text": " ".join(para)})
            para.clear()
        if table:
            header, *rest = table
            body = [r for r in rest if not all(set(c) <= set("-: ") for c in r)]
            numeric = [i for i, c in enumerate(rest[0]) if c.strip().endswith(":")] if rest else []
            blocks.append({"kind": "table", "header": header, "rows": body, "numeric": numeric})
            table.clear()

    for line in md.splitlines():
        s = line.strip()
        if s.startswith("#"):
            flush()
            level = len(s) - len(s.lstrip("#"))
            blocks.append({"kind": f"h{min(level + 1, 4)}", "text": s.lstrip("#").strip()})
        elif s.startswith("|"):
            if para:
                flush()
            table.append([c.strip() for c in s.strip("|").split("|")])
        elif not s:
            flush()
        else:
            if table:
                flush()
            para.append(s)
    flush()
    return blocks


def _png_uri(path: str | Path) -> str:
    return "data:image/png;base64," + base64.b64encode(Path(path).read_bytes()).decode("ascii")


@contextmanager
def runs_at(runs: Path) -> Iterator[None]:
    """Read runs under a benchmark's runs folder (RunFolder and checkpoints follow WORLDS_RUNS)."""
    old = os.environ.get("WORLDS_RUNS")
    os.environ["WORLDS_RUNS"] = str(runs)
    try:
        yield
    finally:
        if old is None:
            os.environ.pop("WORLDS_RUNS", None)
        else:
            os.environ["WORLDS_RUNS"] = old


def _fresh(report: Path, run_dir: Path) -> bool:
    """A run report newer than everything its run wrote last is reused."""
    if not report.is_file():
        return False
    newest = max(
        (
            p.stat().st_mtime
            for p in (run_dir / "result.json", run_dir / "trace.jsonl")
            if p.exists()
        ),
        default=0.0,
    )
    return report.stat().st_mtime >= newest


def _is_flow_arm(name: str) -> bool:
    from worlds_flow.eval.arms import ARMS

    arm = ARMS.get(name)
    return arm is None or arm.kind == "flow"  # an arm defined elsewhere: try its run


def episode_rows(
    rows: list[dict[str, Any]], runs: Path, html_dir: Path, budget: int, *, run_reports: bool
) -> list[dict[str, Any]]:
    """One entry per (episode, arm) with its score at ``budget`` and a link to its run report."""
    from worlds_flow.report.html import write_run_report
    from worlds_flow.runfolder import RunFolder

    out = []
    with runs_at(runs):
        for r in sorted(rows, key=lambda x: (x["episode_id"], x["arm"])):
            sc = (r.get("scores") or {}).get(str(budget)) or {}
            link, note = None, ""
            run = RunFolder(r["run_id"], runs)
            target = run.root / "report.html"
            if r.get("status") != "done":
                note = r.get("error") or r.get("status") or ""
            elif not run.exists() or not _is_flow_arm(r["arm"]):
                note = "baseline arm: no flow graph ran (no stops, Reasoners or Judge to show)"
            elif run_reports:
                try:
                    if not _fresh(target, run.root):
                        write_run_report(r["run_id"], target)
                    link = os.path.relpath(target, html_dir)
                except WorldsError as e:
                    note = f"no run report: {e.message}"
            elif target.is_file():
                link = os.path.relpath(target, html_dir)
            out.append(
                {
                    "episode_id": r["episode_id"],
                    "arm": r["arm"],
                    "status": r.get("status"),
                    "target_kind": r.get("target_kind"),
                    "success": sc.get("success"),
                    "oracle_success": sc.get("oracle_success"),
                    "spl": sc.get("spl"),
                    "ne_m": sc.get("ne_m"),
                    "committed": r.get("committed"),
                    "via": r.get("via"),
                    "stops": r.get("stops"),
                    "requests": r.get("requests"),
                    "wall_s": r.get("wall_s"),
                    "run_id": r["run_id"],
                    "link": link.replace(os.sep, "/") if link else None,
                    "note": note,
                }
            )
    return out


def write_bench_html(
    results_path: str | Path,
    out_dir: str | Path,
    summary: dict[str, Any],
    *,
    title: str = "Benchmark",
    run_reports: bool = True,
) -> Path:
    """report.html beside report.md (which `write_report` wrote from the same summary)."""
    from worlds_flow.eval.report import read_results
    from worlds_flow.fileio import atomic_write_text
    from worlds_flow.report.html import render_page

    out = Path(out_dir)
    results = Path(results_path)
    md = (out / "report.md").read_text(encoding="utf-8")
    budget = int(summary["budgets"][0])
    data = {
        "title": title,
        "results": str(results.resolve()),
        "budget": budget,
        "blocks": markdown_blocks(md),
        "plots": [
            {"name": Path(p).stem.replace("_", " "), "src": _png_uri(p)}
            for p in summary.get("plots", [])
            if Path(p).is_file()
        ],
        "episodes": episode_rows(
            read_results(results),
            results.parent / "runs",
            out.resolve(),
            budget,
            run_reports=run_reports,
        ),
    }
    path = out / "report.html"
    atomic_write_text(path, render_page("bench", title, data))
    return path
