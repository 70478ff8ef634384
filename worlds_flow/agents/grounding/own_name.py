"""The target's own name: the one the reading gives it, a name the description opens with, or
the name of the place it is at that the map gives it too. Split from `anchors` (which resolves
every named anchor) because it decides which named object is the target itself."""

from __future__ import annotations

import random
import re
from collections.abc import Sequence
from dataclasses import replace

from worlds_flow.agents.grounding.anchors import named_ties, resolve_named, said_kind
from worlds_flow.agents.grounding.kinds import of_kind
from worlds_flow.agents.grounding.names import own_names
from worlds_flow.agents.grounding.parts import LINE_CLASSES
from worlds_flow.agents.heuristic_interpret import Parse, ParsedAnchor
from worlds_flow.agents.reading.words import object_word
from worlds_flow.records import Interpretation
from worlds_flow.sws.model import WorldObject
from worlds_flow.sws.names import normalize_name
from worlds_flow.sws.state import StructuredWorldState

# How descriptions open before naming their target ("Find the X, ...", "Go to X, the square ...",
# "X on Y Street"): a proper name there is the sought object itself, not an anchor.
OPENERS = frozenset({
    "", "the", "find", "find the", "go to", "go to the", "locate", "locate the", "fly to",
    "fly to the", "head to", "head to the", "this is", "this is the", "it is", "it is the",
    "please find", "please find the", "please locate", "please locate the", "look for",
    "look for the", "search for", "search for the", "we want", "we want the",
})


def own_name(sws: StructuredWorldState, interp: Interpretation, parse: Parse,
             instruction: str, anchor_objects: dict[str, list[WorldObject]],
             rng: random.Random, turns: list[int],
             ) -> tuple[ParsedAnchor | None, list[WorldObject], bool]:
    """The target's own name and the objects it resolves to: the reading's ``target_name``
    (matched like any named anchor), else a name the description opens with, else the name
    of the place it is at that the map gives it too (`named_at_its_place`; the third value
    says so: that name's anchor stays the place)."""
    if interp.target_name:
        want = normalize_name(interp.target_name)
        kind = interp.target_class
        same = next((a for a in parse.anchors if a.named and normalize_name(a.phrase) == want),
                    None) or _with_class_word(parse, want, anchor_objects, interp)
        a = same or ParsedAnchor(phrase=interp.target_name, relation="near", named=True)
        objs = anchor_objects.get(a.phrase, []) if same is not None else []
        if kind is not None and not (objs and of_kind(objs[0], kind, interp.target_subtype)):
            # The name is the target's: of the objects so named, the one of the class sought
            # ("Orchard Gardens, the garden ...": the garden, not the grass patch of that name
            # in it; the name's own head word, "Gardens", reads as a street).
            typed = resolve_named(sws, replace(a, head_class=kind), rng, turns)
            if typed and typed[0].is_a(kind):
                return a, typed, False
        if objs:
            return a, objs, False
        objs = resolve_named(sws, a, rng, turns)
        if objs:
            return a, objs, False
    own = named_target(instruction, parse.anchors) if instruction else None
    if own is not None and anchor_objects.get(own.phrase):
        return own, anchor_objects[own.phrase], False
    at, objs = named_at_its_place(sws, interp, parse, instruction, anchor_objects, turns)
    return at, objs, at is not None


# Words that say only where a thing is ("at X", "in X", "on X"): they would say the same of a
# thing the map names after its place.
PLACE_WORDS = frozenset({"at", "in", "on", "inside", "within"})


def named_at_its_place(sws: StructuredWorldState, interp: Interpretation, parse: Parse,
                       instruction: str, anchor_objects: dict[str, list[WorldObject]],
                       turns: list[int]) -> tuple[ParsedAnchor | None, list[WorldObject]]:
    """"drinking water fountain at Carter Lane Gardens": the map may give the place's name to
    the object itself (a drinking_water point named Carter Lane Gardens) as well as to the
    place around it (the garden). An object of the kind sought that carries the place's exact
    name, while the place so named is of another kind, is the target named so; otherwise the
    name is the place. Not a place itself of the kind sought: it holds the others ("the garden
    at Lincoln's Inn", "the playground inside X park"), nor an object the name stands for as
    well as for the place (one of its ties: the Inn's park named as the Inn, which the seed
    may pick as the place), nor a place the words call a thing of that kind, nor one that holds
    another thing of that kind (`_holds_its_kind`); only after a
    word of place (`PLACE_WORDS`): "near X", "next to X" say X is another
    object. (None, []) when no such object is mapped."""
    kind = interp.target_class
    if kind is None:
        return None, []
    for a in parse.anchors:
        if not a.named or a.second is not None or a.head_class == kind or \
                not _after_place_word(instruction, a.phrase):
            continue  # ("the chapel in St Paul's Cathedral": a place of the class is another)
        place = anchor_objects.get(a.phrase, [])
        want = normalize_name(a.phrase)
        sought = replace(a, head_class=kind, head_subtype=interp.target_subtype)
        if not place or said_kind(place[0], sought):
            continue
        places = {o.id for o in named_ties(sws, a, turns)[0]}
        tied, _hits = named_ties(sws, sought, turns)
        objs = [o for o in tied if said_kind(o, sought) and o.cls not in LINE_CLASSES
                and o.id not in places and any(n == want for n, _w in own_names(o))
                and not _holds_its_kind(sws, o, sought)]
        if objs:
            return a, objs
    return None, []


def _holds_its_kind(sws: StructuredWorldState, o: WorldObject, sought: ParsedAnchor) -> bool:
    """"Fourteen storeys on Canada Place: the block with the hotel in it": a building named
    after the place that holds another building (the complex around its tower) is that place,
    not the one sought at it; the things of the kind within it are. From the prior's
    containment relation (a point holds nothing)."""
    if sws.prior.index_of(o.id) is None:
        return False
    return any(said_kind(sws.get(i), sought) for i in sws.prior.related(o.id, "contains")
               if i != o.id)


def _after_place_word(instruction: str, phrase: str) -> bool:
    """The phrase is said right after a word of place ("at the X", "in X")."""
    m = re.search(r"\b(\w+)\s+(?:the\s+)?" + re.escape(phrase.lower()), instruction.lower())
    return m is not None and m.group(1) in PLACE_WORDS


def _with_class_word(parse: Parse, want: str, anchor_objects: dict[str, list[WorldObject]],
                     interp: Interpretation) -> ParsedAnchor | None:
    """The named anchor that is the target's name with its class word ("Kaisaniemi park" for
    the name "Kaisaniemi" the reading kept), when its object is of the kind sought: the name as
    written found the place (the map's "Kaisaniemi Park"), where the bare word may be the exact
    name of other things (the district, its metro station)."""
    for a in parse.anchors:
        words = normalize_name(a.phrase).split()
        objs = anchor_objects.get(a.phrase, [])
        if a.named and len(words) > 1 and " ".join(words[:-1]) == want and \
                object_word(words[-1]) is not None and objs and interp.target_class and \
                of_kind(objs[0], interp.target_class, interp.target_subtype):
            return a
    return None


def named_target(instruction: str, anchors: Sequence[ParsedAnchor]) -> ParsedAnchor | None:
    """The named anchor the description opens with ("Lasipalatsi on Postikatu", "Find the
    Erzbischöfliche Finanzkammer, a six-storey building ..."): the target's own name. Not a
    name the reading places the target inside ("The X has two towers. Go to the north one."):
    what holds the target is another object."""
    low = instruction.lower()
    best: tuple[int, ParsedAnchor] | None = None
    for a in anchors:
        if not a.named or a.relation == "inside":
            continue
        i = low.find(a.phrase.lower())
        if i < 0:
            continue
        prefix = " ".join("".join(c if c.isalpha() else " " for c in low[:i]).split())
        if prefix in OPENERS and (best is None or i < best[0]):
            best = (i, a)
    return best[1] if best else None
