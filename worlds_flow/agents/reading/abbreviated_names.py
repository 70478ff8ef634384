"""Names written with an abbreviation inside them, as German-speaking writers shorten them.

A saint's or title's short form joined to the rest of the name by a hyphen ("St.-Anna-Kirche",
"Dr.-Weber-Haus", "Hl.-Kreuz-Kirche") and a street or square whose generic part is shortened in the
word itself ("Blumenstr.", "Max-Joseph-Pl.") carry a period that is the abbreviation's: left as
written, it ends the sentence in mid-name, so the target is read from "St" and what follows is
lost. The short form joined by a hyphen loses its period (grounding folds the saint's forms); the
shortened generic part is written in full, so the name is the map's and its class is read from it
("-straße" a road). A separate "Str." or "Pl." after a name ("Main Str.") is left as it is: it may
be an English street word.
"""

from __future__ import annotations

import re

# A capitalised short form of up to four letters, its period, a hyphen and the name's next word:
# a period before a hyphen never ends a sentence.
_HYPHENED = re.compile(r"\b([A-Z][a-z]{0,3})\.-(?=[A-Z\u00C0-\u00DE])")
# The generic part of a German street or square name shortened inside the word: glued to it in
# lower case ("Blumenstr.", "Hubertuspl.") or after a hyphen ("Max-Joseph-Str.", "Ostermaier-Pl.").
_GLUED = re.compile(r"\b([A-Z\u00C0-\u00DE][\w-]*?[a-z\u00DF-\u00FF])(str|pl)\.")
_AFTER_HYPHEN = re.compile(r"\b([A-Z\u00C0-\u00DE][\w-]*-)(Str|Pl)\.")
_IN_FULL = {"str": "straße", "pl": "platz", "Str": "Straße", "Pl": "Platz"}
# After the shortened word a capital or the text's end: its period also ends the sentence
_SENTENCE_GOES_ON = re.compile(r"(?!\s+[A-Z\u00C0-\u00DE]|\s*$)")


def unabbreviated(text: str) -> str:
    """The text with its abbreviations inside names undone (see the module)."""
    text = _HYPHENED.sub(r"\1-", text)
    text = _AFTER_HYPHEN.sub(lambda m: _in_full(m, text), text)
    return _GLUED.sub(lambda m: _in_full(m, text), text)


def _in_full(m: re.Match[str], text: str) -> str:
    """The name with its generic part in full, and the period kept where the sentence ends."""
    stop = "" if _SENTENCE_GOES_ON.match(text, m.end()) else "."
    return m.group(1) + _IN_FULL[m.group(2)] + stop
