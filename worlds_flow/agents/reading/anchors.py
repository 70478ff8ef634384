"""Anchors of a description from its relation phrases: every mention that locates the target,
with its relation, from the clauses about the target, inverse relations from clauses that place
something against it, coreference, and the anchors of ordinals and trailing "with ..." phrases.
Anchors that no relation phrase names as its object (bare sides, places on the way) are read
below this, in `implicit`; relations to a car park and its owner in `parking`, what a relation
to the target or "it" places against it in `set_against`, sentences about something other
than the target in `others`, and names stated with no relation in `bare_names`."""

from __future__ import annotations

from worlds_flow.agents.reading import vocab as V
from worlds_flow.agents.reading.attributes import names_roof
from worlds_flow.agents.reading.bare_names import BareNameReader
from worlds_flow.agents.reading.generics import Mention
from worlds_flow.agents.reading.last_before import last_before
from worlds_flow.agents.reading.ordinals import GROUP_UNITS
from worlds_flow.agents.reading.own_parts import placed_in_its_own_part
from worlds_flow.agents.reading.picks import contact_pick
from worlds_flow.agents.reading.references import street_pointed_back
from worlds_flow.agents.reading.relations import RelOcc
from worlds_flow.agents.reading.sentence import (
    Found,
    SentenceParse,
    mention_at,
    mention_before,
    norm_relation,
    roofless,
)
from worlds_flow.agents.reading.vertical import vertical_relation
from worlds_flow.agents.reading.way import (
    direction_from,
    walk_start,
    walked_before_a_turn,
)
from worlds_flow.agents.reading.words import is_modifier_word, route_verb

# Verbs by which a thing stands somewhere ("a statue stands in the pool")
_STANDING_VERBS = {"stands", "sits", "lies", "stand", "sit", "lie", "rises", "towers"}


# What stands for a name's words in a clause read for attributes
NAME_WORD = "<name>"


def _names_masked(sp: SentenceParse) -> list[str]:
    """The clause's words with those of its names masked: "the small park on it is Square X"
    says the park's name, not its shape (a name's words are no attribute of the target)."""
    words = [t.low for t in sp.toks]
    for m in sp.mentions:
        if m.kind == "name":
            words[m.start:m.end] = [NAME_WORD] * (m.end - m.start)
    return words


class AnchorReader(BareNameReader):
    """Collects `Structure.anchors` / `context` / `ordinals` sentence by sentence."""

    def anchors_of_sentence(self, si: int, sp: SentenceParse) -> None:
        kind, subj = self._sentence_subject(si, sp)
        frame_obj = self._frame_first(sp)
        used: set[int] = set()
        if self._anchors_of_other(sp, kind, subj, used):
            return
        # --- a clause about the target ---------------------------------------------------------
        self.s.target_clauses.append(_names_masked(sp))
        used.update(self._joined_copula_place(sp))  # "It is empty and the road beside it is X"
        lot = self._lot_listed(si, sp)
        if lot is not None:  # "A white car ..., and a parking lot between A and B": in it
            self._add(Found(lot, "inside"))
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
            self._add(Found(owner, self._owner_relation(sp)))
            used.add(owner.start)
        for r in sp.relations:
            if r.relation in ("with", "for") or self._vehicle_clause(sp, r):
                continue
            if contact_pick(self.s, [x.low for x in sp.toks], r.start, r.relation):
                r = RelOcc(r.start, r.end, "SUP:closest_to", r.words)  # "the one up against X"
            elif (last := last_before(self.s, [x.low for x in sp.toks], r)) is not None:
                r = last  # "the last X before B": the X closest to B
            if self._of_a_lookalike(sp, r):
                ruled_out = self._object_of(sp, r)
                if ruled_out is not None:
                    used.add(ruled_out.start)  # nor is it a name stated without a relation
                continue
            obj = self._object_of(sp, r)
            if obj is None and r.relation.startswith("SUP:") and self.s.superlative is None \
                    and not (r.start and sp.toks[r.start - 1].low in ("row", "rows")):
                # "closest to the dumpsters": the pick stands though its object is no map
                # object; "the third car in the row nearest the hedge" picks the row the count
                # runs along by something no map holds, not the target among others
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
            had = self._held_in_its_middle(sp, r) if obj is None else None
            if had is not None:  # "the park with the pond in the middle": in the middle of it
                self._add(Found(had, "contains"))
                used.add(had.start)
                continue
            placer = self._placed_in_target(sp, r) if obj is not None and \
                obj is self.s.target else None
            if placer is not None:  # "Havis Amanda stands in a little pool" (the pool sought)
                rel = self._converse(r, self._part_relation(sp, r, obj))
                self._add(Found(placer, norm_relation(rel, placer, self.s.target)))
                used.add(placer.start)
                continue
            if obj is None or obj is self.s.target or self._arrangement(r, obj):
                continue
            if placed_in_its_own_part(sp, r, obj, self.s.target):
                used.add(obj.start)  # "with a fishpond in the middle of its lawn": its own
                continue
            if r.relation == "inside" and obj.head == "block" and not obj.mods and obj.det in (
                    "this", "that", "the", "same"):
                used.add(obj.start)
                continue  # "the tallest building in this block": a city block, no building
            if r.relation in ("on", "inside") and obj.head == "ground" and not obj.mods and \
                    obj.det == "the":
                used.add(obj.start)
                continue  # "cars parked on the ground": the surface things stand on, no place
            if r.relation.startswith("SUP:") and r.start and sp.toks[r.start - 1].low in (
                    "row", "rows") and self._the_lots_owner(obj):
                # "5th from the right in the row nearest the building, car park of the X club",
                # "in the car park of the Aldi ... the row nearest to the shop entrance": a row
                # by the owner itself says where in its car park the count runs, no pick
                used.add(obj.start)
                continue
            if r.relation.startswith("SUP:") and r.start and sp.toks[r.start - 1].low in (
                    "row", "line") and (r.start == 1 or sp.toks[r.start - 2].low in (
                        "the", ",", ";", ":")) and not sp.ordinals:
                # "parked ... in the row nearest the road", "..., row nearest X": the pick is
                # of the row it stands in, nothing counts along it, so the target is ranked by
                # nothing; the place is still near it ("three cars parked in a line closest
                # to X" are ranked)
                if self._coref(obj) is None and not self.target_ref(obj):
                    self._add(Found(obj, "near"))
                used.add(obj.start)
                continue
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
            drive = self._end_of_a_drive(sp, r, obj)
            if drive is not None:  # "at the end of the driveway of the yellow house": its end
                self._add(Found(drive, "at_end_of"))
            counted = self._counted_from(sp, r, obj)
            if counted is not None:  # "two doors down from the pub": counted from the pub
                self._add(Found(counted, "near" if r.relation == "from" else r.relation))
                used.add(counted.start)
                continue
            if obj.kind == "pronoun" or self.target_ref(obj):
                self._relation_to_it(sp, r, obj, frame_obj, used)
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
            if walk_start(sp, r, obj):  # "Walking north up X from the Esplanade, ...": no anchor
                used.add(obj.start)
                continue
            if obj.kind == "generic" and self._coref(obj) is not None and obj.det == "the" and \
                    r.relation != "between" and self._owner_of(sp, obj) is None:
                # "between the hotel and X": a second place; "the drive of the house" says
                # whose it is, so it repeats no street named before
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
            if walked_before_a_turn(sp, r, obj):
                # "Walk north on X and turn right into Y: the little lawn ...": X is left at
                # the turn, so it is no anchor: the target may lie anywhere along Y, far from X
                used.add(obj.start)
                continue
            rel = self._part_relation(sp, r, obj)
            if self._parking_relation(sp, r, obj, rel, used):
                continue
            if rel == "across_from" and obj.end + 1 < len(sp.toks) and \
                    sp.toks[obj.end].low == "from":
                y = mention_at(sp, obj.end + 1)
                if y is not None and y.kind == "pronoun" and y.head == "it":
                    y = self._antecedent(sp)  # "Across the water from it there's ...": what
                    # "it" names, the object said before (`_antecedent`)
                    y = y if y is not None and not self.target_ref(y) else None
                    if y is not None:
                        self.placed_by_it(y)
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
            back = street_pointed_back(sp, obj)  # "X: the block, tallest on that street"
            obj = back or obj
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
            if r.words in ("off", "off of") and _a_way_off(sp, r, self.s.target):
                rel = "next_to"  # "the cul-de-sac off X": that way leaves X where it meets
                # it; the target, on the way, is not along X
            f = Found(named or obj, norm_relation(vertical_relation(sp, r, obj, rel), obj,
                                                  self.s.target, r.words),
                      weak=framed, second=second, refine=side_of_attached)
            self._add(f, replace=named is not None or back is not None)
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
                    self._add(Found(other, norm_relation(vertical_relation(sp, r, other, rel),
                                                         other, self.s.target)))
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
        self._named_without_relation(sp, used)

    def _end_of_a_drive(self, sp: SentenceParse, r: RelOcc, obj: Mention) -> Mention | None:
        """The drive of ``obj`` whose end a relation names ("It's at the end of the driveway of
        the yellow house"): a way of its own (a service road), which the target ends, besides
        the house it serves; a driveway said with no end is only the house's own."""
        words = [t.low for t in sp.toks[r.end:obj.start]]
        if r.relation != "at_end_of" or "end" not in r.words.split():
            return None  # (not "the far end of" a street named as the way)
        k = next((r.end + i for i, w in enumerate(words) if w == "driveway"), None)
        if k is None or sp.toks[k - 1].low not in ("the", "its") or \
                sp.toks[k + 1].low != "of":
            return None
        return Mention(k - 1, k + 1, "generic", sp.toks[k].low, "road", "service", "the", [],
                       sp.toks[k].low)

    def _held_in_its_middle(self, sp: SentenceParse, r: RelOcc) -> Mention | None:
        """The thing a "with" gives an open target, placed "in the middle" with no "of" ("the
        park, the small one, with the pond in the middle, ..."): the middle is the target's
        own, as in "with a pond in the middle of it", so the target contains it (a building's
        middle is its own courtyard, no object beside it)."""
        toks = sp.toks
        t = self.s.target
        if t is None or t.vehicle or t.cls == "building":
            return None
        part = [t.low for t in toks[r.end:r.end + 2]]
        if r.relation != "inside" or part[:1] != ["the"] or part[1:] not in (
                ["middle"], ["centre"], ["center"]) or not (
                r.end + 2 >= len(toks) or toks[r.end + 2].punct):
            return None
        had = mention_before(sp, r.start)
        if had is None or had.end != r.start or had.kind != "generic" or had.vehicle or \
                self.target_ref(had) or not had.start or toks[had.start - 1].low != "with":
            return None
        return had

    def _placed_in_target(self, sp: SentenceParse, r: RelOcc) -> Mention | None:
        """"A statue stands in a little pool ... Go to the pool itself": the target is the object
        of a relation, so the clause's subject (right before the relation, past a verb of
        standing) is placed against it: an anchor, by the converse relation."""
        if r.relation.startswith("SUP:"):
            return None
        k = r.start - (1 if r.start and sp.toks[r.start - 1].low in _STANDING_VERBS else 0)
        m = mention_before(sp, k)
        if m is None or m.kind == "pronoun" or m.vehicle or self.target_ref(m):
            return None
        return m

    def _anchors_of_the_placed(self) -> None:
        """"On the corner of A and B there's a tall tower. Find the smaller building right
        behind it": the places that the sentence before puts the tower at locate the target
        through it (the tower's own anchors), as a flat reading of an anchor's anchor."""
        if self.s.placed is None:
            return
        si, placed = self.s.placed
        sp = self.sp[si]
        for r in sp.relations:
            obj = self._object_of(sp, r)
            if r.relation in ("with", "for") or r.relation.startswith("SUP:") or obj is None \
                    or obj is placed or obj.kind == "pronoun" or obj.vehicle or \
                    self.target_ref(obj) or any(x is obj or x is not None and self.refers_to(
                        x, obj) for f in self.s.anchors for x in (f.mention, f.second)):
                continue  # (an anchor already, or said again: "the water" after the canal)
            rel = self._part_relation(sp, r, obj)
            second = self._second(sp, obj) if rel in ("between", "at_corner_of") else None
            self._add(Found(obj, norm_relation(rel, obj, placed, r.words), second=second))

    def ordinals(self) -> None:
        for sp in self.sp:
            for o in sp.ordinals:
                anchor = mention_at(sp, o.anchor_tok) if o.anchor_tok is not None else None
                if anchor is not None and anchor.kind == "pronoun":
                    # "two doors down from it": the object it names is an anchor by now
                    anchor = next((f.mention for f in reversed(self.s.anchors)
                                   if f.mention in sp.mentions and f.mention.end <= o.start),
                                  anchor)
                if anchor is not None and anchor.kind == "generic" and not anchor.vehicle and \
                        o.unit not in GROUP_UNITS and not self.target_ref(anchor) and \
                        not any(f.mention is anchor for f in self.s.anchors):
                    # "counting from the chapel end", "third tree in from the gate": where the
                    # count runs from locates the target (a name is an anchor already); a
                    # count of rows from X puts the row, not the target, by X
                    self.s.anchors.append(Found(anchor, "near"))
                if anchor is None and o.anchor_tok is not None:
                    anchor = next((m for m in sp.mentions if m.start >= o.anchor_tok), None)
                self.s.ordinals.append((o, anchor))

    def _with_phrases(self) -> None:
        """"with/has/having ..." stated of the target later in its sentence ("this is the
        building attached to it directly to the left with a grey roof"); of a group, "they
        have ..." ("a row of garages ..., they have flat roofs")."""
        if self.s.target is None:
            return
        sp = self.sp[self.s.target_sent]
        toks = sp.toks
        for k, tk in enumerate(toks):
            if k < self.s.target.end or tk.low not in ("with", "has", "having") and not (
                    tk.low == "have" and toks[k - 1].low in _GROUP_SUBJECTS):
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
                                                                                       words) \
                        and not (prev.named and names_roof(words)):
                    continue  # (an apposition "..., a tower block with a flat roof" is the
                    # target's; so is a roof said after a name, which needs no description
                    # to pick its object: "the building next to X that has a green roof")
                self.s.with_words.append(words)


def _a_way_off(sp: SentenceParse, r: RelOcc, target: Mention | None) -> bool:
    """"The house at the end of the close off X": what comes "off" X right before it is a way
    of its own (a generic road other than the target)."""
    m = mention_before(sp, r.start)
    return m is not None and m is not target and m.kind == "generic" and m.cls == "road" and \
        m.end == r.start


# The subjects of a clause about a group ("they have flat roofs", "both have red doors")
_GROUP_SUBJECTS = frozenset({"they", "these", "those", "both", "all"})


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
