"""The place said first that holds what a later sentence seeks: "Only one of the two lawns
beside the railway station has a tree on it. Go to that tree." The lawns were read as the
target, with "beside the railway station" placing them; once the tree is the target, the lawns
hold it (their holding verb comes after their own placing phrase, not right after the noun),
and the phrase that placed the lawns places the tree only as far as the lawns reach: read flat
as a place the tree is near, the gold convention for an anchor of an anchor."""

from __future__ import annotations

from collections.abc import Sequence

from worlds_flow.agents.reading.generics import Mention
from worlds_flow.agents.reading.sentence import Found
from worlds_flow.agents.reading.tokens import Tok
from worlds_flow.agents.reading.wholes import HOLDING_VERBS


def holding_verb_after(toks: Sequence[Tok], first: Mention) -> int | None:
    """Where the first-said place's holding verb stands ("... lawns beside the station has a
    tree"): right after it, or after its own placing phrase within the clause (no comma or
    other verb of holding before it); None when no such verb follows."""
    for j in range(first.end, len(toks)):
        if toks[j].low in HOLDING_VERBS:
            return j
        if toks[j].punct:
            return None
    return None


def placing_the_holder(found: Sequence[Found], mentions: Sequence[Mention], first: Mention,
                       verb: int) -> list[Found]:
    """``found`` with the phrases between the first-said place and its holding verb (in its own
    sentence: ``mentions``) read as places the target is near: they placed the holder."""
    own = {id(m) for m in mentions}
    return [Found(f.mention, "near", f.weak, f.refine, None, f.context)
            if id(f.mention) in own and first.end <= f.mention.start < verb
            and f.relation != "near" else f for f in found]
