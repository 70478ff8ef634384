"""Places set against the target: relations whose object is the target or a pronoun ("behind it
the small park", "next to it is X", "north of it", "there is a small island and on it a white
building") and a joined clause whose subject is such a place, named by its copula ("... and the
road beside it is X"). Apart from `anchors` because what they place is the mention before or
after the relation, not its object."""

from __future__ import annotations

from worlds_flow.agents.reading import sides
from worlds_flow.agents.reading import vocab as V
from worlds_flow.agents.reading.generics import Mention
from worlds_flow.agents.reading.parking import ParkingReader
from worlds_flow.agents.reading.relations import RelOcc, bare_side_at
from worlds_flow.agents.reading.sentence import (
    Found,
    SentenceParse,
    compared_with,
    mention_at,
    mention_before,
    norm_relation,
)
from worlds_flow.agents.reading.way import counted_way, way_start


class SetAgainstReader(ParkingReader):
    """Reads what a relation to the target or to "it" places against the target."""

    def _joined_copula_place(self, sp: SentenceParse) -> set[int]:
        """A clause joined after another whose subject is a place set against the target and
        named by its copula ("... and the road beside it is Hadfield Street", "... and the road
        at the back is X", at the target's own side): that name stands to the target as the
        place does, as when the clause is its own sentence. The starts of the mentions it
        took."""
        toks = sp.toks
        for k in range(1, len(toks) - 1):
            if toks[k].low not in ("and", "but", ",", ";"):
                continue
            m = mention_at(sp, k + 1)
            r = next((r for r in sp.relations if m is not None and r.start == m.end), None)
            obj = self._object_of(sp, r) if r is not None else None
            side = bare_side_at(toks, m.end) if m is not None and obj is None else None
            if m is None or (obj is None and side is None) or m.kind != "generic" or \
                    m.vehicle or self.target_ref(m):
                continue
            if any(x.end <= k and not x.vehicle and not self.target_ref(x) for x in sp.mentions):
                continue  # "there is a pond in it, and the road behind it ...": the pond's
            if side is not None:  # "... and the road at the back is X": the target's back
                named = sides.placed_on_side(sp, side[0])
                if named is None or named.kind != "name":
                    continue
                rel = V.INVERSE.get(side[1], side[1])
                self._add(Found(named, norm_relation(rel, named, self.s.target)), replace=True)
                return {m.start, named.start}
            named = self._copula_name(sp, obj) if obj is not None and self.target_ref(obj) \
                else None
            if r is None or named is None:
                continue
            rel = self._fronted_street(self._converse(r, self._part_relation(sp, r, obj)), named)
            self._add(Found(named, norm_relation(rel, named, self.s.target)), replace=True)
            return {m.start, named.start}
        return set()

    def _relation_to_it(self, sp: SentenceParse, r: RelOcc, obj: Mention,
                        frame_obj: Mention | None, used: set[int]) -> None:
        """Relation ``r`` whose object ``obj`` is the target or a pronoun: the place it sets
        against the target (or the antecedent "it" names) is the anchor."""
        if frame_obj is not None and obj.kind == "pronoun" and obj.head == "it":
            self._add(Found(frame_obj, self._part_relation(sp, r, obj)))
            return
        prev = mention_before(sp, r.start)
        start = way_start(sp)
        if obj.kind == "pronoun" and obj.head == "it" and prev is not None and \
                counted_way(sp, prev) and start is not None and start.end <= prev.start and \
                not self.target_ref(start):
            # "Count from X: 1 street north of it, ... stands the library": the streets are
            # counted from X, so the target lies that way of X (no longer just near it); the
            # counted streets are no place
            used.add(prev.start)
            self._add(Found(start, norm_relation(self._part_relation(sp, r, obj), start,
                                                 self.s.target)), replace=True)
            return
        placed = sides.placed_after_it(sp, r, obj)
        if placed is not None and placed is not self.s.target and not self.target_ref(
                placed) and not placed.vehicle:
            # ", behind it the small park", "next to it is X": X stands there
            if self._rim_or_covered(r, placed):
                self.s.context.append(placed.phrase)  # "under it is a bench"
                used.add(placed.start)
                return
            rel = self._converse(r, self._part_relation(sp, r, obj))
            self._add(Found(placed, norm_relation(rel, placed, self.s.target)))
            used.add(placed.start)
            return
        if obj.kind == "pronoun" and obj.head == "it" and self._target_after(sp, obj):
            # "there is a small island and on it a white building": on the island
            ante = self._antecedent(sp)
            if ante is not None and not self.target_ref(ante):
                rel = self._part_relation(sp, r, obj)
                self._add(Found(ante, norm_relation(rel, ante, self.s.target)))
                used.add(ante.start)
                self.placed_by_it(ante)
            return
        prev = mention_before(sp, r.start)
        said = self._object_just_placed(sp, r) if prev is None and \
            obj.kind == "pronoun" and obj.head == "it" else None
        if said is not None:  # "the garden just south of the hall, touching it"
            # (beside the relation it adds to, as "joined onto the north side of X")
            self._add(Found(said, norm_relation(self._part_relation(sp, r, obj), said,
                                                self.s.target), refine=True))
            return
        if prev is not None and self._rim_or_covered(r, prev) and \
                not self.target_ref(prev):
            # "a pitch with a running track around it": what runs round the target is
            # its rim, in the same place, and says nothing of where it is
            self.s.context.append(prev.phrase)
            used.add(prev.start)
            return
        if prev is not None and self._with_another(sp, prev):
            used.add(prev.start)  # "a small island with trees on it": on the island
            return
        if prev is not None and r.words in ("on", "in") and self.own_ground(sp, prev):
            self.s.context.append(prev.phrase)  # "..., a few trees on it"
            used.add(prev.start)
            return
        ante = self._antecedent(sp) if prev is self.s.target and \
            obj.kind == "pronoun" and obj.head in ("it", "them") else None
        if ante is not None and (obj.head == "it" or ante.plural):
            # "... there is a fountain; the target is the lawn north of it": "it" is the
            # fountain ("them" the allotments), the target stands to it as stated
            rel = self._part_relation(sp, r, obj)
            if rel in ("on", "at"):  # a weak preposition, read by the class of what "it"
                rel = norm_relation(rel, ante, self.s.target)  # names: on a square is in it
            self._add(Found(ante, rel), replace=True)
            used.add(ante.start)
            return
        held = next((g for g in self.s.anchors if g.mention is prev
                     or g.second is prev), None)
        if held is not None and (held.second is prev or held.relation not in (
                "inside", "near", "at")):
            return  # "between X and the lower building next to it": about X
        if prev is not None and compared_with(sp, prev):
            # "much bigger than the little Küchenhof courtyard right beside it": where
            # the look-alike lies says which one the target is set against, not a place
            # to check it by (a bare "courtyard" is any courtyard, the target's too)
            used.add(prev.start)
            return
        if prev is not None and not self.target_ref(prev):
            named = self._copula_name(sp, obj) if prev.kind == "generic" else None
            part = self._part_relation(sp, r, obj)
            if part in ("on", "at") and self.s.target is not None and norm_relation(
                    part, self.s.target, prev) == "inside":
                part = "inside"  # "the square with the statue on it": on an area is in it
            rel = self._fronted_street(self._converse(r, part), named)
            x = named or prev
            self._add(Found(x, norm_relation(rel, x, self.s.target)), replace=True)
            used.add(prev.start)
            first = next((y for y in sp.mentions if y.end == prev.start - 1), None) \
                if prev.start and sp.toks[prev.start - 1].low == "and" else None
            if first is not None and first.kind == "generic" and not self.target_ref(
                    first) and not first.vehicle:
                # "It has four garden beds and four trees inside it": both are in it
                self._add(Found(first, norm_relation(rel, first, self.s.target)))
                used.add(first.start)
