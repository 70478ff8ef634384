"""Storey counts said of a group, not of the target ("a cluster of blocks; most have three
storeys"), and the target's own count with its noun left out ("the one with only two")."""

from __future__ import annotations

from worlds_flow.agents.reading import vocab as V

NUM = {**V.NUMBER_WORDS, **{str(i): i for i in range(1, 100)}}

# Subjects of a group ("most have three storeys", "all of them are four-storey"): what the
# clause says is the group's, the target's look-alikes', not the target's.
_GROUP = {"most", "all", "many", "others", "rest", "some", "several", "each", "both"}


def group_fact(words: list[str], k: int) -> bool:
    """The count at ``k`` is predicated of a group: a group subject, then a verb, right before."""
    return k > 1 and words[k - 1] in ("have", "has", "are", "is") and any(
        w in _GROUP for w in words[max(0, k - 5):k - 1])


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
