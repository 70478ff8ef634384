"""Generic mentions: [determiner] [modifiers] head noun, the head being the LAST object noun of
the noun run ("the orange roof building", "brick houses"), unless a feature noun follows it
("garage doors", "parking space": not a map object); a bare house number ("outside number 14")
is a generic building. The `Mention` record is shared with the names (`mentions`)."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

from worlds_flow.agents.reading import vocab as V
from worlds_flow.agents.reading.discourse import OWNERS
from worlds_flow.agents.reading.nouns import CAR_BODIES, CAR_MODELS, model_type
from worlds_flow.agents.reading.streets import house_number_at
from worlds_flow.agents.reading.tokens import Tok
from worlds_flow.agents.reading.words import (
    colour_of,
    is_modifier_word,
    known,
    name_head,
    object_word,
    verb_or_adverb,
)

NO_MENTION_BEFORE = {"empty", "free", "vacant"}  # "an empty lot": a free parking spot
# Compounds that say the map's own kind, which a noun after them only shapes ("a drinking
# water fountain", "the drinking water tap": amenity=drinking_water, no ornamental fountain)
_KINDS_BEFORE_A_NOUN = frozenset({("amenity", "drinking_water")})
_SIDES_OF_WATER = {"far", "near", "other", "opposite", "left", "right"}  # "the far bank"
# What a "<goods> bank" collects: a recycling container ("the bottle bank", "a clothes bank"),
# street furniture as a bin is, no bank and no map place
_COLLECTED = {"bottle", "bottles", "glass", "clothes", "clothing", "textile", "textiles", "book",
              "books", "paper", "can", "cans", "recycling", "shoe", "shoes"}


@dataclass
class Mention:
    start: int  # token index in the sentence
    end: int  # exclusive
    kind: str  # name | generic | pronoun
    phrase: str
    cls: str | None = None
    subtype: str | None = None
    det: str | None = None
    mods: list[str] = field(default_factory=list)  # lower-case modifier words before the head
    head: str = ""
    plural: bool = False
    number: int | None = None
    part: str | None = None  # "the grass edge": a part noun right after the head

    @property
    def vehicle(self) -> bool:
        return self.cls == "vehicle"

    @property
    def named(self) -> bool:
        return self.kind == "name"

    def compound_of_another(self, other: Mention) -> bool:
        """A compound whose first word is no noun of other's class ("the church hall", "the
        village hall" after a house or a hotel) names another object than a bare "the building"
        would; "the parking area" or "the car park" after a car park (a vehicle word names no
        place) and the same compound again do not."""
        words = self.phrase.lower().split()
        tail = words[len(self.mods):]
        if len(tail) < 2 or other.phrase.lower().split()[-len(tail):] == tail or (
                self.subtype is not None and self.subtype == other.subtype):
            return False
        first = object_word(tail[0])
        return first is None or first[0] not in (other.cls, "vehicle")


_RAIL_PAIRS = {"tracks", "rails"}  # "the railway tracks": the rails of one line, no count
# "the steps", "a flight of stairs": one flight, mapped as one highway=steps, no count
ONE_FLIGHT = {"steps", "stairs"}


# Subject pronouns: a bare noun word right after one is its verb ("you drive in and ..."); not
# "I", which is also a regnal number ("the Alexander I memorial")
_SUBJECTS = {"you", "we", "they"}


def _make(t: Tok, det: str | None, mods: list[str]) -> tuple[str, str | None] | None:
    """A car typed by its make in lower case ("silver toyota", "my vw"): a car, when a colour or
    an owner says so ("past the ford" is a river crossing; a capitalised make is a name's)."""
    if t.cap or t.low not in V.CAR_MAKES | CAR_MODELS | CAR_BODIES:
        return None
    said = det in OWNERS or bool(mods) and colour_of(mods[-1]) is not None
    return ("vehicle", model_type([t.low])) if said else None


def _count_after_a_plural(mods: list[str], low: str) -> bool:
    """"Up in the hills two viewpoints ...": a count after a word outside the vocabulary opens
    a noun phrase of its own (the place said before it has no comma); after a word of ours
    ("the first two houses", "a row of three houses") it counts the same phrase."""
    return low in V.NUMBER_WORDS and low not in ("a", "an", "one") and bool(mods) and \
        mods[-1].isalpha() and not known(mods[-1])


def span_text(text: str, toks: list[Tok], a: int, b: int) -> str:
    return text[toks[a].start:toks[b - 1].end]


# Nouns of the land an object stands on: after an object noun they name that object's own area
# ("the school grounds", "the church grounds"), which the map tags as the object (amenity=school).
_SITE_NOUNS = {"grounds"}


class GenericPhrases:
    """The generic noun phrases of one sentence (token list) of the normalised text."""

    def __init__(self, text: str, toks: list[Tok], is_relation_start: Callable[[int], bool],
                 in_relation: Callable[[int], bool] | None = None) -> None:
        self.text = text
        self.toks = toks
        self.rel_start = is_relation_start  # index -> bool: a relation phrase starts here
        # index -> bool: a word of a relation phrase ("against" of "up against"), never a name's
        self.in_relation = in_relation or is_relation_start

    def _tree_at(self, k: int) -> tuple[str, str | None] | None:
        """A lower-case tree kind ending a phrase ("the huge old oak standing ..."), not the
        start of a street name ("oak grove road")."""
        t = self.toks[k]
        if t.cap or t.low not in V.TREE_WORDS or k == 0:
            return None
        nxt = self.toks[k + 1] if k + 1 < len(self.toks) else None
        if nxt is not None and not nxt.punct and (name_head(nxt.low) is not None or
                                                  not known(nxt.low)
                                                  and not verb_or_adverb(nxt.low)):
            return None  # (a participle goes on with the tree: "a willow leaning over ...")
        return ("tree", V.TREE_WORDS[t.low])

    # -- generic noun phrases ---------------------------------------------------------------------
    def _generic_at(self, i: int) -> Mention | None:
        toks = self.toks
        if i and toks[i - 1].low in _SUBJECTS and toks[i].low not in V.DETERMINERS:
            return None  # "you drive in", "we park by it": a verb after its subject, no noun
        k = i
        det = None
        if toks[k].low in V.DETERMINERS and not (toks[k].low == "one" and toks[k].cap and k > 0):
            det = toks[k].low
            k += 1
        mods: list[str] = []
        start_mods = k
        while k < len(toks) and k - start_mods <= 9:
            t = toks[k]
            if t.punct and not (t.low == "," and mods and colour_of(mods[-1]) is not None):
                return None
            if self.rel_start(k) and object_word(t.low) is None and (
                    k > start_mods or det is None and k + 1 < len(toks)
                    and toks[k + 1].low in V.DETERMINERS or not known(t.low)):
                # "beside a terraced house": the relation's object follows it; a preposition
                # and nothing else ("inside kaisaniemi park") is no modifier of what follows
                return None
            if t.low in NO_MENTION_BEFORE or _count_after_a_plural(mods, t.low):
                return None
            if (t.low in V.MEASURE_NOUNS or t.low in V.GROUP_NOUNS) and self._measure_of(k):
                # "a little triangle of grass": grass, triangular; "a long terrace of houses"
                mods.extend((t.low, "of"))
                k += 2
                continue
            if t.low == "green" and det is not None and self._noun_green(k):
                return Mention(i, k + 1, "generic", span_text(self.text, toks, start_mods, k + 1),
                               "grass", "village_green", det, mods, "green")
            ow = self._compound(k) or (object_word(t.low) or self._tree_at(k)
                                       or self._elliptic_at(k) or self._owner_of_site(k)
                                       or _make(t, det, mods), 1)
            if ow[0] is not None:
                # the head is the last object noun of the run ("brick houses", "duplex house")
                n = ow[1]
                end = k + n
                head_cls = ow[0]
                use_noun: tuple[str, str | None] | None = None  # "the school building"
                while end < len(toks):
                    # "the railway station clock tower": a word outside the vocabulary
                    # qualifies the noun after it; the earlier nouns say whose it is, no use
                    q = 1 if self._qualifier_at(end) else 0
                    nxt = self._compound(end + q) or (object_word(toks[end + q].low), 1)
                    if nxt[0] is None or toks[end].cap and not toks[k].cap:
                        break
                    mods.extend(x.low for x in toks[k:end + q])
                    use_noun = None if q else head_cls
                    k, end, head_cls = end + q, end + q + nxt[1], nxt[0]
                if use_noun is not None and toks[end - 1].low in _SITE_NOUNS or \
                        use_noun in _KINDS_BEFORE_A_NOUN:
                    head_cls = use_noun  # "the school grounds": the school's mapped area
                if toks[end - 1].low in V.CAR_MAKES and head_cls[0] == "vehicle":
                    end = self._model_end(end)  # "white ford transit": the make's model
                    head_cls = ("vehicle", model_type([x.low for x in toks[k:end]]))
                if end < len(toks) and toks[end].low in V.FEATURE_NOUNS and \
                        toks[end].low not in V.PART_NOUNS:
                    return None  # "garage doors", "parking space"
                if head_cls[0] == "parking" and toks[end - 1].low == "parking" and \
                        end < len(toks) and (toks[end].low in V.PART_NOUNS
                                             or toks[end].low in V.UNIT_WORDS):
                    return None  # "the rearmost parking row"
                part = toks[end].low if end < len(toks) and toks[end].low in V.PART_NOUNS \
                    and toks[end].low not in {"row", "lane", "area"} else None
                head = toks[end - 1].low if toks[k].low not in V.CAR_MAKES else toks[k].low
                before = toks[end - 2].low if end >= 2 else ""
                if head in ONE_FLIGHT and (before == "few" or before.isdigit() or
                                           before in V.NUMBER_WORDS and before not in ("a", "an")):
                    return None  # "a few steps off X", "twenty steps from it": paces
                if head == "ground" and end < len(toks) and toks[end].low in V.LEVEL_WORDS:
                    return None  # "on (the) ground floor", "at ground level": a storey
                if head in ("lot", "lots") and end < len(toks) and toks[end].low == "of" and \
                        end - k == 1 and det in (None, "a"):
                    return None  # "a lot of trees", "lots of trees": a quantity ("the lot of
                    # the store" is its parking lot)
                if head in ("bank", "banks", "grounds", "yard") and end < len(toks) and \
                        toks[end].low == "of" or head in ("bank", "banks") and mods[-1:] and (
                            mods[-1] in V.DIRECTIONS or mods[-1] in _SIDES_OF_WATER):
                    return None  # "the bank of the river", "on the east bank", "the school
                    # yard of X": a part of it
                if head in ("bank", "banks") and mods[-1:] and mods[-1] in _COLLECTED:
                    return None  # "near the bottle bank": a container, like a bin
                if head in ("lane", "lanes") and (end < len(toks) and toks[end].low == "of" or any(
                        m in V.ORDINAL_WORDS or m[:1].isdigit() for m in mods)):
                    return None  # "the third lane (of the car park)": a part; "a narrow lane"
                if head_cls[0] == "poi" and head in V.UNIT_WORDS and (
                        end < len(toks) and toks[end].low in ("of", "from")
                        or head.endswith("s") or any(
                            m in V.ORDINAL_WORDS or m[:1].isdigit() or m.endswith("most")
                            for m in mods)):
                    return None  # "the 3rd column of cars", "the leftmost column": a unit a
                    # group is counted in, no monument; nor "the columns" of a portico
                # a count of the objects, not of their storeys ("the 4 storey office block")
                counts = [m for k, m in enumerate(mods) if mods[k + 1:k + 2] == [] or
                          mods[k + 1] not in V.LEVEL_WORDS]
                number = next((V.NUMBER_WORDS[m] for m in counts if m in V.NUMBER_WORDS
                               and m not in ("a", "an", "one")), None)
                if number is None:
                    number = next((int(m) for m in counts if m.isdigit()), None)
                plural = head.endswith("s") and not head.endswith(("ss", "us")) and head not in (
                    "bus", "gas", *_SITE_NOUNS, *ONE_FLIGHT) and not (
                        head_cls[0] == "railway" and head in _RAIL_PAIRS) \
                    or (number or 1) > 1 or head == "flats" or "s-of-" in head \
                    or any(w in V.MEASURE_PLURALS and mods[j + 1:j + 2] == ["of"]
                           for j, w in enumerate(mods))  # "patches of lawn": several
                phrase = span_text(self.text, toks, start_mods, end)
                use = next((V.USE_ADJECTIVES[m] for m in mods if m in V.USE_ADJECTIVES), None)
                if head_cls == ("building", None) and use is not None:
                    head_cls = ("building", use)  # "a 17-storey residential block"
                elif head_cls == ("building", None) and use_noun is not None:
                    head_cls = V.building_use(use_noun) or head_cls
                return Mention(i, end + (1 if part else 0), "generic", phrase, head_cls[0],
                               head_cls[1], det, mods, head, plural, number, part)
            if not is_modifier_word(t.low) and t.low not in ("and", ",", "or") and (
                    known(t.low) or t.cap) and not self._make_of_vehicle(k):
                return None
            if t.low in ("and", "or") and not (mods and (colour_of(mods[-1]) is not None
                                                         or mods[-1] == ",")):
                return None
            mods.append(t.low)
            k += 1
        return None

    def _qualifier_at(self, j: int) -> bool:
        """A lower-case word outside the vocabulary right before an object noun, after one
        ("station clock tower", "museum gift shop"): it qualifies that noun, so the noun
        phrase goes on to it; not a name, a verb or adverb (`verb_or_adverb`) or a relation."""
        toks = self.toks
        if j + 1 >= len(toks) or toks[j].cap or toks[j].punct or toks[j + 1].cap or \
                not toks[j].low.isalpha() or known(toks[j].low) or \
                verb_or_adverb(toks[j].low) or self.in_relation(j):
            return False
        return (self._compound(j + 1) or (object_word(toks[j + 1].low), 1))[0] is not None

    def _owner_of_site(self, k: int) -> tuple[str, str | None] | None:
        """"a primary school's grounds": an object noun's possessive before a noun of its land
        names that object's own area, as "the school grounds" does (not grass of a place)."""
        low = self.toks[k].low
        if not low.endswith("'s") or k + 1 >= len(self.toks) or \
                self.toks[k + 1].low not in _SITE_NOUNS:
            return None
        return object_word(low[:-2])

    def _model_end(self, end: int) -> int:
        """Past the lower-case model words typed after a make ("vw golf", "ford transit"):
        words outside the vocabulary, up to two."""
        toks = self.toks
        k = end
        while k < len(toks) and k - end < 2 and not toks[k].punct and not toks[k].cap and \
                not known(toks[k].low) and not self.rel_start(k) and not toks[k].low[:1].isdigit():
            k += 1
        return k

    def _elliptic_at(self, k: int) -> tuple[str, str | None] | None:
        """"the multi-storey on Bradford Street": a modifier standing for its noun when the
        phrase ends after it (`nouns.ELLIPTIC_NOUNS`)."""
        toks = self.toks
        noun = V.ELLIPTIC_NOUNS.get(toks[k].low)
        if noun is None:
            return None
        ends = k + 1 >= len(toks) or toks[k + 1].punct or self.rel_start(k + 1)
        return noun if ends else None

    def _measure_of(self, k: int) -> bool:
        """"triangle of grass", "strip of lawn": a measure noun, "of", then (modifiers and) an
        object noun that is no vehicle."""
        toks = self.toks
        if k + 2 >= len(toks) or toks[k + 1].low != "of":
            return False
        for j in range(k + 2, min(len(toks), k + 5)):
            ow = object_word(toks[j].low)
            if ow is not None:
                return ow[0] != "vehicle"
            if not is_modifier_word(toks[j].low) and (known(toks[j].low) or toks[j].cap):
                return False  # (an unknown word is a modifier, as in `_generic_at`: "terraced")
        return False

    def _make_of_vehicle(self, i: int) -> bool:
        """One capitalised word between a colour and a vehicle noun ("a white Transit van",
        "the silver Sprinter van") is the vehicle's make or model, no name."""
        toks = self.toks
        if i == 0 or i + 1 >= len(toks) or colour_of(toks[i - 1].low) is None:
            return False
        ow = object_word(toks[i + 1].low)
        return ow is not None and ow[0] == "vehicle" and not toks[i + 1].cap

    def _noun_green(self, k: int) -> bool:
        """"facing the green", "the village green": "green" as a noun (a village green) when no
        noun or modifier follows it."""
        toks = self.toks
        if k + 1 >= len(toks):
            return True
        nxt = toks[k + 1]
        if nxt.low == ",":  # "facing the green, next to ...", not "the green, white car"
            return k + 2 >= len(toks) or colour_of(toks[k + 2].low) is None
        if nxt.low in ("and", "or") and self._another_place_after(k + 2):
            return True  # "between the bowling green and Ulverley Street", not "green and white"
        if nxt.low in ("and", "or", "one", "ones") or is_modifier_word(nxt.low) or \
                self._compound(k) or object_word(nxt.low) is not None or \
                nxt.low in V.FEATURE_NOUNS or nxt.low in V.PART_NOUNS or \
                nxt.low in V.CAR_MAKES or nxt.low in CAR_MODELS or nxt.low in CAR_BODIES:
            return False  # "the green space", "the green roof", "the green one", "a green Mini"
        return nxt.punct or self.rel_start(k + 1) or nxt.low in V.COMMON or nxt.cap

    def _another_place_after(self, k: int) -> bool:
        """After "the green and": a second place ("the church", "Elm Street") rather than a
        second colour of one thing ("green and white", "a green and a white car")."""
        toks = self.toks
        if k < len(toks) and toks[k].low in V.DETERMINERS and toks[k].low != "one":
            k += 1
        if k >= len(toks) or toks[k].punct or colour_of(toks[k].low) is not None:
            return False
        ow = object_word(toks[k].low)
        return toks[k].cap or ow is not None and ow[0] != "vehicle"

    def _compound(self, k: int) -> tuple[tuple[str, str | None], int] | None:
        """A two-word class noun at k ("paved area", "tennis courts"), also with "open" between
        its words ("an unnamed paved open area": "open" restates an area or space)."""
        toks = self.toks
        for n in (2, 3):
            if n == 3 and (k + 1 >= len(toks) or toks[k + 1].low != "open"):
                continue
            if k + n <= len(toks):
                first, last = toks[k].low, toks[k + n - 1].low
                # the head of a compound may be plural: "two football pitches", "tennis courts"
                for head in (last, last[:-1] if last.endswith("s") else None,
                             last[:-2] if last.endswith("es") else None):
                    if head and (first, head) in V.COMPOUNDS:
                        return V.COMPOUNDS[(first, head)], n
        return None

    def _house_number_at(self, i: int) -> Mention | None:
        """An address ("outside number 14") as a generic building mention."""
        if not house_number_at(self.toks, i):
            return None
        return Mention(i, i + 2, "generic", span_text(self.text, self.toks, i, i + 2),
                       "building", None, None, [], self.toks[i].low)
