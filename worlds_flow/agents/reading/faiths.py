"""Whose place of worship it is: "the synagogue", "the greek orthodox church", "the mosque". The
map tags it (religion=jewish, denomination=greek_orthodox), so the word is a map fact that
singles the place out among the churches around, not a look from above. Read into the target's
subtype; `grounding.kinds.subtype_fact` checks it against those tags."""

from __future__ import annotations

import re
from collections.abc import Iterable

from worlds_flow.agents.reading.modifiers import DENOMINATIONS, ORDINAL_WORDS, RELIGIONS
from worlds_flow.agents.reading.tokens import Tok

# Nouns that say the faith themselves (the map's religion=*)
FAITH_NOUNS = {"synagogue": "jewish", "synagogues": "jewish", "mosque": "muslim",
               "mosques": "muslim"}
# A nation before a denomination ("orthodox", "catholic": `modifiers.DENOMINATIONS`, the map's
# denomination=*) is part of it ("greek orthodox": greek_orthodox)
_DENOMINATION_NATIONS = {"greek", "russian", "serbian", "romanian", "bulgarian", "armenian",
                         "roman", "old", "ethiopian", "georgian", "ukrainian", "syriac"}
_ARTICLES = ("the", "a", "an", "this", "that", "its", "their")


def opens_a_faith(toks: list[Tok], i: int) -> bool:
    """A nation before a denomination before a lower-case noun ("Ukrainian Orthodox church"):
    the faith of the noun's place, capitalised as adjectives of nations are, not a name ("the
    Greek Orthodox Cathedral" keeps its capitalised head, and is one)."""
    return i + 2 < len(toks) and toks[i].low in _DENOMINATION_NATIONS and \
        toks[i + 1].low in DENOMINATIONS and not toks[i + 2].cap and not toks[i + 2].punct


def faith_of(toks: list[Tok], start: int, end: int) -> str | None:
    """The religion or denomination the target's noun phrase (tokens start..end, back to its
    article) states: "jewish" for "the synagogue", "greek_orthodox" for "the greek orthodox
    church"; None when it states none."""
    k = start - 1
    while k >= 0 and k >= start - 3 and not toks[k].punct and toks[k].low not in _ARTICLES:
        k -= 1
    return faith_in([t.low for t in toks[max(k, 0):end]])


def faith_in(words: list[str]) -> str | None:
    """The religion or denomination some words of the target state ("greek orthodox church";
    a pick's "the Methodist one")."""
    for i, w in enumerate(words):
        if w in DENOMINATIONS:
            nation = words[i - 1] if i > 0 and words[i - 1] in _DENOMINATION_NATIONS else None
            return w if nation is None else f"{nation}_{w}"
        if w in RELIGIONS:
            return RELIGIONS[w]
    return next((FAITH_NOUNS[w] for w in reversed(words) if w in FAITH_NOUNS), None)


def same_faith(have: str, said: str) -> bool:
    """A mapped denomination is the one said, or a branch of it: "catholic" names
    roman_catholic, "orthodox" greek_orthodox."""
    return have == said or have.endswith(f"_{said}")


def named_faith(names: Iterable[str]) -> str | None:
    """The denomination a word of a place's name says, where its map tags none ("St Paul's
    Lutheran Church", "Grace Baptist Chapel", "Greek Orthodox Cathedral of St Sophia"): the
    words of `modifiers.DENOMINATIONS` (and a nation before one), as the words of a description
    are read. Only those English words: a name's compound in another language ("Lutherkirche",
    "Evangelische Kirche") says no denomination here, so such a place is left open."""
    for name in names:
        said = faith_in(re.findall(r"[a-z]+", name.lower()))
        if said is not None and said.split("_")[-1] in DENOMINATIONS:
            return said
    return None


def denomination_named(words: list[str]) -> bool:
    """A name of two or more words ending in a denomination ("First Baptist", "Grace
    Methodist") is a church's short name, its class word left unsaid as people say it: the name
    stands for a place of worship, as "First Baptist Church" does."""
    return len(words) > 1 and words[-1] in DENOMINATIONS


def ordinal_church_name(toks: list[Tok], i: int) -> bool:
    """"First Baptist", "Second Presbyterian": a capitalised ordinal before a capitalised
    denomination opens a church's name (congregations are numbered so), no ordinal of a pick."""
    return i + 1 < len(toks) and toks[i].cap and toks[i + 1].cap and \
        toks[i].low in ORDINAL_WORDS and toks[i + 1].low in DENOMINATIONS
