"""A member of a group set against the rest of it by a ratio or a comparative ("of the four
vans it's the one about twice as long as the rest", "three times the size of the others",
"half as tall as the other two", "bigger than all the others"): the group's extreme, a
superlative with no anchor. A ratio against a named object ("twice the size of X") is a size
against that object, read elsewhere."""

from __future__ import annotations

from worlds_flow.agents.reading import vocab as V

# Ratios said in a word ("twice as long"), else a number before "times" ("three times")
_MULTIPLES = {"twice": 2.0, "double": 2.0, "thrice": 3.0, "triple": 3.0, "half": 0.5}
# Fractions said after "a" / "one" ("not even a third the size of the other")
_FRACTIONS = {"third": 1 / 3, "quarter": 0.25, "fourth": 0.25, "fifth": 0.2, "tenth": 0.1}
# "as long as": the adjective's extreme; "the size of": the measure's
_ADJECTIVES = {"big": "largest", "large": "largest", "small": "smallest", "little": "smallest",
               "long": "longest", "short": "shortest", "tall": "tallest", "high": "tallest",
               "wide": "widest", "narrow": "narrowest", "low": "lowest"}
_MEASURES = {"size": "largest", "length": "longest", "height": "tallest", "width": "widest",
             "area": "largest"}
# A ratio under one makes the member the other extreme ("half as long as the rest")
_OPPOSITE = {"largest": "smallest", "smallest": "largest", "longest": "shortest",
             "shortest": "longest", "tallest": "lowest", "lowest": "tallest",
             "widest": "narrowest", "narrowest": "widest"}
_REST_HEADS = {"rest", "others", "other"}


def _rest_at(words: list[str], k: int) -> bool:
    """"the rest", "the others", "the other (one / two / vans)", "all (of) the others", "any of
    the others", "anything else", "any other" at token k: the rest of the group, no object of
    its own."""
    if words[k:k + 2] in (["anything", "else"], ["everything", "else"], ["any", "other"],
                          ["every", "other"], ["all", "other"]):
        return True  # "taller than anything else on X", "bigger than any other car there"
    while k < len(words) and words[k] in ("all", "any", "of", "each"):
        k += 1
    return words[k:k + 1] == ["the"] and words[k + 1:k + 2] != [] and \
        words[k + 1] in _REST_HEADS


def _ratio_at(words: list[str], i: int) -> tuple[float, int] | None:
    """The ratio said at token i and the token after it, or None."""
    w = words[i]
    if w in _MULTIPLES:
        return _MULTIPLES[w], i + 1
    if w in ("a", "one") and words[i + 1:i + 2] and words[i + 1] in _FRACTIONS:
        return _FRACTIONS[words[i + 1]], i + 2
    n = float(w) if w.isdigit() else V.NUMBER_WORDS.get(w) if w not in ("a", "an") else None
    if n is not None and words[i + 1:i + 2] == ["times"]:
        return float(n), i + 2
    return None


def extreme_against_the_rest(words: list[str]) -> str | None:
    """The superlative kind a ratio or comparative against the rest of the group gives the
    target (the clause's words), or None where it says no such thing."""
    for i, w in enumerate(words):
        if w in V.COMPARATIVE_WORDS and words[i + 1:i + 2] == ["than"] and _rest_at(words, i + 2):
            return V.COMPARATIVE_WORDS[w]  # "bigger than all the others"
        said = _ratio_at(words, i)
        if said is None:
            continue
        ratio, k = said
        kind = None
        if words[k:k + 1] == ["as"] and words[k + 1:k + 2] and words[k + 1] in _ADJECTIVES and \
                words[k + 2:k + 3] == ["as"]:
            kind, k = _ADJECTIVES[words[k + 1]], k + 3  # "twice as long as"
        elif words[k:k + 1] == ["the"] and words[k + 1:k + 2] and words[k + 1] in _MEASURES \
                and words[k + 2:k + 3] == ["of"]:
            kind, k = _MEASURES[words[k + 1]], k + 3  # "twice the size of"
        elif words[k:k + 1] and words[k] in V.COMPARATIVE_WORDS and words[k + 1:k + 2] == [
                "than"]:
            kind, k = V.COMPARATIVE_WORDS[words[k]], k + 2  # "three times bigger than"
        if kind is not None and _rest_at(words, k):
            return _OPPOSITE[kind] if ratio < 1 else kind
    return None


# What says a look-alike is there beside the target: "there is / there's / there are", "with"
_LOOKALIKE_SAID = frozenset({"there", "there's", "theres", "with"})
# ... or the place word it follows ("next to a bigger one", "beside a much larger pond"): the
# target is placed by another one, a look-alike
_PLACED_BY = frozenset({"to", "beside", "besides", "by", "alongside", "near", "behind",
                        "against", "opposite", "past"})
# Degree words between the article and the comparative ("a much bigger one")
_DEGREES = frozenset({"much", "far", "slightly", "somewhat", "considerably", "way"})


def extreme_against_a_lookalike(words: list[str]) -> str | None:
    """"(there is a bigger one right beside it)", "there's a larger pond next to it", "with a
    smaller one beside it": a comparative said of another one, a look-alike said to be there
    (an indefinite article after "there is" or "with"), so the target is the other extreme of
    the pair (the smaller when the other is bigger); None where no look-alike is so said. Read
    as the target's own comparative ("the bigger one"), it made the target the larger. A
    look-alike is said after a place word too ("next to a much bigger one"), a degree word
    between its article and its comparative."""
    for i, w in enumerate(words):
        if w not in V.COMPARATIVE_WORDS:
            continue
        j = i - 1  # the article, before any degree words ("a much bigger one")
        while j > 0 and words[j] in _DEGREES:
            j -= 1
        if j < 1 or words[j] not in ("a", "an"):
            continue
        lead = words[max(0, j - 3):j]
        one = words[i + 1:i + 2] == ["one"]
        if words[i + 1:i + 2] == ["than"] or not (
                _LOOKALIKE_SAID & set(lead) and (one or j == i - 1)
                or words[j - 1] in _PLACED_BY and one):
            # "a bigger one than X" sets it against X (`yardsticks`); "a shed next to a bigger
            # building" places it by another kind of thing, no look-alike; so may "there is a
            # much bigger garden on the other side" (a new object, `structure`)
            continue
        return _OPPOSITE.get(V.COMPARATIVE_WORDS[w])
    return None
