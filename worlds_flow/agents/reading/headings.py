"""Headings before a colon at a sentence start: a form field's label ("Vehicle:", "Target
location:"), which names no object of the map, or a place's name ("Harlow Street:", "john
stenbergin ranta:"), which is an anchor. Apart from tokenising because they read tokens in
context, as mentions and lower-case names do."""

from __future__ import annotations

import re
from typing import TYPE_CHECKING

from worlds_flow.agents.reading.discourse import CONNECTORS, LABEL_WORDS, ROAD_LABELS
from worlds_flow.agents.reading.name_heads import BRIDGE_SUFFIXES, SQUARE_SUFFIXES, STREET_SUFFIXES
from worlds_flow.agents.reading.way_headings import way_heading_end
from worlds_flow.agents.reading.words import known, name_head, object_word

if TYPE_CHECKING:  # (the tokeniser reads `dashed_labels` before it makes tokens)
    from worlds_flow.agents.reading.tokens import Tok

# A street number after a street's name ("Elm Road 12", "12a")
_HOUSE_NUMBER = re.compile(r"\d+[a-z]?")
# The labels of a form's field for where the object is ("Location:", "Where:")
_PLACE_LABELS = {"location", "where", "place", "position"}
# "Location - X.", "Target - blue hatchback.": one to three words at a sentence start, the last
# a label word, then a dash set off by spaces
_DASHED_LABEL = re.compile(r"(^|[.!?;]\s+)((?:[A-Za-z]+\s+){0,2}([A-Za-z]+))\s+[-\u2013\u2014]+\s+")


def field_label_end(toks: list[Tok], i: int) -> int | None:
    """Where the text after a form field's label begins: one to three words at a sentence start,
    the last a label word, then a colon ("Vehicle:", "Subject vehicle:", "Target location:").
    The label names a field, no object of the map. So does a heading of up to four words before
    a colon when the object itself is named after the colon and the heading's last word names no
    object ("Drop-off: grey van", "Service job: the outdoor pool", "Area for checking: the
    track"); "Car park: the multi-storey one" names its object before the colon."""
    if i > 0 and toks[i - 1].low not in (".", "!", "?", ";"):
        return None
    way = way_heading_end(toks, i)
    if way is not None:
        return way  # "Up the clock tower: the viewpoint in X": a stage of the way, no object
    for k in range(i + 1, min(i + 5, len(toks))):
        if not toks[k].punct:
            continue
        if toks[k].low != ":" or _a_name(toks[i:k]) or _an_address(toks[i:k]) or \
                lower_name_heading_end(toks, i):
            return None
        if toks[k - 1].low in LABEL_WORDS and k <= i + 3:
            return k + 1
        if object_word(toks[k - 1].low) is None and any(
                object_word(t.low) is not None for t in _clause_after(toks, k + 1)):
            return k + 1
        return None
    return None


def _a_name(words: list[Tok]) -> bool:
    """"Harlow Street:", "Elm Green:": a heading of two or more capitalised words, one before
    the last no word of the vocabulary (a name's own word), none a label word but a last one
    that ends place names (`name_head`: Street, Road), is a place's name, not a field's label
    ("Subject Vehicle:", "Target Street:", "Car Park:", "Drop-off Point:"). A name's
    lower-case links ("Seamonster and the Mermaid:", "Bank of Lisbon:") leave it a name."""
    last = words[-1].low if words else ""
    if len(words) == 1:
        return _a_one_word_name(words[0])
    return len(words) >= 2 and words[-1].cap and \
        all(t.cap or t.low in CONNECTORS for t in words) and \
        (any(not known(t.low) for t in words[:-1]) or _a_street_name(words)) and \
        not any(t.low in LABEL_WORDS for t in words[:-1]) and \
        (last not in LABEL_WORDS or name_head(last) is not None)


def _an_address(words: list[Tok]) -> bool:
    """"Alphamarkt 3:", "Ostrava Ring 12:": capitalised words, one of them a name's own word
    (outside the vocabulary), and then a street number head the description with the target's
    own address, no form field's label ("Platform 9:", "Phase 2:" stay labels)."""
    return len(words) >= 2 and _HOUSE_NUMBER.fullmatch(words[-1].low) is not None and \
        all(t.cap for t in words[:-1]) and any(not known(t.low) for t in words[:-1])


def _a_one_word_name(word: Tok) -> bool:
    """"Sjöjungfru:", "Wendlerstrasse:": one capitalised word (not shouted: "TASK:" is a label)
    that is no label word and whose own letters say it is a proper name, a letter English
    words never carry ("ö", "ß", "é") or a place's glued class ending ("-strasse", "-katu",
    "-platz"), names the sought object or the place it is in, not a form field's label. An
    English-looking word ("Destination:", "Drop-off:") stays a label: nothing tells it apart."""
    low = word.low
    if not word.cap or word.text.isupper() or low in LABEL_WORDS or known(low):
        return False
    glued = any(low.endswith(s) and len(low) >= len(s) + 3
                for s in (*STREET_SUFFIXES, *BRIDGE_SUFFIXES, *SQUARE_SUFFIXES))
    return glued or any(c.isalpha() and not c.isascii() for c in low)


def _a_street_name(words: list[Tok]) -> bool:
    """"Station Road:", "High Street:": capitalised words that end in a way word name a street
    even when every word is an everyday one and the way word is a label's ("Street:", "Road:"
    alone are labels); as a heading it is the street the target is on. Everyday words that end
    in no way word stay a label ("Car Park:", "Drop-off Point:"), as do ones whose way word is
    another label's ("Meeting Place:")."""
    last = words[-1].low
    head = name_head(last)
    return head is not None and head[0] == "road" and (
        last not in LABEL_WORDS or last in ROAD_LABELS)


def lower_name_heading_end(toks: list[Tok], i: int) -> int | None:
    """"john stenbergin ranta: the seven-storey block ...": a lower-case heading at a sentence
    start of two to four words, two or more of them outside the vocabulary (a name's own words;
    "drop-off point:", "service job:" are labels of known words), and no label word, is a
    place's name, as "Harlow Street:" is (`_a_name`); the end of the name, or None."""
    if i > 0 and toks[i - 1].low not in (".", "!", "?", ";"):
        return None
    k = next((k for k in range(i, min(i + 5, len(toks))) if toks[k].punct), None)
    if k is None or k - i < 2 or toks[k].low != ":" or k + 1 >= len(toks):
        return None
    words = toks[i:k]
    if any(t.cap or not t.low.isalpha() or t.low in LABEL_WORDS for t in words):
        return None
    unknown = sum(not known(t.low) and name_head(t.low) is None for t in words)
    return k if unknown >= 2 else None


def _clause_after(toks: list[Tok], k: int) -> list[Tok]:
    """The tokens from k up to the next punctuation mark."""
    out: list[Tok] = []
    for t in toks[k:]:
        if t.punct:
            break
        out.append(t)
    return out


def dashed_labels(text: str) -> str:
    """"Location - Rockbourne Allotments.", "Target - blue hatchback.": a form's field label set
    off by a spaced dash is the label before a colon ("Location:"), so the heading is read as
    one (a dash after a name, "X Park - the square by Y", describes the named place)."""
    return _DASHED_LABEL.sub(lambda m: f"{m.group(1)}{m.group(2)}: " if _a_label(
        m.group(2).split()) else m.group(0), text)


def _a_label(words: list[str]) -> bool:
    """A field's label: its last word a label word, each one before it a label word too or in
    lower case ("Subject vehicle", "Target location"); "The Living Roof", "Elm Roof" are
    names ending in a label word."""
    return words[-1].lower() in LABEL_WORDS and all(
        w.lower() in LABEL_WORDS or w.islower() and w not in ("the", "a", "an")
        for w in words[:-1])


def place_heading(toks: list[Tok]) -> bool:
    """"Location: Rockbourne Allotments.", "Where: the X car park.": a sentence of a location
    label and then a place only (no relation word before it: "Location: behind X" places the
    target itself) heads the form: it says where the object named after it is, and names no
    sought object of its own (`sought`, with a later sentence that names one)."""
    if not location_label(toks):
        return False
    k = 3 if toks[2].low in ("the", "a", "an") else 2
    return k < len(toks) and (toks[k].cap or object_word(toks[k].low) is not None)


def location_label(toks: list[Tok]) -> bool:
    """The sentence opens with the label of a field for where the object is ("Location:",
    "Where:"), and something follows it."""
    return len(toks) >= 3 and toks[1].low == ":" and toks[0].low in _PLACE_LABELS
