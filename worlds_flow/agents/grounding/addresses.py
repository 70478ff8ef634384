"""A street number as a map fact (issue 11): "Number 9 on X" is the object whose addr:housenumber
holds 9 and whose addr:street (where mapped) is the street the words put it on. The map seldom
numbers every house, so a candidate with no number mapped is left open; one numbered otherwise,
or on another street, is not the target. The object so addressed joins the candidates whatever
its class ("Number 9 on X": the number, not the class noun, says which)."""

from __future__ import annotations

import re

from worlds_flow.agents.reading.streets import HOUSE_NUMBER_WORDS
from worlds_flow.records import Interpretation
from worlds_flow.sws.model import WorldObject
from worlds_flow.sws.names import normalize_name
from worlds_flow.sws.state import StructuredWorldState

# A number the map leaves open: neither met nor failed (`facts.UNKNOWN_FACT`)
NUMBER_OPEN = 0.35
_RANGE = re.compile(r"(\d+)\s*[-–]\s*(\d+)")
_NUMBER = re.compile(r"\d+[a-z]?")


def mapped_numbers(value: str) -> set[str]:
    """The street numbers one addr:housenumber holds: "9", "9;11", "9, 11", "7-11" (a range
    spans its numbers), lower case ("9a")."""
    out: set[str] = set()
    for part in re.split(r"[;,]", value):
        p = part.strip().lower()
        r = _RANGE.fullmatch(p)
        if r is not None and int(r.group(2)) - int(r.group(1)) <= 50:
            out.update(str(n) for n in range(int(r.group(1)), int(r.group(2)) + 1))
        elif p:
            out.add(p)
    return out


def stated_streets(grounded) -> set[str]:
    """The normalised names of the named streets the words put the target on (its address's
    street, when the map gives one)."""
    return {normalize_name(o.name) for a, objs in grounded if a.named for o in objs
            if o.cls == "road" and o.name}


def address_fact(o: WorldObject, number: str, streets: set[str]) -> tuple[float, str]:
    """1 when the object's address is the number (on a stated street, where its address names
    one), 0 when it is another, NUMBER_OPEN when the map gives it no number."""
    have = o.names.get("addr:housenumber")
    if not have:
        return NUMBER_OPEN, f"no street number mapped ({number} asked)"
    if number.lower() not in mapped_numbers(have):
        return 0.0, f"its street number is {have} ({number} asked)"
    street = o.names.get("addr:street")
    if street and streets and normalize_name(street) not in streets:
        return 0.0, f"number {have} of {street}, another street"
    return 1.0, f"its address is number {have}" + (f" {street}" if street else "")


def street_address_fact(o: WorldObject, street: str, grounded) -> tuple[float, str]:
    """"with a Max-Joseph-Str. address": 1 when the object's addr:street is that street (its
    phrase, or the name of a road the phrase resolved to), 0 when it is another street,
    NUMBER_OPEN when the map gives it no street address (standing by the street is not having
    an address on it)."""
    want = {normalize_name(street)} | {normalize_name(x.name) for a, objs in grounded
                                       if a.named and a.phrase == street for x in objs
                                       if x.cls == "road" and x.name}
    have = o.names.get("addr:street")
    if not have:
        return NUMBER_OPEN, f"no street address mapped ({street} asked)"
    if normalize_name(have) not in want:
        return 0.0, f"its address is on {have} ({street} asked)"
    return 1.0, f"its address is on {have}"


def addressed(sws: StructuredWorldState, interp: Interpretation, grounded,
              turns: list[int]) -> list[WorldObject]:
    """The objects at the stated address (its number on a stated street), whatever their class:
    they join the target's candidates."""
    number = interp.attributes.get("address")
    return at_number(sws, number, stated_streets(grounded), turns) if number else []


def address_anchor(sws: StructuredWorldState, phrase: str, grounded,
                   turns: list[int]) -> list[WorldObject]:
    """The object an anchor that is a street number stands for ("the garage beside number 5
    on X": the one numbered 5 on X), on the named streets of ``grounded``; none where the
    phrase is no street number or nothing is mapped at it (the nearest buildings decide)."""
    words = phrase.lower().split()
    if len(words) != 2 or words[0] not in HOUSE_NUMBER_WORDS or \
            not _NUMBER.fullmatch(words[1]):
        return []
    return at_number(sws, words[1], stated_streets(grounded), turns)


def at_number(sws: StructuredWorldState, number: str, streets: set[str],
              turns: list[int]) -> list[WorldObject]:
    """The objects whose address is ``number`` on one of ``streets``."""
    if not streets:
        return []
    turns[0] += 1
    return [o for o in sws.objects() if o.names.get("addr:housenumber")
            and address_fact(o, number, streets)[0] >= 1.0
            and normalize_name(o.names.get("addr:street", "")) in streets]
