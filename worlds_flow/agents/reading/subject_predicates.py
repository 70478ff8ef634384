"""What the main verb says of a target that opens its sentence, past the subject's own
post-modifiers (issue 11): "A trailer, which was left beside the barn, is silver-grey", "The van
that is parked outside X is white", "A car beside the barn is red". The copula's subject is the
whole noun phrase, so its adjectives are the target's; `predicated` reads a copula only right
after "it" / "which" / the target's own noun, where the place phrase or the relative clause
between hid it. Apart from `predicated` because this reads the sentence's structure (where the
subject ends), not a run of words."""

from __future__ import annotations

from worlds_flow.agents.reading.attributes import ROOF_NOUNS, WALL_NOUNS, Attrs
from worlds_flow.agents.reading.generics import Mention
from worlds_flow.agents.reading.predicated import predicative_attrs
from worlds_flow.agents.reading.sentence import SentenceParse, phrase_start

_COPULAS = frozenset({"is", "are", "was", "were", "looks", "look"})
_RELATIVES = frozenset({"that", "which", "who"})
_CLAUSE_ENDS = frozenset({";", ":", ".", "!", "?"})
_CONJUNCTIONS = frozenset({"and", "or", "but"})


def _past_a_parenthesis(low: list[str], k: int) -> int | None:
    """", which was left on the gravel beside X, is": the token after the copula that follows
    the comma closing the aside opened at k; None where no copula follows it."""
    c = next((j for j in range(k + 1, len(low)) if low[j] == "," or low[j] in _CLAUSE_ENDS),
             None)
    if c is None or low[c] != "," or c + 1 >= len(low) or low[c + 1] not in _COPULAS:
        return None
    return c + 2


def _past_a_modifier(sp: SentenceParse, low: list[str], k: int) -> int | None:
    """"beside the barn is", "that is parked outside X is": past a place phrase or a relative
    clause with no punctuation in it, the token after the main copula (a copula right after
    "that" / "which" is the relative clause's own); None where none follows."""
    if low[k] not in _RELATIVES and not any(r.start == k for r in sp.relations):
        return None
    for j in range(k + 1, len(low)):
        if sp.toks[j].punct or low[j] in _CONJUNCTIONS:
            return None  # "which have three floors and the roof is brown": another subject
        if low[j] in _COPULAS and low[j - 1] not in _RELATIVES:
            return None if low[j - 1] in ROOF_NOUNS or low[j - 1] in WALL_NOUNS else j + 1
    return None


def predicate_past_the_subject(sp: SentenceParse, t: Mention) -> Attrs:
    """The size, shape and colour the main copula gives the target that opens ``sp`` past its
    post-modifiers; empty where the sentence is not so built."""
    low = [x.low for x in sp.toks]
    k = t.end
    if phrase_start(sp, t) != 0 or k + 2 >= len(low):
        return Attrs()
    at = _past_a_parenthesis(low, k) if low[k] == "," else _past_a_modifier(sp, low, k)
    if at is None:
        return Attrs()
    for m in sp.mentions:  # "... is Square Rose": a name's words are no adjective of it
        if m.kind == "name":
            low[m.start:m.end] = ["<name>"] * (m.end - m.start)
    return predicative_attrs(low, at)
