"""`worlds map RUN_ID`: draw a finished run's map.png (prior around the search area, candidates
per Reasoner, requested objects, tour, detections, commitment). Runs do not draw it themselves:
it costs more than a mission's set-up, and `worlds report` does not need it."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from worlds_flow.cli.app import app


@app.command("map")
def map_cmd(
    run_id: Annotated[str, typer.Argument(help="run id (worlds runs)")],
    out: Annotated[
        str | None, typer.Option("--out", help="PNG file (default: <run folder>/map.png)")
    ] = None,
) -> None:
    """Draw the run's map.png from its checkpointed final state."""
    from worlds_flow.runfolder import check_run_id
    from worlds_flow.runs import draw_run_map

    path = draw_run_map(check_run_id(run_id), Path(out) if out else None)
    print(f"map: {path.resolve()}")
