"""`worlds agents ...`: iterate on the agents' prompts and rules; `worlds bench interpret`.

    worlds agents interpret "find my red SUV next to Kiasma"            # the reading only
    worlds agents interpret "..." --map demo --seed 2 [--json]          # + Ground and Ask
    worlds agents interpret "..." --map demo --agents configs/models/llm_openai_compatible.yaml
    worlds agents prompts                                               # names, versions, hashes
    worlds bench interpret                                              # CityNav parse report
"""

from __future__ import annotations

import json
import statistics
import time
from pathlib import Path
from typing import Annotated, Any

import typer

from worlds_flow.cli.app import app, bench_app
from worlds_flow.errors import ConfigError
from worlds_flow.fileio import dumps_json

agents_app = typer.Typer(help="Agents (Reasoner / Examiner / Judge): try readings, prompts.",
                         no_args_is_help=True)
app.add_typer(agents_app, name="agents")

JsonOpt = Annotated[bool, typer.Option("--json", help="print JSON instead of text")]


def _agents_cfg(path: str | None):
    from worlds_flow.agents.base import AgentsConfig, load_agents_config

    return load_agents_config(path) if path else AgentsConfig()


@agents_app.command("interpret")
def interpret_cmd(
    text: Annotated[str, typer.Argument(help="the instruction, quoted")],
    map_spec: Annotated[str | None, typer.Option("--map", help="ground it on this map "
                                                 "(path, 'demo', or a ../shared stem)")] = None,
    seed: Annotated[int, typer.Option("--seed", help="the Reasoner's seed")] = 0,
    agents_yaml: Annotated[str | None, typer.Option("--agents", help="agents config YAML "
                                                    "(configs/models/*.yaml)")] = None,
    as_json: JsonOpt = False,
) -> None:
    """Interpret an instruction; with --map, also Ground (candidates) and Ask (requests)."""
    from worlds_flow.agents.heuristic_interpret import interpret

    if not text.strip():
        raise ConfigError("empty instruction", where="TEXT", fix='pass the instruction in quotes')
    cfg = _agents_cfg(agents_yaml)
    if map_spec is None:
        if cfg.backend != "heuristic":
            raise ConfigError("the llm backend interprets while grounding", where="--map",
                              fix="pass --map demo (or another map) with an llm agents config")
        interp, p = interpret(text, seed=seed)
        doc: dict[str, Any] = {"interpretation": interp.model_dump(mode="json"),
                               "parsed": p.parsed, "context": p.context}
        if as_json:
            typer.echo(dumps_json(doc, indent=2, ensure_ascii=False))
            return
        _print_interp(interp)
        typer.echo(f"parsed (target class + anchor/attribute): {p.parsed}")
        return
    from worlds_flow.agents.base import make_agents
    from worlds_flow.sws import StructuredWorldState, load_prior

    sws = StructuredWorldState(load_prior(map_spec))
    agents = make_agents(cfg)
    t0 = time.perf_counter()
    rec = agents.reasoner.plan(text, sws, reasoner_id=f"r{seed}", seed=seed)
    dt = time.perf_counter() - t0
    if as_json:
        typer.echo(dumps_json({"record": rec.model_dump(mode="json"), "seconds": round(dt, 4),
                               "usage": agents.usage.as_dict(), **agents.metadata()},
                              indent=2, ensure_ascii=False))
        return
    _print_interp(rec.interpretation)
    typer.echo(f"candidates ({len(rec.candidates)}):")
    for c in rec.candidates:
        typer.echo(f"  {c.score:5.2f}  {c.object_id:<22} {sws.get(c.object_id).label()}")
        typer.echo(f"         {c.justification}")
    if rec.context_ids:
        typer.echo(f"context: {', '.join(rec.context_ids)}")
    typer.echo(f"requests ({len(rec.requests)}):")
    for r in rec.requests:
        typer.echo(f"  {r.request_id:<7} [{r.kind}] {r.question}"
                   + (f"  (concept: {r.concept})" if r.concept else ""))
    if rec.unresolved:
        typer.echo(f"unresolved: {'; '.join(rec.unresolved)}")
    typer.echo(f"valid plan: {rec.valid}   ({dt * 1000:.1f} ms, backend {agents.name})")


def _print_interp(interp) -> None:
    typer.echo(f"target: {interp.target}  class={interp.target_class}"
               f" subtype={interp.target_subtype} in_prior={interp.in_prior}")
    if interp.attributes:
        typer.echo("attributes: " + ", ".join(f"{k}={v}" for k, v in interp.attributes.items()))
    for a in interp.anchors:
        ids = f" -> {', '.join(a.object_ids)}" if a.object_ids else ""
        kind = "name" if a.named else (a.cls or "?")
        second = f" and {a.second.phrase!r}" if a.second is not None else ""
        typer.echo(f"anchor: {a.relation or '?'} {a.phrase!r}{second} [{kind}]{ids}")
    if interp.superlative is not None:
        s = interp.superlative
        ref = f" {interp.anchors[s.anchor].phrase!r}" if s.anchor is not None and \
            s.anchor < len(interp.anchors) else ""
        typer.echo(f"superlative: {s.kind}{ref}")
    for o in interp.ordinals:
        typer.echo(f"ordinal: {o.n} {o.unit or ''} from {o.side or '?'}"
                   + (f" of {interp.anchors[o.anchor].phrase!r}" if o.anchor is not None
                      and o.anchor < len(interp.anchors) else ""))
    if interp.count > 1:
        typer.echo(f"count: {interp.count}")
    if interp.readings:
        typer.echo(f"readings: {'; '.join(interp.readings)}")
    typer.echo(f"concepts: {', '.join(interp.concepts)}")


@agents_app.command("prompts")
def prompts_cmd(as_json: JsonOpt = False) -> None:
    """The role prompts: name, version, sha256 (what checkpoint metadata records)."""
    from worlds_flow.prompts import load_prompts

    ps = load_prompts()
    if as_json:
        typer.echo(dumps_json({n: {"version": p.version, "sha256": p.sha256, "role": p.role,
                                   "placeholders": sorted(p.placeholders)}
                               for n, p in ps.items()}, indent=2))
        return
    for n, p in ps.items():
        typer.echo(f"{n:<20} v{p.version:<3} {p.sha256[:16]}  {p.role:<9} "
                   f"{', '.join(sorted(p.placeholders))}")


# --------------------------------------------------------------------------------------------
# bench interpret
# --------------------------------------------------------------------------------------------
def _keyword_baseline(text: str) -> bool:
    """A bag-of-words baseline: any object noun plus any colour word or 'near/next to'."""
    from worlds_flow.agents.heuristic_interpret import _object_word
    from worlds_flow.perception import lexicon

    words = text.lower().replace(",", " ").replace(".", " ").split()
    has_obj = any(_object_word(w) is not None for w in words)
    has_feat = any(w in lexicon.colour_words() for w in words) or any(
        w in ("near", "next", "beside", "behind") for w in words)
    return has_obj and has_feat


@bench_app.command("interpret")
def bench_interpret_cmd(
    file: Annotated[str | None, typer.Option(
        "--file", help="descriptions JSON (default: ../shared/data/citynav/descriptions_dev.json)"
    )] = None,
    runs: Annotated[int, typer.Option("--runs", min=1, help="timing repetitions")] = 5,
    gold: Annotated[str | None, typer.Option(
        "--gold", help="gold readings of --file (default: the project's CityNav dev gold, "
        "tests/fixtures/citynav_gold/gold_dev.json, when --file is the default)")] = None,
    failures_out: Annotated[int, typer.Option(
        "--show-failures", min=0, help="print this many wrong readings with their errors")] = 0,
    agents_yaml: Annotated[str | None, typer.Option(
        "--agents", help="also score the llm backend's Interpret step configured here "
        "(configs/models/*.yaml with backend: llm or interpreter: llm)")] = None,
    as_json: JsonOpt = False,
) -> None:
    """Field-level accuracy of the heuristic Interpret against hand-made gold readings of real
    CityNav descriptions (target class, attributes, anchors, relations, whole reading), beside the
    keyword baseline and the old strict-parse counter; and parse time."""
    from collections import Counter

    from worlds_flow import paths
    from worlds_flow.agents.heuristic_interpret import interpret

    if file is None:
        shared = paths.shared_dir()
        if shared is None:
            raise ConfigError("../shared is absent", where="--file",
                              fix="pass --file with a JSON list of {description: ...}")
        path = shared / "data" / "citynav" / "descriptions_dev.json"
    else:
        path = Path(file)
    if not path.is_file():
        raise ConfigError("no such descriptions file", where=str(path))
    try:
        items = json.loads(path.read_text(encoding="utf-8"))
        texts = [str(it["description"]) if isinstance(it, dict) else str(it) for it in items]
    except (json.JSONDecodeError, KeyError, TypeError) as e:
        raise ConfigError(f"not a JSON list of descriptions: {e}", where=str(path)) from e
    from worlds_flow.bench import interpret as bi

    gold_path = Path(gold) if gold else (bi.default_gold_path() if file is None else None)
    scored: dict[str, Any] = {}
    wrong: list[str] = []
    if gold_path is not None:
        readings = bi.load_gold(gold_path, texts)
        readers: list[tuple[str, Any]] = [("heuristic", bi.heuristic_reading),
                                          ("keyword_baseline", bi.keyword_reading)]
        if agents_yaml is not None:
            readers.append(("llm", bi.llm_reader(_agents_cfg(agents_yaml), texts[0])))
        for name, reader in readers:
            sc, n_crash = bi.score_reader(reader, texts, readings)
            scored[name] = {**bi.summarise(sc), "crashes": n_crash,
                            "failure_classes": bi.failure_classes(sc)}
            if name == "heuristic":
                wrong = [f"#{x.index}: " + "; ".join(x.errors) for x in sc if not x.whole]
    classes: Counter[str] = Counter()
    relations: Counter[str] = Counter()
    n_parsed = n_anchor = n_named = n_attr = n_target = n_both = crashes = 0
    failures: list[str] = []
    for t in texts:
        try:
            interp, p = interpret(t)
        except Exception as e:  # the report counts crashes instead of dying on one
            crashes += 1
            failures.append(f"CRASH {type(e).__name__}: {t[:80]}")
            continue
        n_parsed += p.parsed
        n_target += p.target_class is not None
        n_anchor += bool(p.anchors)
        n_named += any(a.named for a in p.anchors)
        has_attr = bool({k for k in p.attributes if k != "context"})
        n_attr += has_attr
        n_both += bool(p.target_class and has_attr and p.anchors)
        classes[p.target_class or "none"] += 1
        relations.update(a.relation for a in p.anchors)
        if not p.parsed and len(failures) < 10:
            failures.append(t[:100])
    base = sum(_keyword_baseline(t) for t in texts)
    times: list[float] = []
    base_times: list[float] = []
    for _ in range(runs):
        t0 = time.perf_counter()
        for t in texts:
            interpret(t)
        times.append((time.perf_counter() - t0) / max(1, len(texts)))
        t0 = time.perf_counter()
        for t in texts:
            _keyword_baseline(t)
        base_times.append((time.perf_counter() - t0) / max(1, len(texts)))
    med, bmed = statistics.median(times), statistics.median(base_times)
    n = len(texts)
    doc = {"file": str(path), "descriptions": n, "crashes": crashes,
           "parsed": n_parsed, "parsed_frac": round(n_parsed / max(1, n), 3),
           "with_target_class": n_target, "with_anchor": n_anchor, "with_named_anchor": n_named,
           "with_attribute": n_attr, "with_class_attribute_and_anchor": n_both,
           "target_classes": dict(classes.most_common()),
           "relations": dict(relations.most_common()),
           "keyword_baseline_parsed": base,
           "parse_ms_p50": round(med * 1000, 3), "baseline_ms_p50": round(bmed * 1000, 3),
           "time_ratio_vs_baseline": round(med / bmed, 1) if bmed > 0 else None,
           "not_parsed_examples": failures, "gold": str(gold_path) if gold_path else None,
           "scores": scored, "wrong_readings": wrong}
    if as_json:
        typer.echo(dumps_json(doc, indent=2, ensure_ascii=False))
        return
    typer.echo(f"CityNav descriptions: {n} from {path}")
    typer.echo(f"parsed into a target class + >= 1 anchor or attribute: {n_parsed}/{n} "
               f"({100 * n_parsed / max(1, n):.1f} %), crashes: {crashes}")
    typer.echo(f"  with target class {n_target}, anchor {n_anchor} (named {n_named}), "
               f"attribute {n_attr}; class + attribute + anchor (stricter) {n_both}")
    typer.echo(f"  keyword baseline (object noun + colour/near word): {base}/{n}")
    typer.echo("  target classes: " + ", ".join(f"{k} {v}" for k, v in classes.most_common()))
    typer.echo("  relations: " + ", ".join(f"{k} {v}" for k, v in relations.most_common()))
    typer.echo(f"parse time p50 over {runs} runs: {med * 1000:.3f} ms/description "
               f"(baseline {bmed * 1000:.3f} ms, ratio {med / bmed if bmed else float('nan'):.1f})")
    for f in failures:
        typer.echo(f"  not parsed: {f}")
    if scored:
        _print_scores(scored, n_parsed, base, n)
        for w in wrong[:failures_out]:
            typer.echo(f"  wrong {w}")


_SCORE_ROWS = (("whole reading correct", "whole_reading"), ("target class", "target_class"),
               ("attribute precision", "attribute_precision"),
               ("attribute recall", "attribute_recall"),
               ("anchor precision", "anchor_precision"), ("anchor recall", "anchor_recall"),
               ("relation accuracy", "relation_accuracy"),
               ("superlative accuracy", "superlative_accuracy"),
               ("ordinal precision", "ordinal_precision"), ("ordinal recall", "ordinal_recall"),
               ("count accuracy", "count_accuracy"))


def _print_scores(scored: dict[str, Any], n_parsed: int, base: int, n: int) -> None:
    def pct(v: float | None) -> str:
        return "   -" if v is None else f"{100 * v:5.1f} %"

    typer.echo(f"\nagainst the gold readings ({n} descriptions):")
    llm = scored.get("llm")
    typer.echo(f"  {'field':<24} {'heuristic':>10} {'keyword':>10}" + (
        f" {'llm':>10}" if llm else ""))
    h, k = scored["heuristic"], scored["keyword_baseline"]
    for label, key in _SCORE_ROWS:
        typer.echo(f"  {label:<24} {pct(h[key]):>10} {pct(k[key]):>10}" + (
            f" {pct(llm[key]):>10}" if llm else ""))
    typer.echo(f"  {'old strict-parse counter':<24} {pct(n_parsed / max(1, n)):>10} "
               f"{pct(base / max(1, n)):>10}")
    typer.echo(f"  crashes: heuristic {h['crashes']}, keyword {k['crashes']}"
               + (f", llm {llm['crashes']}" if llm else ""))
    typer.echo("  heuristic failure classes (readings): " + ", ".join(
        f"{c} {v}" for c, v in h["failure_classes"].items()))
