"""`worlds runs`: list runs (broken ones too), `runs prune` old ones, `runs unlock` a dead lock."""

from __future__ import annotations

from typing import Annotated

import typer

from worlds_flow.cli.app import app
from worlds_flow.fileio import dumps_json

runs_app = typer.Typer(help="Runs: list (default), prune old ones, unlock a crashed writer's run.")
app.add_typer(runs_app, name="runs")


@runs_app.callback(invoke_without_command=True)
def runs_cmd(
    ctx: typer.Context, json_out: Annotated[bool, typer.Option("--json")] = False
) -> None:
    """List runs with status and result (a run whose files are corrupt is listed as broken)."""
    if ctx.invoked_subcommand is not None:
        return
    from worlds_flow.runs import list_runs

    rows = list_runs()
    if json_out:
        print(dumps_json(rows, indent=2))
        return
    if not rows:
        print("no runs yet (worlds run configs/missions/helsinki_yellow_suv.yaml)")
        return
    for r in rows:
        if r["status"] == "broken":
            print(f"{r['run_id']:<48} broken      {r['error'].splitlines()[0]}")
            continue
        err = r["commit_error_m"]
        print(
            f"{r['run_id']:<48} {r['status'] or '-':<11} {r['result'] or '-':<14} "
            f"{r['target_id'] or '-':<22} {r['via'] or '':<12}"
            + (f" {err:.1f} m" if err is not None else "")
            + (f"  (fork of {r['forked_from']})" if r["forked_from"] else "")
        )


@runs_app.command("prune")
def prune_cmd(
    older_than: Annotated[str | None, typer.Option(
        "--older-than", help="remove runs last touched longer ago than this (90s, 12h, 7d, 2w)")]
    = None,
    keep: Annotated[int | None, typer.Option(
        "--keep", help="always keep the newest N runs (alone: remove all but the newest N)")]
    = None,
    dry_run: Annotated[bool, typer.Option("--dry-run", help="list, remove nothing")] = False,
    json_out: Annotated[bool, typer.Option("--json")] = False,
) -> None:
    """Remove old runs: folder, checkpoint thread and binding (runs being written are skipped)."""
    from worlds_flow.housekeeping import parse_age, prune_runs

    rep = prune_runs(
        older_than_s=parse_age(older_than) if older_than is not None else None,
        keep=keep,
        dry_run=dry_run,
    )
    if json_out:
        print(dumps_json(rep.as_dict(), indent=2))
        return
    verb = "would remove" if dry_run else "removed"
    for rid in rep.removed:
        print(f"{verb} {rid}")
    for rid in rep.busy:
        print(f"skipped {rid} (being written)")
    print(f"{verb} {len(rep.removed)} run(s), {rep.freed_bytes / 1e6:.1f} MB; kept {len(rep.kept)}")


@runs_app.command("unlock")
def unlock_cmd(run_id: Annotated[str, typer.Argument(help="run id")]) -> None:
    """Remove a run's writer lock left by a process that can no longer release it (another host
    crashed). A lock of a dead process on this host is taken over automatically."""
    from worlds_flow.housekeeping import unlock_run

    h = unlock_run(run_id)
    print(f"unlocked {run_id} (was held by {h.describe()})" if h else f"{run_id} was not locked")
