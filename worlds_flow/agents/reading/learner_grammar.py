"""English written as a second language, read as meant before the text is tokenised: a spare
"of", a preposition put for the English one, a bare verb of placement. Apart from `tokens` because
these are slips of a learner's grammar, not of typing or of text-speak."""

from __future__ import annotations

import re

from worlds_flow.agents.reading.nouns import VEHICLE_NOUNS

# Relation words written with an "of" they do not take ("beside of", "near of")
_SPARE_OF = re.compile(r"\b(beside|besides|near|behind|nearby|inside|outside|between)\s+of\b",
                       re.I)
# Prepositions a learner puts for the English ones: "in the left of X" (to the left of), "next
# of X" (next to), "faced to X" (facing)
_FOR_PREPOSITION = ((re.compile(r"\bin the (left|right) (?:side )?of\b", re.I), r"to the \1 of"),
                    (re.compile(r"\bnext of\b", re.I), "next to"),
                    (re.compile(r"\b(?:faced|faces|facing|face) to\b(?! (?:the )?(?:left|right)\b)",
                                re.I), "facing"))
_DETERMINER_NEXT = r"(?=\s*(?:the|a|an|this|that|its|his|her|their|my|our|your)\b)"
# Relation words a verb of placement may be followed by ("it is park in front ...")
_PLACE_WORDS = (r"(?=\s+(?:in|on|at|near|next|beside|behind|by|outside|opposite|along|between"
                r"|across|close|under|inside|infront|to|there|here)\b)")


_VEHICLE_WORD = re.compile(r"\b(?:" + "|".join(VEHICLE_NOUNS) + r")s?\b", re.I)


def learner_grammar(t: str) -> str:
    """The common slips of English written as a second language, read as meant: a spare "of"
    ("beside of the shop", "between of A and B"), a preposition put for another ("in the left
    of", "next of", "faced to"), "in front" with no "of" before its object ("in front the
    hospital"), and the bare verb "park" after "is" once a vehicle was named ("the car ..., it is
    park in front of X": it is parked there)."""
    t = _SPARE_OF.sub(r"\1", t)
    for said, meant in _FOR_PREPOSITION:
        t = said.sub(meant, t)
    # "on the street side of Broadway": along that road (its kerb), no second street
    t = re.sub(r"\b(?:on|at) the (?:street|road)[\s-]side of\b", "along", t, flags=re.I)
    t = re.sub(r"\bin\s*front\b(?!\s+of\b)" + _DETERMINER_NEXT, "in front of", t, flags=re.I)
    verb = re.search(r"\b(is|are|was|were|be)\s+park\b" + _PLACE_WORDS, t)
    if verb is None or not _VEHICLE_WORD.search(t[:verb.start()]):
        return t  # "This is park next to the river": a park, the article left out
    return t[:verb.start()] + verb.group(1) + " parked" + t[verb.end():]
