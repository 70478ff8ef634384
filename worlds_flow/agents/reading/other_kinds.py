"""A named place and a later generic of another kind: "the Granby Hotel, near the kiosk" names
two places, the kiosk no second name of the hotel. A generic refers back to a named place of its
class (`references.refers_to`) unless both say their kind and the kinds differ."""

from __future__ import annotations

from worlds_flow.agents.reading.generics import Mention
from worlds_flow.agents.reading.words import object_word


def names_another_kind(m: Mention, x: Mention) -> bool:
    """The generic ``m`` names a kind (kiosk, shed, greenhouse) other than the one the named
    ``x`` is of, by its class reading or its name's head noun ("Wyvern Library": a library);
    a name whose kind is left open ("Ashby Lodge", "Wyvern Hall") may still be "the house"."""
    if not x.named or m.subtype is None:
        return False
    kind = x.subtype or (object_word(x.head) or (None, None))[1]
    return kind is not None and kind != m.subtype


def _singular(word: str) -> str:
    return word[:-1] if word.endswith("s") and not word.endswith("ss") else word


def a_narrower_noun(m: Mention, t: Mention) -> bool:
    """``m`` names the target's kind by a noun of its own, neither the target's noun nor the
    kind's own word ("next to the polytunnels" of a greenhouse sought; "the house" of a cottage
    and "the greenhouses" of a greenhouse are the kind's words): the writer tells another object
    of that kind, no second name of the target."""
    if m.kind != "generic" or m.subtype is None or m.subtype != t.subtype:
        return False
    return _singular(m.head) not in (_singular(t.head), m.subtype)
