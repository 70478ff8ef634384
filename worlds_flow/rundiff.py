"""`worlds diff RUN_A RUN_B`: what changed between two runs, side by side — the prompts and models
the agents used, each Reasoner's interpretation, candidates and requests, the verdicts per stop,
the Judge's decisions, the tokens per role and the result. Sections that are equal say so."""

from __future__ import annotations

from typing import Any

from worlds_flow.runs import inspect_run


def _prompts(info: dict[str, Any]) -> dict[str, str]:
    """The prompt hashes the run recorded (llm backend), else those its config names."""
    from worlds_flow.agents.provenance import prompt_hashes_of
    from worlds_flow.config import load_config
    from worlds_flow.runfolder import RunFolder

    recorded = dict(info["metadata"].get("prompt_hashes") or {})
    return recorded or prompt_hashes_of(load_config(RunFolder(info["run_id"]).config_path).agents)


def _side(info: dict[str, Any]) -> dict[str, Any]:
    from worlds_flow.runfolder import RunFolder

    res = info.get("result") or {}
    interp: dict[str, Any] = {}
    trace = RunFolder(info["run_id"]).read_trace() if info.get("run_id") else []
    for e in trace:
        if e.get("node") == "reason":
            interp[e["reasoner_id"]] = {"target_class": e.get("target_class"),
                                        "anchors": e.get("anchors"),
                                        "concepts": e.get("concepts")}
    if res.get("kind") == "regrade":  # no checkpoints: verdicts and decision from its trace
        regraded = {e["ref"]: e["verdicts"] for e in trace
                    if e.get("node") == "examine" and e.get("regrade")}
        info = {**info, "verdicts_by_stop": {ref: [dict(zip(
            ("request_id", "object_id", "outcome", "confidence", "other_object_id", "source"),
            v, strict=False)) for v in vs] for ref, vs in regraded.items()},
            "decisions": [{"pass_index": e.get("pass_index"), "action": e.get("action"),
                           "target_id": e.get("target_id"), "via": res.get("via")}
                          for e in trace if e.get("node") == "judge" and e.get("regrade")]}
    side = {
        "prompts": res.get("prompt_hashes") or _prompts(info),
        "models": dict(info["metadata"].get("model_ids") or res.get("model_ids") or {}),
        "interpretations": interp,
        "candidates": {r["reasoner_id"]: r["candidates_before_flight"] for r in info["reasoners"]},
        "requests": {r["reasoner_id"]: [[q["request_id"], q["object_id"], q["question"]]
                                        for q in r["requests"]] for r in info["reasoners"]},
        "verdicts": {ref: [[v["request_id"], v["object_id"], v["outcome"],
                            round(float(v["confidence"]), 2), v.get("other_object_id"),
                            v["source"]] for v in vs]
                     for ref, vs in info["verdicts_by_stop"].items()},
        "decisions": [[d["pass_index"], d["action"], d.get("target_id"), d.get("via")]
                      for d in info["decisions"]],
        "tokens": {role: {k: u.get(k) for k in ("requests", "input_tokens", "output_tokens",
                                                  "cached_tokens", "fallbacks")}
                   for role, u in (res.get("usage") or {}).items() if role != "stages"},
        "result": {k: res.get(k) for k in ("status", "target_id", "via", "passes", "stops",
                                           "requests")}
        | {"commit_error_m": (res.get("scoring") or {}).get("commit_error_m")},
    }
    if res.get("kind") == "regrade":  # the plans are the source run's, as recorded
        src = _side(inspect_run(res["regraded_from"], history=False))
        side.update({k: src[k] for k in ("interpretations", "candidates", "requests")})
    return side


def _keyed(a: dict[str, Any], b: dict[str, Any]) -> dict[str, Any]:
    """Per key: {"a": ..., "b": ...} for the keys whose values differ."""
    return {k: {"a": a.get(k), "b": b.get(k)} for k in sorted(set(a) | set(b))
            if a.get(k) != b.get(k)}


def diff_runs(run_a: str, run_b: str) -> dict[str, Any]:
    ia, ib = inspect_run(run_a, history=False), inspect_run(run_b, history=False)
    a, b = _side(ia), _side(ib)
    out: dict[str, Any] = {"a": run_a, "b": run_b,
                           "forked_from": {"a": ia["metadata"].get("forked_from"),
                                           "b": ib["metadata"].get("forked_from")}}
    for section in ("prompts", "models", "interpretations", "candidates", "requests",
                    "verdicts"):
        out[section] = _keyed(a[section], b[section])
    out["decisions"] = {"a": a["decisions"], "b": b["decisions"],
                        "same": a["decisions"] == b["decisions"]}
    out["tokens"] = {"a": a["tokens"], "b": b["tokens"]}
    out["result"] = {"a": a["result"], "b": b["result"], "same": a["result"] == b["result"]}
    return out


def render(d: dict[str, Any]) -> str:
    """Side-by-side text of a diff."""
    lines = [f"diff {d['a']} (a)  vs  {d['b']} (b)"]
    for section in ("prompts", "models", "interpretations", "candidates", "requests",
                    "verdicts"):
        items = d[section]
        if not items:
            lines.append(f"{section}: same")
            continue
        lines.append(f"{section}:")
        for k, v in items.items():
            lines.append(f"  {k}:\n    a: {v['a']}\n    b: {v['b']}")
    for section in ("decisions", "result"):
        v = d[section]
        lines.append(f"{section}: " + ("same" if v["same"] else "differ")
                     + f"\n    a: {v['a']}\n    b: {v['b']}")
    ta, tb = d["tokens"]["a"], d["tokens"]["b"]
    lines.append("tokens (requests / input / output / cached):")
    for role in sorted(set(ta) | set(tb)):
        fa, fb = ta.get(role) or {}, tb.get(role) or {}

        def fmt(u: dict[str, Any]) -> str:
            return "-" if not u else (f"{u.get('requests')} / {u.get('input_tokens')} / "
                                      f"{u.get('output_tokens')} / {u.get('cached_tokens')}")

        lines.append(f"  {role:<16} a: {fmt(fa):<28} b: {fmt(fb)}")
    return "\n".join(lines)


__all__ = ["diff_runs", "render"]
