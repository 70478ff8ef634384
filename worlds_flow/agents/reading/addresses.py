"""A street number the words give the target (issue 11): "Number 9 on X. It's the multi-storey
car park there", "No. 12 X Street", "the car park at number 9 on X". The number and its street
are a map fact (addr:housenumber, addr:street) of the object at that address, whatever its
class: the address stands for the target ("Number 9" is no class of its own, so the class a
later "it's the car park" gives is the target's), and the street after it is the one it stands
along."""

from __future__ import annotations

import re
from dataclasses import replace

from worlds_flow.agents.reading.generics import Mention
from worlds_flow.agents.reading.name_heads import ROAD_HEADS
from worlds_flow.agents.reading.sentence import Found, Structure
from worlds_flow.agents.reading.streets import HOUSE_NUMBER_WORDS, is_street_name

_NUMBER = re.compile(r"\d+[a-z]?")


def is_address(m: Mention | None) -> bool:
    """A mention that is only a street number ("Number 9", "No. 12"): `streets.house_number_at`."""
    return m is not None and m.kind == "generic" and m.head in HOUSE_NUMBER_WORDS


def _number_of(m: Mention) -> str:
    return m.phrase.split()[-1].lower()


def address_class(t: Mention, copula: list[Mention]) -> Mention | None:
    """What an address target is, as a later copula says it ("Number 9 on X. It's the car
    park there"): the first copula mention of a map class, else None."""
    if not is_address(t):
        return None
    return next((m for m in copula if m.kind == "generic" and m.cls not in (None, "vehicle")),
                None)


def target_address(st: Structure, t: Mention, found: list[Found]) -> str | None:
    """The street number of the target: its own mention is the address ("Number 9 on X"), or
    the target stands "at" one ("the car park at number 9 on X": that anchor is the target's
    address, dropped from ``found`` in place). A street named right after the address ("No. 12
    X Street") is the street it stands along (its relation set so in ``found``)."""
    sp = st.sentences[st.target_sent] if 0 <= st.target_sent < len(st.sentences) else None
    if sp is None:
        return None
    numbered = _street_then_number(found)
    if numbered is not None:
        return numbered
    addr = t if is_address(t) and any(m is t for m in sp.mentions) else None
    if addr is None:
        at = next((f for f in found if is_address(f.mention) and f.relation == "near"
                   and any(m is f.mention for m in sp.mentions)
                   and f.mention.start >= 1 and sp.toks[f.mention.start - 1].low == "at"
                   and f.mention.start - 1 == t.end), None)
        if at is None:
            return None
        found.remove(at)
        addr = at.mention
    for f in found:
        m = f.mention
        if m.named and f.relation == "near" and m.start == addr.end and \
                any(x is m for x in sp.mentions) and m.cls == "road":
            f.relation = "along"  # "No. 12 X Street": the street it stands on
    return _number_of(addr)


def heading_address(st: Structure, found: list[Found]) -> tuple[str, str] | None:
    """"Alphamarkt 3: four storeys of offices, ...": a name and a street number heading the
    target's sentence before a colon is the target's own address, whatever the words of the
    name (a market or a square gives houses their addresses as a street does): its number and
    its street's phrase, the anchor dropped from ``found`` in place (the target is at it, not
    near it); else None."""
    sp = st.sentences[st.target_sent] if 0 <= st.target_sent < len(st.sentences) else None
    if sp is None:
        return None
    for f in found:
        m = f.mention
        words = m.phrase.split()
        if m.named and m.start == 0 and m.end < len(sp.toks) and sp.toks[m.end].low == ":" \
                and len(words) >= 2 and _NUMBER.fullmatch(words[-1].lower()) \
                and any(x is m for x in sp.mentions):
            found.remove(f)
            return words[-1].lower(), " ".join(words[:-1])
    return None


def _street_then_number(found: list[Found]) -> str | None:
    """"the car park at Hochbrückenstraße 9", "Elm Road 12, the cafe": a street name with its
    number after it, where the target is (near or along it), is the target's address; the
    anchor becomes the street alone, along which it stands (replaced in ``found``). Only a
    name whose words before the number say it is a street ("Platform 9" is no address)."""
    for k, f in enumerate(found):
        m = f.mention
        words = m.phrase.split()
        if not m.named or f.relation not in ("near", "along") or len(words) < 2 or \
                not _NUMBER.fullmatch(words[-1].lower()):
            continue
        street = [w.lower() for w in words[:-1]]
        if not (is_street_name(street) or street[-1].rstrip(".") in ROAD_HEADS):
            continue
        found[k] = replace(f, relation="along", mention=replace(
            m, end=m.end - 1, phrase=" ".join(words[:-1]), cls="road", subtype=None))
        return words[-1].lower()
    return None


_CLAUSE_ENDS = {".", "!", "?", ";"}


def afterthought_number(clauses: list[list[str]]) -> str | None:
    """"The one right by the theatre, number 38.": a street number set off at the end of a
    clause about the target, with nothing after it, is the target's own (the number of a
    place it is by would be said with that place: "by number 38")."""
    for words in clauses:
        for i, w in enumerate(words[:-2]):
            if w == "," and words[i + 1] in HOUSE_NUMBER_WORDS and \
                    _NUMBER.fullmatch(words[i + 2]) and (
                        i + 3 == len(words) or words[i + 3] in _CLAUSE_ENDS):
                return words[i + 2]
    return None


# The side of its house a plot is on ("the front garden", "the back yard")
_PLOT_SIDES = {"front": "in_front_of", "back": "behind", "rear": "behind"}
_ITEM_ENDS = {";", ","}


def house_of_the_plot(st: Structure, t: Mention, found: list[Found]) -> Found | None:
    """"Front garden; big hedge all round it; number 31 X Road": in a list of facts, an item that
    is only a street number (its street perhaps after it) names the house whose plot the sought
    garden is, when the target is no building (a building's own number is its address): the
    target lies in front of that house (a front garden), behind it (a back one), else by it."""
    sp = st.sentences[st.target_sent] if 0 <= st.target_sent < len(st.sentences) else None
    if sp is None or t.cls in (None, "vehicle", "building", "place_of_worship", "school", "shop"):
        return None
    toks = sp.toks
    for m in sp.mentions:
        if not is_address(m) or m.start <= t.end or toks[m.start - 1].low not in _ITEM_ENDS or \
                any(f.mention is m for f in found):
            continue
        end = next((x.end for x in sp.mentions if x.start == m.end and x.cls == "road"), m.end)
        if end < len(toks) and toks[end].low not in _ITEM_ENDS | {"."}:
            continue  # "..., number 31 is next door": a clause of its own, not an item
        before = [x.low for x in toks[max(0, t.start - 1):t.start]]
        side = next((_PLOT_SIDES[w] for w in (*t.mods, *before) if w in _PLOT_SIDES), "near")
        return Found(m, side)
    return None
