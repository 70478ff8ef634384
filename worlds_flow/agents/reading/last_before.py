"""The last of a kind met before a place ("the last tree along X before you reach the Largo",
"the final house before the bridge"): walking the way, the one met last before the place is
the one nearest it, so the place ranks the target (a distance superlative), as "the one
closest to X" does; read as a plain "near X" every tree near the place would do as well."""

from __future__ import annotations

from typing import TYPE_CHECKING

from worlds_flow.agents.reading.relations import RelOcc

if TYPE_CHECKING:
    from worlds_flow.agents.reading.sentence import Structure

# Words of the target that say it is met last on the way
_LAST = frozenset({"last", "final"})
# Relation words of the place the way reaches after the target
_BEFORE = frozenset({"before", "just before"})


# What the walker does on reaching the place ("before you reach / get to / come to B"): the
# place reached is the relation's object
_REACHING = (("reach",), ("get", "to"), ("come", "to"), ("arrive", "at"), ("hit",),
             ("reaching",), ("getting", "to"), ("coming", "to"))
_WALKERS = frozenset({"you", "we", "one", "i"})


def last_before(st: Structure, toks: list[str], r: RelOcc) -> RelOcc | None:
    """Relation `r` of the sentence `toks` read as a pick when it is the "before B" of a target
    said to be the last of its kind ("the last X ... before [you reach] B"): the target is the
    X closest to B, and the relation's words run to B. Only in the target's own sentence, after
    the target; None otherwise."""
    t = st.target
    if t is None or r.words not in _BEFORE or not _LAST & set(t.mods) or r.start < t.end or \
            [x.low for x in st.sentences[st.target_sent].toks] != toks:
        return None
    end = r.end + (1 if r.end < len(toks) and toks[r.end] in _WALKERS else 0)
    for verb in _REACHING:
        if tuple(toks[end:end + len(verb)]) == verb:
            end += len(verb)
            break
    else:
        end = r.end
    return RelOcc(r.start, end, "SUP:closest_to", r.words)
