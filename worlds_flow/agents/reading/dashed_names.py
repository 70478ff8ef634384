"""A name set off by a free-standing dash ("the garden beside the church -- Praça X, about
4,000 m2", "the lawn by the library - Orrin Court"): an apposition, as a colon sets one off, so
the dash ends the phrase before it (the church's name does not run on into the garden's) and the
name after it is said of the object before (`target.name_of_target` reads a name after a colon
as the sought object's). A dash inside a name ("AETP - Creche e Jardim": a capitalised word of
no name head before it) and a dash before a lower-case word or an article (a clause set off,
`openers`) are left as written, and so is a single hyphen between two place names ("Hastings
Park - Empire Fields"): the map's own way of naming a ground inside a park, one name."""

from __future__ import annotations

import re

from worlds_flow.agents.reading.words import name_head, object_word

# A word, a spaced dash (hyphen, double hyphen, en or em dash), a capitalised word
_SPACED_DASH = re.compile(
    r"(?P<word>[^\W\d_][\w'.]*)\s+(?P<dash>--?|\u2013|\u2014)\s+"
    r"(?=(?P<next>[A-Z\u00C0-\u00DE][\w']*)(?P<more>(?:\s+[A-Z\u00C0-\u00DE][\w'-]*)*))")
# The classes of a place that holds grounds of its own ("X Park", "X Square", "X Fields"): two
# such names on either side of a single hyphen are one compound name
_PLACE_CLASSES = frozenset({"park", "grass", "plaza", "pitch", "landuse"})
# Capitalised words after a dash that open a clause or a phrase of their own, no name
_NO_NAME = frozenset({"the", "a", "an", "it", "it's", "its", "this", "that", "there", "these",
                      "those", "i", "we", "you", "he", "she", "they", "not", "no"})


# A spaced dash before "the" and a capitalised name that closes the sentence ("... on the corner
# of X and Y -- the Hallintorakennus."): that name is said of the object before, as a bare one
# is; a dash before "the" and anything else opens a phrase or a clause of its own
_DASHED_CLOSING_NAME = re.compile(
    r"(?<=[^\W\d_])\s+(?:--?|\u2013|\u2014)\s+(?=the\s+(?:[A-Z\u00C0-\u00DE][\w'-]*\s*){1,4}"
    r"(?:[.!?]|$))")


def dashes_as_colons(text: str) -> str:
    """The text with each dash that sets a name off after a lower-case word or a name's head,
    or that sets off "the" and a name closing the sentence, written as a colon (see the
    module)."""
    return _DASHED_CLOSING_NAME.sub(": ", _SPACED_DASH.sub(_as_colon, text))


def _as_colon(m: re.Match[str]) -> str:
    word, nxt = m.group("word"), m.group("next")
    ends_phrase = word[:1].islower() or name_head(word.lower()) is not None
    if not ends_phrase or nxt.lower() in _NO_NAME or _compound_place_name(m):
        return m.group(0)
    return word + ": "


def _compound_place_name(m: re.Match[str]) -> bool:
    """A single hyphen between a place name's head and a capitalised name ending in one."""
    if m.group("dash") != "-" or not m.group("word")[:1].isupper():
        return False
    last = (m.group("next") + m.group("more")).split()[-1].lower()
    return all((h := name_head(w) or object_word(w)) is not None and h[0] in _PLACE_CLASSES
               for w in (m.group("word").lower(), last))
