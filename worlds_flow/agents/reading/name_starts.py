"""Name starts: whether a capitalised word opens a proper name or something else that is
capitalised (a sentence's first modifier, a field label, a relation or a route verb that opens the
sentence, a vehicle's make, a direction), for the chunker (`mentions.Chunker`) to begin a name's
run at it."""

from __future__ import annotations

from worlds_flow.agents.reading import vocab as V
from worlds_flow.agents.reading.faiths import opens_a_faith, ordinal_church_name
from worlds_flow.agents.reading.headings import field_label_end
from worlds_flow.agents.reading.initials import opens_initials
from worlds_flow.agents.reading.name_heads import ROAD_HEADS
from worlds_flow.agents.reading.name_links import NameLinks
from worlds_flow.agents.reading.tokens import COMPASS
from worlds_flow.agents.reading.words import (
    KIND_OF,
    heading_word,
    is_modifier_word,
    known,
    name_head,
    object_word,
    route_verb,
)


class NameStarts(NameLinks):
    """The tests of whether a capitalised token opens a name."""

    def _name_start_ok(self, i: int) -> bool:
        t = self.toks[i]
        if not t.cap or t.punct or t.low.endswith("."):
            return t.cap and t.low.endswith(".") and len(t.low) <= 4  # "St." "W."
        first = i == 0 or self.toks[i - 1].low in {".", "!", "?", ":", ";", "("}
        if KIND_OF.fullmatch(t.low) or opens_a_faith(self.toks, i):
            return False
        if ordinal_church_name(self.toks, i):
            return True  # "First Baptist": a church's name, no pick's ordinal
        if t.text.isupper() and len(t.text) > 1 and (ow := object_word(t.low)) is not None and \
                (ow[0] == "vehicle" or len(t.text) <= 3):
            return False  # "the SUV", "the ATM": an object noun's acronym, no name
        if self._make_of_vehicle(i):
            return False  # "white Transit van": the van's make or model, no place
        if first and self._hyphened_kind(i):
            return False  # "Mid-terrace house on X": the house's kind, no named house
        if t.low in V.NUMBER_WORDS and not first and self.toks[i - 1].low == "the" and \
                i + 1 < len(self.toks) and self.toks[i + 1].cap and \
                not self.toks[i + 1].punct and not known(self.toks[i + 1].low):
            return True  # "the Three Horseshoes", "the Two Brewers": a name opens with a number
        if t.low in V.PART_NOUNS and not first and self.toks[i - 1].low == "the" and \
                i + 1 < len(self.toks) and self.toks[i + 1].cap and \
                not self.toks[i + 1].punct and not known(self.toks[i + 1].low):
            return True  # "outside the Half Moon", "the Top Hat": a pub's name opens with a part
            # word, capitalised mid-sentence before a word that is no noun of ours
        if t.low in ("the", "one") and not first:
            return i + 1 < len(self.toks) and self.toks[i + 1].cap and not self.toks[i + 1].punct
        if first and t.low in V.LABEL_WORDS and i + 1 < len(self.toks) and (
                self.toks[i + 1].low == ":" or t.low == "target" and self.toks[i + 1].low in (
                    "is", "was")):
            return False  # "Target: black sedan", "Target is a dark estate car": a field label
        if first and field_label_end(self.toks, i) is not None:
            return False  # "Subject vehicle: white van"
        if first and route_verb(t.low) and not self._titled_road_at(i + 1):
            return False  # "Start at the town hall.", "Turn left at X" ("Cross Street" is one)
        if first and heading_word(t.low) and not self._titled_road_at(i + 1):
            return False  # "Westbound on X, turn ...": the way's direction ("Eastbound Rd" is one)
        if first and self.rel_start(i):
            return False  # "Beside the mill there's ...": a capitalised relation opens it
        if t.text in COMPASS and not (self._titled_road_at(i + 1) or self._titled_road_at(i + 2)
                                      and self.toks[i + 1].cap or opens_initials(self.toks, i)):
            return False  # "the NE corner": a direction, not a name ("E Colfax Ave", "W T Stead")
        if (self._titled_road_at(i + 1) or self._titled_road_at(i + 2) and self.toks[i + 1].cap
                and not self.toks[i + 1].punct) and (is_modifier_word(t.low)
                                                    or t.low in V.PART_NOUNS):
            return True  # "High St", "Long Lane", "Middle Temple Lane": a descriptor word that
            # opens a capitalised street name is the name's
        return not (t.low in V.COMMON or t.low in V.DETERMINERS or t.low in V.PART_NOUNS)

    def _hyphened_kind(self, i: int) -> bool:
        """A hyphened word opening a sentence, capitalised only there (its later parts in lower
        case: "Mid-terrace", "Ex-council", "Low-rise"), before a lower-case object noun says the
        kind of that object, as "semi-detached" does; a hyphened name capitalises its parts
        ("Stoke-on-Trent station", "Kaiser-Joseph-Strasse")."""
        toks = self.toks
        parts = toks[i].text.split("-")
        if len(parts) < 2 or not all(p.isalpha() and p.islower() for p in parts[1:]) or \
                i + 1 >= len(toks):
            return False
        nxt = toks[i + 1]
        return not nxt.cap and not nxt.punct and object_word(nxt.low) is not None

    def _descriptor_opening(self, i: int) -> bool:
        """A capitalised word opening a sentence before two or more lower-case words that end
        in an object noun is the noun phrase's first modifier, not a name ("Charming detached
        family home ...", "Waterfront apartment block ...")."""
        toks = self.toks
        if i > 0 and toks[i - 1].low not in {".", "!", "?", ":", ";"}:
            return False
        if name_head(toks[i].low) is not None or object_word(toks[i].low) is not None:
            return False
        if toks[i].low.endswith(("'s", "\u2019s")):
            return False  # "Harlow's birthplace plaque": an owner's name, no describing word
        k = i + 1
        while k < len(toks) and k - i <= 4 and not toks[k].cap and not toks[k].punct and \
                not self.rel_start(k) and toks[k].low not in V.COMMON:
            k += 1
        if k - i < 3 or object_word(toks[k - 1].low) is None:
            return False
        # "Tesco car park", "Harrods department store": a name before a compound noun keeps it,
        # unless the compound opens with a building's use ("Prime retail unit", "Modern office
        # block"): a listing's descriptor before a kind of building
        return (toks[i + 1].low, toks[i + 2].low) not in V.COMPOUNDS or \
            toks[i + 1].low in V.USE_ADJECTIVES

    def _titled_road_at(self, k: int) -> bool:
        """A capitalised street suffix at token k ("St", "Lane", "Ave.")."""
        return k < len(self.toks) and self.toks[k].cap and \
            self.toks[k].low.rstrip(".") in ROAD_HEADS
