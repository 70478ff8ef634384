"""Name links: the words that go on inside a capitalised name rather than end it (a pub's
"and", a dedication's "by the", a shop's "at", a Romance "de", a name's own number), for the
chunker (`mentions.Chunker`) to read a name's run."""

from __future__ import annotations

import re

from worlds_flow.agents.reading import vocab as V
from worlds_flow.agents.reading.discourse import CONNECTORS
from worlds_flow.agents.reading.lower_names import SAINT_WORDS, LowerNames
from worlds_flow.agents.reading.words import known, name_head, object_word, route_verb

ROMANCE_LINKS = CONNECTORS - {"of", "the", "and"}  # "de", "do", "du" ... inside a name
# A saint's name said with where its church stands: "St Andrew by the Wardrobe", "St Martin
# within Ludgate", "St Botolph without Aldgate", "St Peter upon Cornhill"
DEDICATION_PLACES = {"by", "within", "without", "upon"}
# Words that follow a whole noun phrase, never a count's number (a count needs its noun: "3
# doors"): "Gate 20 is ...", "Lounge 33 and the bank"
_AFTER_A_NAME = V.CLAUSE_WORDS | {"is", "was", "has", "stands", "and", "or", "then"}
NAME_NUMBER = re.compile(r"\d{1,4}[a-z]?")  # "4", "39", "2b": tells numbered siblings apart


def _vehicle_word(low: str) -> bool:
    ow = object_word(low)
    return ow is not None and ow[0] == "vehicle"


class NameLinks(LowerNames):
    """The tests of whether a name's run goes on over a lower-case word."""

    def _paired_name(self, i: int, j: int) -> bool:
        """"the Fox and Hounds": after "the", two single capitalised words of no known class
        joined by "and" (at token j) are one name, as pubs are named; not after "between" ("between
        the Odeon and Boots" names two places), nor vocabulary words ("the Park and Ride"). A
        vehicle noun may be one of the two ("the Coach and Horses"): a vehicle is no map place,
        so a capitalised one there is a name's word."""
        toks = self.toks
        if j != i + 1 or i == 0 or toks[i - 1].low != "the" or j + 1 >= len(toks):
            return False
        a, b = toks[i], toks[j + 1]
        after = toks[j + 2] if j + 2 < len(toks) else None
        if not b.cap or b.punct or after is not None and after.cap and not after.punct:
            return False
        if self._between_open(i) or i > 1 and toks[i - 2].low in ("both", "either", "neither"):
            return False  # "adjoining both the Hofbräuhaus and Schuhbeck's": two places
        return all(name_head(w.low) is None and not w.low.endswith(".") and (
            not known(w.low) or _vehicle_word(w.low)) for w in (a, b))

    def _trading_pair(self, i: int, j: int) -> bool:
        """"Lanchester Cash and Carry", "Ormsby Bed and Breakfast": a run of two or more
        capitalised words of no known class, "and" (at token j) and one more such word that the
        name ends with, as traders are named; not after an open "between" (which names two
        places), nor when a word names a class ("Mill Road and Tallow": two roads) or is the
        reading's own vocabulary."""
        toks = self.toks
        if j < i + 2 or j + 1 >= len(toks):
            return False
        b = toks[j + 1]
        after = toks[j + 2] if j + 2 < len(toks) else None
        if not b.cap or b.punct or after is not None and after.cap and not after.punct:
            return False
        if self._between_open(i):
            return False
        words = [*toks[i:j], b]
        return all(w.cap and not w.punct and name_head(w.low) is None and not w.low.endswith(".")
                   for w in words) and not known(toks[j - 1].low) and not known(b.low)

    def _between_open(self, i: int) -> bool:
        """A "between" before token i still waits for its "and": neither an "and" nor another
        relation stands between them ("between the Odeon and Boots"). One whose pair was closed
        earlier ("between a red car and a van in the car park of the Fox and Hounds", "between
        two vans behind the X") does not govern what follows."""
        k = next((k for k in range(i - 1, -1, -1) if self.toks[k].low == "between"), None)
        return k is not None and not any(self.toks[j].low in ("and", "&") or self.rel_start(j)
                                         for j in range(k + 1, i))

    def _dedication_place(self, i: int, j: int) -> bool:
        """"St Andrew by the Wardrobe": the lower-case word of place at token j ("by the",
        "within", "without", "upon") and the capitalised word after it go on with a saint's name
        (a saint and at least one word, none possessive): the church's own name, not a place by
        it ("St Paul's by the river" is near the river)."""
        toks = self.toks
        if toks[i].low.rstrip(".") not in SAINT_WORDS or j - i < 2 or \
                toks[j - 1].low.endswith(("'s", "'")) or j + 1 >= len(toks):
            return False
        k = j + 2 if toks[j].low == "by" and toks[j + 1].low == "the" else j + 1
        if toks[j].low == "by" and k == j + 1:
            return False  # "St Mary by Ludgate Hill": "by" alone says near
        return k < len(toks) and toks[k].cap and not toks[k].punct

    def _titled_phrase(self, j: int) -> bool:
        """"the Pets at Home": a preposition at token j between a capitalised word and one
        capitalised common noun that ends the run, with no article (a place after "at" needs
        one: "at the Home"), is a phrase inside a name; "the Aldi on Kilnsey Road", "the Costa
        at Kingsway" (a street, a proper word) are two places."""
        toks = self.toks
        if not toks[j - 1].cap or toks[j - 1].punct or j + 1 >= len(toks):
            return False
        w = toks[j + 1]
        ow = object_word(w.low)
        if not w.cap or w.punct or ow is None or ow[0] == "vehicle" or name_head(w.low):
            return False
        return j + 2 >= len(toks) or toks[j + 2].punct or not toks[j + 2].cap

    def _name_number(self, j: int) -> bool:
        """A bare number right after a capitalised name word that ends the phrase ("Bentall 4,",
        "Terminal 2 on X", "Pier 39 Plaza"): it tells that object from its numbered siblings, so
        it belongs to the name; so before a verb of going ("From Midtown 322 go west"; not
        "3 turns", a noun), a copula, a conjunction or a clause word ("Gate 20 is ..."); not a
        count or a distance ("X Road 3 doors down", "200 m")."""
        toks = self.toks
        t = toks[j]
        if not (NAME_NUMBER.fullmatch(t.low) and toks[j - 1].cap and not toks[j - 1].punct):
            return False
        if j + 1 >= len(toks):
            return True
        nxt = toks[j + 1]
        return nxt.punct or nxt.cap or self.rel_start(j + 1) or nxt.low in ("-", "–", "—") or \
            self._dated(j + 1) or route_verb(nxt.low) and not nxt.low.endswith("s") or \
            nxt.low in _AFTER_A_NAME

    def _dated(self, j: int) -> bool:
        """A Romance article or preposition at j, then a capitalised word: a date or number
        inside the name goes on ("Campo 24 de Agosto", "Rua 31 de Janeiro", "Rue du 4
        Septembre"); "of", "and" and "the" do not ("Terminal 2 of the airport")."""
        toks = self.toks
        return toks[j].low in ROMANCE_LINKS and j + 1 < len(toks) and toks[j + 1].cap and \
            not toks[j + 1].punct

    def _dedication(self, i: int) -> bool:
        """A name after "<object noun> of" ("the church of St. Anne and St. Agnes", "the
        school of Saints Peter and Paul") is a dedication or title that may hold an "and"; a
        part noun ("the corner of A and B") or "between" is not one."""
        toks = self.toks
        if i < 2 or toks[i - 1].low != "of":
            return False
        prev = toks[i - 2].low
        return object_word(prev) is not None and prev not in V.PART_NOUNS and \
            name_head(prev) is not None
