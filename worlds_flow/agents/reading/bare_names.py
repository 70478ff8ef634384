"""Names a clause states with no relation phrase ("these cars are on X", "Fischbrunnen,
Marienplatz", "Street: Bridgewater Way", "..., Elm Road."): how each still locates the target
(at it, along it, in its grounds or its parking, or weakly near); `anchors` reads those a
relation names."""

from __future__ import annotations

from worlds_flow.agents.reading import vocab as V
from worlds_flow.agents.reading.generics import Mention
from worlds_flow.agents.reading.headings import place_heading
from worlds_flow.agents.reading.held_members import HOLDERS
from worlds_flow.agents.reading.others import OtherSentenceReader
from worlds_flow.agents.reading.sentence import (
    Found,
    SentenceParse,
    compared_with,
    norm_relation,
    types_a_ruled_out,
)
from worlds_flow.agents.reading.way import passed_before_a_turn


class BareNameReader(OtherSentenceReader):
    """Anchors of the names stated without a relation (`_named_without_relation`)."""

    def _named_without_relation(self, sp: SentenceParse, used: set[int]) -> None:
        """Named mentions stated without a relation: "these cars are on X", "... as the X"."""
        for m in sp.mentions:
            if m.kind == "name" and m.start not in used and m is not self.s.target and not any(
                    f.mention is m or f.second is m for f in self.s.anchors):
                prev = sp.toks[m.start - 1].low if m.start else ""
                if prev in ("named", "called") and m is not self.s.target_name or \
                        compared_with(sp, m):
                    continue
                if types_a_ruled_out(sp, m):
                    self.s.context.append(f"{m.phrase} {sp.toks[m.end].low}")
                    continue
                if prev == "," and m.start >= 2 and any(f.mention.end == m.start - 1
                                                        for f in self.s.anchors):
                    if _names_listed(sp):
                        # "fischbrunnen, marienplatz": a label of names only, the target's
                        # own first, then the place it is at (no restatement of the first)
                        self._add(Found(m, norm_relation("at", m, self.s.target)))
                    elif m.cls == "road" and _ends_clause(sp, m):
                        # "outside the Boots, Elm Road": the street the place (and so the
                        # target) is on, written as an address
                        self._add(Found(m, "along"))
                    continue
                if self._holds_the_vehicle(sp, m):
                    self._add(Found(m, "in_parking_of"))  # "..., Costco lot off Route 9"
                    continue
                if prev == ":" and m.cls == "road" and sp.toks[0].low in V.ROAD_LABELS:
                    self._add(Found(m, "along"))  # "Street: Bridgewater Way"
                    continue
                if prev == ":" and m.cls in HOLDERS and place_heading(sp.toks):
                    self._add(Found(m, "inside"))  # "Location: X Allotments": in its grounds
                    continue
                if m.cls == "road" and m.start >= 2 and [
                        x.low for x in sp.toks[m.start - 2:m.start]] == ["end", "of"]:
                    # "Second bungalow from the A Road end of B Close": counted along B from
                    # the end where A meets it, so the target is on B
                    self._add(Found(m, "along"))
                    continue
                if prev == "," and m.cls == "road" and _ends_clause(sp, m):
                    self._add(Found(m, "along"))  # "Black car parked by X, Tockwith Street":
                    continue  # a street set off at the end is the one the target is on
                if passed_before_a_turn(sp, m):
                    continue  # "Up X, then turn onto Y; the church on that street"
                self._add(Found(m, "near", weak=True))


def _names_listed(sp: SentenceParse) -> bool:
    """A terse label of names set apart by commas, nothing else ("Fischbrunnen, Marienplatz",
    "kettlewick, ashby."): no relation, no verb, each item one name."""
    toks, j = sp.toks, 0
    if sp.relations or len(sp.mentions) < 2:
        return False
    for m in sp.mentions:
        if m.kind != "name" or m.start not in (j, j + 1) or (
                m.start == j + 1 and toks[j].low not in ((",", "the") if j else ("the",))):
            return False
        j = m.end
    return j == len(toks) or j + 1 == len(toks) and toks[j].low == "."


def _ends_clause(sp: SentenceParse, m: Mention) -> bool:
    """m ends its sentence or its comma's clause ("..., Elm Road." / "..., Elm Road, the red
    one")."""
    return m.end >= len(sp.toks) or sp.toks[m.end].low in (".", "!", "?", ",", ";")
