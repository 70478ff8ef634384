"""The sought object of a description: past a locating opener ("On the north side of X, ...",
"Go to the end of Y, there you will see ...", `openers`), never the object of a relation. A
target stated later ("the target is the grassy patch north of it") replaces it (`stated`); one
that is a part, the pieces or the contents of a named object is read in `wholes`."""

from __future__ import annotations

from worlds_flow.agents.reading.clauses import one_with_modifiers
from worlds_flow.agents.reading.generics import Mention
from worlds_flow.agents.reading.headings import field_label_end, location_label, place_heading
from worlds_flow.agents.reading.held_members import HOLDERS
from worlds_flow.agents.reading.openers import PASSED, OpenerReader
from worlds_flow.agents.reading.sentence import (
    Found,
    SentenceParse,
    also_called,
    mention_at,
    mention_before,
    negated,
)
from worlds_flow.agents.reading.target import (
    name_of_target,
    named_target,
    sought_without_its_noun,
    vehicle_by_cue,
)
from worlds_flow.agents.reading.way import counted_way, opens_a_way
from worlds_flow.agents.reading.words import route_verb


def _corrected(sp: SentenceParse) -> Mention | None:
    """"Not the white car, the silver one next to it", "not the front garden but the back one",
    "its not the car on the drive its the black one": a ruled-out look-alike, then "the <mods>
    one" after the comma, "but" or "it's" that ends its clause is the sought object, of the
    look-alike's class (not its colour)."""
    toks = sp.toks
    for m in sp.mentions:
        if m.kind != "generic" or not negated(sp, m):
            continue
        end = next((k for k in range(m.end, min(m.end + 8, len(toks))) if toks[k].low in (
            ",", ";", "but", "it's")), None)
        if end is None:
            continue
        while end + 1 < len(toks) and toks[end + 1].low in ("but", "it's"):
            end += 1  # ", but it's the ..."
        lead = [t.low for t in toks[end + 1:end + 6]]
        mods = one_with_modifiers(lead) or (lead[1:2] if lead[:1] == ["the"] and lead[1:2] in (
            ["front"], ["back"], ["rear"]) and lead[2:3] == ["one"] else None)
        if mods is None and lead[:2] == ["the", "one"]:
            mods = []  # "Not the bench by the gate, the one further in, ...": placed, not described
        if mods is not None:
            a, b = end + 1, end + 3 + len(mods)
            phrase = " ".join(t.text for t in toks[a:b])
            return Mention(a, b, "generic", phrase, m.cls, m.subtype, "the", mods, m.head)
    return None


def _past_a_count(sp: SentenceParse, cands: list[Mention]) -> list[Mention]:
    """"Two houses to the left of X, the semi-detached house ...": the counted unit of an
    ordinal that opens the sentence is how to find the target, not the target; the mention of
    the same class after it is, or a vehicle after it ("2 houses to the right of X, the blue car
    on the drive of the house"): it stands at one of the counted units."""
    counted = {o.start for o in sp.ordinals if o.anchor_tok is not None}
    if not cands or cands[0].start not in counted:
        return cands
    rest = [m for m in cands[1:] if m.start not in counted and (
        m.cls == cands[0].cls or m.vehicle)]
    return rest or cands


def _answer_of_which(sp: SentenceParse, cands: list[Mention]) -> list[Mention]:
    """"Which of the buildings along X is the fire station?": the group after "which of" is the
    candidate set, the object after the verb is sought."""
    toks = sp.toks
    if len(toks) < 3 or toks[0].low != "which" or toks[1].low != "of" or len(cands) < 2:
        return cands
    later = [m for m in cands[1:] if m.start > 0 and toks[m.start - 1].low in ("is", "are")]
    return later + [m for m in cands if m not in later] if later else cands


# Who means the sought one ("the one I'm after is", "I'm after the old church of X")
SPEAKERS = {"i", "we", "you", "i'm", "we're", "you're"}


class TargetReader(OpenerReader):
    """Finds `Structure.target` (and its sentence) over the clause reading."""

    def _relation_objects(self, sp: SentenceParse) -> set[int]:
        objs: set[int] = set()
        joined: list[Mention] = []
        for r in sp.relations:
            if r.relation in ("for",):
                continue  # "I'm looking for a building ..."
            m = self._object_of(sp, r)
            if m is not None and not any(x is m for x in sp.mentions):
                continue  # "look for X Hall; ... north of the hall": the object is an earlier
                # sentence's mention, and its token span is that sentence's, not this one's
            if m is not None:
                objs.add(m.start)
                # "south of the church St Olaf": the class noun before the name is that object
                noun = mention_before(sp, m.start) if m.kind == "name" else None
                if noun is not None and noun.kind == "generic" and noun.end == m.start:
                    objs.add(noun.start)
                # "turn left at the church of St Martin": the noun before "of NAME" is it too
                # (not after a speaker: "I'm after the old church of St X" seeks it)
                lead = mention_at(sp, r.end)
                if lead is not None and lead is not m and lead.kind == "generic" and \
                        lead.end < m.start and sp.toks[lead.end].low == "of" and not (
                            r.start and sp.toks[r.start - 1].low in SPEAKERS):
                    objs.add(lead.start)
                alias = also_called(sp, m)
                if alias is not None:  # "next to the Prince's Palace (Palais Princier)"
                    objs.add(alias.start)
                joined += self._coordinated(sp, m)
        for b in joined:
            if any(x.kind == "generic" and x.start >= b.end and x.start not in objs
                   for x in sp.mentions):
                # "past the tennis courts and the playground and it's the big lawn": each place
                # joined by "and" to a relation's object is one too (as `_coordinated` reads
                # its anchors), when another object is sought after it
                objs.add(b.start)
        for k, t in enumerate(sp.toks):
            if t.low in ("named", "called", "as", "than"):
                m = mention_at(sp, k + 1)
                if m:
                    objs.add(m.start)
        for k, t in enumerate(sp.toks):
            m = mention_at(sp, k + 1) if t.low in PASSED and any(
                x.low in SPEAKERS or x.low == "you'll" for x in sp.toks[max(0, k - 3):k]) else None
            if m is not None and any(x.kind == "generic" and x.start >= m.end and x.start not in
                                     objs for x in sp.mentions):
                # "Walking down X you'll pass the Y and the car is just after it": what one
                # passes on the way is a landmark when another object is sought after it
                # ("you pass the X Substation right beside the road. It's ..." seeks it)
                objs.add(m.start)
        return objs

    def find_target(self) -> None:
        self.s.target_sent = 0  # with no sought object found, the first sentence is still read
        held: tuple[int, Mention] | None = None  # a name of no known class that opened it
        held_target: Mention | None = None  # the target that name gave, if it had a class
        asked: tuple[int, Mention] | None = None  # the class a question asks for
        for si, sp in enumerate(self.sp):
            if self._heads_the_form(si):
                continue  # "Location: X. The long shed ...": where the object after it is
            start = self._opener_end(sp)
            objs = self._relation_objects(sp)
            meet = self._meeting_point(sp)
            if meet is not None:  # "Meet at the square ...": where to meet is sought
                objs.discard(meet.start)
            fixed = _corrected(sp)
            if fixed is not None:  # "Not the white car, the silver one next to it, ..."
                self.s.target, self.s.target_sent = fixed, si
                return
            cands = [m for m in sp.mentions if m.start >= start and m.kind == "generic"
                     and m.start not in objs and not negated(sp, m) and not counted_way(sp, m)]
            cands = _past_a_count(sp, cands)
            if self._side_part_of(sp, si) or self._pieces_of_named(sp, si) or \
                    not cands and self._part_of_named(sp, si):
                return
            if not cands:
                # a generic after "of" at the start: "A row of storage units"
                cands = [m for m in sp.mentions if m.kind == "generic" and m.start >= start
                         and sp.toks[m.start - 1].low == "of" and m.start <= 4] if sp.toks else []
            if not cands and si == 0:
                typo = vehicle_by_cue(sp) or sought_without_its_noun(sp)
                if typo is not None:
                    cands = [typo]
            if cands and self._asks_which(sp, cands[0]):
                asked = asked or (si, cands[0])  # "Which road are we looking for? The lane ..."
                if si + 1 < len(self.sp):
                    continue
            cands = _answer_of_which(sp, cands)
            if held is None and (self._contents_of_named(sp, si) or self._thing_on_named(sp, si)
                                 or self._contents_by_inversion(sp, si)
                                 or self._place_before_colon(sp, si, cands)):
                return
            if held is not None and cands and _restates(sp, cands[0]) and \
                    self._said_of_nothing_else(sp, held):
                # "... take me to the Alter Peter? the church just off X": a verbless "the
                # <noun> ..." after the name says what the named target is (its class)
                self.s.target, self.s.target_sent = cands[0], si
                self.s.target_name = held[1]
                return
            if held is not None and not (cands and (self._introduced(sp, cands[0]) or
                                                    opens_a_way(self.sp[held[0]]))):
                continue
            named = named_target(self.s, sp, start, objs, cands) if held is None else None
            way = opens_a_way(sp)
            if named is not None and (self.s.target is None or way) and si + 1 < len(self.sp):
                # "Marks & Spencer is on the corner. Next door there's a narrow building": a
                # name of no known class may be the first landmark, if a later sentence
                # introduces a new object; else it is the target after all. So may any name
                # of a way ("Head to the corner of A and B. The little park on that corner")
                held, self.s.target_name = (si, named), None
                held_target, self.s.target = self.s.target, None
                continue
            there = _thing_there(self.sp[si + 1]) if named is not None and \
                si + 1 < len(self.sp) else None
            if there is not None and named is not None and \
                    (there.cls, there.subtype) != (named.cls, named.subtype):
                # "X Park, by the river. The pond there, ...": the named place is where the
                # sought object is ("there" points back at it), not the target
                self.s.target, self.s.target_sent, self.s.target_name = there, si + 1, None
                self.s.anchors.append(Found(named, "inside" if named.cls in HOLDERS else "near"))
                self._placed_there(si, named)
                return
            it = _what_it_is(self.sp[si + 1], named) if named is not None and \
                si + 1 < len(self.sp) else None
            if it is not None and named is not None:
                # "X Island, right by Y. It's a paved square": no island is a square, so "it"
                # is the sought object, which the first sentence places; the island is where
                self.s.target, self.s.target_sent, self.s.target_name = it, si, None
                self.s.anchors.append(Found(named, "inside"))
                return
            if named is not None:
                self.s.target_sent = si
                return
            if cands:
                self.s.target, self.s.target_sent = cands[0], si
                name_of_target(self.s, sp)
                return
        if held is not None:
            self.s.target_sent, self.s.target_name = held
            self.s.target = held_target
        elif asked is not None:
            self.s.target_sent, self.s.target = asked

    def _placed_there(self, si: int, named: Mention) -> None:
        """"Harbour Green Park, by the Seawall. The kids' water playground there": what the
        sentence of the place says of where the place is ("by the Seawall") places the object
        there too, as the places said of an object "it" points back at do
        (`Structure.placed`: the flat reading of an anchor's anchor)."""
        if self.s.placed is None:
            self.s.placed = (si, named)

    def _heads_the_form(self, si: int) -> bool:
        """A location heading ("Location: X car park.", `headings.place_heading`) of places only,
        or of a relation right after its label ("Where: outside the X pub."), before a sentence
        that opens with an object of its own ("The long shed ...", "Vehicle: white minibus
        ..."): the object is sought there, the heading says where it is."""
        sp = self.sp[si]
        placed = location_label(sp.toks) and any(r.start == 2 for r in sp.relations)
        if si + 1 >= len(self.sp) or not (placed or place_heading(sp.toks) and not sp.relations) \
                or any(m.vehicle for m in sp.mentions):
            return False
        nxt = self.sp[si + 1]
        k = field_label_end(nxt.toks, 0) or 0 if nxt.toks else 0
        m = mention_at(nxt, k)
        return m is not None and m.kind == "generic" and m.cls is not None

    def _said_of_nothing_else(self, sp: SentenceParse, held: tuple[int, Mention]) -> bool:
        """A fragment that restates the name held: the name's sentence states nothing of it
        ("X is on the corner. The narrow building next door": a landmark, then another
        object), and each relation of the fragment has an object of its own ("next door"
        alone is next to the name)."""
        name_sp = self.sp[held[0]]
        if any(t.low in ("is", "are", "'s", "was") for t in name_sp.toks[held[1].end:]):
            return False
        return all(self._object_of(sp, r) is not None for r in sp.relations)

    def _meeting_point(self, sp: SentenceParse) -> Mention | None:
        """The place of "Meet (me/us) at/by/outside X": the description leads there."""
        toks = sp.toks
        k = 1 if toks and toks[0].low in ("meet", "meeting") else 0
        if k and k < len(toks) and toks[k].low in ("me", "us"):
            k += 1
        r = next((r for r in sp.relations if r.start == k), None) if k else None
        return self._object_of(sp, r) if r is not None else None

    @staticmethod
    def _asks_which(sp: SentenceParse, m: Mention) -> bool:
        """"Which road are we looking for?": a question that names only the class sought; the
        sentence that answers it names the object."""
        toks = sp.toks
        return bool(toks) and toks[-1].low == "?" and toks[0].low in ("which", "what") and \
            m.start == 1 and m.det is None and not m.mods

    @staticmethod
    def _introduced(sp: SentenceParse, m: Mention) -> bool:
        """The mention is introduced as a new object: "there is / there's / you'll see a X"."""
        lead = [t.low for t in sp.toks[max(0, m.start - 2):m.start]]
        return lead[-1:] in (["there's"], ["see"], ["find"]) or lead == ["there", "is"] or \
            lead == ["there", "are"]


def _thing_there(sp: SentenceParse) -> Mention | None:
    """"The little pond there, about 300 m2": a sentence that opens with "the <noun> there"
    names an object at the place said before; None where it opens otherwise."""
    m = sp.mentions[0] if sp.mentions else None
    if m is None or m.start != 0 or m.kind != "generic" or m.det != "the" or m.cls is None or \
            m.vehicle or m.end >= len(sp.toks) or sp.toks[m.end].low != "there":
        return None
    return m


# Named areas of many objects, never themselves one square or lawn ("X Island. It's a lawn"); a
# churchyard may be one ("X Churchyard. It's a little park": the churchyard is the park)
_AREAS_OF_PLACES = frozenset({"island", "residential", "industrial", "commercial", "retail"})


def _what_it_is(sp: SentenceParse, named: Mention) -> Mention | None:
    """"It's a paved square, ...": the object a sentence after a named area of many objects says
    "it" is, where that is no land use (a square, a lawn, a car park in the area); None where the
    sentence opens otherwise or restates the area ("It's an industrial estate")."""
    low = [t.low for t in sp.toks[:3]]
    k = 1 if low[:1] == ["it's"] else 2 if low[:2] == ["it", "is"] else 0
    m = mention_at(sp, k) if k and named.subtype in _AREAS_OF_PLACES else None
    if m is None or m.kind != "generic" or m.det not in ("a", "an") or m.cls is None or \
            m.cls == named.cls or m.vehicle:
        return None
    return m


# Words that make a sentence a clause of its own, no restating fragment ("The church is ...")
_CLAUSE_WORDS = frozenset({"is", "are", "was", "were", "'s", "has", "have", "there", "it",
                           "it's", "you", "we", "i", "go", "take", "find", "fly"})


def _restates(sp: SentenceParse, m: Mention) -> bool:
    """The sentence is a verbless fragment opening with "the <noun>" ("the church just off
    Marienplatz"): it restates an object named before, with the class its noun says."""
    low = [t.low for t in sp.toks]
    return m.start == 0 and m.det == "the" and m.cls is not None and not m.vehicle and \
        not any(w in _CLAUSE_WORDS or route_verb(w) for w in low)
