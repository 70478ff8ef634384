"""Anchors of a description from its relation phrases: every mention that locates the target,
with its relation, from the clauses about the target, inverse relations from clauses that place
something against it, coreference, and the anchors of ordinals and trailing "with ..." phrases.
Anchors that no relation phrase names as its object (bare sides, places on the way) are read
below this, in `implicit`."""

from __future__ import annotations

from dataclasses import replace

from worlds_flow.agents.reading import sides
from worlds_flow.agents.reading import vocab as V
from worlds_flow.agents.reading.access import (
    comes_in_from,
    entrance_verb,
    joined_entrance_verb,
)
from worlds_flow.agents.reading.implicit import ImplicitAnchorReader
from worlds_flow.agents.reading.relations import bare_side_at
from worlds_flow.agents.reading.sentence import (
    Found,
    SentenceParse,
    compared_with,
    mention_at,
    mention_before,
    norm_relation,
    roofless,
)
from worlds_flow.agents.reading.storeys import storey_at
from worlds_flow.agents.reading.way import direction_from
from worlds_flow.agents.reading.words import is_modifier_word, route_verb

# Relations that place the target beside a place, not in it
_PLACING = ("next_to", "behind", "in_front_of", "across_from", "left_of", "right_of", "facing",
            "north_of", "south_of", "east_of", "west_of")
_DRIVES = {"drive", "driveway", "forecourt"}  # a private drive of a building is its parking


class AnchorReader(ImplicitAnchorReader):
    """Collects `Structure.anchors` / `context` / `ordinals` sentence by sentence."""

    def _entrance_on(self, sp: SentenceParse, verb: int | None) -> set[int]:
        """The place the target's way in (whose verb is at token verb) is on or faces places
        the target; the starts of the mentions it took."""
        r = next((r for r in sp.relations if r.start in (verb, (verb or 0) + 1)), None) \
            if verb is not None else None
        obj = self._object_of(sp, r) if r is not None else None
        if r is None or obj is None or self.target_ref(obj):
            return set()
        self._add(Found(obj, norm_relation(r.relation, obj, self.s.target)))
        return {obj.start}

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

    def anchors_of_sentence(self, si: int, sp: SentenceParse) -> None:
        kind, subj = self._sentence_subject(si, sp)
        frame_obj = self._frame_first(sp)
        used: set[int] = set()
        if kind == "other" and subj is not None and subj.vehicle:
            self.s.context.append(" ".join(t.text for t in sp.toks)[:80])
            self._joined_copula_place(sp)  # "Few cars are parked and the road beside it is X"
            return
        if kind == "fronted":
            r = sp.relations[0]
            obj = self._object_of(sp, r)
            rest = [t.low for t in sp.toks]
            k = next((j for j in range(r.end, len(rest)) if rest[j] in ("is", "are")), None)
            if obj is not None and self.target_ref(obj) and k is not None:
                x = mention_at(sp, k + 1)
                if x is not None and not self.target_ref(x):
                    rel = self._converse(r, self._part_relation(sp, r, obj))
                    # "To the north of the pitch there is a playground and a car park": each
                    for y in (x, *self._coordinated(sp, x)):
                        self._add(Found(y, norm_relation(rel, y, self.s.target)))
            return
        if kind == "other" and self._said_of_an_anchor(subj):
            # "- where: gravel lot beside the mill - lot is off Quarry Road": what a later
            # sentence says of an anchor places the target too (near what holds it)
            for r in sp.relations:
                obj = self._object_of(sp, r)
                if obj is not None and obj is not subj and not self.target_ref(obj):
                    self._add(Found(obj, norm_relation(self._part_relation(sp, r, obj), obj,
                                                       self.s.target)))
            return
        if kind == "other" and subj is None and entrance_verb(sp.toks) is not None:
            # "The main gate is on Bristol Road": the target's way in is on its edge
            self._entrance_on(sp, entrance_verb(sp.toks))
            return
        if kind == "other":  # "The car park is at the back and the entrance faces X"
            used.update(self._entrance_on(sp, joined_entrance_verb(sp.toks)))
        if kind == "other":
            targets = {m.start for m in sp.mentions if self.target_ref(m)}
            own_its = False
            for r in sp.relations:
                obj = self._object_of(sp, r)
                said = mention_before(sp, r.start) if obj is None else None
                if said is not None and said.kind == "name" and (
                        said is subj or sp.toks[0].low == "there's") and \
                        storey_at([t.low for t in sp.toks], r.end):
                    # "There is a Subway on the ground floor": a floor with no owner is the
                    # target's, so the named place is in it
                    self._add(Found(said, "contains"))
                    break
                if obj is not None and r.words in ("from", "off", "off of") and \
                        not self.target_ref(obj) and comes_in_from(sp.toks, r.start,
                                                                   targets.__contains__):
                    # "you drive into it from Vicarage Road": the road one comes in from
                    self._add(Found(obj, norm_relation(r.relation, obj, self.s.target)))
                    continue
                end = self.possessive_part_end(sp, r) if obj is None else None
                if end is not None and subj is not None and subj.kind != "pronoun" and \
                        not subj.vehicle and not any(subj.end <= m.start < r.start and not
                                                     self._of_the_target(sp, subj, m)
                                                     for m in sp.mentions):
                    # "Colmore Row runs along its north side": "its" is the target's (nothing
                    # is its own side's), so the target lies south of the subject
                    rel = self._part_relation(sp, r, subj, end)
                    self._add(Found(subj, norm_relation(V.INVERSE.get(rel, rel), subj,
                                                        self.s.target)))
                    own_its = True  # (nor does the side refine the subject's relation)
                    break
                if obj is not None and self.target_ref(obj) and subj is not None and \
                        self._rim_or_covered(r, subj):
                    self.s.context.append(subj.phrase)  # "the market stalls are around it"
                    break
                if obj is not None and self.target_ref(obj) and subj is not None:
                    named = self._copula_name(sp, obj)
                    rel = self._fronted_street(
                        self._converse(r, self._part_relation(sp, r, obj)), named)
                    self._add(Found(named or subj, norm_relation(rel, named or subj,
                                                                  self.s.target)))
                    break
            self._bare_sides(sp, set(), own_its=own_its)
            return
        # --- a clause about the target ---------------------------------------------------------
        self.s.target_clauses.append([t.low for t in sp.toks])
        used.update(self._joined_copula_place(sp))  # "It is empty and the road beside it is X"
        used.update(self.listed_with_lookalikes(sp))
        held = self._labelled_place(si, sp)
        if held is not None:  # "Where: gravel lot beside the mill": the target is at the lot
            self._add(Found(held, norm_relation("at", held, self.s.target)))
            used.add(held.start)
        owner = self._owner(si, sp)
        if owner is not None:
            # "It's the parking lot for the Baptist church": its parking; "the pitches of the
            # school", "the garden of the church": on its grounds, which they may lie in,
            # overlap or border (near holds for all three)
            parking = self.s.target is not None and self.s.target.cls == "parking"
            self._add(Found(owner, "in_parking_of" if parking else "near"))
            used.add(owner.start)
        for r in sp.relations:
            if r.relation in ("with", "for") or self._vehicle_clause(sp, r):
                continue
            if self._of_a_lookalike(sp, r):
                ruled_out = self._object_of(sp, r)
                if ruled_out is not None:
                    used.add(ruled_out.start)  # nor is it a name stated without a relation
                continue
            obj = self._object_of(sp, r)
            if obj is None and r.relation.startswith("SUP:") and self.s.superlative is None:
                # "closest to the dumpsters": the pick stands though its object is no map object
                self.s.superlative = (r.relation[4:], None)
            spliced = self._spliced(sp, r) if obj is None else None
            if spliced is not None:  # "..., the car park of the building is at its front"
                self._add(spliced)
                used.add(spliced.mention.start)
                continue
            owned = self._possessed_part(sp, r) if obj is None and not self.subject_owns_its(
                si, sp) else None
            if owned is not None:  # "there's a field ...; the tree line along its east edge"
                ante, end = owned
                self._add(Found(ante, norm_relation(self._part_relation(sp, r, ante, end), ante,
                                                    self.s.target)))
                used.add(ante.start)
                continue
            if obj is None or obj is self.s.target or self._arrangement(r, obj):
                continue
            if r.relation == "inside" and obj.head == "block" and not obj.mods and obj.det in (
                    "this", "that", "the", "same"):
                used.add(obj.start)
                continue  # "the tallest building in this block": a city block, no building
            if r.relation.startswith("SUP:"):
                ref = self._coref(obj)
                if ref is None and not self.target_ref(obj):
                    # "the row nearest to the entrance of the Tesco car park": Tesco's parking
                    self._add(Found(obj, "in_parking_of" if self._holds_the_vehicle(sp, obj)
                                    else "near"))
                    ref = obj
                self.s.superlative = (r.relation[4:], ref)
                used.add(obj.start)
                continue
            counted = self._counted_from(sp, r, obj)
            if counted is not None:  # "two doors down from the pub": counted from the pub
                self._add(Found(counted, "near" if r.relation == "from" else r.relation))
                used.add(counted.start)
                continue
            if obj.kind == "pronoun" or self.target_ref(obj):
                if frame_obj is not None and obj.kind == "pronoun" and obj.head == "it":
                    self._add(Found(frame_obj, self._part_relation(sp, r, obj)))
                    continue
                placed = sides.placed_after_it(sp, r, obj)
                if placed is not None and placed is not self.s.target and not self.target_ref(
                        placed) and not placed.vehicle:
                    # ", behind it the small park", "next to it is X": X stands there
                    if self._rim_or_covered(r, placed):
                        self.s.context.append(placed.phrase)  # "under it is a bench"
                        used.add(placed.start)
                        continue
                    rel = self._converse(r, self._part_relation(sp, r, obj))
                    self._add(Found(placed, norm_relation(rel, placed, self.s.target)))
                    used.add(placed.start)
                    continue
                if obj.kind == "pronoun" and obj.head == "it" and self._target_after(sp, obj):
                    # "there is a small island and on it a white building": on the island
                    ante = self._antecedent(sp)
                    if ante is not None and not self.target_ref(ante):
                        rel = self._part_relation(sp, r, obj)
                        self._add(Found(ante, norm_relation(rel, ante, self.s.target)))
                        used.add(ante.start)
                    continue
                prev = mention_before(sp, r.start)
                said = self._object_just_placed(sp, r) if prev is None and \
                    obj.kind == "pronoun" and obj.head == "it" else None
                if said is not None:  # "the garden just south of the hall, touching it"
                    # (beside the relation it adds to, as "joined onto the north side of X")
                    self._add(Found(said, norm_relation(self._part_relation(sp, r, obj), said,
                                                        self.s.target), refine=True))
                    continue
                if prev is not None and self._rim_or_covered(r, prev) and \
                        not self.target_ref(prev):
                    # "a pitch with a running track around it": what runs round the target is
                    # its rim, in the same place, and says nothing of where it is
                    self.s.context.append(prev.phrase)
                    used.add(prev.start)
                    continue
                if prev is not None and self._with_another(sp, prev):
                    used.add(prev.start)  # "a small island with trees on it": on the island
                    continue
                if prev is not None and r.words in ("on", "in") and self.own_ground(sp, prev):
                    self.s.context.append(prev.phrase)  # "..., a few trees on it"
                    used.add(prev.start)
                    continue
                ante = self._antecedent(sp) if prev is self.s.target and \
                    obj.kind == "pronoun" and obj.head == "it" else None
                if ante is not None:  # "... there is a fountain; the target is the lawn north
                    # of it": "it" is the fountain, the target stands to it as stated
                    self._add(Found(ante, self._part_relation(sp, r, obj)), replace=True)
                    used.add(ante.start)
                    continue
                held = next((g for g in self.s.anchors if g.mention is prev
                             or g.second is prev), None)
                if held is not None and (held.second is prev or held.relation not in (
                        "inside", "near", "at")):
                    continue  # "between X and the lower building next to it": about X
                if prev is not None and compared_with(sp, prev):
                    # "much bigger than the little Küchenhof courtyard right beside it": where
                    # the look-alike lies says which one the target is set against, not a place
                    # to check it by (a bare "courtyard" is any courtyard, the target's too)
                    used.add(prev.start)
                    continue
                if prev is not None and not self.target_ref(prev):
                    named = self._copula_name(sp, obj) if prev.kind == "generic" else None
                    rel = self._fronted_street(
                        self._converse(r, self._part_relation(sp, r, obj)), named)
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
                continue
            span = self._span_end(sp, r, obj)
            if span is not None:  # "runs from the tennis courts to the playground": between
                self._add(Found(obj, "between", second=span))
                used.update({obj.start, span.start})
                continue
            route = direction_from(sp, r, obj)
            if route is not None:  # "From the cathedral go south until ...": south of it
                self._add(Found(obj, route))
                used.add(obj.start)
                continue
            if r.relation == "from" and obj.kind != "name":
                continue
            if obj.kind == "generic" and self._coref(obj) is not None and obj.det == "the" and \
                    r.relation != "between":  # "between the hotel and X": a second place
                used.add(obj.start)
                continue
            located = self.anchors_of_anchor(sp, r, obj)
            if located is not None:  # "the long park on X": where the park is
                for f in located:  # (`located_anchor`)
                    self._add(f)
                    used.add(f.mention.start)
                used.add(obj.start)
                continue
            if r.start == 1 and obj.cls == "road" and sp.toks[0].low.endswith("ing") and \
                    route_verb(sp.toks[0].low) and any(t.low in ("turn", "turning")
                                                       for t in sp.toks[obj.end:]):
                # "Coming up Ludgate Hill, turn left at the church; the hall behind it": the
                # street walked is left at the turn, so the target is near it, not along it
                self._add(Found(obj, "near"))
                used.add(obj.start)
                continue
            rel = self._part_relation(sp, r, obj)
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
                continue
            if obj.kind == "name" and nxt_m is not None and nxt_m.kind == "generic" and \
                    nxt_m.cls == "parking" and (rel in ("inside", "on", "at", "near") or any(
                        t.low in ("row", "rows", "section") for t in sp.toks[r.end:obj.start])
                        or sides.part_phrase(r.words) and self._holds_the_vehicle(sp, obj)):
                # "in the Custody Suite parking lot", "in the back row of the Tesco car park";
                # "parked at the back of the Asda car park": a part of the car park holds it
                self._add(Found(obj, "in_parking_of"))
                used.update({obj.start, nxt_m.start})
                continue
            if obj.kind == "name" and nxt_m is not None and nxt_m.kind == "generic" and \
                    nxt_m.cls == "parking" and rel in _PLACING:
                # "next to the Bunnings car park": the car park is placed, and it is Bunnings'
                self._add(Found(nxt_m, norm_relation(rel, nxt_m, self.s.target)))
                self._add(Found(obj, "in_parking_of"))
                used.update({obj.start, nxt_m.start})
                continue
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
                    self._add(Found(owner, "in_parking_of"))
                    used.update({obj.start, owner.start})
                    continue
            if rel == "across_from" and obj.end + 1 < len(sp.toks) and \
                    sp.toks[obj.end].low == "from":
                y = mention_at(sp, obj.end + 1)
                y = self._dedicated(sp, y) if y is not None else None
                if y is not None:
                    self._add(Found(y, "across_from", second=obj))
                    used.update({obj.start, y.start})
                    continue
            if rel == "across_from" and r.words == "across" and obj.kind == "generic" and \
                    obj.cls == "road":
                # "the car park across the road": the road is what is crossed, not what the
                # target is across from (the viewer, or "Standing at X, ...")
                used.add(obj.start)
                continue
            obj = self._named_after(sp, obj)
            second = self._second(sp, obj) if rel in ("between", "at_corner_of") else None
            named = self._name_said_before(obj) if second is not None else None
            # "joined onto the north side of X": attached to X, and on its north side (the
            # side refines the attachment, it does not replace it)
            side_of_attached = rel.endswith("_of") and rel[:-3] in V.DIRECTIONS and any(
                g.mention is obj and g.relation == "attached_to" for g in self.s.anchors)
            framed = self._in_frame(sp, r.start)
            if rel == "facing" and framed:
                rel = "near"  # "If you're facing X, this is ...": the viewer faces X, the
                # target is only in view of it ("Facing X, the tower ...": the tower faces it)
            f = Found(named or obj, norm_relation(rel, obj, self.s.target, r.words),
                      weak=framed, second=second, refine=side_of_attached)
            self._add(f, replace=named is not None)
            used.add(obj.start)
            owner = self._owner_of(sp, obj)
            if owner is not None:  # "next to the gym of the high school": on the school's site
                self._add(Found(owner, "near"))
                used.add(owner.start)
            street = self.street_before(sp, obj)
            if street is not None:  # "behind the Elm Road shops": the shops are along Elm Road
                self._add(Found(street, "along"))
                used.add(street.start)
            if second is not None:
                used.add(second.start)
            else:
                for other in self._coordinated(sp, obj):  # "next to X and a tree"
                    self._add(Found(other, norm_relation(rel, other, self.s.target)))
                    used.add(other.start)
        self._bare_sides(sp, used, own_its=self.subject_owns_its(si, sp))
        self._opening_side(si, sp)
        if si == self.s.target_sent:
            self._seen_on_the_way(sp)
        for m in self._listed_places(si, sp, used):
            # "find my car. silver toyota, multi storey on X, top floor": a place listed in a
            # verbless note about the target is where the target is
            self._add(Found(m, norm_relation("at", m, self.s.target)))
            used.add(m.start)
        # named mentions stated without a relation: "these cars are on X", "... as the X"
        for m in sp.mentions:
            if m.kind == "name" and m.start not in used and m is not self.s.target and not any(
                    f.mention is m or f.second is m for f in self.s.anchors):
                prev = sp.toks[m.start - 1].low if m.start else ""
                if prev in ("named", "called") and m is not self.s.target_name or \
                        compared_with(sp, m):
                    continue
                if prev == "," and m.start >= 2 and any(f.mention.end == m.start - 1
                                                        for f in self.s.anchors):
                    continue
                if self._holds_the_vehicle(sp, m):
                    self._add(Found(m, "in_parking_of"))  # "..., Costco lot off Route 9"
                    continue
                if prev == ":" and m.cls == "road" and sp.toks[0].low in V.ROAD_LABELS:
                    self._add(Found(m, "along"))  # "Street: Bridgewater Way"
                    continue
                self._add(Found(m, "near", weak=True))

    def ordinals(self) -> None:
        for sp in self.sp:
            for o in sp.ordinals:
                anchor = mention_at(sp, o.anchor_tok) if o.anchor_tok is not None else None
                if anchor is not None and anchor.kind == "pronoun":
                    # "two doors down from it": the object it names is an anchor by now
                    anchor = next((f.mention for f in reversed(self.s.anchors)
                                   if f.mention in sp.mentions and f.mention.end <= o.start),
                                  anchor)
                if anchor is None and o.anchor_tok is not None:
                    anchor = next((m for m in sp.mentions if m.start >= o.anchor_tok), None)
                self.s.ordinals.append((o, anchor))

    def _with_phrases(self) -> None:
        """"with/has/having ..." stated of the target later in its sentence ("this is the
        building attached to it directly to the left with a grey roof")."""
        if self.s.target is None:
            return
        sp = self.sp[self.s.target_sent]
        toks = sp.toks
        for k, tk in enumerate(toks):
            if tk.low not in ("with", "has", "having") or k < self.s.target.end:
                continue
            end = k + 1
            while end < len(toks) and not toks[end].punct and not any(
                    r.start == end and r.relation not in ("with",) for r in sp.relations):
                end += 1
            prev = mention_before(sp, k)
            for words in ([t.low for t in toks[k:end]], *(
                    [tk.low, *(t.low for t in toks[a:b])] for a, b in _features_after(sp, end))):
                if prev is not None and not self.target_ref(prev) and prev.kind != "pronoun" \
                        and not any(prev is m for m in self.s.copula) and not roofless(prev,
                                                                                       words):
                    continue  # (an apposition "..., a tower block with a flat roof" is the
                    # target's)
                self.s.with_words.append(words)


def _features_after(sp: SentenceParse, end: int) -> list[tuple[int, int]]:
    """"that has a white van parked in front of it and the flat roof": where a relation cut
    the "has / with" phrase at token ``end``, each later "and <a feature of it>" before the
    clause's punctuation is one more thing it has (a map object or a new clause is not)."""
    toks = sp.toks
    out: list[tuple[int, int]] = []
    if end >= len(toks) or toks[end].punct:
        return out
    for j in range(end, next((k for k in range(end, len(toks)) if toks[k].punct), len(toks))):
        if toks[j].low != "and" or mention_at(sp, j + 1) is not None:
            continue
        b = j + 1
        while b < len(toks) and not toks[b].punct and toks[b].low != "and" and not any(
                r.start == b for r in sp.relations):
            b += 1
        low = [t.low for t in toks[j + 1:b]]
        if low and (low[0] in V.DETERMINERS or is_modifier_word(low[0])) and any(
                w in V.FEATURE_NOUNS for w in low):
            out.append((j + 1, b))
    return out
