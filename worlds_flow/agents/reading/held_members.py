"""What a named place holds and which of its members a description picks ("John Park has
several ball fields. Find the biggest of them.", "X is tiny, with three lawns", "four ponds and
three plots ... the biggest of the plots"): the held groups, a later pick among them, and the
one member sought. Apart from `wholes`, which finds where a named whole's part, pieces or
contents are sought, because these read only the words of the holding and of the pick."""

from __future__ import annotations

from dataclasses import replace

from worlds_flow.agents.reading import vocab as V
from worlds_flow.agents.reading.access import is_access_word
from worlds_flow.agents.reading.generics import Mention
from worlds_flow.agents.reading.sentence import SentenceParse
from worlds_flow.agents.reading.side_picks import picks_a_side
from worlds_flow.agents.reading.words import is_modifier_word


def _picks_by(word: str) -> bool:
    """A word that picks one of a group before "one" ("the smaller one", "the western one")."""
    return word in V.SUPERLATIVE_WORDS or word in V.COMPARATIVE_WORDS or \
        word in V.EXTREME_WORDS or picks_a_side(word)


# Quantities said before the objects a place holds ("X has lots of lawns", "a couple of
# ponds"): no noun of their own (`generics` reads none), so the objects' noun follows them
_QUANTITIES = (("a", "lot", "of"), ("lots", "of"), ("plenty", "of"), ("loads", "of"),
               ("a", "couple", "of"), ("a", "number", "of"), ("a", "bunch", "of"),
               ("a", "handful", "of"), ("dozens", "of"), ("a", "few"))


def past_a_quantity(low: list[str], k: int) -> int:
    """The token after a quantity phrase that starts at k ("lots of", "a couple of"); k where
    none starts there."""
    return k + next((len(q) for q in _QUANTITIES if tuple(low[k:k + len(q)]) == q), 0)


# Classes of a named place that holds other objects ("Douglas Park: ...", the place's pitches)
HOLDERS = {"park", "school", "landuse", "grass"}


def picked_from(held: Mention, later: list[str]) -> bool:
    """The words after a plural held noun pick one of its members: "the biggest of them", "of
    the three" (the count said before), "the one ...", "the western one", "the football one"
    (a word that with the held noun names a kind: a football pitch), "of the lawns" (its
    noun)."""
    counts = {str(held.number), *(w for w, n in V.NUMBER_WORDS.items() if n == held.number)} \
        if held.number is not None else set()
    noun = held.head.rstrip("s")
    return any(a == "of" and (b in ("them", "these", "those") or b == "the" and (
        c in counts or bool(noun) and c.rstrip("s") == noun))
               or a == "the" and (b == "one" or c == "one" and (
                   _picks_by(b) or member_kind(b, held.head) is not None))
               for a, b, c in zip(later, later[1:], [*later[2:], ""], strict=False))


def meant_not_the_other(held: Mention, later: list[SentenceParse]) -> bool:
    """A later sentence "The lawn, not the church." says which of the two said before is
    meant: the held object (its noun first), not the place that has it."""
    return any([t.low for t in p.toks[:4]] == ["the", held.head, ",", "not"] for p in later)


def fragment_pick(openings: list[list[str]]) -> bool:
    """A later sentence that is a verbless pick with no article: "Biggest one, maybe 600 m2.",
    "Smallest of them.", "North one." (its first words)."""
    return any(len(w) >= 2 and _picks_by(w[0]) and (
        w[1] in ("one", "ones") or w[1:3] in (["of", "them"], ["of", "these"], ["of", "those"]))
        for w in openings)


def said_of_the_held(low: list[str], start: int, held: Mention) -> bool:
    """The words from ``start`` to the held noun only count or describe it ("has four private
    car parks": the count, then who may go in)."""
    return all(w.isdigit() or w in V.NUMBER_WORDS or is_modifier_word(w) or is_access_word(w)
               for w in low[start:held.start])


# Words that say what a named place is before "with" ("X is tiny, with three lawns")
_BEING = ("is", "'s", "was")


def with_after_its_predicate(sp: SentenceParse, name: Mention) -> int | None:
    """The token of "with" after a predicate of the named place that names nothing ("X is
    tiny, with three lawns", "X is quite small with two ponds"): what it is with, it holds, as
    "X has three lawns" says; None where the sentence goes on otherwise."""
    toks = sp.toks
    if toks[name.end].low not in _BEING:
        return None
    for k in range(name.end + 1, min(len(toks), name.end + 6)):
        if toks[k].low == "with":
            said = any(name.end < m.start < k for m in sp.mentions)
            return None if said or k == name.end + 1 else k
        if toks[k].punct and toks[k].low != ",":
            return None
    return None


def held_list(sp: SentenceParse, first: Mention) -> list[Mention]:
    """The plural groups a place holds, listed from ``first`` ("four ponds and three plots",
    "two courts, a pavilion and three lawns"): generic mentions of a class joined by "and" or a
    comma."""
    out = [first]
    low = [t.low for t in sp.toks]
    for m in sp.mentions[sp.mentions.index(first) + 1:]:
        if m.kind != "generic" or m.cls is None or \
                low[out[-1].end:m.start] not in (["and"], [","], [",", "and"]):
            break
        out.append(m)
    return out


def group_picked(listed: list[Mention], later: list[str]) -> Mention:
    """Of the groups a place holds, the one a later pick names: by its count ("the biggest of
    the three": the group of three) or by its noun ("the biggest of the plots"); the first where
    the pick says neither, or names several."""
    if len(listed) == 1:
        return listed[0]
    said = [a == "the" and b for a, b in zip(later, later[1:], strict=False)]
    by_count = [m for m in listed if m.plural and m.number is not None and any(
        b and (b == str(m.number) or V.NUMBER_WORDS.get(b) == m.number) for b in said)]
    if len(by_count) == 1:
        return by_count[0]
    by_noun = [m for m in listed if m.head and m.head.rstrip("s") in
               {w.rstrip("s") for w in later}]
    return by_noun[0] if len(by_noun) == 1 else listed[0]


def member_kind(word: str, head: str) -> tuple[str, str | None] | None:
    """(class, subtype) of a member of a group of ``head`` picked by ``word`` ("the football
    one" of "three pitches": a football pitch, sport=soccer), or None where the two words make
    no compound noun; the group's noun may be plural."""
    for noun in (head, head[:-2] if head.endswith("es") else head, head.rstrip("s")):
        if (word, noun) in V.COMPOUNDS:
            return V.COMPOUNDS[(word, noun)]
    return None


def picked_member(held: Mention, later: list[str]) -> Mention:
    """One member of the plural held noun, sought: of the kind a "the <word> one" pick names
    ("three pitches ... the football one": a football pitch, sport=soccer), else of the held
    noun's own kind."""
    one = replace(held, number=None, plural=False)
    for a, b, c in zip(later, later[1:], [*later[2:], ""], strict=False):
        kind = member_kind(b, held.head) if a == "the" and c == "one" else None
        if kind is not None and kind[0] == held.cls:
            return replace(one, subtype=kind[1] or held.subtype, mods=[*held.mods, b])
    return one
