"""Storey counts said of a group, not of the target ("a cluster of blocks; most have three
storeys"), the target's own count with its noun left out ("the one with only two"), and a
storey named without an owner ("on the ground floor")."""

from __future__ import annotations

import re

from worlds_flow.agents.reading import vocab as V

NUM = {**V.NUMBER_WORDS, **{str(i): i for i in range(1, 100)}}

# "ground plus two", "G+3", "G + 1": the ground floor and the floors above it, as Irish and
# Indian English count a building's storeys (a number, then no storey noun of its own)
_GROUND_PLUS = re.compile(
    r"\b(?:ground(?: floor)?\s+plus|G\s*\+)\s*(\d{1,2}|"
    + "|".join(w for w in V.NUMBER_WORDS if w not in ("a", "an", "single"))
    + r")\b(?!\s*(?:storey|story|floor|level)s?\b)", re.I)


# "ground plus four storeys", "G+2 floors": the same count with the upper storeys' noun said
_GROUND_PLUS_NOUN = re.compile(
    r"\b(?:ground(?: floor)?\s+plus|G\s*\+)\s*(\d{1,2}|"
    + "|".join(w for w in V.NUMBER_WORDS if w not in ("a", "an", "single"))
    + r")\s*(?:more\s+|upper\s+)?(storey|stor(?:y|ie)|floor|level)s?\b", re.I)
# one spelling of the noun, so its plural is "storeys"
_LEVEL_NOUN = {"story": "storey", "storie": "storey"}


def floors_counted(text: str) -> str:
    """"Ground plus two, grey walls", "Building is G+3": the storeys in all, written as the
    reader counts them ("3-storey"), so the count is the building's and "ground" names no
    pitch, "G" no place. With the upper storeys' noun ("Ground plus four storeys on the
    corner of ...") the storeys in all with that noun ("5 storeys"), read as any count is: of
    a building, the object a count of storeys with no noun of its own describes."""
    text = _GROUND_PLUS_NOUN.sub(lambda m: f"{NUM[m.group(1).lower()] + 1} "
                                 f"{_LEVEL_NOUN.get(m.group(2).lower(), m.group(2).lower())}s",
                                 text)
    return _GROUND_PLUS.sub(lambda m: f"{NUM[m.group(1).lower()] + 1}-storey", text)


# Subjects of a group ("most have three storeys", "all of them are four-storey"): what the
# clause says is the group's, the target's look-alikes', not the target's.
_GROUP = {"most", "all", "many", "others", "rest", "some", "several", "each", "both"}


# Words that name one storey of a building ("the ground floor", "the top level")
_STOREY_WORDS = {"ground", "first", "second", "third", "top", "upper", "lower", "bottom"}


def storey_at(words: list[str], k: int) -> bool:
    """Words from ``k`` name a storey and no owner ("the ground floor.", "ground level"): a
    floor of the building the sentence is about."""
    k += words[k:k + 1] == ["the"]
    return words[k:k + 1] != [] and words[k] in _STOREY_WORDS and words[k + 1:k + 2] != [] and \
        words[k + 1] in V.LEVEL_WORDS and words[k + 2:k + 3] != ["of"]


def group_fact(words: list[str], k: int) -> bool:
    """The count at ``k`` is predicated of a group: a group subject, then a verb, right before."""
    return k > 1 and words[k - 1] in ("have", "has", "are", "is") and any(
        w in _GROUP for w in words[max(0, k - 5):k - 1])


def compared_count(words: list[str], k: int) -> bool:
    """The count at ``k`` is that of what the target is compared with ("about as tall as the
    two storey house behind it", "taller than the three-storey block"): "as" or "than", then
    its article and a describing word at most, right before."""
    j = k - 1
    while j >= 0 and k - j <= 3 and words[j] in ("the", "a", "an", "that", "this", "old", "new"):
        j -= 1
    return j >= 0 and words[j] in ("as", "than")


def elided_levels(clauses: list[list[str]]) -> int | None:
    """"...; most have three storeys. The target is the one with only two": after a storey count
    of the group, a bare number after "with" is the target's own count, its noun left out."""
    if not any(w in V.LEVEL_WORDS and k and words[k - 1] in NUM and group_fact(words, k - 1)
               for words in clauses for k, w in enumerate(words)):
        return None
    for words in clauses:
        for k, w in enumerate(words[:-1]):
            j = k + 1 + (words[k + 1] in ("only", "just"))
            if w == "with" and words[j:j + 1] and words[j] in NUM and words[j] not in (
                    "a", "an") and not "".join(words[j + 1:j + 2]).isalpha():
                return NUM[words[j]]
    return None
