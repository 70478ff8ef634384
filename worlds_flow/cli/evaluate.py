"""Evaluation commands: `worlds bench run` (arms over episode sets), `worlds bench scaling`,
`worlds eval score RUN_ID`, `worlds eval report`, `worlds eval episodes make|show`."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from worlds_flow.cli.app import app, bench_app
from worlds_flow.fileio import dumps_json

eval_app = typer.Typer(
    help="Score runs with the discrete executor; make and show episode sets.", no_args_is_help=True
)
episodes_app = typer.Typer(
    help="Episode sets: generate on a map, list a file.", no_args_is_help=True
)
eval_app.add_typer(episodes_app, name="episodes")
app.add_typer(eval_app, name="eval")


def _split(v: str | None) -> list[str] | None:
    return [s.strip() for s in v.split(",") if s.strip()] if v else None


@bench_app.command("run")
def bench_run(
    config: Annotated[str, typer.Argument(help="benchmark YAML (configs/bench/*.yaml)")],
    arms: Annotated[
        str | None, typer.Option("--arms", help="comma list (default: the config's)")
    ] = None,
    episodes: Annotated[int | None, typer.Option("--episodes", help="first N of each set")] = None,
    workers: Annotated[int | None, typer.Option("--workers", help="parallel workers")] = None,
    executor: Annotated[str | None, typer.Option("--executor", help="local | ray")] = None,
    out: Annotated[str | None, typer.Option("--out", help="output folder")] = None,
    ray_address: Annotated[
        str | None,
        typer.Option("--ray-address", help="join a Ray cluster (auto, ray://host:10001)"),
    ] = None,
    quiet: Annotated[bool, typer.Option("--quiet", "-q", help="no progress line")] = False,
    html: Annotated[
        bool, typer.Option("--html", help="also report.html, linking each episode's run report")
    ] = False,
) -> None:
    """Run arms over the episode sets (resumable), then write results.jsonl, report.md, plots."""
    import faulthandler

    if not faulthandler.is_enabled():  # a native crash then prints every thread's Python stack
        faulthandler.enable()
    from worlds_flow.errors import ConfigError
    from worlds_flow.eval.arms import LABELS
    from worlds_flow.eval.report import write_report
    from worlds_flow.eval.suite import load_bench_config, run_suite

    if executor not in (None, "local", "ray"):
        raise ConfigError(
            f"unknown executor {executor!r}", where="--executor", fix="use local or ray"
        )
    cfg, base = load_bench_config(config)
    if ray_address:
        cfg = cfg.model_copy(update={"ray_address": ray_address})
    summary = run_suite(
        cfg,
        base,
        arms=_split(arms),
        episodes_limit=episodes,
        workers=workers,
        executor=executor,
        out_dir=out,
        progress=not quiet,
    )  # type: ignore[arg-type]
    rep = write_report(
        summary["results"],
        summary["out"],
        budgets=cfg.budgets,
        title=f"Benchmark {cfg.name}",
        labels=LABELS,
    )
    print((Path(summary["out"]) / "report.md").read_text(encoding="utf-8"))
    print(
        f"ran {summary['ran']} tasks ({summary['skipped']} skipped as done, "
        f"{summary['errors']} errors) in {summary['wall_s']:.1f} s"
        + (f" = {summary['tasks_per_min']} tasks/min" if summary["tasks_per_min"] else "")
        + f"; {summary['executor']} executor, {summary['workers']} worker(s)"
    )
    print(
        f"results: {summary['results']}; report: {summary['out']}/report.md; plots: "
        + ", ".join(Path(p).name for p in rep.get("plots", []))
    )
    if html:
        from worlds_flow.report.bench import write_bench_html

        page = write_bench_html(
            summary["results"], summary["out"], rep, title=f"Benchmark {cfg.name}"
        )
        print(f"html report: {page.resolve()} (with a run report per flow episode)")


@bench_app.command("rescore")
def bench_rescore(
    config: Annotated[str, typer.Argument(help="benchmark YAML")],
    out: Annotated[str | None, typer.Option("--out", help="output folder of the run")] = None,
    budget: Annotated[
        list[int] | None, typer.Option("--budget", help="budgets (repeatable)")
    ] = None,
) -> None:
    """Replay every recorded outcome again (no policy runs) and rebuild the report."""
    from worlds_flow.eval.arms import LABELS
    from worlds_flow.eval.report import write_report
    from worlds_flow.eval.suite import load_bench_config, rescore

    cfg, base = load_bench_config(config)
    s = rescore(cfg, base, out_dir=out, budgets=budget)
    write_report(
        s["results"],
        s["out"],
        budgets=budget or cfg.budgets,
        title=f"Benchmark {cfg.name}",
        labels=LABELS,
    )
    print((Path(s["out"]) / "report.md").read_text(encoding="utf-8"))
    print(f"rescored {s['rescored']} of {s['rows']} rows in {s['results']}")


@bench_app.command("scaling")
def bench_scaling(
    config: Annotated[str, typer.Argument(help="benchmark YAML")],
    episodes: Annotated[int, typer.Option("--episodes", help="first N of each set")] = 8,
    arms: Annotated[str, typer.Option("--arms", help="comma list")] = "control",
    repeats: Annotated[int, typer.Option("--repeats", min=1, help="runs per set-up")] = 3,
    workers: Annotated[str, typer.Option("--workers", help="worker counts, comma list")] = "1,2",
    executors: Annotated[
        str, typer.Option("--executors", help="comma list of local, ray")
    ] = "local,ray",
    out: Annotated[str, typer.Option("--out")] = "runs/bench/scaling",
    ceiling: Annotated[
        bool, typer.Option("--ceiling/--no-ceiling", help="also time N processes of plain CPU work")
    ] = True,
) -> None:
    """Episodes per minute for 1 and 2 workers, process pool and Ray (medians, ratios, the
    machine's own N-process ceiling, and a check that every executor decided every task the same
    way)."""
    from worlds_flow.bench.suite import scaling
    from worlds_flow.errors import ConfigError

    kinds = _split(executors) or ["local"]
    if any(k not in ("local", "ray") for k in kinds):
        raise ConfigError(f"unknown executor in {executors!r}", where="--executors",
                          fix="use local and/or ray")
    try:
        counts = [int(w) for w in _split(workers) or ["1"]]
    except ValueError:
        raise ConfigError(f"--workers {workers!r} is not a comma list of integers",
                          where="--workers", fix="e.g. --workers 1,2") from None
    if any(c < 1 for c in counts):
        raise ConfigError("worker counts must be >= 1", where="--workers", fix="e.g. 1,2")
    for line in scaling(config, episodes=episodes, arms=_split(arms) or ["control"], out=out,
                        repeats=repeats, workers=counts, executors=kinds, ceiling=ceiling):
        print(line, flush=True)


@eval_app.command("score")
def eval_score(
    run_id: Annotated[str, typer.Argument(help="a run id (worlds runs lists them)")],
    budget: Annotated[
        list[int] | None,
        typer.Option("--budget", help="action budget (repeatable; default 200 and 100)"),
    ] = None,
    json_out: Annotated[bool, typer.Option("--json")] = False,
) -> None:
    """Replay a run's recorded stops and commitment with the discrete executor and score it."""
    from worlds_flow.eval.score import score_run

    res = score_run(run_id, budgets=tuple(budget or (200, 100)))
    if json_out:
        print(dumps_json(res, indent=2, default=str))
        return
    print(
        f"run {run_id}: {res['stops']} sensing stops, commitment "
        f"{'leg to ' + str(res['commit_xy']) if res['commit_leg'] else 'none flown'} "
        f"(via {res['via']}); target {res['target_xy']}"
    )
    for b, s in res["scores"].items():
        print(
            f"budget {b:>4}: SR {int(s['success'])}  OSR {int(s['oracle_success'])}  "
            f"SPL {s['spl']:.3f}  NE {s['ne_m']:.1f} m  path {s['path_length_m']:.0f} m  "
            f"actions {s['actions']}"
            + (
                f"  (budget ran out during {s['exhausted_during']})"
                if s["budget_exhausted"]
                else ""
            )
        )
    a = res["arrival"]
    if a.get("n"):
        print(
            f"sensing legs: {a['n']} completed, arrival error median {a['median_m']:.2f} m, "
            f"max {a['max_m']:.2f} m, altitude error max {a['max_altitude_m']:.2f} m"
        )


@eval_app.command("report")
def eval_report(
    results: Annotated[str, typer.Argument(help="results.jsonl of a bench run")],
    out: Annotated[str | None, typer.Option("--out", help="folder (default: beside it)")] = None,
    html: Annotated[
        bool, typer.Option("--html", help="also report.html, linking each episode's run report")
    ] = False,
) -> None:
    """Rebuild report.md, report.json and the plots from a results.jsonl."""
    from worlds_flow.eval.arms import LABELS
    from worlds_flow.eval.report import write_report

    p = Path(results)
    folder = Path(out) if out else p.parent
    summary = write_report(p, folder, labels=LABELS)
    print((folder / "report.md").read_text(encoding="utf-8"))
    if html:
        from worlds_flow.report.bench import write_bench_html

        page = write_bench_html(p, folder, summary, title=f"Benchmark {p.parent.name}")
        print(f"html report: {page.resolve()} (with a run report per flow episode)")


@episodes_app.command("make")
def episodes_make(
    map_spec: Annotated[str, typer.Argument(help="map: demo, a ../shared stem, or a path")],
    n: Annotated[int, typer.Option("--n", help="episodes in the set")] = 24,
    seed: Annotated[int, typer.Option("--seed")] = 0,
    scene_seed: Annotated[int, typer.Option("--scene-seed")] = 1,
    name: Annotated[str | None, typer.Option("--name", help="set name (default <map>-v1)")] = None,
    kinds: Annotated[
        str | None, typer.Option("--kinds", help="building,parking,vehicle,pool")
    ] = None,
    out: Annotated[str | None, typer.Option("--out", help="JSON file (default: print)")] = None,
) -> None:
    """Generate a fixed, versioned episode set on a real map with the synthetic truth layer."""
    from worlds_flow.eval.episodes import save_episode_set
    from worlds_flow.eval.generator import KINDS, generate_for_map

    es = generate_for_map(
        map_spec,
        n=n,
        seed=seed,
        scene_seed=scene_seed,
        name=name,
        kinds=tuple(_split(kinds) or KINDS),
    )
    if out:
        p = save_episode_set(es, out)
        kinds_n: dict[str, int] = {}
        for e in es.episodes:
            kinds_n[str(e.target_kind)] = kinds_n.get(str(e.target_kind), 0) + 1
        print(f"wrote {len(es.episodes)} episodes ({kinds_n}) to {p}")
    else:
        print(dumps_json(es.model_dump(mode="json", exclude_none=True), indent=2))


@episodes_app.command("show")
def episodes_show(
    path: Annotated[str, typer.Argument(help="our episode set (.json/.yaml) or CityNav records")],
    citynav_objects: Annotated[
        str | None,
        typer.Option(
            "--citynav-objects",
            help=(
                "objects file binding CityNav blocks to maps (format: worlds_flow/eval/episodes.py)"
            ),
        ),
    ] = None,
) -> None:
    """List the episodes of a file."""
    from worlds_flow.eval.episodes import load_episode_set

    es = load_episode_set(path, citynav_objects=citynav_objects)
    print(f"{es.name}: {len(es.episodes)} episodes")
    for e in es.episodes:
        t = e.target_xy
        print(
            f"{e.episode_id:28s} {e.map:18s} {str(e.target_kind):9s} start ({e.start.x:.0f}, "
            f"{e.start.y:.0f}, {e.start.z:.0f}) target ({t[0]:.0f}, {t[1]:.0f}) | "
            f"{e.instruction[:80]}"
        )
