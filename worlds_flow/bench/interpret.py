"""`worlds bench interpret`: readings scored field by field against hand-made gold readings.

The gold (tests/fixtures/citynav_gold/gold_dev.json, schema and guidelines in its README) is keyed
by description index and the sha256 of the text, so the texts stay in ../shared and a changed
source file is refused instead of scored against the wrong reading. Every reader under test is a
function text -> `Interpretation` (anchors with ``named`` / ``cls``): the heuristic interpreter,
the keyword baseline below, or any other backend's Interpret step.

"Parsed something" is not "read it right": the old strict-parse counter (a target class plus one
anchor or attribute) is reported beside the field scores so the gap stays visible.
"""

from __future__ import annotations

import hashlib
import json
import re
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from functools import cache
from pathlib import Path
from typing import Any

from worlds_flow.errors import ConfigError
from worlds_flow.perception import lexicon
from worlds_flow.records import Anchor, Interpretation

GOLD_SCHEMA = "worlds-flow/interpret-gold/1"
SCORED_ATTRIBUTES = ("colour", "roof_colour", "wall_colour", "roof_shape", "material", "levels",
                     "size", "shape", "vehicle_type")
_COLOUR_KEYS = ("colour", "roof_colour", "wall_colour")
Reader = Callable[[str], Interpretation]


def default_gold_path() -> Path:
    from worlds_flow import paths

    return paths.REPO_ROOT / "tests" / "fixtures" / "citynav_gold" / "gold_dev.json"


def load_gold(gold_path: Path, texts: Sequence[str]) -> list[dict[str, Any]]:
    """The gold readings, checked against the texts they annotate (count and sha256 each)."""
    try:
        doc = json.loads(gold_path.read_text(encoding="utf-8"))
    except (OSError, json.JSONDecodeError) as e:
        raise ConfigError(f"cannot read the gold readings: {e}", where=str(gold_path),
                          fix="pass --gold with a gold file (see its README)") from e
    if doc.get("schema") != GOLD_SCHEMA:
        raise ConfigError(f"not a {GOLD_SCHEMA} file", where=str(gold_path))
    readings = doc["readings"]
    if len(readings) != len(texts):
        raise ConfigError(f"{len(readings)} gold readings for {len(texts)} descriptions",
                          where=str(gold_path), fix="score the descriptions file it annotates")
    for g, t in zip(readings, texts, strict=True):
        if hashlib.sha256(t.encode("utf-8")).hexdigest() != g["sha256"]:
            raise ConfigError(f"description {g['index']} differs from the annotated text "
                              "(sha256)", where=str(gold_path),
                              fix="re-annotate that description or restore the source file")
    return readings


# --------------------------------------------------------------------------------------------
# Matching helpers
# --------------------------------------------------------------------------------------------
_TRAILING = ("building", "buildings", "parking lot", "car park", "parking area", "parking")


def norm_name(s: str) -> str:
    """A name for matching: case, apostrophes, periods, hyphens, a leading "the" and a trailing
    generic head ("building", "parking lot") do not count."""
    t = s.lower().replace("\u2019", "'")
    t = re.sub(r"'s\b", "s", t)
    t = re.sub(r"[^\w\s]", " ", t)
    t = re.sub(r"\s+", " ", t).strip()
    t = re.sub(r"^the ", "", t)
    changed = True
    while changed:
        changed = False
        for tail in _TRAILING:
            if t.endswith(" " + tail):
                t = t[: -len(tail) - 1].strip()
                changed = True
    return t


def _colour_set(v: str) -> frozenset[str]:
    parts = [p.strip() for p in re.split(r"\band\b|,|/|\+", v) if p.strip()]
    return frozenset(lexicon.canonical_colour(p) or p for p in parts)


def _value_ok(key: str, got: str, want: str | list[str]) -> bool:
    options = want if isinstance(want, list) else [want]
    for w in options:
        if key in _COLOUR_KEYS:
            if _colour_set(got) == _colour_set(w):
                return True
        elif key == "roof_shape":  # "gable" / "gabled" / "pitched": one shape
            if lexicon.canonical_roof_shape(str(got)) == lexicon.canonical_roof_shape(str(w)):
                return True
        elif str(got).lower() == str(w).lower():
            return True
    return False


def _flat_anchors(interp: Interpretation) -> list[Anchor]:
    out: list[Anchor] = []
    for a in interp.anchors:
        out.append(a)
        if a.second is not None:
            out.append(a.second.model_copy(update={"relation": a.second.relation or a.relation}))
    return out


def _anchor_matches(g: dict[str, Any], a: Anchor) -> bool:
    if g["named"]:
        names = {norm_name(g["phrase"]), *(norm_name(x) for x in g.get("aliases", ()))}
        return norm_name(a.phrase) in names
    if a.named:
        return False
    want = g["class"] if isinstance(g["class"], list) else [g["class"]]
    return a.cls in want


def _relation_ok(g: dict[str, Any], a: Anchor) -> bool:
    ok = {g["relation"], *g.get("also", ())}
    if g.get("of") is not None:
        ok.add("near")
    return a.relation in ok


def _restated(golds: Sequence[dict[str, Any]], pairing: Sequence[int | None], a: Anchor) -> bool:
    """A read anchor that is a matched gold anchor again, by a second relation the gold accepts
    for it ("attached to the west side of X": attached_to X and west_of X, where the gold reads
    attached_to, west_of accepted): one place read with two right relations, no extra place."""
    return any(i is not None and not g.get("optional") and _anchor_matches(g, a)
               and _relation_ok(g, a) for g, i in zip(golds, pairing, strict=True))


def match_anchors(golds: Sequence[dict[str, Any]], pred: Sequence[Anchor]) -> list[int | None]:
    """The read anchor each gold anchor is scored against (None: unmatched), chosen to make the
    fewest errors: a matched required anchor saves a miss and an extra, a matched optional one an
    extra, a right relation breaks ties (then the earlier read anchor). Matching each gold anchor
    in turn to its first fit let an optional read anchor take a required gold anchor's place and
    then count the anchor that fitted it as extra. Readings hold a handful of anchors: exact
    search over the used ones, memoised."""
    fits = [[i for i, a in enumerate(pred) if _anchor_matches(g, a)] for g in golds]

    @cache
    def best(k: int, used: int) -> tuple[tuple[int, int], tuple[int | None, ...]]:
        if k == len(golds):
            return (0, 0), ()
        (v, r), rest = best(k + 1, used)
        out = ((v, r), (None, *rest))
        gain = 1 if golds[k].get("optional") else 2
        for i in fits[k]:
            if used >> i & 1:
                continue
            (v2, r2), rest2 = best(k + 1, used | 1 << i)
            cand = ((v2 + gain, r2 + _relation_ok(golds[k], pred[i])), (i, *rest2))
            if cand[0] > out[0]:
                out = cand
        return out

    return list(best(0, 0)[1])


# --------------------------------------------------------------------------------------------
# Scoring one reading
# --------------------------------------------------------------------------------------------
@dataclass
class ReadingScore:
    index: int
    class_ok: bool
    attr_tp: int = 0
    attr_fp: int = 0
    attr_fn: int = 0
    anchor_tp: int = 0
    anchor_fp: int = 0
    anchor_fn: int = 0
    relation_ok: int = 0
    relation_n: int = 0
    superlative_ok: bool = True
    ordinal_tp: int = 0
    ordinal_fp: int = 0
    ordinal_fn: int = 0
    count_ok: bool = True
    errors: list[str] = field(default_factory=list)

    @property
    def whole(self) -> bool:
        return (self.class_ok and not self.attr_fp and not self.attr_fn and not self.anchor_fp
                and not self.anchor_fn and self.relation_ok == self.relation_n
                and self.superlative_ok)


def score_reading(gold: dict[str, Any], interp: Interpretation) -> ReadingScore:
    """Field-level comparison of one reading with its gold (see the gold README for the rules)."""
    gt = gold["target"]
    want_cls = gt["class"] if isinstance(gt["class"], list) else [gt["class"]]
    s = ReadingScore(index=gold["index"], class_ok=interp.target_class in want_cls)
    if not s.class_ok:
        s.errors.append(f"class {interp.target_class} != {gt['class']}")
    # --- attributes ---------------------------------------------------------------------------
    # the keys the README reads but does not score (access, surface, region) neither help
    # nor hurt, wherever the gold states them
    req: dict[str, Any] = {k: v for k, v in gold["attributes"].items() if k in SCORED_ATTRIBUTES}
    opt: dict[str, Any] = dict(gold.get("optional_attributes", {}))
    vehicle = "vehicle" in want_cls
    got = {k: v for k, v in interp.attributes.items() if k in SCORED_ATTRIBUTES}
    if not vehicle and "roof_colour" in got and "roof_colour" not in req and "colour" in req \
            and "colour" not in got:
        got["colour"] = got.pop("roof_colour")  # from above, a building's colour is its roof's
    matched: set[str] = set()
    for k, v in got.items():
        if k in req and _value_ok(k, v, req[k]):
            s.attr_tp += 1
            matched.add(k)
        elif k in opt and _value_ok(k, v, opt[k]):
            continue
        else:
            s.attr_fp += 1
            s.errors.append(f"attribute {k}={v}" + (f" (gold {req[k]})" if k in req else ""))
    for k in req:
        if k not in matched:
            s.attr_fn += 1
            if k not in got:
                s.errors.append(f"missing attribute {k}={req[k]}")
    # --- anchors ------------------------------------------------------------------------------
    pred = _flat_anchors(interp)
    golds = sorted(gold["anchors"], key=lambda g: bool(g.get("optional")))  # required first
    pairing = match_anchors(golds, pred)
    used = {i for i in pairing if i is not None}
    for g, i in zip(golds, pairing, strict=True):
        if i is None:
            if not g.get("optional"):
                s.anchor_fn += 1
                s.errors.append(f"missing anchor {g['phrase']!r} ({g['relation']})")
            continue
        if g.get("optional"):
            continue
        s.anchor_tp += 1
        s.relation_n += 1
        if _relation_ok(g, pred[i]):
            s.relation_ok += 1
        else:
            s.errors.append(f"relation of {g['phrase']!r}: {pred[i].relation} "
                            f"(gold {g['relation']})")
    for i, a in enumerate(pred):
        if i not in used and not _restated(golds, pairing, a):
            s.anchor_fp += 1
            s.errors.append(f"extra anchor {a.phrase!r} ({a.relation})")
    # --- superlative, ordinals, count -----------------------------------------------------------
    gsup = gold.get("superlative")
    psup = interp.superlative
    s.superlative_ok = (gsup is None and psup is None) or (
        gsup is not None and psup is not None and psup.kind == gsup["kind"])
    if not s.superlative_ok:
        s.errors.append(f"superlative {psup.kind if psup else None} "
                        f"(gold {gsup['kind'] if gsup else None})")
    gords = [(o["n"], o.get("side")) for o in gold.get("ordinals", ())]
    for o in interp.ordinals:
        hit = next((k for k, (n, side) in enumerate(gords)
                    if n == o.n and (side is None or side == o.side)), None)
        if hit is None:
            s.ordinal_fp += 1
        else:
            s.ordinal_tp += 1
            gords.pop(hit)
    s.ordinal_fn = len(gords)
    s.count_ok = interp.count == gt.get("count", 1) or (gt.get("count", 1) > 1 and interp.count > 1)
    return s


# --------------------------------------------------------------------------------------------
# Aggregates
# --------------------------------------------------------------------------------------------
def _ratio(a: int, b: int) -> float | None:
    return round(a / b, 3) if b else None


def summarise(scores: Sequence[ReadingScore]) -> dict[str, Any]:
    n = len(scores)
    tot = {f: sum(getattr(s, f) for s in scores) for f in (
        "attr_tp", "attr_fp", "attr_fn", "anchor_tp", "anchor_fp", "anchor_fn", "relation_ok",
        "relation_n", "ordinal_tp", "ordinal_fp", "ordinal_fn")}
    return {
        "n": n,
        "target_class": _ratio(sum(s.class_ok for s in scores), n),
        "attribute_precision": _ratio(tot["attr_tp"], tot["attr_tp"] + tot["attr_fp"]),
        "attribute_recall": _ratio(tot["attr_tp"], tot["attr_tp"] + tot["attr_fn"]),
        "anchor_precision": _ratio(tot["anchor_tp"], tot["anchor_tp"] + tot["anchor_fp"]),
        "anchor_recall": _ratio(tot["anchor_tp"], tot["anchor_tp"] + tot["anchor_fn"]),
        "relation_accuracy": _ratio(tot["relation_ok"], tot["relation_n"]),
        "superlative_accuracy": _ratio(sum(s.superlative_ok for s in scores), n),
        "ordinal_precision": _ratio(tot["ordinal_tp"], tot["ordinal_tp"] + tot["ordinal_fp"]),
        "ordinal_recall": _ratio(tot["ordinal_tp"], tot["ordinal_tp"] + tot["ordinal_fn"]),
        "count_accuracy": _ratio(sum(s.count_ok for s in scores), n),
        "whole_reading": _ratio(sum(s.whole for s in scores), n),
    }


def failure_classes(scores: Sequence[ReadingScore]) -> dict[str, int]:
    """How many readings fail for each kind of error (a reading may count in several), most
    first and ties by name, so the line does not change with the hash seed."""
    from collections import Counter

    c: Counter[str] = Counter()
    for s in scores:
        kinds = set()
        for e in s.errors:
            kinds.add(e.split(" ")[0] if not e.startswith("missing") else " ".join(e.split()[:2]))
        if s.relation_ok < s.relation_n:
            kinds.add("relation")
        c.update(kinds)
    return dict(sorted(c.items(), key=lambda kv: (-kv[1], kv[0])))


# --------------------------------------------------------------------------------------------
# The keyword baseline: a bag of words, no structure
# --------------------------------------------------------------------------------------------
_NAME_RUN = re.compile(r"(?<![.!?]\s)(?<!^)\b((?:[A-Z][\w'\-]*\s+){0,3}[A-Z][\w'\-]*)")


def keyword_reading(text: str) -> Interpretation:
    """First object noun = class, first colour word = colour, every capitalised run not at a
    sentence start = a named anchor 'near'. What a reader without structure gets."""
    from worlds_flow.agents.heuristic_interpret import _object_word

    words = re.findall(r"[\w'\-]+", text.lower())
    cls = sub = None
    for w in words:
        ow = _object_word(w)
        if ow is not None:
            cls, sub = ow
            break
    attrs: dict[str, str] = {}
    for w in words:
        c = lexicon.canonical_colour(w)
        if c is not None:
            attrs["colour" if cls in (None, "vehicle") else "roof_colour"] = c
            break
    anchors = tuple(Anchor(phrase=m.group(1), relation="near", named=True)
                    for m in _NAME_RUN.finditer(text))
    return Interpretation(target=text[:60] or "?", target_class=cls, target_subtype=sub,
                          attributes=attrs, anchors=anchors, in_prior=cls != "vehicle")


def score_reader(reader: Reader, texts: Sequence[str], gold: Sequence[dict[str, Any]]
                 ) -> tuple[list[ReadingScore], int]:
    """Scores of one reader over all texts; a reader that raises scores as a wrong, empty reading
    and is counted as a crash."""
    out: list[ReadingScore] = []
    crashes = 0
    for t, g in zip(texts, gold, strict=True):
        try:
            interp = reader(t)
        except Exception as e:  # the bench counts crashes instead of dying on one
            crashes += 1
            interp = Interpretation(target="?")
            s = score_reading(g, interp)
            s.errors.insert(0, f"CRASH {type(e).__name__}")
            out.append(s)
            continue
        out.append(score_reading(g, interp))
    return out, crashes


def heuristic_reading(text: str) -> Interpretation:
    """The heuristic Interpret's reading, with each anchor's ``named`` / ``cls`` from its parse
    (older interpreters kept them only there)."""
    from worlds_flow.agents.heuristic_interpret import interpret

    interp, p = interpret(text)
    if len(interp.anchors) == len(p.anchors) and not any(a.named or a.cls for a in interp.anchors):
        interp = interp.model_copy(update={"anchors": tuple(
            a.model_copy(update={"named": pa.named, "cls": pa.head_class})
            for a, pa in zip(interp.anchors, p.anchors, strict=True))})
    return interp


def llm_reader(cfg: Any, probe: str, *, chat_model_obj: Any = None) -> Reader:
    """The llm backend's Interpret step as a reader (on the demo map's graph, which the step only
    uses to check ids). One probe call first, so an unreachable server is one clear error rather
    than 106 slow failures."""
    from worlds_flow.agents.interpreters import LLMInterpreter
    from worlds_flow.sws import StructuredWorldState, load_prior

    sws = StructuredWorldState(load_prior("demo"))
    llm = LLMInterpreter(cfg, chat_model_obj=chat_model_obj)
    llm.interpret(probe, sws, reasoner_id="bench", seed=0)  # raises WorldsError when it cannot

    def read(text: str) -> Interpretation:
        return llm.interpret(text, sws, reasoner_id="bench", seed=0)[0]

    return read
