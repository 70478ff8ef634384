"""Single words as the reading sees them: object nouns (-> SWS class), colour words, modifiers,
name heads, and which words belong to the vocabulary (a lower-case word outside it may be part of
a name). The phrase grammar (`mentions`) and the later stages build on these."""

from __future__ import annotations

import re
from functools import lru_cache

from worlds_flow.agents.reading import vocab as V
from worlds_flow.agents.reading.modifiers import RELIGIONS
from worlds_flow.agents.reading.name_heads import NAME_HEADS
from worlds_flow.perception import lexicon

_MOD_OK = {"very", "multi", "light", "dark", "bright", "big", "large", "small", "long",
            "narrow", "tall", "open", "massive", "other", "another", "same", "identically",
            "colored", "coloured", "color", "colour", "first", "second", "third", "last",
            "final", "few", "lower", "upper", "roofed", "roof", "lane", "one", "two", "three",
            "both", "multiple", "several", "many", "lot", "little", *V.USE_ADJECTIVES}
# How a house's walls are finished ("a pebbledash one", "the rendered house", "a thatched
# cottage"): words that describe it and tell it apart, with no attribute value of their own
_WALL_FINISHES = {"pebbledash", "pebbledashed", "pebble-dashed", "rendered", "stuccoed",
                  "whitewashed", "half-timbered", "thatched", "weatherboarded"}
_LEX_VEHICLES = lexicon.vehicle_type_words()

# "a Transit-type van", "a Tudor-style house": a make or style named as a kind, not a name
KIND_OF = re.compile(r"[\w']+-(type|style|like)")


@lru_cache(maxsize=4096)
def object_word(low: str) -> tuple[str, str | None] | None:
    """(class, subtype) of a single object noun, vehicles first; plurals too."""
    low = low.rstrip("'")
    for w in (low, low[:-1] if low.endswith("s") else None,
              low[:-2] if low.endswith("es") else None,
              low[:-3] + "y" if low.endswith("ies") else None,  # "lorries", "nurseries"
              low.replace("s-of-", "-of-", 1) if "s-of-" in low else None):  # "places-of-worship"
        if not w:
            continue
        if w in V._VEHICLES:
            return ("vehicle", V._VEHICLES[w])
        lex = _LEX_VEHICLES.get(w)
        if lex is not None:
            return ("vehicle", lex)
        if w in V._PRIOR:
            return V._PRIOR[w]
    return None


@lru_cache(maxsize=4096)
def colour_of(low: str) -> str | None:
    """A colour word ("grey", "reddish", "bluish") -> its palette or family name."""
    if low in V.COLOUR_WORDS:
        return V.COLOUR_WORDS[low]
    if "-" in low:  # a shade named by a thing: "petrol-blue", "bottle-green" is that colour
        head, tail = low.rsplit("-", 1)
        if tail in ("ish", "y"):  # a hedged colour said apart: "silver-ish", "red-ish", "green-y"
            return colour_of(head)
        return colour_of(tail)
    m = re.fullmatch(r"([a-z]+?)(?:d?ish)", low)
    if m:
        base = {"redd": "red", "blu": "blue", "purpl": "purple", "whit": "white"}.get(
            m.group(1), m.group(1))
        return V.COLOUR_WORDS.get(base)
    return None


_GONE = {"went", "drove", "flew", "came", "come", "coming", "moving", "rode",
         # verbs of going whose base form is also a noun ("the cycle lane", "a bike ride", "a
         # jog"): only their -ing / -ed forms say a going ("Cycling down X, ...")
         "cycling", "cycled", "riding", "biking", "biked", "jogging", "jogged", "strolling",
         "strolled", "wandering", "wandered", "hiking", "hiked"}


@lru_cache(maxsize=4096)
def route_verb(low: str) -> bool:
    """A verb of going in any form ("head", "heading", "walks", "drove", "travelling")."""
    if low in V.ROUTE_VERBS or low in _GONE:
        return True
    for v in V.ROUTE_VERBS:
        stem = v[:-1] if v.endswith("e") else v
        if low in (f"{stem}ing", f"{v}s", f"{stem}ed", f"{v}{v[-1]}ing", f"{v}{v[-1]}ed"):
            return True
    return False


def heading_word(low: str) -> bool:
    """"Westbound", "north-bound": the direction one travels in, said as one word; like a verb
    of going it opens a way ("Westbound on X, turn right into Y; ..."), never a name."""
    stem = low.removesuffix("bound").rstrip("-")
    return low.endswith("bound") and stem in V.DIRECTIONS


_GAZE_VERBS = ("look", "face", "gaze", "stare")


@lru_cache(maxsize=4096)
def gaze_verb(low: str) -> bool:
    """A verb of looking in a direction in any form ("looking", "faces", "stared"): what one
    looks down or up is a way the viewer stands on ("looking down Wharf Lane")."""
    for v in _GAZE_VERBS:
        stem = v[:-1] if v.endswith("e") else v
        if low in (v, f"{v}s", f"{stem}ing", f"{stem}ed"):
            return True
    return False


# Verbs of a way's or an area's extent ("a path that runs along X", "it stretches from A to B")
_EXTENT_VERBS = ("run", "lead", "stretch", "extend", "cut", "wind", "cross")


@lru_cache(maxsize=4096)
def extent_verb(low: str) -> bool:
    """A verb of going or of a way's extent in any form ("goes", "runs", "leading", "cuts")."""
    if route_verb(low) or low in ("goes", "gone"):
        return True
    return any(low in (v, f"{v}s", f"{v}es", f"{v}ing", f"{v}{v[-1]}ing") for v in _EXTENT_VERBS)


# Verbs of where a way ends or begins ("where the funicular comes out", "where X starts")
_WAY_END_VERBS = ("come", "end", "start", "begin", "finish", "emerge", "stop")


@lru_cache(maxsize=4096)
def said_of_a_way(low: str) -> bool:
    """The -s form of a verb of going, of a way's extent or of its end ("comes", "runs",
    "ends"): it follows a name ("where the Elm Tramway comes out"), never ends one."""
    return low.endswith("s") and (extent_verb(low) or low[:-1] in _WAY_END_VERBS or
                                  low.endswith("es") and low[:-2] in _WAY_END_VERBS)


@lru_cache(maxsize=4096)
def shape_of(low: str) -> str | None:
    """A shape word -> its value: "round", "L-shaped"; any "<thing>-shaped" is that shape
    ("kidney-shaped" -> kidney_shaped). A lone letter is no shape ("a u cant miss")."""
    if len(low) > 1 and low in V.SHAPE_WORDS:
        return V.SHAPE_WORDS[low]
    m = re.fullmatch(r"([a-z]+)-shaped", low)
    if m is None:
        return None
    # a shape noun is the shape it names ("rectangle-shaped" is rectangular)
    return V.SHAPE_WORDS.get(m.group(1)) or V.MEASURE_NOUNS.get(m.group(1)) or \
        f"{m.group(1)}_shaped"


def shape_at(words: list[str], k: int) -> str | None:
    """The shape word at k; "round" before an article is the preposition ("the car park round
    the back", as the British say "around"), no shape."""
    if words[k] == "round" and words[k + 1:k + 2] and words[k + 1] in (
            "the", "a", "an", "its", "their", "this", "that", "my", "your", "our"):
        return None
    return shape_of(words[k])


@lru_cache(maxsize=4096)
def is_modifier_word(low: str) -> bool:
    """A word that may stand before a head noun (colour, size, count, material, ...)."""
    return (colour_of(low) is not None or low in V.SIZE_WORDS or low in V.SHAPE_WORDS
            or low in V.MATERIAL_WORDS or low in V.ROOF_SHAPE_WORDS or low in _MOD_OK
            or low in V.NUMBER_WORDS or low in V.ORDINAL_WORDS or low in V.SUPERLATIVE_WORDS
            or low in V.EXTREME_WORDS or low in V.COMPARATIVE_WORDS
            or bool(re.fullmatch(r"\d+(st|nd|rd|th)?", low))
            or bool(re.fullmatch(r"[\w]+-(shaped|storey|story|level|colou?red|toned?)", low))
            or bool(KIND_OF.fullmatch(low)) or low in V.DENOMINATIONS or low in RELIGIONS
            or low.endswith("-colored") or low.endswith("-coloured") or low in V.LEVEL_WORDS
            or low in _WALL_FINISHES)


@lru_cache(maxsize=4096)
def known(low: str) -> bool:
    """A word of the reading's vocabulary (not a name word when lower-case)."""
    return (low in V.COMMON or low in V.DETERMINERS or object_word(low) is not None
            or is_modifier_word(low) or low in V.FEATURE_NOUNS or low in V.PART_NOUNS
            or low in V.DIRECTIONS)


def verb_or_adverb(low: str) -> bool:
    """An English participle or adverb ("counting", "reversed", "-ly"): it follows a name or a
    noun ("Blue SUV reversed in ..."), never ends one ("-eed" words are nouns: "tweed")."""
    return len(low) > 4 and (low.endswith(("ing", "ly")) or
                             low.endswith("ed") and not low.endswith("eed"))


@lru_cache(maxsize=4096)
def name_head(low: str) -> tuple[str, str | None] | None:
    """(class, subtype) a proper name ending in this word has ("Road", "Church", "Hotel")."""
    low = low.rstrip("'.")
    return NAME_HEADS.get(low) or (NAME_HEADS.get(low[:-1]) if low.endswith("s") else None)
