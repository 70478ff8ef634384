"""Running benchmark arms over episode sets, in parallel, resumably.

A *task* is one (episode, arm). Its run id derives from the bench name, the arm and the episode id
(`arms.run_id_for`), so each task is its own LangGraph thread and a rerun finds it: a task with a
``done`` row in results.jsonl is skipped; an interrupted flow run resumes from its checkpoint
(`runner.run_mission` does that for a known run id); a failed task runs again.

Executors (`eval.executors`, over `eval.workers` and `eval.ray_actors`): long-lived workers,
each warmed once (imports, map/prior, scene, renderer, segmenter) before the first task, so
per-episode cost is the episode's own work:
- ``local``: in this process for one worker, else a process pool (``spawn``: no forked threads or
  sqlite handles) of N workers;
- ``ray``: N Ray actors running the same task function; ``ray.init(address=...)`` joins a cluster
  when an address is given (or RAY_ADDRESS is set), otherwise starts a local Ray instance with N
  CPUs. On a cluster every node must see the same runs folder and map files (a shared file
  system) and, for many workers, a PostgreSQL checkpointer (`checkpoint.dsn`) instead of one
  SQLite file.

Only the driver appends to results.jsonl (one JSON line per finished task, flushed), so workers
never contend for it; a line cut by a kill is ignored on read and its task runs again.
"""

from __future__ import annotations

import json
import os
import sys
import time
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field

from worlds_flow.errors import ConfigError, WorldsError
from worlds_flow.eval.arms import ARMS, ArmSpec, resolve_arms, run_arm, run_id_for
from worlds_flow.eval.episodes import Episode, load_episode_set
from worlds_flow.eval.executor import DEFAULT_BUDGET, SHORT_BUDGET
from worlds_flow.eval.executors import make_executor
from worlds_flow.eval.outcome import score_outcome
from worlds_flow.eval.report import read_results
from worlds_flow.eval.throughput import footprint, thread_sched, timeline, tree_cpu
from worlds_flow.eval.workers import InProcess, setup_keys
from worlds_flow.fileio import atomic_write_text, dumps_json

RESULTS_FILE = "results.jsonl"
IN_FLIGHT_FILE = "in_flight.json"  # the in-process worker's running task (`report_died`)


class BenchConfig(BaseModel):
    """A benchmark config (configs/bench/*.yaml)."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    name: str = Field(min_length=1, pattern=r"^[A-Za-z0-9][A-Za-z0-9._-]*$")
    episodes: tuple[str, ...] = Field(min_length=1, description="episode set files")
    episodes_per_set: int | None = Field(None, ge=1, description="first N of each set")
    arms: tuple[str, ...] = tuple(ARMS)
    budgets: tuple[int, ...] = (DEFAULT_BUDGET, SHORT_BUDGET)
    out: str | None = Field(None, description="output folder (default runs/bench/<name>)")
    workers: int = Field(1, ge=1)
    executor: Literal["local", "ray"] = "local"
    ray_address: str | None = None
    mission: dict[str, Any] = Field(
        default_factory=dict,
        description="base mission keys (flow, agents, perception, contract, planner, checkpoint)",
    )


def load_bench_config(path: str | Path) -> tuple[BenchConfig, Path]:
    from worlds_flow.yaml_io import load_model

    p = Path(path)
    cfg = load_model(p, BenchConfig, example="configs/bench/synthetic.yaml")
    for a in cfg.arms:
        if a not in ARMS:
            raise ConfigError(
                f"unknown arm {a!r}", where=f"{p}: arms", fix=f"choose from {', '.join(ARMS)}"
            )
    return cfg, p.parent


def _resolve_episode_file(spec: str, base_dir: Path) -> Path:
    from worlds_flow.paths import REPO_ROOT

    for cand in (Path(spec), base_dir / spec, REPO_ROOT / spec):
        if cand.is_file():
            return cand
    raise ConfigError(
        f"episode set {spec!r} not found",
        where="episodes",
        fix="paths are tried as given, beside the config, and from the repo root",
    )


def load_episodes(cfg: BenchConfig, base_dir: Path, limit: int | None = None) -> list[Episode]:
    """The config's episode sets, the first ``limit`` (or episodes_per_set) of each."""
    n = limit or cfg.episodes_per_set
    out: list[Episode] = []
    for spec in cfg.episodes:
        es = load_episode_set(_resolve_episode_file(spec, base_dir))
        out.extend(es.episodes[:n] if n else es.episodes)
    ids = [e.episode_id for e in out]
    if len(set(ids)) != len(ids):
        raise ConfigError(
            "episode ids repeat across sets",
            where="episodes",
            fix="give each set its own name prefix",
        )
    return out


# --------------------------------------------------------------------------------------------
# One task (runs in a worker)
# --------------------------------------------------------------------------------------------
def run_task(task: dict[str, Any]) -> dict[str, Any]:
    """Run one (episode, arm) and score it; returns a results.jsonl row (never raises)."""
    ep = Episode.model_validate(task["episode"])
    arm = ArmSpec.model_validate(task["arm"])
    os.environ["WORLDS_RUNS"] = task["runs_dir"]
    run_id = run_id_for(task["bench"], arm.name, ep)
    row: dict[str, Any] = {
        "episode_id": ep.episode_id,
        "arm": arm.name,
        "run_id": run_id,
        "map": ep.map,
        "target_kind": ep.target_kind,
        "pid": os.getpid(),
    }
    from worlds_flow.services import service_builds

    builds = service_builds()
    row["t_start"] = round(time.time(), 4)  # epoch: a timeline across workers on one host
    t0, c0, s0 = time.perf_counter(), time.process_time(), thread_sched()
    try:
        out = run_arm(ep, arm, run_id, task.get("mission"))
        target = ep.target_position()
        scores, legs = score_outcome(out, target, task["budgets"])
        row.update(
            status="done",
            scores={k: v.model_dump(mode="json") for k, v in scores.items()},
            committed=out.committed,
            via=out.via,
            commit_leg=out.commitment_leg_xy is not None,
            selected_provenance=out.selected_provenance,
            stops=len(out.stops),
            initial_stops=out.initial_stops,
            requested_objects=out.requested_objects,
            coverage=out.coverage(target),
            target_id=ep.target_id,
            committed_id=out.target_id if out.committed else None,
            identity=out.identity(ep.target_id),
            candidate_recall=out.candidate_recall(ep.target_id),
            requests=out.requests,
            input_tokens=out.input_tokens,
            output_tokens=out.output_tokens,
            wall_s=round(out.wall_s, 3),
            sensing_leg_errors=[[round(a, 3), round(b, 3)] for a, b in legs],
            policy_status=out.status,
        )
    except WorldsError as e:
        row.update(status="error", error=e.message)
    except Exception as e:  # a task's crash must not end the benchmark
        row.update(status="error", error=f"{type(e).__name__}: {e}")
    row["task_wall_s"] = round(time.perf_counter() - t0, 3)
    # CPU seconds of this worker process on the task: the per-episode work whatever the load.
    row["task_cpu_s"] = round(time.process_time() - c0, 3)
    s1 = thread_sched()
    if s0 is not None and s1 is not None:  # the task's thread: waiting for a CPU vs blocked
        row["task_runq_s"] = round(s1[1] - s0[1], 3)
        row["task_blocked_s"] = round(
            max(0.0, row["task_wall_s"] - (s1[0] - s0[0]) - (s1[1] - s0[1])), 3)
    row["service_builds"] = service_builds() - builds  # 0 once the worker is warm
    row["t_end"] = round(time.time(), 4)
    return row


# --------------------------------------------------------------------------------------------
# Progress
# --------------------------------------------------------------------------------------------
class Progress:
    """A plain stderr progress line with rate and ETA (a tty gets it redrawn in place)."""

    def __init__(self, total: int, *, stream: Any = None, label: str = "bench") -> None:
        self.total = total
        self.done = 0
        self.errors = 0
        self.t0 = time.perf_counter()
        self.stream = stream or sys.stderr
        self.label = label
        self.tty = hasattr(self.stream, "isatty") and self.stream.isatty()

    def update(self, row: dict[str, Any]) -> None:
        self.done += 1
        self.errors += row.get("status") != "done"
        el = time.perf_counter() - self.t0
        rate = self.done / el * 60.0 if el > 0 else 0.0
        eta = (self.total - self.done) / (self.done / el) if self.done and el > 0 else 0.0
        line = (
            f"[{self.label}] {self.done}/{self.total} ({100 * self.done / max(1, self.total):.0f}%)"
            f" {rate:.1f} tasks/min, ETA {int(eta // 60)}m{int(eta % 60):02d}s"
            f"{f', {self.errors} errors' if self.errors else ''}"
            f" | {row['arm']} {row['episode_id']} {row.get('status')}"
        )
        end = "\r" if self.tty and self.done < self.total else "\n"
        print(line.ljust(100) if self.tty else line, end=end, file=self.stream, flush=True)


# --------------------------------------------------------------------------------------------
# The suite
# --------------------------------------------------------------------------------------------
def plan_tasks(
    bench: str,
    episodes: Sequence[Episode],
    arms: Sequence[ArmSpec],
    results_path: Path,
    *,
    budgets: Sequence[int],
    mission: dict[str, Any],
    runs_dir: Path,
) -> tuple[list[dict[str, Any]], int]:
    """Tasks still to run (episode-major order, so arms stay paired while a run is partial) and
    how many were skipped as already done."""
    done = {
        (r["episode_id"], r["arm"]) for r in read_results(results_path) if r.get("status") == "done"
    }
    tasks: list[dict[str, Any]] = []
    skipped = 0
    for ep in episodes:
        for arm in arms:
            if (ep.episode_id, arm.name) in done:
                skipped += 1
                continue
            tasks.append(
                {
                    "bench": bench,
                    "episode": ep.model_dump(mode="json"),
                    "arm": arm.model_dump(mode="json"),
                    "budgets": list(budgets),
                    "mission": mission,
                    "runs_dir": str(runs_dir),
                }
            )
    return tasks, skipped


# Fields of a results row that say where and how fast a task ran, not what it decided.
RUN_FIELDS = ("pid", "task_wall_s", "task_cpu_s", "wall_s", "service_builds", "ray_node",
              "t_start", "t_end", "task_runq_s", "task_blocked_s")


def decision_fields(row: dict[str, Any]) -> dict[str, Any]:
    """A results row without its run-placement fields: equal across executors for one task."""
    return {k: v for k, v in row.items() if k not in RUN_FIELDS}


def _append(path: Path, row: dict[str, Any]) -> None:
    with path.open("a", encoding="utf-8") as f:
        f.write(dumps_json(row) + "\n")
        f.flush()
        os.fsync(f.fileno())


def report_died(out: Path) -> str | None:
    """The warning for a previous in-process run whose driver died during a task (a native
    crash or a kill leaves `IN_FLIGHT_FILE`; a task that returns removes it), or None. The task
    has no row in results.jsonl, so this run runs it again; the finished rows are kept."""
    path = out / IN_FLIGHT_FILE
    if not path.exists():
        return None
    try:
        t = json.loads(path.read_text(encoding="utf-8"))
        what = f"{t['arm']} {t['episode_id']} (pid {t['pid']})"
    except (OSError, ValueError, KeyError, TypeError):
        what = "an unknown task"
    path.unlink(missing_ok=True)
    return (f"[bench] the previous run died during {what}: no Python error, so a native crash "
            f"(faulthandler wrote its threads' stacks to that run's stderr) or a kill; it runs "
            f"again now")


def run_suite(
    cfg: BenchConfig,
    base_dir: Path,
    *,
    arms: Sequence[str] | None = None,
    episodes_limit: int | None = None,
    workers: int | None = None,
    executor: Literal["local", "ray"] | None = None,
    out_dir: str | Path | None = None,
    progress: bool = True,
    on_row: Callable[[dict[str, Any]], None] | None = None,
    spawn: bool = False,
) -> dict[str, Any]:
    """Run every pending (episode, arm) task and write results.jsonl; returns a run summary."""
    arm_specs = resolve_arms(list(arms) if arms else list(cfg.arms))
    episodes = load_episodes(cfg, base_dir, episodes_limit)
    out = Path(out_dir or cfg.out or Path("runs") / "bench" / cfg.name)
    out.mkdir(parents=True, exist_ok=True)
    runs = (out / "runs").resolve()
    runs.mkdir(parents=True, exist_ok=True)
    results = out / RESULTS_FILE
    tasks, skipped = plan_tasks(
        cfg.name,
        episodes,
        arm_specs,
        results,
        budgets=cfg.budgets,
        mission=cfg.mission,
        runs_dir=runs,
    )
    died = report_died(out)
    if died is not None:
        print(died, file=sys.stderr, flush=True)
    n_workers = workers or cfg.workers
    kind = executor or cfg.executor
    bar = Progress(len(tasks)) if progress else None
    if progress:
        print(
            f"[bench] {cfg.name}: {len(episodes)} episodes x {len(arm_specs)} arms, "
            f"{len(tasks)} to run, {skipped} already done; {kind} executor, "
            f"{n_workers} worker(s); results in {results}",
            file=sys.stderr,
            flush=True,
        )
    t0 = time.perf_counter()
    errors = 0
    setup_s = ready_at = driver_cpu = 0.0
    procs: dict[str, float] = {}
    done: list[dict[str, Any]] = []
    worker_info: list[dict[str, Any]] = []
    if tasks:
        with make_executor(kind, setup_keys(tasks), n_workers, cfg.ray_address,
                           spawn=spawn) as ex:
            setup_s, ready_at, worker_info = ex.setup_s, ex.ready_at, ex.info
            if isinstance(ex, InProcess):
                ex.in_flight = out / IN_FLIGHT_FILE
            c0, snap0 = time.process_time(), tree_cpu(os.getpid())
            for row in ex.run(tasks):
                _append(results, row)
                done.append(row)
                errors += row.get("status") != "done"
                if bar is not None:
                    bar.update(row)
                if on_row is not None:
                    on_row(row)
            # The driver's own CPU while the workers ran (an in-process worker's tasks aside),
            # and every process's of the benchmark (before the executor's teardown).
            procs = footprint(snap0, tree_cpu(os.getpid()), os.getpid(),
                              {r["pid"] for r in done if r.get("pid") != os.getpid()})
            driver_cpu = time.process_time() - c0 - sum(
                float(r.get("task_cpu_s") or 0.0) for r in done if r.get("pid") == os.getpid())
    wall = time.perf_counter() - t0
    tl = timeline(done, ready_at, n_workers)
    return {
        "out": str(out),
        "results": str(results),
        "episodes": len(episodes),
        "arms": [a.name for a in arm_specs],
        "ran": len(tasks),
        "skipped": skipped,
        "errors": errors,
        "wall_s": round(wall, 3),
        "executor": kind,
        "workers": n_workers,
        "tasks_per_min": round(len(tasks) / wall * 60.0, 2) if tasks and wall > 0 else None,
        # Worker start-up (process/Ray start, imports, map, scene, renderer), paid once per
        # worker, and the throughput after it (what a long benchmark converges to).
        "setup_s": round(setup_s, 3),
        # ... measured while every worker had work (`eval.throughput.timeline`): no start-up,
        # no tail where the last tasks run alone.
        "steady_tasks_per_min": tl["steady_tasks_per_min"],
        "window_s": tl["window_s"],
        "tail_s": tl["tail_s"],
        "per_worker": tl["per_worker"],
        "ready_at": ready_at,
        "driver_cpu_s": round(max(0.0, driver_cpu), 3),
        # CPU seconds of each process of the benchmark while the tasks ran (Linux): "driver"
        # (an in-process worker included), "workers", and the rest by name (Ray's daemons).
        "process_cpu_s": procs,
        "worker_threads": [w.get("threads") for w in worker_info],
    }


def rescore(
    cfg: BenchConfig,
    base_dir: Path,
    *,
    out_dir: str | Path | None = None,
    budgets: Sequence[int] | None = None,
) -> dict[str, Any]:
    """Score every finished task again from its recorded outcome (outcome.json), without running
    any policy: after an executor change, or for another budget. Rewrites results.jsonl."""
    from worlds_flow.eval.arms import read_outcome
    from worlds_flow.runfolder import RunFolder

    out = Path(out_dir or cfg.out or Path("runs") / "bench" / cfg.name)
    results = out / RESULTS_FILE
    rows = read_results(results)
    eps = {e.episode_id: e for e in load_episodes(cfg, base_dir)}
    bud = list(budgets or cfg.budgets)
    runs = out / "runs"
    n = 0
    new_rows = []
    for r in rows:
        if r.get("status") == "done" and r["episode_id"] in eps:
            o = read_outcome(RunFolder(r["run_id"], runs))
            if o is not None:
                target = eps[r["episode_id"]].target_position()
                scores, legs = score_outcome(o, target, bud)
                r = {
                    **r,
                    "scores": {k: v.model_dump(mode="json") for k, v in scores.items()},
                    "sensing_leg_errors": [[round(a, 3), round(b, 3)] for a, b in legs],
                }
                n += 1
        new_rows.append(r)
    atomic_write_text(results, "".join(dumps_json(r) + "\n" for r in new_rows))
    return {"results": str(results), "out": str(out), "rescored": n, "rows": len(new_rows)}
