"""References between anchors: which earlier anchor a later phrase means ("the building" after
"the One Stop building", "the hotel" after "the Marriott", "it" in "two doors down from it"),
a class noun before its name ("the supermarket Aldi"), a location field's place ("Where: gravel
lot ..."), owners ("the car park of X", "the Tesco car park"), what "it" names after "with" ("an
island with trees on it"), look-alikes of the target's kind ("two more courts") and the
relations of a ruled-out look-alike ("not the one by X"), which give no anchor; how a thing
said to stand to the target places the target (`_converse`, `_rim_or_covered`); and phrases
that locate an anchor rather than the target ("the park on X", "X, the church at the corner of
A and B").
`anchors.AnchorReader` builds on these."""

from __future__ import annotations

from worlds_flow.agents.reading import vocab as V
from worlds_flow.agents.reading.bracketed import bracket_placed
from worlds_flow.agents.reading.generics import Mention
from worlds_flow.agents.reading.other_kinds import names_another_kind
from worlds_flow.agents.reading.relations import RelOcc
from worlds_flow.agents.reading.sentence import (
    ROAD_POINTS,
    Found,
    SentenceParse,
    mention_at,
    mention_before,
    norm_relation,
)
from worlds_flow.agents.reading.stated import StatedTargetReader

# What may open the clause of "the other one, in Y, ...": the sentence's start or a clause break
_CLAUSE_OPENINGS = {";", ",", ".", ":", "and", "but", "while", "whereas", "-"}
_ROAD_PLACES = {"roundabout", "junction", "crossroads", "bridge", "crosswalk", "crossing"}
# Nouns that name only a class, so they may refer back to any earlier object of it
_CLASS_NOUNS = {"building", "buildings", "structure", "road", "street", "lot", "area", "place"}
# Nouns of a kind that name an object of any of its classes ("across the water from it" after
# "along the canal": the canal)
_KIND_NOUNS = {"water": ("water", "waterway")}
# Sides of its owner a sought "X of Y" may be named by ("the back garden of the house")
_OWNER_SIDES = {"back": "behind", "rear": "behind", "front": "in_front_of"}
# Classes a brand name of no stated class is read as when a later bare noun says so ("the car
# park of the Aldi ... the shop entrance": shops are named by their brand)
_PREMISES = {"shop"}
# Places that serve the customers who park at them: a name of no known class that holds the car
# park may be one
_EATERIES = {"restaurant", "pub", "cafe", "bar", "fast_food"}
# Classes of lines: a phrase after a street says where the target is on it, not where the street is
_LINES = ("road", "railway", "waterway")
# Bare locatives that, right after a noun phrase, say where that object is ("the park on X")
_LOCATIVES = ("on", "at")
# The target's relations to an anchor that holds it: where the anchor is, the target is
_HOLDING = ("inside", "in_parking_of", "on_top_of")
# Phrases of containment ("in the square", "in the car park of X"): what stands beside a thing
# inside an area is inside it too
_CONTAINING = ("inside", "in_parking_of")

# What a thing placed around the target encircles it by ("a fence all around it")
_AROUND = ("around",)
# What lies under the target is covered by it (a bench under the tree, cars under a canopy): in
# its own place, as its rim is, unless the target spans it (a bridge over a river or a road)
_UNDER = ("under", "underneath", "beneath")
_SPANNED = ("road", "waterway", "railway", "water")
# "X is on the other side of the target": X borders the target on its far side (from the one
# who speaks or from what was named before), so the target is next to X, not across from it
_FAR_SIDE = ("on the other side of", "on the far side of")


class ReferenceReader(StatedTargetReader):
    """What later phrases refer back to, over the target reading."""

    def _lookalike(self, m: Mention) -> bool:
        """"another court", "two more courts", "the other houses" of the target's own class:
        more objects of its kind, which look like it and so cannot tell where it is."""
        t = self.s.target
        return t is not None and m.kind == "generic" and m is not t and m.cls == t.cls and (
            m.det == "another" or any(w in ("more", "other") for w in m.mods))

    def listed_with_lookalikes(self, sp: SentenceParse) -> set[int]:
        """"; the other lawns nearby, and Festival Gardens, are outside it": names listed with
        the target's look-alikes as one subject are look-alikes too, set against the target,
        so they are no places it is by. The starts of those names."""
        out: set[int] = set()
        toks = sp.toks
        for m in sp.mentions:
            if not self._lookalike(m) or m.start and toks[m.start - 1].low not in (
                    ";", ",", "and", "but"):
                continue
            for k in range(m.end, len(toks)):
                if toks[k].low in ("is", "are", ";", ".", ":") or any(
                        r.start == k for r in sp.relations) and toks[k].low != "nearby":
                    break
                x = next((x for x in sp.mentions if x.start == k), None)
                if x is not None and x.kind == "name":
                    out.add(x.start)
        return out

    def _of_a_lookalike(self, sp: SentenceParse, r: RelOcc) -> bool:
        """The relation places a look-alike the description rules out ("..., not the one by
        the tennis courts", "not the primary school on Elm Grove"): its object says where the
        target is not, so it is no anchor of the target. The clause runs back from the relation
        to "not" with no comma, dash or other relation between."""
        starts = {o.start for o in sp.relations}
        if self._placed_other(sp, r, starts):
            return True
        for k in range(r.start - 1, max(r.start - 9, -1), -1):  # ("not the small grey-blue
            t = sp.toks[k]  # one by the road": the look-alike's words may run to seven)
            if t.punct or k in starts or self._dashed(sp, k + 1):
                return False
            if t.low == "not" or t.low in ("neither", "none") and sp.toks[k + 1].low == "of":
                return sp.toks[k + 1 + (t.low != "not")].low in V.DETERMINERS  # "neither of the"
        return False

    @staticmethod
    def _placed_other(sp: SentenceParse, r: RelOcc, starts: set[int]) -> bool:
        """"The smaller of the two pitches, by X; the other one, in Y Park, is ten times its
        size": a clause opened by "the other one" (or "the other N") places the look-alike the
        target is set against, so its place is no place of the target. The opening runs back
        from the relation, past commas and a copula, to "the other" at a clause's start."""
        toks = sp.toks
        k = r.start - 1
        while k >= 0 and toks[k].low in (",", "is", "are", "lies", "sits", "stands"):
            k -= 1
        if k >= 0 and toks[k].low not in ("other", "others"):
            k -= 1  # the noun after "the other": "one", "pitch", ...
        if k < 1 or toks[k].low not in ("other", "others") or toks[k - 1].low != "the" or \
                any(s in starts for s in range(k, r.start)):
            return False
        return k == 1 or toks[k - 2].low in _CLAUSE_OPENINGS

    def _counted_from(self, sp: SentenceParse, r: RelOcc, obj: Mention) -> Mention | None:
        """The place a count of buildings starts from ("two doors down from the pub", "3 houses
        up from it", "2 houses to the left of the bakery"): an anchor near the target (on the
        stated side); "it" is the last other object named before
        the count in the sentence ("that's the old town hall - it's the one two doors down from
        it")."""
        toks = sp.toks
        k = r.start - (1 if r.start and toks[r.start - 1].low in ("down", "up", "along",
                                                                   "away") else 0)
        if r.relation not in ("from", "left_of", "right_of") or k < 2 or \
                toks[k - 1].low not in V.UNIT_WORDS or \
                not (toks[k - 2].low.isdigit() or toks[k - 2].low in V.NUMBER_WORDS and (
                    r.relation == "from" or toks[k - 2].low not in ("a", "an"))):
            return None
        if obj.kind != "pronoun":
            # "2 houses to the right of the house with solar panels": where a count starts is
            # another object than the counted target, whatever noun it shares with it
            return obj if r.relation != "from" or not self.target_ref(obj) else None
        before = [m for m in sp.mentions if m.end <= k - 2 and m.kind != "pronoun"
                  and not self.target_ref(m)]
        return before[-1] if before else None

    def _name_said_before(self, m: Mention) -> Mention | None:
        """The named anchor a bare "the <noun>" repeats by its last word ("between the library
        and X" after "the Central Library"): a two-place relation of it restates where the
        target is against that name."""
        if m.kind != "generic" or m.det != "the" or m.mods:
            return None
        return next((f.mention for f in self.s.anchors if f.mention.kind == "name" and
                     f.second is None and (f.mention.head == m.head or self._coref(m) is
                                           f.mention)), None)

    @staticmethod
    def _named_after(sp: SentenceParse, obj: Mention) -> Mention:
        """A class noun right before a name is that name ("the supermarket Mercadona", "in the
        street Calle Mayor", "my school St Anne's"): the name, of the noun's class when it has
        none of its own (or the noun itself when no name follows)."""
        if obj.kind != "generic" or obj.mods or obj.det not in ("the", "my", "our", "their"):
            return obj
        name = mention_at(sp, obj.end)
        if name is None or name.kind != "name" or name.start != obj.end or \
                name.cls not in (None, obj.cls):
            return obj
        if name.cls is None:
            name.cls, name.subtype = obj.cls, obj.subtype
        return name

    def _labelled_place(self, si: int, sp: SentenceParse) -> Mention | None:
        """The place a location field names first ("Where: gravel lot beside X", "Location:
        car park of Y"), in a sentence after the target's: the target is at it."""
        toks = sp.toks
        if si == self.s.target_sent or len(toks) < 3 or toks[1].low != ":" or \
                toks[0].low not in V.LOCATION_LABELS - V.ROAD_LABELS:
            return None
        m = mention_at(sp, 2)
        if m is None or m.kind != "generic" or self.target_ref(m) or m.vehicle:
            return None
        return m

    def _said_of_an_anchor(self, subj: Mention | None) -> bool:
        """The sentence's subject is an anchor named before, by its head noun with no modifier
        ("the lot", or "lot" in a terse note), or by a class noun of a name whose class was not
        said ("... at the Marriott. The hotel faces X.")."""
        if subj is None or subj.kind != "generic" or subj.det not in (None, "the", "that") or \
                subj.mods:
            return False
        return any(f.mention is not subj and (
            f.mention.kind == "generic" and f.mention.head == subj.head and
            f.mention.cls == subj.cls or f.mention.kind == "name" and f.mention.cls is None
            and subj.cls not in (None, "vehicle", "road")) for f in self.s.anchors)

    @staticmethod
    def refers_to(m: Mention, x: Mention) -> bool:
        """Whether the definite bare generic ``m`` ("the building", "the water") names ``x``,
        said before it: of its class (a noun of a kind, "water", of any class of that kind),
        by a name, its head noun or a class noun; not a place on a road ("the road just before
        the roundabout", "the bus stop") nor a compound of another thing ("the church hall")."""
        if m.kind != "generic" or m.det not in ("the", "that") or [
                w for w in m.mods if w not in ("very",)] or x is m:
            return False
        if (m.head in _ROAD_PLACES or m.subtype in ROAD_POINTS) and x.head != m.head:
            return False
        kind = x.cls == m.cls or x.cls in _KIND_NOUNS.get(m.head, ())
        return kind and (x.named or x.head == m.head or m.head in _CLASS_NOUNS or
                         m.head in _KIND_NOUNS) and not m.compound_of_another(x) and \
            not names_another_kind(m, x)

    def _coref(self, m: Mention) -> Mention | None:
        """An earlier anchor a definite bare generic refers to ("the building" after "the One
        Stop building")."""
        if m.kind != "generic" or m.det not in ("the", "that") or [
                w for w in m.mods if w not in ("very",)]:
            return None
        for f in self.s.anchors:
            if self.refers_to(m, f.mention):
                return f.mention  # "the building" after "the One Stop building"
            if m.cls == "parking" and f.relation == "in_parking_of":
                return f.mention  # "the parking lot" after "the parking lot of X"
        unsaid = [f for f in self.s.anchors if f.mention.named and f.mention.cls is None]
        if len(unsaid) == 1 and (m.cls in _PREMISES or m.subtype in _EATERIES and
                                 unsaid[0].relation == "in_parking_of"):
            # "the car park of the Aldi ... the shop entrance": the Aldi's; "in the Brewers
            # Fayre car park ..., closest to the restaurant": the one whose car park it is
            return unsaid[0].mention
        return None

    def _holds_the_vehicle(self, sp: SentenceParse, m: Mention) -> bool:
        """A name right before a parking noun ("the Tesco car park", "Costco lot") holds a
        sought vehicle."""
        nxt = mention_at(sp, m.end)
        return m.named and nxt is not None and nxt.kind == "generic" and nxt.cls == "parking" \
            and self.s.target is not None and self.s.target.vehicle

    def _owner(self, si: int, sp: SentenceParse) -> Mention | None:
        """X of a sought "parking lot for X" / "car park of X" / "the pitches of X"."""
        t = self.s.target
        if t is None or si != self.s.target_sent or t.end + 1 >= len(sp.toks):
            return None
        k = t.end + (sp.toks[t.end].low == "," and sp.toks[t.end - 1].low == "one")
        # ("not the front garden but the back one, of the house": the owner set off after "one")
        if k + 1 >= len(sp.toks) or sp.toks[k].low not in (
                ("for", "of") if t.cls == "parking" else ("of",)):
            return None
        owner = mention_at(sp, k + 1)
        if owner is None or owner.kind == "pronoun" or owner.cls == t.cls or \
                owner.vehicle or t.vehicle:
            return None
        return owner

    def _owner_relation(self, sp: SentenceParse) -> str:
        """How the sought "X of Y" stands to its owner Y: its parking; "the back garden of the
        third house" lies behind it, "the front garden" in front; else on its grounds (near)."""
        t = self.s.target
        if t is None or t.cls == "parking":
            return "in_parking_of"
        before = [x.low for x in sp.toks[max(0, t.start - 1):t.start]]
        return next((_OWNER_SIDES[w] for w in (*t.mods, *before) if w in _OWNER_SIDES), "near")

    def _owner_of(self, sp: SentenceParse, obj: Mention) -> Mention | None:
        """Y of an anchor "X of Y" that is an object of its own ("the gym of the school", "the
        car park of the hotel" is read as Y's parking before): Y locates the target too."""
        k = obj.end
        if obj.kind != "generic" or obj.part or k + 1 >= len(sp.toks) or sp.toks[k].low != "of":
            return None
        y = mention_at(sp, k + 1)
        if y is None or y.kind == "pronoun" or y.vehicle or self.target_ref(y):
            return None
        return y

    def _with_another(self, sp: SentenceParse, m: Mention) -> bool:
        """m is what "with" gives another object ("it has a small island with trees on it"):
        in "N with M on it", "it" is N, so M stands on N, not on the target."""
        k = m.start
        if k < 2 or sp.toks[k - 1].low != "with":
            return False
        owner = mention_before(sp, k - 1)
        return owner is not None and owner.kind != "pronoun" and not self.target_ref(owner)

    def _target_after(self, sp: SentenceParse, obj: Mention) -> bool:
        """The target follows "REL it" ("on it a white building", "next to it is the house",
        "Behind it there's a low one")."""
        k = obj.end + (1 if obj.end < len(sp.toks) and sp.toks[obj.end].low in (
            "is", "are", "stands", "sits") else 0)
        if [x.low for x in sp.toks[k:k + 2]] in (["there", "is"], ["there", "are"]):
            k += 2
        return mention_at(sp, k) is self.s.target

    def placed_by_it(self, ante: Mention) -> None:
        """"There's a long brick one along the canal by X. Across the water from it there's a
        small one ...": the target is set against what "it" names, said in a sentence before
        its own, so the places that sentence puts it at locate the target through it
        (`Structure.placed`, as for "Find the smaller building right behind it")."""
        ai = next((k for k, q in enumerate(self.sp) if any(x is ante for x in q.mentions)), None)
        if ai is not None and ai < self.s.target_sent and self.s.placed is None:
            self.s.placed = (ai, ante)

    @staticmethod
    def _converse(r: RelOcc, rel: str) -> str:
        """How the target stands to a thing said to stand ``rel`` to the target."""
        return "next_to" if r.words in _FAR_SIDE else V.INVERSE.get(rel, rel)

    @staticmethod
    def _fronted_street(rel: str, named: Mention | None) -> str:
        """"The road in front of the building is Lorimer Street": the street a place fronts is
        the one it stands on (along), not one it lies behind."""
        return "along" if rel == "behind" and named is not None and named.cls == "road" else rel

    @staticmethod
    def _rim_or_covered(r: RelOcc, m: Mention) -> bool:
        """``m`` is placed around the target or under it (not a street or water it spans), or
        is a row of trees along it ("the garden ..., with a row of trees along it"): its edge."""
        return r.words in _AROUND or (r.words in _UNDER and m.cls not in _SPANNED) or (
            r.words == "along" and m.cls == "tree" and not V.GROUP_NOUNS.isdisjoint(
                m.phrase.lower().split()))

    def _spliced(self, sp: SentenceParse, r: RelOcc) -> Found | None:
        """"An L-shaped building near X, the car park of the building is at its front": a
        clause spliced on with a comma whose subject stands at a part of "its" (the target's)
        places the target on the other side of that subject."""
        end = self.possessive_part_end(sp, r)
        if end is None or r.start < 1 or sp.toks[r.start - 1].low not in ("is", "are"):
            return None
        for m in sp.mentions:
            if m.start < 1 or sp.toks[m.start - 1].low != "," or m.end >= r.start or \
                    self.target_ref(m) or m.kind == "pronoun" or m.vehicle:
                continue
            between = [x for x in sp.mentions if m.end <= x.start < r.start]
            if all(self._of_the_target(sp, m, x) for x in between) and (
                    m.end == r.start - 1 or between and between[-1].end == r.start - 1):
                rel = self._part_relation(sp, r, m, end)  # a side: its front, back, north
                return Found(m, norm_relation(V.INVERSE[rel], m, self.s.target)) \
                    if rel in V.INVERSE else None
        return None

    def _of_the_target(self, sp: SentenceParse, subj: Mention, m: Mention) -> bool:
        """"the car park of the building is at its front": ``m`` is the subject's own "of"
        phrase, naming the target whose part ("its front") places the subject."""
        toks = sp.toks
        return subj.end < len(toks) and toks[subj.end].low == "of" and \
            m.start <= subj.end + 2 and self.target_ref(m)

    def owner_for_target(self, sp: SentenceParse, m: Mention | None) -> Mention | None:
        """"the car park of the building is at its left side": the mention whose own "of"
        phrase ``m`` names the target stands where a side of the target puts it."""
        if m is None or not self.target_ref(m):
            return m
        return next((x for x in sp.mentions if x.end < m.start and self._of_the_target(sp, x, m)),
                    m)

    def _named_before(self, sp: SentenceParse, m: Mention, k: int) -> bool:
        """Is the mention named before token `k` of sentence `sp` (in it or an earlier one)?"""
        for q in self.sp:
            if q is sp:
                return any(x is m for x in q.mentions if x.end <= k)
            if any(x is m for x in q.mentions):
                return True
        return False

    def _arrangement(self, r: RelOcc, obj: Mention) -> bool:
        """"four of them in a square", "set in a circle": how a group of targets is laid out
        (an indefinite shape noun after "in"), no place of the map."""
        t = self.s.target
        return t is not None and t.plural and r.relation == "inside" and obj.det in (
            "a", "an") and obj.head in V.MEASURE_NOUNS

    def located_anchor(self, sp: SentenceParse, r: RelOcc) -> Mention | None:
        """The anchor a relation phrase locates instead of the target: any phrase inside an
        apposition that restates the anchor ("closest to the Y kirche, the small church at the
        corner of A and B": the church stands at the corner), and a bare locative "on" / "at"
        right after the anchor's noun phrase, which says where that anchor is ("at the west end
        of the long park on X": the park is on X). Stacked placing relations ("east of the
        cathedral beside Z", "in front of the hotel between the two roads") each place the
        target. Never a street (a phrase after it places the target along it), the target
        itself, or a vehicle."""
        prev = mention_before(sp, r.start)
        if prev is None or prev.kind == "pronoun" or prev.vehicle or self.target_ref(prev):
            return None
        t = self.s.target
        apposed = None
        if prev.kind == "generic" and prev.start >= 2 and sp.toks[prev.start - 1].low == "," \
                and prev.cls is not None and (t is None or prev.cls != t.cls):
            # an apposition restates the anchor before it (a name of no class read, or one of
            # its class); one of the target's class restates the target ("..., a tall oak")
            held = mention_before(sp, prev.start - 1)
            if held is not None and not self.target_ref(held) and (
                    held.cls == prev.cls or held.kind == "name" and held.cls is None):
                prev = apposed = held
        if apposed is None and r.relation not in _LOCATIVES:
            return None
        if prev.cls in _LINES or not any(f.mention is prev and not f.weak for f in self.s.anchors):
            return None
        return prev

    def anchors_of_anchor(self, sp: SentenceParse, r: RelOcc,
                          obj: Mention) -> list[Found] | None:
        """What a phrase that locates an anchor (`located_anchor`) gives the target when the
        phrase's relation does not carry over to it: the phrase's objects, read flat as places
        the target is near (the gold convention for an anchor of an anchor), where the phrase
        bounds the distance (at the corner of A and B, on X, next to Y); nothing for a compass
        phrase ("the tree closest to X, the church just north of Y": north of Y says no how
        far, and the tree by the church lies 87 m from Y). It carries over,
        and stands for the target as stated (None), when the anchor holds the target ("my
        SUV in the parking lot next to Hotel Alpha"), when it states containment ("next to the
        statue in Place X": in the square too) and when it names a street ("the third house
        from the hotel on Elm Street" is on that street)."""
        bracketed = bracket_placed(sp, r)
        if bracketed is not None and not self.target_ref(bracketed) and \
                not r.relation.startswith("SUP:"):
            return [Found(obj, "near")]  # "in X (the one on Y)": which X, near Y as well
        held = self.located_anchor(sp, r)
        if held is None or r.relation.startswith("SUP:") or r.relation in _CONTAINING:
            return None
        if any(f.mention is held and f.relation in _HOLDING for f in self.s.anchors):
            return None
        rel = self._part_relation(sp, r, obj)
        if norm_relation(rel, obj, self.s.target, r.words) == "along":
            return None
        if rel.endswith("_of") and rel[:-3] in V.DIRECTIONS:
            return []  # no distance: what lies north of Y may lie far from Y
        second = self._second(sp, obj) if rel in ("between", "at_corner_of") else None
        objs = [obj, second] if second is not None else [obj, *self._coordinated(sp, obj)]
        return [Found(m, "near") for m in objs if not self.target_ref(m)] or None

    def _object_just_placed(self, sp: SentenceParse, r: RelOcc) -> Mention | None:
        """What ", touching it" refers to when no mention stands before it: the object of the
        relation right before the comma ("south of the hall, touching it": the hall), which the
        target is placed against; never the target itself. Only where "it" ends the clause:
        ", in front of it across the street is X" places X, not the earlier object."""
        toks = sp.toks
        if r.start < 2 or toks[r.start - 1].low != "," or r.end + 1 < len(toks) and \
                not toks[r.end + 1].punct:
            return None
        r0 = next((x for x in reversed(sp.relations) if x.end <= r.start - 1), None)
        if r0 is None or any(t.punct for t in toks[r0.end:r.start - 1]):
            return None
        o = self._object_of(sp, r0)
        return o if o is not None and o.kind != "pronoun" and not self.target_ref(o) else None


# Nouns of a way that "that" points back to a named street with ("tallest on that street")
_WAY_NOUNS = frozenset({"street", "road", "lane", "avenue"})


def street_pointed_back(sp: SentenceParse, obj: Mention) -> Mention | None:
    """"john stenbergin ranta: the seven-storey block, tallest on that street": "that street"
    points back to the place named before it in its sentence (a street, or a name of no class
    the noun then gives one), so the relation is to that name; so does "the bridge" to a bridge
    named before it ("Elm Bridge", "Pitkäsilta"); None when no name comes before or the noun
    says more ("that narrow street")."""
    if obj.kind != "generic" or obj.mods:
        return None
    if obj.det == "the" and obj.head == "bridge":
        # "where Pitkäsilta lands ... right against the bridge": the bridge named before
        return next((m for m in reversed(sp.mentions) if m.end <= obj.start and m.kind == "name"
                     and m.head == obj.head), None)
    if obj.det != "that" or obj.head not in _WAY_NOUNS:
        return None
    name = next((m for m in reversed(sp.mentions) if m.end <= obj.start and m.kind == "name"
                 and m.cls in (None, "road")), None)
    if name is not None and name.cls is None:
        name.cls, name.subtype = obj.cls, obj.subtype
    return name
