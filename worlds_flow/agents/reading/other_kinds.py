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
