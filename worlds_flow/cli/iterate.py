"""Prompt iteration: `worlds diff` and `worlds regrade` (with `worlds fork --prompt`).

    worlds fork RUN --checkpoint CKPT --prompt examiner=my_examiner.md    # any role's prompt
    worlds fork RUN --checkpoint CKPT --set agents.model=other-model
    worlds diff RUN_A RUN_B [--json]          # prompts, models, plans, verdicts, decisions, tokens
    worlds regrade RUN --prompt examiner=my_examiner.md [--set agents.model=...] [--json]
"""

from __future__ import annotations

from typing import Annotated

import typer

from worlds_flow.cli.app import app
from worlds_flow.fileio import dumps_json

PromptOpt = Annotated[
    list[str] | None, typer.Option("--prompt", help="NAME=FILE: replace a role prompt (repeatable)")
]


@app.command("diff")
def diff_cmd(
    run_a: Annotated[str, typer.Argument(help="first run id")],
    run_b: Annotated[str, typer.Argument(help="second run id (e.g. a fork)")],
    json_out: Annotated[bool, typer.Option("--json", help="print JSON")] = False,
) -> None:
    """What changed between two runs, side by side."""
    from worlds_flow.rundiff import diff_runs, render

    d = diff_runs(run_a, run_b)
    typer.echo(dumps_json(d, indent=2, default=str) if json_out else render(d))


@app.command("regrade")
def regrade_cmd(
    run_id: Annotated[str, typer.Argument(help="a finished run")],
    prompt: PromptOpt = None,
    set_: Annotated[
        list[str] | None, typer.Option("--set", help="agents.* override key=value (repeatable)")
    ] = None,
    new_run_id: Annotated[str | None, typer.Option("--run-id", help="id of the new run")] = None,
    json_out: Annotated[bool, typer.Option("--json", help="print JSON")] = False,
) -> None:
    """Re-run the Examiner and the Judge over RUN's recorded observations, as a new run."""
    from worlds_flow.regrade import regrade

    r = regrade(run_id, prompts=prompt, sets=set_, new_run_id=new_run_id,
                progress=None if json_out else typer.echo)
    if json_out:
        typer.echo(dumps_json(r, indent=2, default=str))
    else:
        o = r["original"]
        typer.echo(f"original: {o['status']} {o['target_id'] or ''} via {o['via']}")
        typer.echo(f"regraded: {r['status']} {r['target_id'] or ''} via {r['via']}  "
                   f"({r['verdicts']['regraded']} visual verdicts, was "
                   f"{r['verdicts']['original']})")
        typer.echo(f"changed:  {r['changed']}")
        typer.echo(f"run folder: {r['run_id']}")
