"""`worlds report RUN_ID`: one self-contained HTML page about a run (map, stops, verdicts, Judge,
timeline, usage) that opens from disk."""

from __future__ import annotations

from typing import Annotated

import typer

from worlds_flow.cli.app import app


@app.command("report")
def report_cmd(
    run_id: Annotated[str, typer.Argument(help="run id (worlds runs)")],
    out: Annotated[
        str | None, typer.Option("--out", help="HTML file (default: <run folder>/report.html)")
    ] = None,
    image_px: Annotated[
        int,
        typer.Option(
            "--image-px", min=64, max=4096, help="longest side of the embedded observation images"
        ),
    ] = 720,
) -> None:
    """Write the run's HTML report: pannable map, per-stop images and verdicts, decisions."""
    from worlds_flow.report.html import write_run_report
    from worlds_flow.runfolder import check_run_id

    path = write_run_report(check_run_id(run_id), out, image_px=image_px)
    print(f"report: {path.resolve()} (open it in a browser; no server needed)")
