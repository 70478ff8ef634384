"""Mission commands: `worlds run`, `resume`, `inspect`, `fork`, and `worlds bench flow`
(`worlds runs` lives in cli/runs.py)."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from worlds_flow.cli.app import app, bench_app
from worlds_flow.fileio import dumps_json


def _progress(line: str) -> None:
    print(line, flush=True)


def _print_result(r, *, as_json: bool = False) -> None:
    if as_json:
        print(dumps_json(r.to_dict(), indent=2))
        return
    if r.status == "committed":
        x, y = r.target_xy
        print(
            f"decision: commit {r.target_id} at ({x:.1f}, {y:.1f}) m via {r.via} "
            f"({r.passes} pass(es), {r.stops} stops, {r.requests} requests)"
        )
    elif r.status == "aborted":
        print("decision: no commitment (aborted before flight: no valid plan)")
    else:
        print(f"decision: no commitment ({r.passes} pass(es), {r.stops} stops)")
    if r.scoring:
        s = r.scoring
        err = s.get("commit_error_m")
        print(
            f"scoring:  target {s.get('target_object_id') or s['target_xy']}: "
            + (
                f"committed {err:.1f} m away ({'within' if s['commit_success'] else 'outside'}"
                f" 20 m)"
                if err is not None
                else "no commitment"
            )
        )
    if r.reused:
        print("(finished earlier: stored result, nothing re-ran)")
    print(f"run folder: {r.run_dir}")


SetOpt = Annotated[list[str] | None, typer.Option("--set", help="override key=value (repeatable)")]


@app.command("run")
def run_cmd(
    config: Annotated[str, typer.Argument(help="mission YAML (configs/missions/*.yaml)")],
    run_id: Annotated[str | None, typer.Option("--run-id", help="run id (= thread id)")] = None,
    set_: SetOpt = None,
    json_out: Annotated[bool, typer.Option("--json", help="print the result as JSON")] = False,
    quiet: Annotated[bool, typer.Option("--quiet", "-q", help="no progress lines")] = False,
) -> None:
    """Run a mission: reason, retain, tour, observe/examine/update per stop, judge, finalize."""
    from worlds_flow.config import load_config
    from worlds_flow.runfolder import check_run_id

    # Validate before importing the flow (LangGraph, OR-Tools): a bad file is refused at once.
    cfg = load_config(config, set_)
    if run_id is not None:
        check_run_id(run_id)
    from worlds_flow.runner import run_mission

    r = run_mission(cfg, run_id, progress=None if (quiet or json_out) else _progress)
    _print_result(r, as_json=json_out)


@app.command("resume")
def resume_cmd(
    run_id: Annotated[str, typer.Argument(help="run id")],
    json_out: Annotated[bool, typer.Option("--json")] = False,
    allow_config_change: Annotated[bool, typer.Option(
        "--allow-config-change",
        help="resume although runs/ID/config.yaml was edited (recorded in run.json)")] = False,
    connect: Annotated[
        str | None, typer.Option("--connect", help="vehicle URL now (a flown run)")
    ] = None,
) -> None:
    """Continue an interrupted run from its last checkpoint (completed stages do not re-run)."""
    from worlds_flow.runner import resume

    r = resume(run_id, progress=None if json_out else _progress,
               allow_config_change=allow_config_change, connect=connect)
    _print_result(r, as_json=json_out)


@app.command("fork")
def fork_cmd(
    run_id: Annotated[str, typer.Argument(help="run id to branch from")],
    checkpoint: Annotated[
        str, typer.Option("--checkpoint", help="checkpoint id (worlds inspect RUN --history)")
    ],
    set_: SetOpt = None,
    new_run_id: Annotated[str | None, typer.Option("--run-id", help="id of the new run")] = None,
    json_out: Annotated[bool, typer.Option("--json")] = False,
    prompt: Annotated[
        list[str] | None,
        typer.Option("--prompt", help="NAME=FILE: replace a role prompt (repeatable)"),
    ] = None,
) -> None:
    """Run on from a past checkpoint with changed settings, as a new run that records its origin."""
    from worlds_flow.agents.provenance import prompt_overrides
    from worlds_flow.runner import fork

    sets = [*(set_ or []), *prompt_overrides(prompt)]
    r = fork(
        run_id, checkpoint, sets, new_run_id=new_run_id, progress=None if json_out else _progress
    )
    _print_result(r, as_json=json_out)


def _print_usage(usage: dict) -> None:
    """Model accounting per role and per stage (the server's usage fields; llm backend)."""
    rows = [(k, u) for k, u in usage.items() if k != "stages"]
    rows += [(f"stage {k}", u) for k, u in (usage.get("stages") or {}).items()]
    for name, u in rows:
        if u.get("input_tokens") or u.get("fallbacks"):
            print(f"  usage {name:<22} {u.get('requests', 0):>4} requests  "
                  f"{u.get('input_tokens', 0):>8} in  {u.get('output_tokens', 0):>6} out  "
                  f"{u.get('cached_tokens', 0):>8} cached ({u.get('cached_fraction', 0):.2f})  "
                  f"{u.get('latency_s', 0):.1f} s  fallbacks {u.get('fallbacks', 0)}")


@app.command("inspect")
def inspect_cmd(
    run_id: Annotated[str, typer.Argument(help="run id")],
    history: Annotated[bool, typer.Option("--history", help="list every checkpoint")] = False,
    json_out: Annotated[bool, typer.Option("--json")] = False,
) -> None:
    """Stage history, per-Reasoner candidates and requests, tour, verdicts, decisions, result."""
    from worlds_flow.runs import inspect_run

    info = inspect_run(run_id, history=True)
    if json_out:
        if not history:
            info = {**info, "history": info["history"][-1:]}
        print(dumps_json(info, indent=2))
        return
    m = info["metadata"]
    print(f"run {info['run_id']}  ({info['run_dir']})")
    print(
        f"  config {m.get('config_hash')}  seed {m.get('seed')}  scene {m.get('scene_seed')}  "
        f"prior {str(m.get('prior_hash'))[:12]}  agents {m.get('agents_backend')}"
    )
    if m.get("forked_from"):
        f = m["forked_from"]
        print(f"  forked from {f['run_id']} @ {f['checkpoint_id']} with {f.get('overrides')}")
    status = "finished" if not info["next"] else "unfinished, next: " + ", ".join(info["next"])
    print(f"  status: {status}  checkpoint {info['checkpoint_id']}")
    stages = [h for h in info["history"] if h["wrote"]]
    print(f"stages ({len(info['history'])} checkpoints):")
    for h in info["history"] if history else stages:
        print(
            f"  step {h['step']:>3}  {h['checkpoint_id']}  {','.join(h['wrote']) or '-':<24}"
            f" next: {','.join(h['next']) or 'END'}"
        )
    print(f"concepts: {', '.join(info['concepts'])}")
    for r in info["reasoners"]:
        flag = "retained" if r["retained"] else ("valid" if r["valid"] else "invalid")
        print(f"reasoner {r['reasoner_id']} (seed {r['seed']}, {flag}):")
        print("  candidates: " + ", ".join(f"{o} {s:.2f}" for o, s in r["candidates_now"][:6]))
        for q in r["requests"][:8]:
            print(f"  ask {q['request_id']} [{q['object_id']}] {q['question']}")
        for e in r["errors"]:
            print(f"  error handed back: {e.splitlines()[0]}")
    for t in info["tours"]:
        print(
            f"tour pass {t['pass_index']} ({t['solver']}): {len(t['stops'])} stops, "
            f"{t['length_m']:.0f} m, {len(t['uncovered'])} uncovered"
        )
        for s in t["stops"]:
            v = s["view"]
            print(
                f"  stop {s['index']} {v['view_id']} ({v['x']:.0f}, {v['y']:.0f}, {v['alt']:.0f}"
                f" m) serves {', '.join(s['request_ids'])}"
            )
    for ref, vs in info["verdicts_by_stop"].items():
        print(f"verdicts at {ref}:")
        for v in vs:
            other = f" -> {v['other_object_id']}" if v.get("other_object_id") else ""
            print(
                f"  {v['request_id']} [{v['object_id']}] {v['outcome']} {v['confidence']:.2f}"
                f" ({v['source']}){other}"
            )
    for d in info["decisions"]:
        print(
            f"judge pass {d['pass_index']}: {d['action']} {d.get('target_id') or ''} "
            f"{list(d.get('extension_object_ids') or [])}"
        )
    res = info["result"]
    if res:
        print(f"result: {res.get('status')} {res.get('target_id') or ''} via {res.get('via')}")
        if res.get("scoring"):
            print(f"  scoring: commit error {res['scoring'].get('commit_error_m')} m")
        _print_usage(res.get("usage") or {})
    st = info["checkpoint_stats"]
    print(
        f"checkpoints: {st['checkpoint_rows']} rows, {st['write_rows']} writes, "
        f"{st['bytes'] / 1024:.0f} KiB"
    )


@bench_app.command("flow")
def bench_flow_cmd(
    config: Annotated[
        str, typer.Argument(help="mission YAML")
    ] = "configs/missions/helsinki_yellow_suv.yaml",
    runs: Annotated[int, typer.Option("--runs", help="end-to-end runs (p50 over them)")] = 3,
    json_out: Annotated[bool, typer.Option("--json")] = False,
) -> None:
    """One demo mission end to end: wall time per stage (p50), checkpoint rows/bytes, resume."""
    from worlds_flow.bench.flow import bench_flow, print_report
    from worlds_flow.paths import REPO_ROOT

    if not Path(config).exists() and (REPO_ROOT / config).exists():
        config = str(REPO_ROOT / config)  # the default mission, from any working directory
    rep = bench_flow(config, runs=runs)
    if json_out:
        print(dumps_json(rep, indent=2))
    else:
        print_report(rep)
