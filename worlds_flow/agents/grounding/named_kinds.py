"""Whether the object a description names is its target, by kind: the words may call it by
another class than the map's (a sports centre for "the swimming hall", a museum's building for
"the museum"), or the class read may be only the head word of its name ("Pigeon Park")."""

from __future__ import annotations

import re

from worlds_flow.agents.grounding.kinds import used_as
from worlds_flow.agents.grounding.names import class_word_swapped, numbered_as, own_names
from worlds_flow.agents.grounding.pools import BASIN_KINDS, BASIN_MAX_M2
from worlds_flow.agents.heuristic_interpret import ParsedAnchor
from worlds_flow.agents.reading.words import object_word
from worlds_flow.records import Interpretation
from worlds_flow.sws.model import WorldObject
from worlds_flow.sws.names import normalize_name


def same_kind(interp: Interpretation, lead: WorldObject) -> bool:
    """The named object is of the very kind the words name, mapped under another class ("a
    sports centre, Sport Clube X": leisure=sports_centre, a pitch, where "sports centre" reads
    as a building): the kind is the more precise of the two statements. The kind may be what
    the object is for rather than its subtype ("the X fitness centre": leisure=sports_centre
    with sport=fitness, whose subtype is the sport), or a kind the map tags for it
    (`KIN_KINDS`: "the X gym" mapped leisure=fitness_centre)."""
    return interp.target_subtype is not None and used_as(lead, interp.target_subtype)


# The sport a class word names a venue of ("the swimming hall", "the swimming baths" read as a
# swimming pool): maps hold such a hall as a sports centre of that sport (a pitch of it).
SPORT_OF_CLASS = {"swimming_pool": "swimming"}


def mapped_otherwise(interp: Interpretation, lead: WorldObject) -> bool:
    """The named object is what the words call it, drawn by the map under another class: a
    sports centre of the sport the class word's venue is for ("the old swimming hall, NAME":
    leisure=sports_centre with sport=swimming), or a part of a building for a building word
    ("the clock tower of the station, NAME": man_made=tower with building:part)."""
    kind = interp.target_class
    sport = SPORT_OF_CLASS.get(kind or "")
    if sport is not None and lead.is_a("pitch") and lead.subtype == sport:
        return True
    if named_basin(interp, lead):
        return True
    return kind == "building" and lead.tags.get("building:part") not in (None, "no")


def named_basin(interp: Interpretation, lead: WorldObject) -> bool:
    """"Three pools at the aquarium are all called Dolphins": an aquarium's or a garden's pools
    are mapped as still water (natural=water), not as swimming pools; a pool-sized basin that
    carries the name is the pool named, as the basins are sought where no swimming pool is
    mapped (`pools.basins_pool`)."""
    return interp.target_class == "swimming_pool" and lead.is_a("water") and \
        lead.subtype in BASIN_KINDS and lead.footprint.geom_type != "Point" and \
        lead.footprint.area <= BASIN_MAX_M2


def use_of_named(interp: Interpretation, lead: WorldObject) -> bool:
    """The words call the named object a building of a use ("the Swedish school of social
    sciences, the whole campus block": a building for a school) and the map holds it as an
    object of that use's class (amenity=college, a school area): the use is what it is."""
    sub = interp.target_subtype
    return interp.target_class == "building" and sub is not None and not lead.is_a("building") \
        and lead.is_a(sub)


def class_from_name(interp: Interpretation, own: ParsedAnchor, lead: WorldObject) -> bool:
    """The class sought is only the head word of the target's own name ("Pigeon Park" read as a
    park) and the map holds an object of exactly that name (or that name after a house number,
    "25 Cannon Street Gardens", or that name in the map's language with its class word first,
    "Jardins du Cafe de Paris" for "the Cafe de Paris gardens"), as its main name or another of
    its own (name:en "Toy Museum" beside name "Spielzeugmuseum"): a name is no class statement
    (the square named a park, the building named a pool, the garden named as a street), so the
    named object's class is sought."""
    words = normalize_name(own.phrase).split()
    if not any(named_as(name, words, lead) for name, weight in own_names(lead) if weight == 1.0):
        return False
    return (own.head_class == interp.target_class and len(words) > 1
            and normalize_name(interp.target) == words[-1])


def named_as(name: str, words: list[str], lead: WorldObject) -> bool:
    """The words are the name, or it after a house number, before its noun or class word first."""
    said = " ".join(words)
    return name == said or numbered_as(name, said) or named_before_its_noun(name, words, lead) \
        or class_word_swapped({said}, name)


def named_before_its_noun(name: str, words: list[str], lead: WorldObject) -> bool:
    """"Society of Genealogists library": the map names the object without the class noun the
    words set after its name, and the object is of the kind that noun names (an
    amenity=library): the noun is no part of the name, so the words say what the map says.
    Words that only qualify the noun may stand between ("amos rex art museum" for the
    tourism=museum point "Amos Rex"): no object noun, so no other thing the name could be of."""
    said = object_word(words[-1]) if len(words) > 1 else None
    if said is None:
        return False
    k = len(name.split())
    if not 0 < k < len(words) or name != " ".join(words[:k]) or any(
            object_word(w) is not None for w in words[k:-1]):
        return False
    cls, sub = said
    return used_as(lead, sub) if sub is not None else lead.is_a(cls)


# Classes people call one another: a park is "the big lawn", a lawn "the green".
KIN_CLASSES: tuple[frozenset[str], ...] = (frozenset({"park", "grass"}),)


def kin_named(interp: Interpretation, own: ParsedAnchor, lead: WorldObject,
               instruction: str) -> bool:
    """The description opens with an object's exact name and, in apposition, calls it by a word
    of a kin class ("Gray's Inn Fields, the big lawn ..." for a park): the named object is the
    target, not an anchor of a lawn somewhere else. A name that is the subject of a clause
    locating the target ("Postman's Park has several lawns inside it") stays an anchor."""
    if lead.name is None or normalize_name(lead.name) != normalize_name(own.phrase):
        return False
    if not any(interp.target_class in kin and lead.cls in kin for kin in KIN_CLASSES):
        return False
    i = instruction.lower().find(own.phrase.lower())
    head = interp.target.split()[-1].lower() if interp.target else ""
    m = re.match(r"\s*[,:\u2013\u2014-]\s*((?:[\w'-]+\s+){0,4}?)" + re.escape(head) + r"\b",
                 instruction[i + len(own.phrase):].lower()) if i >= 0 and head else None
    return m is not None and not any(w in m.group(1).split() for w in ("has", "have", "with"))
