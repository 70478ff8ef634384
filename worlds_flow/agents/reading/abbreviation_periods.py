"""Which periods belong to an abbreviation and which end a sentence, as the tokens are cut
("St. Mary-Le-Bow", "W. D. M. Cars", "Hanover St. and X", "Rt. 30"): an abbreviation's period
stays on its token, so a name is not cut at it; before a word that opens a sentence ("... Albert
Rd. Opposite it is ...") the period ends the sentence."""

from __future__ import annotations

import re

_ABBREV = ("st", "dr", "mt", "rd", "ave", "av", "jr", "sr", "ft", "no", "nr", "sq", "ln", "pl",
           "cres", "ter", "blvd", "ct", "hwy", "pkwy", "rt", "rte")

# Capitalised words that open a new sentence after an abbreviation's period ("... Albert Rd.
# Opposite it is ..."): the period ends the sentence, the name does not run on.
_OPENERS = ("The", "It", "It's", "Its", "There", "This", "That", "Opposite", "Next", "Behind",
            "Near", "Across", "Beside", "Between", "Then", "Look", "Find", "Go", "Turn", "Take")
# Street types shortened after a name ("Sendlinger Str.", "Orsino Pl.", "Tamar Ave."): before a
# lower-case word the period is the abbreviation's ("Sendlinger Str. a few doors down"), as a
# new sentence would open with a capital
_STREET_TYPES = ("st", "str", "rd", "ave", "av", "ln", "pl", "sq", "pc", "cres", "ter", "blvd",
                 "ct", "hwy", "pkwy")
# The tokens of a normalised text: initials and abbreviations with their period, words, marks
TOKEN_RE = re.compile(
    r"(?:(?<![\w.])[A-Z]\.(?=\s?[A-Z\u00C0-\u024F]))"  # an initial: "W." "C."
    r"|(?:(?<![\w.])(?:" + "|".join(a.capitalize() for a in _ABBREV) + r")\.(?=\s+"
    r"(?!(?:" + "|".join(_OPENERS) + r")\b)[A-Z]"
    r"|\s+(?:and|or|&|near|by|next|opposite|on|at|in|to|across|past|behind|between|beside"
    r"|outside|off|just|from|with|facing)\b|\s*,))"  # "Hanover St. and X", "Elm St. across"
    r"|(?:(?<![\w.])(?:" + "|".join(a.capitalize() for a in _STREET_TYPES) + r")\.(?=\s+[a-z]))"
    r"|(?:(?<![\w.])(?:Rt|Rte|Hwy|No)\.(?=\s*\d))"  # "Rt. 30", "No. 22": before a number
    # words: "Mary-Le-Bow", "Kettle's", "Friars'", "18-storey", "3rd", "m&s"
    r"|[^\W_][\w'\-]*(?<!-)(?:&[^\W_]+)?"
    r"|[.,;:!?()&]"
)
