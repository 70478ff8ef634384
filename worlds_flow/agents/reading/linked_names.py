"""German names that hold a preposition and the place it names ("Haus am See", "Hotel an der
Oper", "Gasthof zum Löwen", "Cafe im Hof", "Haus auf dem Berg"): the preposition goes on inside
the capitalised name, and the name's class is its head, the word before the preposition, not
a class word of the place after it ("Haus am Park" is a house, not a park). For the chunker
(`mentions.Chunker`) and its name maker."""

from __future__ import annotations

from worlds_flow.agents.reading.tokens import Tok
from worlds_flow.agents.reading.words import name_head, object_word

# A preposition and article written as one word: the place's name follows straight after
_CONTRACTED = frozenset({"am", "im", "zum", "zur", "beim", "vom"})
# A preposition the article follows ("an der Oper", "auf dem Berg", "unter den Linden")
_BEFORE_AN_ARTICLE = frozenset({"an", "auf", "in", "unter", "vor", "hinter", "bei"})
_ARTICLES = frozenset({"der", "dem", "den", "die", "das"})
# German heads that name a building ("Haus", "Gasthof")
_GERMAN_HEADS: dict[str, tuple[str, str | None]] = {
    "haus": ("building", None), "gasthaus": ("building", None), "gasthof": ("building", None),
}


def linked_place_start(toks: list[Tok], j: int) -> int | None:
    """The index of the place's capitalised first word where a German preposition at ``j``
    goes on inside a capitalised name (the word before it capitalised); else None."""
    if j == 0 or not toks[j - 1].cap or toks[j - 1].punct:
        return None
    low = toks[j].low
    k = j + 1 if low in _CONTRACTED else (
        j + 2 if low in _BEFORE_AN_ARTICLE and j + 1 < len(toks) and
        toks[j + 1].low in _ARTICLES else None)
    if k is None or k >= len(toks) or not toks[k].cap or toks[k].punct:
        return None
    return k


def head_before_link(words: list[str]) -> tuple[str, tuple[str, str | None]] | None:
    """The head before a name's German preposition and the (class, subtype) it says ("haus am
    park": "haus", a building; "cafe am markt": a cafe), or None where no such preposition or
    no known head."""
    at = next((k for k, w in enumerate(words) if k and (w in _CONTRACTED or (
        w in _BEFORE_AN_ARTICLE and k + 1 < len(words) and words[k + 1] in _ARTICLES))), None)
    if at is None:
        return None
    head = words[at - 1]
    said = _GERMAN_HEADS.get(head) or name_head(head) or object_word(head)
    return (head, said) if said is not None else None
