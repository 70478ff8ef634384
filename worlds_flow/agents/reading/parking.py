"""Relations to a named place's parking and to a car park's owner: "in the back row of the Tesco
car park", "next to the Bunnings car park", "across the road from the Marsh Lane car park", "the
parking lot of X", "the drive of X". Apart from `anchors` because each reads the mention after
a relation's object (a car park named after its owner or street), not the object alone."""

from __future__ import annotations

from dataclasses import replace

from worlds_flow.agents.reading import sides
from worlds_flow.agents.reading import vocab as V
from worlds_flow.agents.reading.generics import Mention
from worlds_flow.agents.reading.implicit import ImplicitAnchorReader
from worlds_flow.agents.reading.relations import RelOcc
from worlds_flow.agents.reading.sentence import Found, SentenceParse, mention_at, norm_relation
from worlds_flow.agents.reading.words import object_word

# Relations that place the target beside a place, not in it
_PLACING = ("next_to", "behind", "in_front_of", "across_from", "left_of", "right_of", "facing",
            "north_of", "south_of", "east_of", "west_of")
# ... and its end: what stands at the end of a car park is beside it, not in it
_BESIDE_A_LOT = (*_PLACING, "at_end_of")
_DRIVES = {"drive", "driveway", "forecourt"}  # a private drive of a building is its parking


class ParkingReader(ImplicitAnchorReader):
    """Reads a relation whose object is a car park of a named place, or its owner."""

    def _parking_relation(self, sp: SentenceParse, r: RelOcc, obj: Mention, rel: str,
                          used: set[int]) -> bool:
        """Relation ``r`` (its relation ``rel``) to ``obj`` is to a car park and its owner:
        adds that anchor; whether the relation was taken."""
        nxt_m = mention_at(sp, obj.end)
        if obj.kind == "name" and obj.cls == "road" and nxt_m is not None and \
                nxt_m.kind == "generic" and nxt_m.cls == "parking" and not nxt_m.plural:
            # "across the road from the Marsh Lane car park": a street owns no parking; the
            # car park is named after the street it is on, and the relation is to it
            named = replace(obj, end=nxt_m.end, phrase=f"{obj.phrase} {nxt_m.phrase}",
                            cls="parking", subtype=nxt_m.subtype, head=nxt_m.head)
            # its parts are a car park's: "in the corner of the Mill Street car park" is
            # inside that area, not at the street's corner
            rel = self._part_relation(sp, r, named)
            self._add(Found(named, norm_relation(rel, named, self.s.target)))
            used.update({obj.start, nxt_m.start})
            return True
        if obj.kind == "name" and nxt_m is not None and nxt_m.kind == "generic" and \
                nxt_m.cls == "parking" and (rel in ("inside", "on", "at", "near") or any(
                    t.low in ("row", "rows", "column", "columns", "section")
                    for t in sp.toks[r.end:obj.start])
                    or (sides.part_phrase(r.words) or rel == "at_end_of" or rel == "along" and any(
                        t.low in V.PART_NOUNS for t in sp.toks[r.end:obj.start]))
                    and self._holds_the_vehicle(sp, obj)):
            # "in the Custody Suite parking lot", "in the back row of the Tesco car park";
            # "parked at the back of the Asda car park", "along the bottom of the Toby Carvery
            # car park": a part of the car park holds it
            self._add(Found(obj, "in_parking_of"))
            used.update({obj.start, nxt_m.start})
            return True
        if obj.kind == "name" and nxt_m is not None and nxt_m.kind == "generic" and \
                nxt_m.cls == "parking" and rel in _BESIDE_A_LOT:
            # "next to the Bunnings car park", "at the far end of the Dobbies car park": the
            # car park is placed, and it is Bunnings'
            self._add(Found(nxt_m, norm_relation(rel, nxt_m, self.s.target)))
            self._add(Found(obj, "in_parking_of"))
            used.update({obj.start, nxt_m.start})
            return True
        t = self.s.target
        owner = next((f.mention for f in reversed(self.s.anchors) if f.mention.named and
                      f.mention.cls not in ("road", "parking")), None) \
            if obj.kind == "generic" and obj.cls == "parking" and obj.det in ("its", "their") \
            and t is not None and t.vehicle else None
        if owner is not None:
            # "farthest from the Greene King in its car park": a vehicle owns no car park, so
            # "its" is the place named before, whose parking holds the target
            self._add(Found(owner, "in_parking_of"), replace=True)
            used.add(obj.start)
            return True
        owned = _owner_in_the_noun(sp, obj) if rel in _BESIDE_A_LOT else None
        if owned is not None:
            # "next to the clubhouse parking lot", "behind the hotel car park": the car park is
            # placed, and it is the building's the noun before it names (as "the car park of
            # the clubhouse" says)
            self._add(Found(obj, norm_relation(rel, obj, t)))
            self._add(Found(owned, "in_parking_of"))
            used.add(obj.start)
            return True
        # "the parking lot of X" / "... for X" / "the drive of X": X's parking; "the car
        # park at Whitfield Station" is the named place's own ("at the back" is a side)
        if obj.kind == "generic" and (obj.cls == "parking" or obj.head in _DRIVES):
            nxt = sp.toks[obj.end].low if obj.end < len(sp.toks) else ""
            owner = mention_at(sp, obj.end + 1) if nxt in ("of", "for", "at") else None
            owner = None if nxt == "at" and owner is not None and owner.kind != "name" \
                else owner
            owner = self._named_after(sp, owner) if owner is not None else None
            if owner is not None and owner.cls not in ("parking", "road") and \
                    not owner.vehicle:
                if rel in _BESIDE_A_LOT and not (t is not None and t.vehicle):
                    # "the shed behind the car park of the Red Lion": placed by the car park
                    self._add(Found(obj, norm_relation(rel, obj, t)))
                self._add(Found(owner, "in_parking_of"))
                used.update({obj.start, owner.start})
                return True
        return False

    def _the_lots_owner(self, m: Mention) -> bool:
        """``m`` is the owner of the car park the target is in, or its own building: a bare
        definite noun of it ("the shop" after "the car park of the Aldi"), or "the building"
        where a named place's car park is said anywhere ("..., car park of the X club")."""
        ref = self._coref(m)
        if ref is not None:
            return any(f.mention is ref and f.relation == "in_parking_of" for f in self.s.anchors)
        if m.kind != "generic" or m.det != "the" or m.mods or m.head not in ("building", "shop"):
            return False
        for sp in self.s.sentences:
            for r in sp.relations:
                owner = self._object_of(sp, r) if r.relation == "in_parking_of" else None
                if owner is not None and owner.named:
                    return True
        return False

    def _lot_listed(self, si: int, sp: SentenceParse) -> Mention | None:
        """A car park listed after a sought vehicle with a place of its own ("A white car
        between two other white cars, ..., and a parking lot between A and B"): no relation
        ties the two, and the car stands in it."""
        t = self.s.target
        if t is None or not t.vehicle or si != self.s.target_sent:
            return None
        low = [x.low for x in sp.toks]
        for m in sp.mentions:
            if m.kind == "generic" and m.cls == "parking" and not m.plural and \
                    m.start >= t.end + 2 and low[m.start - 2:m.start] == [",", "and"] and \
                    any(r.start == m.end for r in sp.relations) and \
                    not any(f.mention is m for f in self.s.anchors):
                return m
        return None


# Classes a car park's owner said before its noun may have ("the clubhouse parking lot")
_OWNER_CLASSES = {"building", "amenity", "school", "shop", "place_of_worship"}


def _owner_in_the_noun(sp: SentenceParse, obj: Mention) -> Mention | None:
    """The building a car park's noun names before its head ("the clubhouse parking lot", "the
    hotel car park"), as a mention of its own; None where no word before the head is one (a
    named owner, "the Tesco car park", is a name of its own, `_parking_relation`)."""
    if obj.kind != "generic" or obj.cls != "parking" or obj.plural or not obj.mods:
        return None
    word = obj.mods[-1]
    kind = object_word(word)
    k = next((k for k in range(obj.start, obj.end) if sp.toks[k].low == word), None)
    if kind is None or kind[0] not in _OWNER_CLASSES or k is None or sp.toks[k].cap or \
            k + 1 >= obj.end or object_word(sp.toks[k + 1].low) is None:
        return None
    return Mention(k, k + 1, "generic", word, kind[0], kind[1], "the", [], word)
