"""A name and at once the lower-case noun of a small thing ("near the Carter Lane Gardens
drinking fountain", "the basin with the Hei vaan statue in it"): one mention, the thing of that
class the name is of. Apart from `mentions` because it joins a finished name to the generic
after it, not the chunking of a name's run."""

from __future__ import annotations

from worlds_flow.agents.reading import vocab as V
from worlds_flow.agents.reading.generics import Mention
from worlds_flow.agents.reading.name_links import NameLinks
from worlds_flow.agents.reading.words import object_word

# Street-type words that are area nouns too ("Gardens", "Square"): a name of such a head is an
# area, not a street, where a thing or the target stands inside it
AREA_HEADS = {"park", "plaza", "grass"}
# A small feature named after the place it stands in, as the map tags it: "the Carter Lane
# Gardens drinking fountain" is amenity=drinking_water (a fountain named for itself, "London's
# first drinking fountain", may be amenity=fountain: the target keeps the noun's class)
_NAMED_FEATURES = {("drinking", "fountain"): ("amenity", "drinking_water")}


class NamedFeatures(NameLinks):
    """The chunker's joining of a name to the small thing named after it."""

    def _feature_of(self, m: Mention) -> None:
        """"near the Carter Lane Gardens drinking fountain": a name, then at once a lower-case
        noun of a small thing, in a relation's object, is one anchor: the thing of that class the
        name is of (the map names the fountain after its garden; none so named: the place
        itself; a street's name ("the Elm Road pavilion") is where the thing stands, and stays an
        anchor of its own). The name stays the phrase; the noun gives the class (in place).
        A car park is left to `parking` ("the Tesco car park" is the shop's)."""
        toks = self.toks
        k = m.end
        a = m.start - (m.start > 0 and toks[m.start - 1].low == "the")
        if k >= len(toks) or toks[k].cap or toks[k].punct or toks[k].low in V.DETERMINERS or \
                not any(self.rel_start(j) for j in range(max(a - 3, 0), a)) and not (
                    a > 0 and toks[a - 1].low == "with"):
            return  # ("the basin with the Hei vaan statue in it": what it holds is one too)
        g = self._generic_at(k)
        if g is None or g.start != k or g.cls in (None, "vehicle", "parking") or \
                g.plural:
            return
        last = object_word(toks[m.end - 1].low)
        if m.cls == "road" and (last is None or last[0] not in AREA_HEADS):
            return  # "behind the Elm Road pavilion": a thing on a street, not named after it
        m.end, m.cls, m.subtype, m.head = g.end, g.cls, g.subtype, g.head
        kind = _NAMED_FEATURES.get((g.mods[-1] if g.mods else "", g.head))
        if kind is not None:
            m.cls, m.subtype = kind
