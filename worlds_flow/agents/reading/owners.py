"""A whole said as the owner of the target: "the biggest pond of Fernhill Park", a pick among
the whole's parts. The pick runs over the whole's parts, so the target lies inside the whole;
found without a relation word, the whole was read as a place the target is only near, and a
look-alike just outside it won the pick. A possessive owner ("the Abbey's ponds", "Ateneum's
lawn", "X's offices") says no more than near: a park's pond lies in it, a museum's lawn beside
it, a firm's offices are its building; only its name is read (`possessor`, for the grounding's
name match). Apart from `anchors` so the rule reads the finished anchors of the target's
sentence."""

from __future__ import annotations

from dataclasses import replace

from worlds_flow.agents.reading import vocab as V
from worlds_flow.agents.reading.generics import Mention
from worlds_flow.agents.reading.sentence import Found, SentenceParse, Structure

POSSESSIVE_ENDS = ("'s", "\u2019s")
# Likenesses and tributes, whose "of" names whom they show or honour: the map names them after
# that one ("Statue of Queen Anne" is the statue named "Queen Anne")
LIKENESSES = frozenset({"statue", "bust", "memorial", "monument", "sculpture", "figure", "plaque",
                        "mural", "portrait"})
# Targets whose "of" names what they show or whom they honour ("the statue of Queen Anne", "the
# church of St Mary"), not a whole they are part of
_DEPICTING = {*LIKENESSES, "church", "chapel", "cathedral", "abbey", "temple", "shrine"}


def possessor(phrase: str) -> str | None:
    """The owner a possessive phrase names ("the Abbey's": "the Abbey"), else None."""
    for end in POSSESSIVE_ENDS:
        if phrase.endswith(end) and len(phrase) > len(end):
            return phrase[:-len(end)]
    return None


def _owns_the_pick(sp: SentenceParse, m: Mention, t: Mention) -> bool:
    """"the largest courtyard of the Residenz": a superlative pick whose "of" names a whole, the
    set the pick runs over (a bare "the X of Y" may name a likeness or a dedication)."""
    toks = sp.toks
    at = t.end
    if at >= len(toks) or toks[at].low != "of":
        return False
    at += 1
    if at < len(toks) and toks[at].low == "the":
        at += 1
    return m.start == at and any(w in V.SUPERLATIVE_WORDS for w in t.mods)


def owned_by_a_whole(st: Structure, t: Mention | None, found: list[Found]) -> list[Found]:
    """The anchors with a whole whose parts a pick runs over placed as holding the target
    ("inside")."""
    if t is None or t.vehicle or t.cls == "parking" or t.head in _DEPICTING or not st.sentences:
        return found
    sp = st.sentences[st.target_sent]
    if not any(m is t for m in sp.mentions):
        return found
    out: list[Found] = []
    for f in found:
        m = f.mention
        if f.relation == "near" and m.named and any(x is m for x in sp.mentions) and (
                _owns_the_pick(sp, m, t)):
            f = replace(f, relation="inside", weak=False)
        out.append(f)
    return out
