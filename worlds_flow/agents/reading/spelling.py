"""Misspelt object nouns ("the white truk", "the middle of the feild"): one slip of the keyboard
away from exactly one noun of the vocabulary. Names are matched fuzzily by grounding; this is for
the generic nouns that decide the target's and the anchors' classes."""

from __future__ import annotations

from functools import lru_cache

from worlds_flow.agents.reading import vocab as V
from worlds_flow.agents.reading.name_heads import ROAD_HEADS
from worlds_flow.agents.reading.words import known, name_head

# Nouns long enough that one slip cannot turn another word into them by chance ("car", "lot").
_NOUNS = frozenset(w for w in (*V._VEHICLES, *V._PRIOR) if len(w) >= 4 and " " not in w)


def _vocabulary(low: str) -> bool:
    """A word of the reading's own vocabulary, a measure or group noun included ("a patch of
    grass" is no slip of "path"): never read as a slip of another word."""
    return known(low) or low in V.MEASURE_NOUNS or low in V.GROUP_NOUNS


def _deletions(w: str) -> set[str]:
    return {w[:i] + w[i + 1:] for i in range(1, len(w))}  # the first letter is never slipped


@lru_cache(maxsize=1)
def _by_deletion() -> dict[str, frozenset[str]]:
    out: dict[str, set[str]] = {}
    for n in _NOUNS:
        for d in _deletions(n):
            out.setdefault(d, set()).add(n)
    return {k: frozenset(v) for k, v in out.items()}


def _slips_of(low: str, words: frozenset[str]) -> set[str]:
    """The words of ``words`` that ``low`` is one slip of: a letter left out, one too many or
    two swapped (the first letter is kept)."""
    fits = {w for w in words if low in _deletions(w)}  # a letter left out
    fits |= {d for d in _deletions(low) if d in words}  # a letter too many
    fits |= {s for i in range(1, len(low) - 1)
             if (s := low[:i] + low[i + 1] + low[i] + low[i + 2:]) in words}  # two swapped
    return fits


@lru_cache(maxsize=4096)
def misspelt_noun(low: str) -> str | None:
    """The one noun a word outside the vocabulary is a slip of: a letter left out ("truk"), one
    too many ("buildding") or two swapped ("feild"); a substitution ("horse"/"house") is a word of
    its own too often, and the first letter is kept. None when no or several nouns fit."""
    if len(low) < 4 or not low.isalpha() or _vocabulary(low) or name_head(low) is not None:
        return None
    fits = set(_by_deletion().get(low, ()))  # a letter left out (indexed: many nouns)
    fits |= {d for d in _deletions(low) if d in _NOUNS}  # a letter too many
    fits |= {s for i in range(1, len(low) - 1)
             if (s := low[:i] + low[i + 1] + low[i] + low[i + 2:]) in _NOUNS}  # two swapped
    return next(iter(fits)) if len(fits) == 1 else None


def opens_a_compound(low: str, after: str) -> bool:
    """The word and the one after it are a multi-word noun ("health club", "tram stop"): the
    first is no slip of another noun ("a health club" is no heath)."""
    return (low, after) in V.COMPOUNDS


@lru_cache(maxsize=1)
def _compound_ends() -> dict[str, frozenset[str]]:
    out: dict[str, set[str]] = {}
    for words in V.COMPOUNDS:
        if len(words) == 2 and len(words[1]) >= 4:
            out.setdefault(words[0], set()).add(words[1])
    return {k: frozenset(v) for k, v in out.items()}


@lru_cache(maxsize=4096)
def misspelt_compound_end(first: str, low: str) -> str | None:
    """The word a slip after the first word of a compound stands for: the one word that ends
    a compound of it ("the petrol staion" -> station, "the car prak" -> park); None when it
    is none or several, or a known word."""
    ends = _compound_ends().get(first)
    if not ends or len(low) < 4 or not low.isalpha() or _vocabulary(low):
        return None
    fits = _slips_of(low, ends)
    return next(iter(fits)) if len(fits) == 1 else None


# One-word prepositions of place long enough that one slip of them is no other word
# ("Oppposite", "bhind", "betwen"), and "in front" run together ("infornt" = "infront");
# short ones ("near", "by") are not guessed.
_PREPOSITIONS = frozenset({"opposite", "behind", "beside", "between", "across", "alongside",
                           "outside", "inside", "underneath", "beneath", "facing", "towards",
                           "overlooking", "adjacent", "infront"})


@lru_cache(maxsize=4096)
def misspelt_preposition(low: str) -> str | None:
    """The preposition of place a word outside the vocabulary is one slip of ("oppposite" ->
    opposite); None when it is none, several, or a known word or name head."""
    if len(low) < 5 or not low.isalpha() or _vocabulary(low) or name_head(low) is not None:
        return None
    fits = _slips_of(low, _PREPOSITIONS)
    return next(iter(fits)) if len(fits) == 1 else None


# Part nouns long enough that one slip of them is no other word ("midle", "cornr", "bottm")
_PARTS = frozenset(w for w in V.PART_NOUNS if len(w) >= 5)


@lru_cache(maxsize=4096)
def misspelt_part(low: str) -> str | None:
    """The part noun a word outside the vocabulary is one slip of ("midle" -> middle, in "in
    the midle of the green"); None when it is none, several, or a known word or name head."""
    if len(low) < 4 or not low.isalpha() or _vocabulary(low) or name_head(low) is not None:
        return None
    fits = _slips_of(low, _PARTS)
    return next(iter(fits)) if len(fits) == 1 else None


# Street words long enough that one slip of them is no other word ("Stret", "Avenu", "Stree").
_ROAD_HEADS = frozenset(w for w in ROAD_HEADS if len(w) >= 6)
# Abbreviations of street words as other languages' writers shorten them ("SW 5th Av").
_ROAD_SHORTS = {"av": "ave", "str": "street"}


@lru_cache(maxsize=4096)
def misspelt_road_head(low: str) -> str | None:
    """The street word that the last word of a name is a slip or a foreign shortening of
    ("Burnside Stret" -> street, "5th Av" -> ave); None when it is none or a known word."""
    if low in _ROAD_SHORTS:
        return _ROAD_SHORTS[low]
    if len(low) < 5 or not low.isalpha() or _vocabulary(low) or name_head(low) is not None:
        return None
    fits = _slips_of(low, _ROAD_HEADS)
    return next(iter(fits)) if len(fits) == 1 else None


# One-word colour names long enough that one slip of them is no other word ("blu", "yelow").
_COLOURS = frozenset(w for w in V.COLOUR_WORDS if len(w) >= 4 and " " not in w)


@lru_cache(maxsize=4096)
def misspelt_colour(low: str) -> str | None:
    """The colour word a word outside the vocabulary is one slip of ("blu" -> blue); None when
    it is none, a known word or name head, or a slip of colours of two palette names."""
    if len(low) < 3 or not low.isalpha() or _vocabulary(low) or name_head(low) is not None:
        return None
    fits = _slips_of(low, _COLOURS)
    return next(iter(fits)) if len({V.COLOUR_WORDS[w] for w in fits}) == 1 else None
