"""The sought object of a description: past a locating opener ("On the north side of X, ...",
"Go to the end of Y, there you will see ..."), never the object of a relation. A target stated
later ("the target is the grassy patch north of it") replaces it (`stated`); one that is a part,
the pieces or the contents of a named object is read in `wholes`."""

from __future__ import annotations

from worlds_flow.agents.reading import vocab as V
from worlds_flow.agents.reading.clauses import FRAME_START, one_with_modifiers
from worlds_flow.agents.reading.generics import Mention
from worlds_flow.agents.reading.headings import field_label_end, location_label, place_heading
from worlds_flow.agents.reading.lead_places import leads_a_place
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
from worlds_flow.agents.reading.tokens import Tok
from worlds_flow.agents.reading.way import (
    counted_way,
    opens_a_way,
    way_of_names,
    way_with_no_verb,
)
from worlds_flow.agents.reading.wholes import HOLDERS, NamedWholeReader
from worlds_flow.agents.reading.words import object_word, route_verb

_PARTICIPLES = {"hidden", "tucked", "set", "built", "sat", "stood"}
# Verbs of a locative inversion ("..., on the east bank, is a mill"): what follows is placed
_INVERTED = {"is", "are", "stands", "sits", "lies", "stood", "sat"}
# What "you" does after a locating opener that introduces the sought object ("On the east side
# of X you will find a small house", "Coming along X you reach the old swimming hall, NAME"):
# what is found, seen or reached is sought, the words after it about that object.
_YOU_FIND = ("will", "'ll", "can", "should", "find", "see", "would", "reach")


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


_PASSED = {"pass", "passes", "passed", "passing"}  # (of a way's landmark, said by its walker)
# Who means the sought one ("the one I'm after is", "I'm after the old church of X")
SPEAKERS = {"i", "we", "you", "i'm", "we're", "you're"}


def _counts_them(toks: list[Tok], k: int) -> bool:
    """"(there are 3 of them in the area)", "there are three": the "there" clause at k counts
    the sought ones, it introduces no object of its own."""
    j = k + (1 if toks[k].low == "there's" else 2)
    w = toks[j].low if j < len(toks) else ""
    if not (w.isdigit() or w in V.NUMBER_WORDS and w not in ("a", "an")):
        return False
    after = [t.low for t in toks[j + 1:j + 3]]
    return not after or toks[j + 1].punct or after in (["of", "them"], ["of", "those"],
                                                      ["of", "these"])


# What the viewer sees, a side of which places a thing ("at the left of the view").
_VIEWS = {"view", "image", "picture", "screen", "photo", "frame"}


def _view_framed(toks: list[Tok]) -> int:
    """End of an opening clause that places something in the view ("Railway at the left of the
    view, ...", "River along the top of the image, ..."): a frame, like "With X at the left of
    the view,", so what follows its comma is sought; 0 when the sentence opens otherwise."""
    comma = next((k for k, t in enumerate(toks) if t.low in (",", ";")), None)
    if comma is None or comma < 4 or comma + 1 >= len(toks):
        return 0
    tail = [t.low for t in toks[comma - 3:comma]]
    return comma + 1 if tail[:2] == ["of", "the"] and tail[2] in _VIEWS else 0


class TargetReader(NamedWholeReader):
    """Finds `Structure.target` (and its sentence) over the clause reading."""

    def _opener_end(self, sp: SentenceParse) -> int:
        """End of a locating opener: "On the north side of X," / "If you're facing X ..."."""
        toks = sp.toks
        if not toks:
            return 0
        first = toks[0].low
        # past an adverb of the relation ("Diagonally across X from Y, ...", "Directly opposite");
        # "Fly up X to the park, just south of Y" opens with a verb of going, not an adverb
        lead = 1 if len(toks) > 1 and (first.endswith("ly") or leads_a_place(first) and not any(
            r.start == 0 for r in sp.relations)) and object_word(first) is None \
            and first not in V.ROUTE_VERBS else 0
        framed = _view_framed(toks)
        if framed:  # "Railway at the left of the view, the grey van ...": where X lies in view
            return framed
        said = self._after_a_comma_free_clause(sp)
        if said:  # "As you come round the bend on X the bungalow ... is on your left"
            return said
        dashed = _dash_after_places(sp, next((k for k in range(2, len(toks))
                                             if self._dashed(sp, k)), None))
        if dashed:  # "X, where Y lands on the Z side - a lawn of some 700 m2 ..."
            return dashed
        bare = way_with_no_verb(sp)
        if bare:  # "Up X, then turn into Y; the little square ... is NAME"
            return bare
        # (a way kept to, "Follow X ...", is no locating opener: its clause is read below)
        starts_rel = any(r.start == lead for r in sp.relations) and first not in ("with",) \
            and first not in V.ROUTE_VERBS
        if first in FRAME_START or starts_rel or first == "with":
            heading = _colon_ended_place(toks)
            if heading:  # "On X at the corner of Y: the small lawn by Z, about 180 m2"
                return heading
            for k, t in enumerate(toks):
                if _inverted_at(toks, k):
                    return k + 1  # "Between A and B is a little garden, about 15 by 12 m"
                if k and (t.low == "," or t.low in ("this", "there", "there's", "it's") and k > 1):
                    # ("In the queue along X it's the third car ..., dark blue": the main
                    # clause opens at "it's" before any comma)
                    if t.low == "," and any(r.start == k + 1 for r in sp.relations):
                        continue  # "In X Park, between A and B, there is ...": one more place
                    return k + (1 if t.low == "," else 0)
                if k > 1 and t.low == "you" and k + 1 < len(toks) and toks[k + 1].low in \
                        _YOU_FIND:
                    return k  # "On the east side of X you will find a small house"
        if first in V.ROUTE_VERBS or first in _PARTICIPLES or (
                len(first) > 4 and first.endswith(("ed", "ing")) and object_word(first) is None
                and tuple(t.low for t in toks[:2]) not in V.COMPOUNDS):  # not "parking lot ..."
            # "Parked beside the shed in the yard of X there is a red van", "Go to the end of
            # X, there you will see a van": what "there is / you will see" introduces is sought
            for k in range(2, len(toks) - 1):
                nxt = toks[k + 1].low
                if (toks[k].low == "there's" or toks[k].low == "there" and nxt in (
                        "is", "are", "'s", "you", "stands", "sits")) and not _counts_them(toks, k):
                    return k
                if toks[k].low == "you" and (nxt in _YOU_FIND or nxt in _PASSED) or \
                        toks[k].low == "you'll":
                    return k  # (what "you'll pass / see" comes to is read from there)
                if toks[k].low in _INVERTED and toks[k - 1].low == "," and nxt in ("a", "an"):
                    return k + 1  # "Follow X ...; just past Y, on the east bank, is a mill"
            stop = next((k for k, t in enumerate(toks) if k > 1 and t.low in (";", ":")), None)
            if stop is not None and stop + 1 < len(toks) and not first.endswith("ing") and (
                    any(r.start == 0 for r in sp.relations) or way_of_names(sp, stop)):
                # "Follow Rua X; the multi-storey car park along the street ...": the way kept
                # to ends at its semicolon (or colon), what follows is about the sought object
                return stop + 1
            if first.endswith("ing") and route_verb(first):
                # "Walking north up X from Y, the NAME is the building on your right": the
                # way walked ends at its comma (or semicolon: "Walking along X you come to Y;
                # the church ...", or colon: "coming along X: the little plaza ..., roughly
                # two tennis courts in size"), what follows is about the sought object
                comma = next((k for k, t in enumerate(toks) if k > 1
                              and t.low in (",", ";", ":")), None)
                if comma is not None and comma + 1 < len(toks):
                    return comma + 1
        return 0

    def _after_a_comma_free_clause(self, sp: SentenceParse) -> int:
        """Start of the main clause's subject after "As / When / If you ..." with no comma
        before its verb ("As you come round the bend on X the bungalow with the conservatory
        is on your left"): the last mention before the first "is / are / sits / stands" that
        is no relation's object; 0 when the sentence opens otherwise or a comma ends the
        clause first (read as before)."""
        toks = sp.toks
        if len(toks) < 4 or toks[0].low not in (*FRAME_START, "as", "once") or \
                toks[1].low != "you":
            return 0
        verb = next((k for k in range(3, len(toks)) if toks[k].punct or toks[k].low in (
            *_INVERTED, "'s")), None)
        if verb is None or toks[verb].punct:
            return 0
        objs = {m.start for r in sp.relations if (m := self._object_of(sp, r)) is not None}
        subj = next((m for m in reversed(sp.mentions) if m.end <= verb and
                     m.start not in objs and m.kind != "pronoun"), None)
        return subj.start if subj is not None and subj.start > 2 else 0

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
            m = mention_at(sp, k + 1) if t.low in _PASSED and any(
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


def _inverted_at(toks: list[Tok], k: int) -> bool:
    """"Between A and B is a little garden, about 15 by 12 metres": a locating opener's own
    verb ("is", "stands", ... then "a") before any comma puts the place first and the sought
    object after the verb (an inversion of "a little garden is between A and B"), so the
    comma that follows sets off what is said of that object, not the end of the opener."""
    return k > 1 and toks[k].low in _INVERTED and toks[k - 1].low != "," and \
        k + 1 < len(toks) and toks[k + 1].low in ("a", "an")


def _dash_after_places(sp: SentenceParse, dash: int | None) -> int:
    """Start of what follows the first dash (before token ``dash``) after a sentence opening of
    names only, placed by a "where" clause ("X, where Y lands on the Z side - a lawn of some
    700 m2 right against the bridge"): the names say where, the dash sets off the sought
    object, a noun phrase with its article; 0 otherwise ("X - the square next to Y" describes
    the named X, `target.name_of_target`)."""
    toks = sp.toks
    if dash is None or not sp.mentions or sp.mentions[0].start != 0 or \
            sp.mentions[0].kind != "name" or toks[dash].low not in ("a", "an", "the") or \
            not any(t.low == "where" for t in toks[1:dash]):
        return 0
    after = mention_at(sp, dash)
    before = [m for m in sp.mentions if m.end <= dash]
    if after is None or after.kind != "generic" or any(m.kind != "name" for m in before):
        return 0
    return dash


def _colon_ended_place(toks: list[Tok]) -> int:
    """Start of what follows a locating opener that ends at a colon before any comma ("On X at
    the corner of Y: the small lawn by Z, about 180 m2"): the colon sets off the place as a
    heading, so the sought object follows it (the first comma would end the opener only within
    the target's own words); 0 when no such colon comes first."""
    for k, t in enumerate(toks):
        if t.low in (",", ";", ".", "(", "-"):
            return 0
        if t.low == ":":
            return k + 1 if k > 1 and k + 1 < len(toks) else 0
    return 0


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
