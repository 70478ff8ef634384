"""A place said again is the anchor already read: one anchor per object, however often (or
however misspelt) the description names it, its first stated relation standing; a bare "the
road" beside a named road is that road, and "both streets" names the two said before.
`heuristic_interpret` merges `Structure.anchors` with these rules before it converts them."""

from __future__ import annotations

import re
from dataclasses import replace

from worlds_flow.agents.reading import vocab as V
from worlds_flow.agents.reading.generics import Mention
from worlds_flow.agents.reading.name_heads import ROAD_HEADS
from worlds_flow.agents.reading.sentence import Found


def phrase_key(phrase: str) -> str:
    """What two mentions of one name share: no case, possessive, punctuation, leading "the" or
    trailing "building(s)" / "side"."""
    t = re.sub(r"'s\b", "s", phrase.lower())
    t = re.sub(r"[^\w\s]", " ", t)
    t = re.sub(r"^\s*the\s+", "", re.sub(r"\s+", " ", t)).strip()
    return re.sub(r"\s+(building|buildings|side)$", "", t)


def _near_same(a: str, b: str) -> bool:
    """Two spellings of one name: equal, one a word-prefix of the other, or one typo apart."""
    if a == b:
        return True
    long, short = (a, b) if len(a) > len(b) else (b, a)
    if long.startswith(short + " ") and long[len(short) + 1:] in ROAD_HEADS | {"side"}:
        return True  # "Pentlands Close" / "Pentlands Close Road"
    if min(len(a), len(b)) < 6 or abs(len(a) - len(b)) > 1:
        return False
    # edit distance <= 1
    if len(a) == len(b):
        return sum(x != y for x, y in zip(a, b, strict=True)) <= 1
    s, t = (a, b) if len(a) < len(b) else (b, a)
    return any(s == t[:i] + t[i + 1:] for i in range(len(t)))


# A street's own edges: "half on the pavement on Grange Road" is on that road
_ROAD_EDGES = ("pavement", "sidewalk")


def _the_road(m: Mention) -> bool:
    """A bare "the road" / "the street" / "the pavement": the description's named road (or its
    edge), when it has one."""
    return m.kind == "generic" and m.det == "the" and not m.mods and m.head in (
        "road", "street", *_ROAD_EDGES)


# The ways a parked vehicle stands on when it is on the pavement (Australian and Irish English:
# "pulled up on the footpath", "parked up on the path")
_FOOTWAYS = ("footpath", "path")


def _stood_on(m: Mention, f: Found) -> bool:
    return m.kind == "generic" and m.det == "the" and not m.mods and m.head in _FOOTWAYS and \
        f.relation == "along"


def dedupe(found: list[Found], vehicle: bool = False) -> list[Found]:
    """One anchor per object: a name mentioned again (or misspelt: "Botolph Laine") is the same
    anchor, and its first stated relation stands; a frame or bare mention gives way to a stated
    one. A refinement ("on its east side") is kept beside the relation it refines. A ``vehicle``
    target on "the footpath" beside another place is on the pavement there, as on "the
    sidewalk"."""
    out: list[Found] = []

    def same(m: Mention, g: Found) -> bool:
        for x in (g.mention, g.second):
            if x is None:
                continue
            if x is m or m.named and x.named and _near_same(phrase_key(m.phrase),
                                                            phrase_key(x.phrase)):
                return True
        return False

    named_road = any(f.mention.named and f.mention.cls == "road" for f in found)
    placed = any(not _the_road(f.mention) and not (vehicle and _stood_on(f.mention, f))
                 for f in found)
    for f in found:
        m = f.mention
        if named_road and _the_road(m):
            continue  # "on the left side of the road ... on Station Road": that road, named
        if placed and (_the_road(m) and m.head in _ROAD_EDGES or vehicle and _stood_on(m, f)):
            continue  # "parked on the sidewalk across from X": where on the street it stands
        if f.refine:
            out.append(f)
            continue
        clash = next((i for i, g in enumerate(out) if not g.refine and same(m, g)), None)
        if clash is not None and f.second is not None and not same(f.second, out[clash]):
            clash = None  # "at Alder and Birch, between Birch St and Cedar St": a new pair
        if clash is None and not m.named:
            clash = next((i for i, g in enumerate(out) if not g.mention.named and not g.refine
                          and g.mention.cls == m.cls and (g.relation == f.relation or f.weak)),
                         None)
        if clash is None:
            out.append(f)
        elif out[clash].weak and not f.weak or _refines_near(out[clash], f):
            out[clash] = f
    return out


def both_named(found: list[Found]) -> list[Found]:
    """"Coming down Oak Street, stop where West 8th Avenue comes in: the small church near both
    streets": "both <class nouns>" names the two places of that class said before, no third
    object; what it says of the target holds of each of them (near each street, not along the
    way one came down)."""
    for f in found:
        m = f.mention
        if m.named or not m.plural or "both" not in (m.det, *m.mods) or m.cls is None:
            continue
        named = [g for g in found if g.mention.named and g.mention.cls == m.cls and not g.refine]
        if len(named) != 2:
            continue
        return [replace(g, relation=f.relation) if any(g is x for x in named) else g
                for g in found if g is not f]
    return found


def _refines_near(kept: Found, later: Found) -> bool:
    """A compass side said later of an anchor first only "near" ("Coming up from X, ... north
    of X"): the side is the stated relation, "near" only its vaguest reading."""
    rel = later.relation
    return kept.relation == "near" and not later.weak and later.second is None and \
        rel.endswith("_of") and rel[:-3] in V.DIRECTIONS
