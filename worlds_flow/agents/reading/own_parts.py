"""A thing the target is said to have, placed in a part of the target's own ("the garden ...,
with a round fishpond in the middle of its lawn", "the yard with a skip at the end of its
drive"): the thing and the part are the target's own detail (context), no place the target
stands by (heldout34 #7's benches, heldout35 #17's lawn). Read as any relation, "its lawn" was an
anchor the target lay inside. "the lawn" says the same where the target is an area or a building
that holds such ground ("the park with a bandstand in the middle of the lawn", "the house with
a trampoline at the end of the garden"); a fountain or a bench holds none, so "the fountain
with a bench in the middle of the lawn" still stands in the lawn."""

from __future__ import annotations

from worlds_flow.agents.reading.generics import Mention
from worlds_flow.agents.reading.relations import RelOcc
from worlds_flow.agents.reading.sentence import SentenceParse

# Targets that hold ground of their own, and the ground they hold (a lawn, a garden, a pond)
_HOLDERS = frozenset({"park", "grass", "school", "plaza", "landuse", "building",
                      "place_of_worship", "pitch"})
_HELD_GROUND = frozenset({"grass", "park", "water"})
# A built target's own parts: what "with" gives is then no thing standing in the ground ("the
# shed with a red roof at the bottom of the garden"), so the place after it places the target
_BUILT_PARTS = frozenset({"roof", "roofs", "wall", "walls", "door", "doors", "window", "windows",
                          "chimney", "porch", "facade", "trim"})


def placed_in_its_own_part(sp: SentenceParse, r: RelOcc, obj: Mention,
                           target: Mention | None) -> bool:
    """``r`` places what a "with" phrase of the target gives it against ``obj``, a part of the
    target's own ("its lawn", or "the lawn" of a target holding ground): the target said before
    the "with" in this sentence, and no punctuation nor other relation between the "with" and
    ``r``."""
    if target is None or obj.kind != "generic" or not any(m is target for m in sp.mentions):
        return False
    if obj.det != "its" and not (obj.det == "the" and target.cls in _HOLDERS
                                 and obj.cls in _HELD_GROUND):
        return False
    having = [w for w in sp.relations if w.relation == "with" and w.end <= r.start]
    if not having:
        return False
    w = having[-1]
    if any(sp.toks[k].low in _BUILT_PARTS for k in range(w.end, r.start)):
        return False
    return target.end <= w.start and not any(
        sp.toks[k].punct for k in range(w.end, r.start)) and not any(
        o is not r and w.end <= o.start < r.start for o in sp.relations)
