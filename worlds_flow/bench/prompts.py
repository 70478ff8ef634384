"""`worlds bench prompts`: the llm backend's cost on the demo missions with a real local model.

Starts `worlds model serve` (SmolLM2-135M-Instruct unless --model) in a subprocess with
`agents.llm_server.launch_server` — or uses --base-url — and runs each demo mission
(configs/missions/helsinki_*.yaml, bundled map) with the agents of
configs/models/local_llamacpp.yaml (json tool mode, small caps) and L=2, M=1. Per episode:
requests and prompt / completion / cached tokens per role (the server's usage fields), wall time
per model call, the cached-token fraction, fallbacks, and whether it committed within
20 m. Printed next to the paper's control (median 115 requests and 1.64 M input tokens per
episode, GPT-class models with the paper's caps 60 / 6 / 16 and L=5, M=3).

A 135 M model's success is a floor for the protocol on a laptop, not a result for WORLDS.
"""

from __future__ import annotations

import os
import statistics
import tempfile
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

from worlds_flow.agents.llm_server import launch_server
from worlds_flow.paths import REPO_ROOT

PAPER = {"requests": 115, "input_tokens": 1_640_000}
MISSIONS = ("helsinki_yellow_suv", "helsinki_station_parking", "helsinki_cathedral_east")
AGENTS_YAML = REPO_ROOT / "configs" / "models" / "local_llamacpp.yaml"


def _episode(mission: str, base_url: str, runs_dir: Path, overrides: list[str]) -> dict[str, Any]:
    from worlds_flow.config import config_from_dict
    from worlds_flow.runfolder import RunFolder
    from worlds_flow.runner import run_mission
    from worlds_flow.yaml_io import read_yaml

    path = REPO_ROOT / "configs" / "missions" / f"{mission}.yaml"
    doc = read_yaml(path, example="configs/missions/helsinki_yellow_suv.yaml")
    doc["agents"] = {**read_yaml(AGENTS_YAML, example=str(AGENTS_YAML)), "base_url": base_url}
    cfg = config_from_dict(doc, source=str(path), overrides=[
        "flow.reasoners.launched=2", "flow.reasoners.retained=1", *overrides])
    os.environ["WORLDS_RUNS"] = str(runs_dir)
    run_id = f"bench-{mission}-{time.strftime('%H%M%S')}"
    r = run_mission(cfg, run_id)
    calls = [e for e in RunFolder(run_id, runs_dir).read_trace()
             if e["node"] == "model_call" and not e["replayed"]]
    usage = r.usage
    total = usage.get("total", {})
    return {
        "mission": mission, "run_id": run_id, "status": r.status,
        "success": bool((r.scoring or {}).get("commit_success")),
        "requests": total.get("requests", 0), "input_tokens": total.get("input_tokens", 0),
        "output_tokens": total.get("output_tokens", 0),
        "cached_tokens": total.get("cached_tokens", 0),
        "cached_fraction": total.get("cached_fraction", 0.0),
        "fallbacks": total.get("fallbacks", 0),
        "per_role": {role: {k: u.get(k) for k in ("requests", "input_tokens", "output_tokens",
                                                   "cached_tokens", "fallbacks")}
                     for role, u in usage.items() if role not in ("total", "stages")},
        "call_s_p50": round(statistics.median([c["latency_s"] for c in calls]), 2) if calls
        else None,
        "call_s_max": round(max(c["latency_s"] for c in calls), 2) if calls else None,
        "wall_s": r.wall_s,
    }


def run_bench(*, model: str = "smollm2", base_url: str | None = None,
              missions: tuple[str, ...] = MISSIONS, overrides: list[str] | None = None,
              log: Callable[[str], None] = print) -> dict[str, Any]:
    server = None
    if base_url is None:
        server = launch_server(model)
        base_url = server.base_url
        log(f"server   {model} at {base_url} (pid {server.pid})")
    old_runs = os.environ.get("WORLDS_RUNS")
    episodes = []
    try:
        with tempfile.TemporaryDirectory(prefix="bench-prompts-") as tmp:
            for m in missions:
                t0 = time.perf_counter()
                e = _episode(m, base_url, Path(tmp), list(overrides or []))
                episodes.append(e)
                log(f"episode  {m}: {e['status']} success={e['success']} {e['requests']} "
                    f"requests, {e['input_tokens']} in / {e['output_tokens']} out / "
                    f"{e['cached_tokens']} cached tokens, {e['fallbacks']} fallbacks, "
                    f"{time.perf_counter() - t0:.0f} s")
    finally:
        if server is not None:
            server.stop()
        if old_runs is None:
            os.environ.pop("WORLDS_RUNS", None)
        else:
            os.environ["WORLDS_RUNS"] = old_runs

    def med(k: str) -> float:
        return statistics.median([e[k] for e in episodes])

    summary = {
        "model": model if server is not None else base_url,
        "episodes": len(episodes), "requests_p50": med("requests"),
        "input_tokens_p50": med("input_tokens"), "output_tokens_p50": med("output_tokens"),
        "cached_fraction_p50": med("cached_fraction"),
        "call_s_p50": statistics.median([e["call_s_p50"] for e in episodes
                                         if e["call_s_p50"] is not None] or [0.0]),
        "success": sum(e["success"] for e in episodes), "fallbacks": sum(
            e["fallbacks"] for e in episodes),
        "paper_control": PAPER,
        "ratio_requests": round(med("requests") / PAPER["requests"], 4),
        "ratio_input_tokens": round(med("input_tokens") / PAPER["input_tokens"], 6),
    }
    return {"summary": summary, "episodes": episodes}


def render(doc: dict[str, Any]) -> str:
    s, eps = doc["summary"], doc["episodes"]
    lines = ["| episode | status | success | requests | input tok | output tok | cached | "
             "cached frac | fallbacks | call s p50 | call s max | wall s |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for e in eps:
        lines.append(f"| {e['mission']} | {e['status']} | {e['success']} | {e['requests']} | "
                     f"{e['input_tokens']} | {e['output_tokens']} | {e['cached_tokens']} | "
                     f"{e['cached_fraction']:.3f} | {e['fallbacks']} | {e['call_s_p50']} | "
                     f"{e['call_s_max']} | {e['wall_s']:.0f} |")
    lines += ["", "| per role (all episodes) | requests | input tok | output tok | cached | "
              "fallbacks |", "|---|---|---|---|---|---|"]
    roles: dict[str, dict[str, int]] = {}
    for e in eps:
        for role, u in e["per_role"].items():
            acc = roles.setdefault(role, {})
            for k, v in u.items():
                acc[k] = acc.get(k, 0) + (v or 0)
    for role, u in sorted(roles.items()):
        lines.append(f"| {role} | {u.get('requests')} | {u.get('input_tokens')} | "
                     f"{u.get('output_tokens')} | {u.get('cached_tokens')} | "
                     f"{u.get('fallbacks')} |")
    lines += ["", f"median per episode: {s['requests_p50']} requests "
              f"(paper control {PAPER['requests']}, ratio {s['ratio_requests']}), "
              f"{s['input_tokens_p50']} input tokens (paper control 1.64 M, ratio "
              f"{s['ratio_input_tokens']}), cached fraction {s['cached_fraction_p50']}, "
              f"model call p50 {s['call_s_p50']} s",
              f"success {s['success']}/{s['episodes']} with {s['fallbacks']} heuristic "
              "fallbacks: a floor for a 135 M model on 2 CPU cores, not a result for WORLDS"]
    return "\n".join(lines)


__all__ = ["MISSIONS", "PAPER", "render", "run_bench"]
