"""Where a capitalised name's run of words ends: a car's body word after its make ("Volvo
estate"), a verb after "where" ("where Elmsilta lands"), a lower-case compound head ("Zell post
office"). Apart from `mentions` because these are
tests on single words at a name's end, not the chunking of a sentence into mentions."""

from __future__ import annotations

from worlds_flow.agents.reading import vocab as V
from worlds_flow.agents.reading.nouns import CAR_BODIES
from worlds_flow.agents.reading.tokens import Tok
from worlds_flow.agents.reading.words import object_word, route_verb

# Words of the way gone that follow a verb of going ("walk straight on", "drive north"); not
# "to", "on" or a side, which follow a street's head too ("There is Holford drive to the left")
_WAY_GONE = frozenset({"straight", "past", "along", "down", "up", "through", "towards",
                       "toward", "into", "across", "ahead", "forward", "forwards", "until",
                       "till", *V.DIRECTIONS})


def body_word(toks: list[Tok], k: int) -> bool:
    """A car's lower-case body word ending a make's name ("Volvo estate"), no place's noun
    after it ("the Volvo estate car park")."""
    return toks[k].low in CAR_BODIES and not (
        k + 1 < len(toks) and object_word(toks[k + 1].low) is not None)


def verb_of_where(toks: list[Tok], i: int, j: int) -> bool:
    """"where Elmsilta lands on the east side", "where the Elm Tunnel surfaces": after
    "where", the name a clause opens with is its subject, so a lower-case -s word after it is
    the clause's verb, never a word of the name (which ends before it); the verbs of a way's
    end (`said_of_a_way`) are only some of them."""
    w = toks[j].low
    start = i - (i > 0 and toks[i - 1].low == "the")
    return start > 0 and toks[start - 1].low == "where" and not toks[j].cap and len(w) > 3 and \
        w.endswith("s") and not w.endswith(("'s", "ss", "us"))


def verb_of_going_on(toks: list[Tok], j: int) -> bool:
    """"From the gate of Ashgrove Park walk straight on": a lower-case verb of going after a
    name, with a word of the way gone after it, is the instruction's verb, not a road head of
    the name ("Holford drive" ends the sentence or a clause)."""
    nxt = toks[j + 1].low if j + 1 < len(toks) else ""
    after = toks[j + 2].low if j + 2 < len(toks) else ""
    return not toks[j].cap and route_verb(toks[j].low) and (
        nxt in _WAY_GONE or nxt == "on" and after in _WAY_GONE)  # "walk on past the X"


def compound_head_end(toks: list[Tok], k: int) -> int:
    """The index past a name's lower-case word at k: past the word after it too where the two
    are one compound noun ("Zell post office": not "Zell post" and an office after it)."""
    if k + 1 < len(toks) and not toks[k + 1].cap and (toks[k].low, toks[k + 1].low) in V.COMPOUNDS:
        return k + 2
    return k + 1
