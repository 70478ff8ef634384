"""A class noun said before an anchor's own noun names the place the anchor belongs to ("the
cathedral steps", "the station car park", "the church garden"): the steps of, or beside, a
cathedral, not any steps on the map. The reading keeps one anchor, the phrase (as the golds
do: "church hall", "the school gate"); grounding keeps the anchor's objects that lie by an
object of the modifier's class, all of them where none does."""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING

from shapely.strtree import STRtree

from worlds_flow.agents.reading.words import object_word
from worlds_flow.tools.sws import find_objects

if TYPE_CHECKING:
    from worlds_flow.agents.heuristic_interpret import ParsedAnchor
    from worlds_flow.sws.model import WorldObject
    from worlds_flow.sws.state import StructuredWorldState

BELONGS_M = 30.0  # the steps of a church: on its plot, at its door
_CAP = 2000


def owner_class(a: ParsedAnchor) -> tuple[str, str | None] | None:
    """The class (and kind) of a class noun before the anchor's head ("cathedral" of "the
    cathedral steps"), or None: a vehicle word ("car" of "car park") is part of the head, and
    a noun of the anchor's own class only says its kind ("the rose garden")."""
    words = a.phrase.lower().split()
    if a.named or a.head_class is None or len(words) < 2:
        return None
    for w in words[:-1]:
        said = object_word(w)
        if said is None or said[0] in ("vehicle", a.head_class):
            continue
        return said
    return None


def beside_owner(sws: StructuredWorldState, a: ParsedAnchor, objs: Sequence[WorldObject],
                 turns: list[int]) -> list[WorldObject]:
    """Of the anchor's objects, those within `BELONGS_M` of an object of the class its words
    say it belongs to (`owner_class`); every one when none is, or no such class is said."""
    said = owner_class(a)
    if said is None or not objs:
        return list(objs)
    turns[0] += 1
    owners = [o for o, _s in find_objects(sws, cls=said[0], subtype=said[1], limit=_CAP)]
    if not owners:
        return list(objs)
    tree = STRtree([o.footprint for o in owners])
    hits = tree.query([o.footprint for o in objs], predicate="dwithin", distance=BELONGS_M)
    near = set(hits[0].tolist())
    kept = [o for i, o in enumerate(objs) if i in near]
    return kept or list(objs)
