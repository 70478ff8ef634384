"""Whose side a bare side phrase states (issue 11): the noun a "with" phrase belongs to ("the
pavilion with red roof is on the south east side"), or the object a fronted side places ("on the
north side there is X"), or after "it" ("behind it the small park"); and what "its" is when the
side follows the target ("the building directly to its left")."""

from __future__ import annotations

from collections.abc import Callable

from worlds_flow.agents.reading import vocab as V
from worlds_flow.agents.reading.generics import Mention
from worlds_flow.agents.reading.relations import RelOcc
from worlds_flow.agents.reading.sentence import SentenceParse, mention_at, mention_before
from worlds_flow.agents.reading.words import route_verb

_TRAVEL_WORDS = {"onto", "into", "down", "up", "along"}
_WALKERS = {"you", "youre", "you're", "ur"}  # the reader, told a walk ("you're walking down X")


def part_phrase(words: str) -> bool:
    """A relation or side phrase that places the target at a part of its object ("at the back
    of", "in the far corner of", "at the front"): within that object, not beside it as "behind"
    is."""
    w = words.split()
    return w[:1] in (["at"], ["in"], ["on"], ["towards"]) and any(x in V.PART_NOUNS for x in w)


def owner_of_with(sp: SentenceParse, k: int) -> Mention | None:
    """"the pavilion with red roof is on the south east side": the side is said of the noun
    whose "with" phrase stands before the copula, not of the roof."""
    j = k
    while j > 0 and sp.toks[j - 1].low in ("is", "are", "stands", "sits"):
        j -= 1
    if j == k:
        return None
    for w in range(j - 1, max(j - 6, 0), -1):
        if sp.toks[w].punct:
            return None
        if sp.toks[w].low == "with":
            return mention_before(sp, w)
    return None


def placed_on_side(sp: SentenceParse, e: int) -> Mention | None:
    """The object a fronted side places ("on the north side there is X", "at east side is the
    X"): the mention right after "there is" or "is" that follows the side phrase."""
    low = [x.low for x in sp.toks]
    k = e + (1 if e < len(low) and low[e] == "," else 0)
    if low[k:k + 2] in (["there", "is"], ["there", "are"]):
        k += 2
    elif low[k:k + 1] in (["there's"], ["is"], ["are"], ["stands"], ["lies"]):
        k += 1
    else:
        return None
    return mention_at(sp, k)


def placed_after_it(sp: SentenceParse, r: RelOcc, obj: Mention) -> Mention | None:
    """", behind it the small park", "and next to it is X": a clause that opens with a relation
    to "it" (the target) and names X after it places X there; None when the relation does not
    open its clause or nothing but the target follows."""
    low = [x.low for x in sp.toks]
    if obj.kind != "pronoun" or obj.head != "it" or obj.start != r.end or not (
            r.start == 0 or low[r.start - 1] in (",", ";", "and")):
        return None
    k = obj.end + (1 if obj.end < len(low) and low[obj.end] in ("is", "are", "lies") else 0)
    if low[k:k + 2] in (["there", "is"], ["there", "are"]):
        k += 2
    return mention_at(sp, k)


def its_side_after_target(sp: SentenceParse, k: int, rel: str,
                          is_target: Callable[[Mention | None], bool]) -> bool:
    """"this is the narrow building directly to its left": a left / right side with "its"
    (the bare side phrase at k) right after the target. Nothing stands on its own left, so
    "its" names another object, the one a view frame looks at or one named before, and the
    target stands on that side of it."""
    return k + 1 < len(sp.toks) and sp.toks[k + 1].low in ("its", "their") and rel in (
        "left_of", "right_of") and is_target(mention_before(sp, k))


def travelled(sp: SentenceParse, m: Mention) -> bool:
    """A road the description moves on ("turn onto X", "down X"): a side stated after it is
    the side of it the target stands on, not where the road lies ("There is X to the
    left")."""
    k = m.start - 1
    if k >= 0 and sp.toks[k].low == "the":
        k -= 1
    return m.cls == "road" and k >= 0 and sp.toks[k].low in _TRAVEL_WORDS


def walker_side(sp: SentenceParse, m: Mention) -> bool:
    """"youre walking down X and theres a row of shops on the right": in a walk told to its
    walker (a verb of going after "you" / "you're", or opening the sentence: "Walking down X"),
    a side after "there is M" is the side of the way M lies on, in the walker's frame; it says
    nothing of the target's side of M, which the target's own phrase states ("the car is
    outside the third shop")."""
    low = [t.low for t in sp.toks]
    if low[m.start - 2:m.start] not in (["there", "is"], ["there", "are"]):
        return False
    return any(route_verb(w) and (j == 0 and w.endswith("ing") or low[j - 1] in _WALKERS or
                                  low[max(j - 2, 0):j] == ["you", "are"])
               for j, w in enumerate(low[:m.start - 2]))


def member_after(sp: SentenceParse, m: Mention) -> Mention | None:
    """"there is a row of shops ..., the car is outside the third shop": a later mention of one
    of M's own kind ("shop" of "shops") is one member of M, the place the target's own relation
    is to, so M adds no place of its own."""
    if m.kind != "generic" or not m.plural:
        return None
    one = m.head.removesuffix("es") if m.head.endswith(("ches", "shes", "sses")) else \
        m.head.removesuffix("s")
    return next((x for x in sp.mentions if x.start >= m.end and x.kind == "generic" and
                 x.cls == m.cls and not x.plural and x.head == one), None)
