"""English written as a second language, read as meant before the text is tokenised: a spare
"of", a preposition put for the English one, a bare verb of placement. Apart from `tokens` because
these are slips of a learner's grammar, not of typing or of text-speak."""

from __future__ import annotations

import re

from worlds_flow.agents.reading import vocab as V
from worlds_flow.agents.reading.nouns import VEHICLE_NOUNS
from worlds_flow.agents.reading.words import object_word
from worlds_flow.perception.lexicon import canonical_colour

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


_SHADE = r"(?:(?:light|dark|pale|deep|bright)\s+)?"
# "Jeep with colour dark green", "a van with the colour white and blue": the colour said after
# the noun "colour", as "of dark green colour" says it
_WITH_COLOUR = re.compile(r"\bwith (?:the |a )?colou?r (?:of )?(" + _SHADE + r"([a-z]+)(?: and "
                          + _SHADE + r"([a-z]+))?)\b", re.I)
# "..., the colour is white and blue", "colour is grey, it is ...": the thing said before is
# that colour, as "it is white and blue" says it
_COLOUR_IS = re.compile(r"(^|[,;]\s*)(?:the |its )?colou?r (?:is|was) (?=" + _SHADE
                        + r"([a-z]+)\b)", re.I)


def colour_said_as_a_noun(t: str) -> str:
    """A colour said with the noun "colour" in a learner's order ("with colour dark green",
    "the colour is white and blue"), read as the colour of the thing described."""
    def _with(m: re.Match[str]) -> str:
        if canonical_colour(m.group(2).lower()) is None or (
                m.group(3) and canonical_colour(m.group(3).lower()) is None):
            return m.group(0)
        return f"of {m.group(1)} colour"

    def _is(m: re.Match[str]) -> str:
        return m.group(0) if canonical_colour(m.group(2).lower()) is None else m.group(1) + "it is "
    return _COLOUR_IS.sub(_is, _WITH_COLOUR.sub(_with, t))


# "on left from it is a park": the side of it a thing is on, "to the left of it"
_SIDE_FROM_IT = re.compile(r"\b(?:on|at|to|in) (?:the )?(left|right)(?: side)? from (it|them)\b",
                           re.I)
# "behind from X", "in front from X": a "from" the relation does not take
_SPARE_FROM = re.compile(r"\b(behind|in front|next|close|near|nearer|closer) from\b", re.I)
# A relation word a place follows ("in front of hotel X"): the article a learner leaves out
_BEFORE_A_PLACE = re.compile(r"\b(in front of|behind|near|next to|beside|opposite|outside|"
                             r"close to|at|by|from) ([a-z]+(?: [a-z]+)?) (?=[A-Z][a-z])")


def _the_kind_before_its_name(m: re.Match[str]) -> str:
    """"in front of hotel Vyshgorod", "behind sport hall X": "the hotel Vyshgorod", a kind (an
    object noun, with a word before it) said before its name, as "the hotel X" is read (one
    place, not "hotel" and "X")."""
    words = m.group(2).split()
    if object_word(words[-1]) is None or any(
            w in V.DETERMINERS or w in _NOT_A_KINDS_WORD for w in words[:-1]):
        return m.group(0)
    return f"{m.group(1)} the {m.group(2)} "


# Words that say no kind before a noun ("near it ...", "at least ...", "from there ...")
_NOT_A_KINDS_WORD = {"it", "them", "there", "here", "and", "or", "of", "to", "in", "on", "is",
                     "are", "least", "most", "about", "around", "where", "which", "what"}


def learner_grammar(t: str) -> str:
    """The common slips of English written as a second language, read as meant: a spare "of"
    ("beside of the shop", "between of A and B"), a preposition put for another ("in the left
    of", "next of", "faced to"), "in front" with no "of" before its object ("in front the
    hospital"), a colour said with the noun "colour" ("with colour dark green"), and the bare
    verb "park" after "is" once a vehicle was named ("the car ..., it is park in front of X":
    it is parked there)."""
    t = colour_said_as_a_noun(_SPARE_OF.sub(r"\1", t))
    t = _SPARE_FROM.sub(r"\1", _SIDE_FROM_IT.sub(r"to the \1 of \2", t))
    t = _BEFORE_A_PLACE.sub(_the_kind_before_its_name, t)
    # "this one is more near of the river": the comparative of "near" said with "more"
    t = re.sub(r"\bmore (near|close)(?: (?:of|to)\b)?", lambda m: {"near": "nearer", "close":
               "closer"}[m.group(1).lower()] + " to", t, flags=re.I)
    for said, meant in _FOR_PREPOSITION:
        t = said.sub(meant, t)
    # "on the street side of Broadway": along that road (its kerb), no second street
    t = re.sub(r"\b(?:on|at) the (?:street|road)[\s-]side of\b", "along", t, flags=re.I)
    t = re.sub(r"\bin\s*front\b(?!\s+of\b)" + _DETERMINER_NEXT, "in front of", t, flags=re.I)
    verb = re.search(r"\b(is|are|was|were|be)\s+park\b" + _PLACE_WORDS, t)
    if verb is None or not _VEHICLE_WORD.search(t[:verb.start()]):
        return t  # "This is park next to the river": a park, the article left out
    return t[:verb.start()] + verb.group(1) + " parked" + t[verb.end():]
