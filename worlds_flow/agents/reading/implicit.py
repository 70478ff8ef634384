"""Anchors that no relation phrase names as its object: bare sides ("There is X to the left",
"on the north side there is X"), a side opening the target's sentence ("Next door, there's ..."),
places seen on the way ("until you see a long car park"), where a route ends ("until Ocean Road
ends") and places listed in a verbless note about the target. Apart from `anchors` because each
is read from the words around a mention, not from a relation phrase's object; `_add`, the one
door every anchor goes through, lives here as both add anchors."""

from __future__ import annotations

import re

from worlds_flow.agents.reading import sides
from worlds_flow.agents.reading import vocab as V
from worlds_flow.agents.reading.generics import Mention
from worlds_flow.agents.reading.nouns import VEHICLE_FURNITURE
from worlds_flow.agents.reading.references import ReferenceReader
from worlds_flow.agents.reading.relations import bare_side_at
from worlds_flow.agents.reading.sentence import (
    Found,
    SentenceParse,
    mention_at,
    mention_before,
    norm_relation,
    phrase_start,
)
from worlds_flow.agents.reading.ways_crossing import ways_crossing

# Words that state what the target has ("with a tree in it", "It has five trees in it")
_HAVING = {"with", "has", "have", "having", "got"}
# Determiners of a garden said as one the target has ("a small garden at the back", "its garden")
_HAD = {None, "a", "an", "its", "their", "some"}


def _own_garden(m: Mention, target: Mention) -> bool:
    """A garden said of a house as one it has (no name, no "the"): the house's own."""
    return target.cls == "building" and target.subtype == "house" and m.kind == "generic" and \
        m.head in ("garden", "gardens") and m.det in _HAD and m.cls in ("park", "grass")

# What a house or its garden has of its own: outbuildings and garden features too small or too
# private for the map to hold apart ("a garage on the side", "the one with a pond in it")
_OWN_FEATURES = {"shed", "sheds", "garage", "conservatory", "greenhouse", "summerhouse", "pond",
                 "trampoline", "porch", "extension", "carport"}
_GARDENS = {"garden", "gardens", "yard", "backyard", "allotment", "allotments"}


def _own_feature(m: Mention, target: Mention, relation: str) -> bool:
    """A feature said of a house or a garden as one it has (no name, no "the"): its own,
    which locates nothing beyond it (a "the shed" it stands by is a place). What the garden
    is said to have in it (``relation`` contains: "the community garden with the shed in
    it") is its own with "the" too; a garden is a park, a lawn or an allotment."""
    own = target.cls == "building" and target.subtype == "house" or \
        target.head in _GARDENS and target.cls in ("park", "grass", "landuse")
    had = m.det in _HAD or m.det == "the" and relation == "contains"
    return own and m.kind == "generic" and m.head in _OWN_FEATURES and had and not m.plural


# Street furniture: a seat, a box or a cash machine on the pavement locates nothing the map can
# be asked for (the gold's "bins, containers", "post box", "phone box" are context too); it is
# sought itself only as the target
_FURNITURE = {"bench", "atm"}


def _furniture(m: Mention, target: Mention) -> bool:
    return m.kind == "generic" and m.subtype in _FURNITURE and target.subtype != m.subtype


# Street furniture beside a parked vehicle (`nouns.VEHICLE_FURNITURE`) is context; a hut or a
# kiosk beside one stands against it as one mapped object against another (an anchor)


def _furniture_by_a_vehicle(m: Mention, target: Mention) -> bool:
    return target.vehicle and m.kind == "generic" and m.subtype in VEHICLE_FURNITURE


def _denied_place(sps: list[SentenceParse], m: Mention) -> bool:
    """"the tree at the back of the hall, not behind the church itself": a place the target is
    said not to stand by (its relation phrase right after "not") locates it nowhere; one an "it"
    points back to after it is still the place ("not in front of X but opposite it")."""
    sp = next((q for q in sps if any(x is m for x in q.mentions)), None)
    if sp is None:
        return False
    k = phrase_start(sp, m)
    r = next((r for r in sp.relations if r.end == k), None)
    return r is not None and r.start > 0 and sp.toks[r.start - 1].low == "not" and \
        not any(t.low == "it" for t in sp.toks[m.end:])


def _counted(m: Mention) -> bool:
    """"the fourth house on the right": a mention picked by a count, whose bare side is the
    side the count starts from (`ordinals.find_ordinals` reads it), not a place beside it."""
    return any(w in V.ORDINAL_WORDS or re.fullmatch(r"\d+(st|nd|rd|th)", w) for w in m.mods)


class ImplicitAnchorReader(ReferenceReader):
    """Admits anchors into `Structure.anchors` / `context`, and reads those stated without a
    relation phrase to them."""

    def own_ground(self, sp: SentenceParse, m: Mention) -> bool:
        """``m`` is a tree that a remark ("there is / are", a verbless fragment) places on the
        target or at one of its own parts ("There are some yew trees at the front", "..., a few
        trees on it", "big tree in the front garden"): a feature of the target's own plot,
        which locates nothing beyond it. A tree stated as one it has ("the lawn with a tree in
        it", "It has five trees in it") is a fact of the target to check and stays an anchor,
        as one beside it does ("It has a tree behind it")."""
        t = self.s.target
        if t is None or t.vehicle or m is t or m.kind != "generic" or m.cls != "tree" or \
                self.target_ref(m):
            return False
        for j in range(m.start - 1, -1, -1):  # "It has about five trees in it"
            if sp.toks[j].low in _HAVING:
                return False
            if sp.toks[j].punct or any(x.start <= j < x.end for x in sp.mentions):
                break
        return True

    def _add(self, f: Found, replace: bool = False) -> None:
        """The one door to `Structure.anchors`: a vehicle or a look-alike of the target is
        context, the target's own group no place; ``replace`` lets a stated side win over
        an earlier relation to the same mention."""
        if f.mention.vehicle or (f.second is not None and f.second.vehicle):
            self.s.context.append(f.mention.phrase)
            return
        t = self.s.target
        if t is not None and f.second is None and (
                _own_garden(f.mention, t) or _own_feature(f.mention, t, f.relation)):
            self.s.context.append(f.mention.phrase)  # "a small garden at the back": the
            return  # house's own plot, which the map seldom holds and which locates nothing
        if t is not None and (_furniture(f.mention, t) or _furniture_by_a_vehicle(
                f.mention, t)) and f.second is None:
            self.s.context.append(f.mention.phrase)  # "the tree ..., next to a bench"
            return
        if _denied_place(self.sp, f.mention) and f.second is None:
            self.s.context.append(f.mention.phrase)  # "..., not behind the church itself"
            return
        if t is not None and self._lookalike(f.mention) and f.second is None:
            self.s.context.append(f.mention.phrase)  # "two more courts beside it": look-alikes
            return
        if t is not None and f.relation == "inside" and f.mention.plural and f.second is None \
                and f.mention.kind == "generic" and f.mention.cls == t.cls and not t.plural:
            return  # "2nd from the left in the row of 5 townhouses": its group, no place
        if replace:  # "in the parking lot in front of it": the stated side wins over "in"
            for i, g in enumerate(self.s.anchors):
                if g.mention is f.mention:
                    self.s.anchors[i] = f
                    return
        self.s.anchors.append(f)

    def _listed_places(self, si: int, sp: SentenceParse, used: set[int]) -> list[Mention]:
        """Generic places that open a comma-separated item of a verbless note describing the
        target (`describing_fragment`), stated without a relation."""
        low = [t.low for t in sp.toks]
        if si <= self.s.target_sent or self.describing_fragment(low, mention_at(sp, 0)) is None:
            return []
        return [m for m in sp.mentions if m.kind == "generic" and not m.vehicle and m.start
                and low[m.start - 1] == "," and m.start not in used and not self.target_ref(m)
                and not any(f.mention is m for f in self.s.anchors)]

    def _seen_on_the_way(self, sp: SentenceParse) -> None:
        """"... until you see a long car park beside the river, the target is the red van": the
        place seen before the target is named holds it (a vehicle) or is near it, as does what
        a route opening the sentence follows or crosses on the way to it. So does a
        place the description introduces on the way ("so there is one big park ..., there is a
        small island and on it a white building"), unless a stated relation says more."""
        t = self.s.target
        if t is None:
            return
        toks = sp.toks
        for k, tk in enumerate(toks[:t.start]):
            seen = tk.low in ("see", "find", "reach", "spot", "notice") or (
                k == 0 and tk.low in V.ROUTE_VERBS or tk.low in V.JUNCTION_VERBS)
            # (also what a route follows or crosses: "Follow the canal until it meets the river")
            there = tk.low == "there's" or tk.low == "there" and k + 1 < len(toks) and toks[
                k + 1].low in ("is", "are")
            if not (seen or there):
                continue
            m = mention_at(sp, k + 1 if seen or tk.low == "there's" else k + 2)
            if m is None or m.kind != "generic" or m.vehicle or m is t or self.target_ref(m) or \
                    there and sides.member_after(sp, m) is not None:
                continue  # ("there is a row of shops ... outside the third shop": the member's)
            inside = t.vehicle and m.cls in ("parking", "road", "plaza")
            self._add(Found(m, "inside" if inside else "near", weak=there))

    def _bare_sides(self, sp: SentenceParse, used: set[int], own_its: bool = False) -> None:
        """Bare sides ("There is X to the left"); ``own_its``: "its" is the target's, so "on
        its east side" refines no earlier anchor (`subject_owns_its`)."""
        for k in range(len(sp.toks)):
            hit = bare_side_at(sp.toks, k)
            if hit is None or any(r.start == k and self._object_of(sp, r) for r in sp.relations):
                continue
            if k + 1 < len(sp.toks) and sp.toks[k + 1].low in ("its", "their") and \
                    self.s.anchors and hit[1].endswith("_of") and hit[1] not in (
                        "left_of", "right_of") and not own_its:
                # "next to X, the white cathedral, on its east side": the target is on X's side;
                # "its" points back, to an anchor named before it ("Of the gardens around X,
                # the one at its south-west side, on Y": X's side, not Y's)
                before = [f for f in self.s.anchors if self._named_before(sp, f.mention, k)]
                last = next((f for f in reversed(before) if f.mention.named),
                            before[-1] if before else None)
                if last is not None:
                    self._add(Found(last.mention, hit[1], refine=True))
                continue
            if sides.its_side_after_target(sp, k, hit[1], self.target_ref) and \
                    self.owner_for_target(sp, mention_before(sp, k)) is mention_before(sp, k):
                ante = self._frame_first(sp) or self._antecedent(sp)  # what "its" names
                if ante is not None and not self.target_ref(ante) and not ante.vehicle:
                    self._add(Found(ante, hit[1]), replace=True)
                continue
            placed = sides.placed_on_side(sp, hit[0])
            at_part = sides.part_phrase(" ".join(t.low for t in sp.toks[k:hit[0]]))
            own = placed if placed is not None else mention_before(sp, k)
            if at_part and own is not None and self.own_ground(sp, own):
                self.s.context.append(own.phrase)  # "There are some yew trees at the front"
                used.add(own.start)
                continue
            if placed is not None and placed is not self.s.target and not self.target_ref(
                    placed) and placed.kind != "pronoun" and not placed.vehicle:
                # "on the north side there is X", "at east side is the X": X stands on the
                # target's side, so the target is on the opposite side of X
                self._add(Found(placed, V.INVERSE.get(hit[1], hit[1])))
                used.add(placed.start)
                continue
            if any(f.mention is mention_before(sp, k) for f in self.s.anchors):
                continue  # "next to X on the left side": qualifies the stated relation
            prev = self.owner_for_target(sp, sides.owner_of_with(sp, k) or mention_before(sp, k))
            if prev is None or self.target_ref(prev) or prev.start in used or prev.kind == \
                    "pronoun" or _counted(prev):
                continue  # ("..., the fourth house on the right": the side the count runs from)
            if sides.walker_side(sp, prev):
                used.add(prev.start)  # "youre walking down X, theres a church on the right":
                continue  # the walker's side of the way; the target's relation is its own
            rel = V.INVERSE.get(hit[1], hit[1])  # "There is Elm Drive to the left": right_of
            if sides.travelled(sp, prev):  # "the 3rd house after the turn onto X on the right"
                rel = norm_relation(hit[1], prev, self.s.target)  # the target's side of X
            self._add(Found(prev, rel, weak=self._in_frame(sp, k)))
            used.add(prev.start)

    def route_ends(self) -> None:
        """"Keep going until Ocean Road ends. The last house there ...": where a route stated
        up to the target's sentence ends locates the target (at the end of that road), as does
        "..., where X ends"."""
        for sp in self.sp[:self.s.target_sent + 1]:
            toks = sp.toks
            for k in range(len(toks) - 2):
                m = mention_at(sp, k + 1) if toks[k].low in ("until", "till", "where") else None
                if m is not None and m.kind != "pronoun" and m.cls == "road" and \
                        m.end < len(toks) and toks[m.end].low in ("ends", "end", "stops") or \
                        m is not None and toks[k].low == "where" and _a_named_way_ends(sp, m):
                    self._add(Found(m, "at_end_of"))
            for m in ways_crossing(sp):  # "..., where the two footpaths cross"
                self._add(Found(m, "at_corner_of"))
        for sp in self.sp[self.s.target_sent + 1:]:
            # "Can you find X? It's where the funicular comes out": said of the target after it
            low = [t.low for t in sp.toks]
            if low[:1] == ["it's"] or low[:2] == ["it", "is"]:
                for k in range(1, len(low) - 2):
                    m = mention_at(sp, k + 1) if low[k] == "where" else None
                    if m is not None and _a_named_way_ends(sp, m):
                        self._add(Found(m, "at_end_of"))
        sp = self.sp[self.s.target_sent] if self.s.target is not None else None
        low = [t.low for t in sp.toks] if sp is not None else []
        for o in sp.ordinals if sp is not None else ():
            # "take the first left after the Shell garage and the white van is parked at the
            # end on the left": the end is the end of the way taken, which is no name
            ends = [k for k in range(o.end, len(low) - 2) if low[k:k + 3] == ["at", "the", "end"]
                    and (k + 3 >= len(low) or low[k + 3] != "of")]
            if o.unit != "road" or not ends or not o.start or low[o.start - 1] != "the":
                continue
            words = " ".join(low[o.start - 1:o.end])
            way = Mention(o.start - 1, o.end, "generic", words, "road", None, "the", [],
                          low[o.end - 1])
            self._add(Found(way, "at_end_of"))

    def _opening_side(self, si: int, sp: SentenceParse) -> None:
        """"The bakery is on the corner. Next door, there's a narrow house" (also "Opposite,"
        and "Behind it,"): a relation with no object but "it" that opens the target's sentence
        places the target against the subject of the sentence before."""
        toks = sp.toks
        hit = bare_side_at(toks, 0) if si and si == self.s.target_sent else None
        r = next((r for r in sp.relations if r.start == 0), None) if si and hit is None else None
        if r is not None and si == self.s.target_sent and not r.relation.startswith("SUP:"):
            hit = (r.end, norm_relation(r.relation, Mention(0, 0, "generic", ""), None))
        if hit is not None and hit[0] < len(toks) and toks[hit[0]].low == "it":
            hit = (hit[0] + 1, hit[1])  # "Behind it, there's ..."
        if hit is None or hit[0] >= len(toks) or toks[hit[0]].low != ",":
            return
        before = self.sp[si - 1].mentions
        subj = before[0] if before else None
        if subj is not None and subj.kind != "pronoun" and not subj.vehicle and subj.start <= 1:
            self._add(Found(subj, hit[1]))


def _a_named_way_ends(sp: SentenceParse, m: Mention) -> bool:
    """"It's where the Funicular X comes out", "where X starts / begins": a named way (a
    street, a railway, a river; no building) said to end or begin there has the place at its
    end, not only near it ("where X meets Y" is a junction, read elsewhere)."""
    toks = sp.toks
    if m.kind != "name" or m.cls not in (None, "road", "waterway") or m.end >= len(toks):
        return False
    verb = toks[m.end].low
    if verb == "comes":
        return m.end + 1 < len(toks) and toks[m.end + 1].low in ("out", "up")
    return verb in _ENDS_THERE


# Verbs that a way ends or begins at a place with ("where X ends / starts / emerges")
_ENDS_THERE = frozenset({"ends", "starts", "begins", "stops", "finishes", "emerges"})
