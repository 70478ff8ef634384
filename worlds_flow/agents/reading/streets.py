"""Street names and addresses whose words the name grammar would otherwise cut or misread:
numbered streets ("5th Ave", "W 42nd st", "10th Street"), route numbers ("Rt. 30", "Route 9",
"Hwy 101", "I-95") and compass affixes ("Peachtree St NE"). An ordinal or a number is a
modifier elsewhere ("the 3rd row"), and a compass letter a direction ("the NE corner"); followed
by a street suffix (or after a route word) they are part of one name. Also the names whose own
words say they are streets elsewhere ("Klenzestraße", "Rua do Sol"), or lead with their class
("Jardim de João Chagas", also written in lower case), lower-case abbreviated
street names ("station rd": the noun names the street) and bare house numbers ("number 14").
"""

from __future__ import annotations

import re
from collections.abc import Callable

from worlds_flow.agents.reading import vocab as V
from worlds_flow.agents.reading.name_heads import (
    BRIDGE_SUFFIXES,
    COMPOUND_HEADS,
    LEADING_HEADS,
    NAME_LINKS,
    ONE_WORD_STREET_SUFFIXES,
    ROAD_HEADS,
    ROUTE_WORDS,
    SQUARE_PREFIXES,
    SQUARE_SUFFIXES,
    STREET_PREFIXES,
    STREET_SUFFIXES,
)
from worlds_flow.agents.reading.tokens import COMPASS, Tok
from worlds_flow.agents.reading.words import known, object_word

_COMPASS_WORDS = {"north", "south", "east", "west"}
_ORDINAL = re.compile(r"\d+(st|nd|rd|th)")
_ROUTE_NUMBER = re.compile(r"\d+[a-z]?")
_ROUTE_TOKEN = re.compile(r"(i|us|sr|a|m|b)-\d+[a-z]?")  # "I-95", "US-1", "A-40"


# Suffixes of a numbered street; in lower case only those that are no counted noun ("42nd st",
# "5th avenue" are streets; "the 3rd row", "the 2nd road on the left" are counts).
_NUMBERED_SUFFIXES = {"street", "st", "avenue", "ave", "road", "rd", "boulevard", "blvd", "drive",
                      "dr", "lane", "ln", "place", "pl", "court", "ct", "way", "terrace",
                      "parkway", "pkwy", "highway", "hwy"}
_LOWER_SUFFIXES = {"st", "ave", "street", "avenue", "blvd", "boulevard"}
# Abbreviated street suffixes: never a generic noun, so even after an object noun they end a
# lower-case name ("station rd", "church st", "park ave").
_LOWER_ROAD_ABBREVIATIONS = {"rd", "st", "ave", "ln", "dr", "blvd", "cres", "ter", "ct", "hwy",
                             "pkwy", "pl"}


# Street words that, written out after a building or place noun, name a street after it ("mill
# lane", "church street"); not after a vehicle, a parking place or a road ("the bus lane",
# "the parking lane").
_NAMED_BY_A_PLACE = {"lane", "street"}
_NO_STREET_NAMERS = {"vehicle", "parking", "road", "grass"}


def _suffix(t: Tok) -> bool:
    return t.low.rstrip(".") in ROAD_HEADS and not t.punct


def _numbered_suffix(t: Tok) -> bool:
    w = t.low.rstrip(".")
    return w in _NUMBERED_SUFFIXES and (t.cap or w in _LOWER_SUFFIXES)


def _ordinal_number(t: Tok) -> bool:
    return bool(_ORDINAL.fullmatch(t.low)) or (t.cap and t.low in V.ORDINAL_WORDS
                                                and t.low not in ("last", "final"))


def numbered_street_end(toks: list[Tok], i: int) -> int | None:
    """End (exclusive) of a numbered street or route name starting at token i, else None."""
    n = len(toks)
    k = i
    t = toks[k]
    if _ROUTE_TOKEN.fullmatch(t.low) and t.cap:
        return compass_suffix_end(toks, k + 1)
    if t.low.rstrip(".") in ROUTE_WORDS and (t.cap or t.low == "route") and k + 1 < n and \
            _ROUTE_NUMBER.fullmatch(toks[k + 1].low):
        return compass_suffix_end(toks, k + 2)  # "Rt. 30", "Route 9", "Hwy 101"
    if (t.text in COMPASS or t.cap and t.low in _COMPASS_WORDS) and k + 1 < n and \
            _ordinal_number(toks[k + 1]):
        k += 1  # "W 42nd st", "East 10th Street"
    if _ordinal_number(toks[k]) and k + 1 < n and _numbered_suffix(toks[k + 1]):
        return compass_suffix_end(toks, k + 2)  # "5th Ave", "42nd st", "Fifth Avenue"
    return None


def compass_suffix_end(toks: list[Tok], end: int) -> int:
    """A capital compass abbreviation after a street name is part of it ("Peachtree St NE"),
    unless it opens a relation ("... St N of the bridge")."""
    if end < len(toks) and toks[end].text in COMPASS and not (
            end + 1 < len(toks) and toks[end + 1].low == "of"):
        return end + 1
    return end


def core_end(toks: list[Tok], a: int, b: int) -> int:
    """The end of a name without its trailing compass abbreviation: its class is the word
    before it ("Peachtree St NE" is a street)."""
    if b - a > 1 and toks[b - 1].text in COMPASS and _suffix(toks[b - 2]):
        return b - 1
    return b


def is_street_name(words: list[str]) -> bool:
    """A proper name whose own words say it is a street: a street suffix on its last word
    ("Klenzestraße", "Keskuskatu") or a leading street word ("Rua do Sol")."""
    words = [w for w in words if w != "the"]
    if not words:
        return False
    last = words[-1]
    return words[0] in STREET_PREFIXES and len(words) >= 2 or any(
        last.endswith(s) and len(last) >= len(s) + 3 for s in STREET_SUFFIXES) or (
        len(words) == 1 and "-" not in last and any(
            last.endswith(s) and len(last) >= len(s) + 3 for s in ONE_WORD_STREET_SUFFIXES))


def is_bridge_name(words: list[str]) -> bool:
    """A proper name whose last word says it is a bridge by a bridge suffix ("Pitkäsilta",
    "Oberbaumbrücke"): its head is "bridge", as in "Elm Bridge"."""
    words = [w for w in words if w != "the"]
    return bool(words) and any(words[-1].endswith(s) and len(words[-1]) >= len(s) + 3
                               for s in BRIDGE_SUFFIXES)


def is_square_name(words: list[str]) -> bool:
    """A proper name whose own words say it is a square: a leading square word ("Piazza
    Navona", "Praça do Comércio"; "Place" only before the French article: "Place du Marché",
    while "Temple Place" is a street) or a square suffix ("Marienplatz", "Rembrandtplein")."""
    words = [w for w in words if w != "the"]
    if len(words) < 2:
        return bool(words) and any(words[0].endswith(s) and len(words[0]) >= len(s) + 3
                                   for s in SQUARE_SUFFIXES)
    first, nxt = words[0], words[1]
    return first in SQUARE_PREFIXES or first == "place" and (
        nxt in ("du", "de", "des", "d'") or nxt.startswith("d'"))


def compound_head(words: list[str]) -> tuple[str, str | None] | None:
    """The class a German compound says inside a name: its last word ("Merkurbrunnen": a
    fountain) or, in a longer name, its first ("Justizgebäude Maxburgstraße": a building,
    whatever street it is named for); None where no such compound is in it."""
    words = [w for w in words if w != "the"]
    for w in (words[-1:] + words[:1] if len(words) >= 2 else words):
        for suffix, head in COMPOUND_HEADS.items():
            if w.endswith(suffix) and len(w) >= len(suffix) + 3:
                return head
    return None


def leading_head(words: list[str]) -> tuple[str, str | None] | None:
    """The class a name's first word says in another language ("Jardim de João Chagas": a
    park, "Igreja de São Francisco": a church); None for a lone word."""
    words = [w for w in words if w != "the"]
    return LEADING_HEADS.get(words[0]) if len(words) >= 2 else None


def possessed_lead(words: list[str]) -> tuple[str, tuple[str, str | None]] | None:
    """"Santa Clara's capela", "X's igreja matriz": a half-translated name, its owner said first
    in the English way and the other language's class word right after the possessive (the head
    of "Capela de Santa Clara"; an adjective may follow it, as that language writes it). The
    class word and its class, or None."""
    for k in range(len(words) - 1):
        if words[k].endswith(("'s", "\u2019s")) and words[k + 1] in LEADING_HEADS:
            return words[k + 1], LEADING_HEADS[words[k + 1]]
    return None


# The class words that lead a name in another language (streets, squares, parks, churches)
_LEADING_WORDS = (STREET_PREFIXES | SQUARE_PREFIXES | set(LEADING_HEADS)) - {"via", "boulevard"}
# French class words that are English words too ("the place where", "along the boulevard"): in
# lower case they lead a name only right before its article ("place de la liberation",
# "boulevard des moulins", "avenue de la gare"), as "Place" does capitalised (`is_square_name`)
_LINKED_LEADING_WORDS = frozenset({"place", "boulevard", "avenue"})


def lower_leading_name_end(toks: list[Tok], i: int,
                           ends: Callable[[int], bool] | None = None) -> int | None:
    """"jardim de joão chagas", "rua de santa catarina", "piazza della signoria": a leading
    class word of another language, then its article or preposition and words outside the
    vocabulary, is a name when written in lower case too (where no capital marks it); so is a
    French "square" before two such words (a person's names: "square odile marchetti"), and a
    day's number after the article before such a word (a date: "avenue du 14 juillet"). A
    relation phrase (``ends``: "the plaza beside the church") ends the name, its word outside
    the vocabulary though it is. The end of the name, or None."""
    if toks[i].cap:
        return None
    if toks[i].low not in _LEADING_WORDS and not (
            toks[i].low in _LINKED_LEADING_WORDS and i + 1 < len(toks)
            and toks[i + 1].low in NAME_LINKS) and not _named_square_at(toks, i):
        return None
    j, end = i + 1, None
    while j < len(toks) and not toks[j].punct and not toks[j].cap and not (
            ends is not None and ends(j)):
        w = toks[j].low
        if w in NAME_LINKS and j + 1 < len(toks) and not toks[j + 1].punct and \
                (not known(toks[j + 1].low) or _dated_at(toks, j + 1)):
            j += 1
        elif w not in NAME_LINKS and (not known(w) and not w[:1].isdigit() or _dated_at(toks, j)):
            j += 1
            end = j
        else:
            break
    return end


def _dated_at(toks: list[Tok], j: int) -> bool:
    """Token ``j`` is a day's number after a name's article, a word outside the vocabulary
    (its month) after it: "du 14 juillet", "de 25 abril" (streets named after dates)."""
    w = toks[j].low
    return w.isdigit() and 1 <= int(w) <= 31 and j > 0 and toks[j - 1].low in NAME_LINKS and \
        j + 1 < len(toks) and toks[j + 1].low.isalpha() and not known(toks[j + 1].low)


def _named_square_at(toks: list[Tok], i: int) -> bool:
    """"square odile marchetti": the French "square" (a small public garden) leads a name
    before two words outside the vocabulary, a person's given and family names; "the square
    stone fountain" has a vocabulary word there."""
    return toks[i].low == "square" and i + 2 < len(toks) and all(
        t.low.isalpha() and not t.cap and not known(t.low) for t in toks[i + 1:i + 3])


def abbreviated_street_at(toks: list[Tok], i: int) -> bool:
    """"station rd", "church st": an object noun or unknown word, then a lower-case street
    abbreviation, is a street name (the noun names the street, it is no anchor itself)."""
    if i + 1 >= len(toks) or toks[i].cap or toks[i].punct or toks[i + 1].cap:
        return False
    w, nxt = toks[i].low, toks[i + 1].low
    ow = object_word(w)
    if nxt in _NAMED_BY_A_PLACE and ow is not None and ow[0] not in _NO_STREET_NAMERS:
        return True  # "mill lane", "church street": a street named after a place on it
    if nxt not in _LOWER_ROAD_ABBREVIATIONS or w in V.ROAD_MODIFIERS:
        return False
    return ow is not None and ow[0] != "vehicle" or not known(w)


# The words a street number is written after ("number 14", "No. 22", "Nr 5")
HOUSE_NUMBER_WORDS = frozenset({"number", "no.", "no", "nr"})


def house_number_at(toks: list[Tok], i: int) -> bool:
    """"outside number 14", "No. 22": an address names a building (a generic one: the map
    seldom has the number), unless a vehicle or a lower-case object noun follows ("the number 9
    bus") or an object noun comes before ("pad number 4", "court no. 2": the number of that
    object, `numbered_member`)."""
    if toks[i].low not in HOUSE_NUMBER_WORDS or i + 1 >= len(toks) or \
            not toks[i + 1].low.isdigit():
        return False
    if i > 0 and not toks[i - 1].punct and object_word(toks[i - 1].low) is not None:
        return False
    after = object_word(toks[i + 2].low) if i + 2 < len(toks) else None
    # a capitalised noun after the number begins the street's name ("number 14 Mill Avenue"),
    # unless it is a vehicle ("the Number 9 Bus")
    return after is None or toks[i + 2].cap and after[0] != "vehicle"
