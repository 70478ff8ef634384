"""The sought object of a description: past a locating opener ("On the north side of X, ...",
"Go to the end of Y, there you will see ..."), never the object of a relation; a target stated
later ("the target is the grassy patch north of it") replaces the first one."""

from __future__ import annotations

from dataclasses import replace

from worlds_flow.agents.reading import vocab as V
from worlds_flow.agents.reading.clauses import FRAME_START, one_with_modifiers
from worlds_flow.agents.reading.generics import Mention
from worlds_flow.agents.reading.objects import ObjectReader
from worlds_flow.agents.reading.sentence import (
    Found,
    SentenceParse,
    compared_with,
    mention_at,
    mention_before,
    pointed_back,
)
from worlds_flow.agents.reading.target import name_of_target, named_target, vehicle_by_cue
from worlds_flow.agents.reading.way import opens_a_way
from worlds_flow.agents.reading.words import is_modifier_word, object_word, route_verb

# Requests that name the sought object ("Find the ...", "Look for the ...")
_REQUESTS = (("find",), ("locate",), ("look", "for"), ("search", "for"), ("show", "me"),
             ("i", "want"), ("we", "want"), ("pick",))
_PARTICIPLES = {"hidden", "tucked", "set", "built", "sat", "stood"}
# Verbs of a locative inversion ("..., on the east bank, is a mill"): what follows is placed
_INVERTED = {"is", "are", "stands", "sits", "lies", "stood", "sat"}
# Verbs by which a named place holds objects ("X has several courts")
_HAS = {"has", "have", "contains", "holds"}
# What a named object mapped in several objects is made of ("X is two pieces on the map")
_PIECES = {"pieces", "parts", "sections", "halves", "bits", "polygons", "areas", "shapes"}


def _negated(sp: SentenceParse, m: Mention) -> bool:
    """"Not the church itself, the garden beside it", "not a house but the shed": a look-alike
    the description rules out is never the sought object."""
    return m.start > 0 and sp.toks[m.start - 1].low in ("not", "never")


def _corrected(sp: SentenceParse) -> Mention | None:
    """"Not the white car, the silver one next to it": a ruled-out look-alike, then "the <mods>
    one" after its comma is the sought object, of the look-alike's class (not its colour)."""
    toks = sp.toks
    for m in sp.mentions:
        if m.kind != "generic" or not _negated(sp, m) or m.end + 3 >= len(toks) or \
                toks[m.end].low != ",":
            continue
        lead = [t.low for t in toks[m.end + 1:m.end + 6]]
        mods = one_with_modifiers(lead)
        if mods:
            a, b = m.end + 1, m.end + 3 + len(mods)
            phrase = " ".join(t.text for t in toks[a:b])
            return Mention(a, b, "generic", phrase, m.cls, m.subtype, "the", mods, m.head)
    return None


# Verbs whose subject a mention before them is (so it is not the subject of a later one)
_VERBS_OF_SUBJECT = {"is", "are", "was", "were", "'s", "has", "have"}
_COMPASS_RELATIONS = {f"{d}_of" for d in ("north", "south", "east", "west", "northeast",
                                           "northwest", "southeast", "southwest")}
# Units a way is counted in ("1 street north of it", "two blocks east of X")
_WAY_UNITS = {"street", "streets", "block", "blocks"}


def _counted_way(sp: SentenceParse, m: Mention) -> bool:
    """"1 street north of it, across X, stands the library": a count of streets or blocks
    right before a relation says how far along it the target lies; it is no object."""
    toks = sp.toks
    w = toks[m.start].low if m.start < len(toks) else ""
    counted = w.isdigit() or w in V.NUMBER_WORDS and w not in ("a", "an")
    return m.head in _WAY_UNITS and counted and any(
        r.start == m.end and r.relation in _COMPASS_RELATIONS for r in sp.relations)


def _past_a_count(sp: SentenceParse, cands: list[Mention]) -> list[Mention]:
    """"Two houses to the left of X, the semi-detached house ...": the counted unit of an
    ordinal that opens the sentence is how to find the target, not the target; the mention of
    the same class after it is."""
    counted = {o.start for o in sp.ordinals if o.anchor_tok is not None}
    if not cands or cands[0].start not in counted:
        return cands
    rest = [m for m in cands[1:] if m.start not in counted and m.cls == cands[0].cls]
    return rest or cands


# Clauses that point back at the sought object ("..., that is the one", "..., this is what I
# search"): the object named right before them is sought.
_POINTERS = (("that", "is", "the", "one"), ("this", "is", "the", "one"), ("that's", "the", "one"),
             ("this", "is", "what"), ("that", "is", "what"), ("this", "is", "the", "building"),
             ("that", "is", "the", "building"), ("this", "is", "it"), ("that", "is", "it"))
# A comma or a dash sets such a clause off ("..., that is the one"); a bare "that one" points
# back only after a dash, at the clause's end ("... with a flat roof - that one.")


def _answer_of_which(sp: SentenceParse, cands: list[Mention]) -> list[Mention]:
    """"Which of the buildings along X is the fire station?": the group after "which of" is the
    candidate set, the object after the verb is sought."""
    toks = sp.toks
    if len(toks) < 3 or toks[0].low != "which" or toks[1].low != "of" or len(cands) < 2:
        return cands
    later = [m for m in cands[1:] if m.start > 0 and toks[m.start - 1].low in ("is", "are")]
    return later + [m for m in cands if m not in later] if later else cands


# Who means the sought one, and the words between them and the copula ("the one I'm after
# is", "the one we are looking for is")
_SPEAKERS = {"i", "we", "you", "i'm", "we're", "you're"}
_STATING_GAP = 4


def _states_the_target(low: list[str], i: int) -> int:
    """Length of the words at i that state the sought object before its copula: "the target
    is", a run-on "..., target is the bigger one", or "the one I mean / want / am after is"
    (the speaker picking it out of what was set out before); 0 where none starts at i."""
    opens = i == 0 or low[i - 1] in (",", ";", "and", ".", ":")
    if low[i:i + 3] == ["the", "target", "is"]:
        return 3
    if opens and low[i:i + 2] == ["target", "is"]:
        return 2  # "Target is the small parking area ...", a run-on
    if not opens or low[i:i + 2] != ["the", "one"]:
        return 0
    k = i + 2 + (low[i + 2:i + 3] == ["that"])
    if low[k:k + 1] and low[k] in _SPEAKERS:
        for j in range(k + 1, min(k + 2 + _STATING_GAP, len(low))):
            if low[j] == "is":
                return j + 1 - i if j > k + 1 else 0
            if low[j] in (",", ";", ":", ".", "?", "!", "the", "a", "an"):
                return 0
    return 0


class TargetReader(ObjectReader):
    """Finds `Structure.target` (and its sentence) over the clause reading."""

    def _opener_end(self, sp: SentenceParse) -> int:
        """End of a locating opener: "On the north side of X," / "If you're facing X ..."."""
        toks = sp.toks
        if not toks:
            return 0
        first = toks[0].low
        # past an adverb of the relation ("Diagonally across X from Y, ...", "Directly opposite")
        lead = 1 if len(toks) > 1 and first.endswith("ly") and object_word(first) is None else 0
        starts_rel = any(r.start == lead for r in sp.relations) and first not in ("with",)
        if first in FRAME_START or starts_rel or first == "with":
            for k, t in enumerate(toks):
                if k and (t.low == "," or t.low in ("this", "there", "there's") and k > 1):
                    if t.low == "," and any(r.start == k + 1 for r in sp.relations):
                        continue  # "In X Park, between A and B, there is ...": one more place
                    return k + (1 if t.low == "," else 0)
                if k > 1 and t.low == "you" and k + 1 < len(toks) and toks[k + 1].low in (
                        "will", "'ll", "can", "should", "find", "see", "'ll", "would"):
                    return k  # "On the east side of X you will find a small house"
        if first in V.ROUTE_VERBS or first in _PARTICIPLES or (
                len(first) > 4 and first.endswith(("ed", "ing")) and object_word(first) is None
                and tuple(t.low for t in toks[:2]) not in V.COMPOUNDS):  # not "parking lot ..."
            # "Parked beside the shed in the yard of X there is a red van", "Go to the end of
            # X, there you will see a van": what "there is / you will see" introduces is sought
            for k in range(2, len(toks) - 1):
                nxt = toks[k + 1].low
                if toks[k].low == "there's" or toks[k].low == "there" and nxt in (
                        "is", "are", "'s", "you", "stands", "sits"):
                    return k
                if toks[k].low == "you" and nxt in ("will", "'ll", "can", "should", "see", "find"):
                    return k
                if toks[k].low in _INVERTED and toks[k - 1].low == "," and nxt in ("a", "an"):
                    return k + 1  # "Follow X ...; just past Y, on the east bank, is a mill"
            if first.endswith("ing") and route_verb(first):
                # "Walking north up X from Y, the NAME is the building on your right": the
                # way walked ends at its comma, what follows is about the sought object
                comma = next((k for k, t in enumerate(toks) if k > 1 and t.low == ","), None)
                if comma is not None and comma + 1 < len(toks):
                    return comma + 1
        return 0

    def _relation_objects(self, sp: SentenceParse) -> set[int]:
        objs: set[int] = set()
        for r in sp.relations:
            if r.relation in ("for",):
                continue  # "I'm looking for a building ..."
            m = self._object_of(sp, r)
            if m is not None:
                objs.add(m.start)
                # "south of the church St Olaf": the class noun before the name is that object
                noun = mention_before(sp, m.start) if m.kind == "name" else None
                if noun is not None and noun.kind == "generic" and noun.end == m.start:
                    objs.add(noun.start)
        for k, t in enumerate(sp.toks):
            if t.low in ("named", "called", "as", "than"):
                m = mention_at(sp, k + 1)
                if m:
                    objs.add(m.start)
        return objs

    def find_target(self) -> None:
        self.s.target_sent = 0  # with no sought object found, the first sentence is still read
        held: tuple[int, Mention] | None = None  # a name of no known class that opened it
        held_target: Mention | None = None  # the target that name gave, if it had a class
        asked: tuple[int, Mention] | None = None  # the class a question asks for
        for si, sp in enumerate(self.sp):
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
                     and m.start not in objs and not _negated(sp, m) and not _counted_way(sp, m)]
            cands = _past_a_count(sp, cands)
            if self._pieces_of_named(sp, si) or not cands and self._part_of_named(sp, si):
                return
            if not cands:
                # a generic after "of" at the start: "A row of storage units"
                cands = [m for m in sp.mentions if m.kind == "generic" and m.start >= start
                         and sp.toks[m.start - 1].low == "of" and m.start <= 4] if sp.toks else []
            if not cands and si == 0:
                typo = vehicle_by_cue(sp)
                if typo is not None:
                    cands = [typo]
            if cands and self._asks_which(sp, cands[0]):
                asked = asked or (si, cands[0])  # "Which road are we looking for? The lane ..."
                if si + 1 < len(self.sp):
                    continue
            cands = _answer_of_which(sp, cands)
            if held is None and self._contents_of_named(sp, si):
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

    def _part_of_named(self, sp: SentenceParse, si: int) -> bool:
        """"The centre part of The Bridge of Sighs", "the lower, 17-storey part of X Tower":
        a part of a named object is sought. It carries the whole's name (a whole mapped in
        pieces names each piece so) and lies inside the whole; the words before the part noun
        are the part's own (its storeys, its size)."""
        toks = sp.toks
        k = next((k for k, t in enumerate(toks[:-1]) if t.low in V.PART_NOUNS
                  and toks[k + 1].low == "of"), None)
        whole = mention_at(sp, k + 2) if k is not None else None
        if whole is None or whole.kind != "name" or whole.cls is None or any(
                m.start < k for m in sp.mentions) or any(
                not (t.punct or t.low in V.DETERMINERS or t.low in V.PART_NOUNS
                     or is_modifier_word(t.low)) for t in toks[:k]):
            return False
        mods = [t.low for t in toks[:k] if not t.punct and t.low not in V.DETERMINERS]
        part = Mention(whole.start, whole.end, "generic", whole.phrase, whole.cls,
                       whole.subtype, "the", mods, whole.head)
        self.s.target, self.s.target_sent, self.s.target_name = part, si, whole
        self.s.anchors.append(Found(whole, "inside"))  # the part is inside the whole
        return True

    def _pieces_of_named(self, sp: SentenceParse, si: int) -> bool:
        """"X is really two pieces on the map, a big basin and a smaller one; I want the smaller
        piece": a named object said to be mapped in pieces is what is sought, one of the objects
        that carry its name (a superlative or the pieces' words pick which)."""
        toks, ms = sp.toks, sp.mentions
        name = ms[0] if ms else None
        if name is None or name.kind != "name" or name.cls is None or name.start > 1:
            return False
        for k in range(name.end, min(name.end + 5, len(toks) - 1)):
            if toks[k].punct or any(m.start == k for m in ms):
                return False
            low, nxt = toks[k].low, toks[k + 1].low
            count = low in V.NUMBER_WORDS or low.isdigit() or low in ("several", "multiple")
            if count and nxt in _PIECES and k > name.end:
                self.s.target, self.s.target_sent, self.s.target_name = Mention(
                    name.start, name.end, "generic", name.phrase, name.cls, name.subtype, "the",
                    [], name.head), si, name
                return True
        return False

    def _contents_of_named(self, sp: SentenceParse, si: int) -> bool:
        """"John Park has several ball fields. Find the biggest of them.": a named place that
        has objects a later clause picks from ("of them", "of these", "the one") is where they are,
        not the target; the plural object is sought, inside the place."""
        toks, ms = sp.toks, sp.mentions
        name = ms[0] if ms else None
        if name is None or name.kind != "name" or name.start > 1 or name.end >= len(toks) or \
                toks[name.end].low not in _HAS:
            return False
        held = next((m for m in ms[1:] if m.start > name.end), None)
        if held is None or held.kind != "generic" or not held.plural or held.cls is None or \
                held.start > name.end + 3:
            return False
        # the pick may follow in a later sentence or, after a clause break, in the same one
        # ("X has several lawns inside it; find the biggest of them")
        later = [t.low for t in toks[held.end:]] + [t.low for p in self.sp[si + 1:] for t in p.toks]
        # "... the biggest of them", or of the count said before ("has three pitches ... the
        # biggest of the three"); "... Take the one that is nearest to X": "the one" picks one
        # of them as well
        counts = {str(held.number), *(w for w, n in V.NUMBER_WORDS.items() if n == held.number)} \
            if held.number is not None else set()
        if not any(a == "of" and (b in ("them", "these", "those") or b == "the" and c in counts)
                   or a == "the" and b == "one"
                   for a, b, c in zip(later, later[1:], [*later[2:], ""], strict=False)):
            return False
        # one of them is sought, not all ("has three courts ... the smallest of them")
        one = replace(held, number=None, plural=False)
        ms[ms.index(held)] = one  # the mention is the target ("lawns inside it": not an anchor)
        self.s.target, self.s.target_sent = one, si
        self.s.anchors.append(Found(name, "inside"))  # the objects it has are inside it
        return True

    def _stated_target(self) -> None:
        """"...there is a fountain; the target is the grassy patch north of it": what "the
        target is" names is sought, so the anchors are read against it, not the fountain."""
        t = self.s.target
        for si, sp in enumerate(self.sp):
            low = [x.low for x in sp.toks]
            for i in range(len(low) - 2):
                n = _states_the_target(low, i)
                if n and i + n < len(low) and low[i + n] in ("the", "a", "an"):
                    m = mention_at(sp, i + n)
                    if m is None or m.cls is None:
                        m = self._apposed_object(sp, i + n)
                    if m is not None and m.kind == "generic" and m is not t and (
                            t is not None and m.cls != t.cls or t is None and m.cls is not None):
                        # "Walking along X, there's the old Y: the target is the paved area
                        # ...": a name said before it is a landmark, not the target's name
                        name = self.s.target_name
                        if name is not None and (si > self.s.target_sent or name.end <= i):
                            self.s.target_name = None
                        self.s.target = m
                        return
        if self._target_by_copula_after(t):
            return
        self._found_against_it()
        self._placed_against_it()
        self._pointed_target()
        self._pointed_by_noun()

    def _target_by_copula_after(self, t: Mention | None) -> bool:
        """"...; the small park on the north side of X, under 2000 m2, is the target": the
        subject of a clause that ends "is the target" is what is sought (the first object of
        the clause that no relation phrase names)."""
        for si, sp in enumerate(self.sp):
            low = [x.low for x in sp.toks]
            for j in range(1, len(low) - 2):
                if low[j:j + 3] != ["is", "the", "target"] or j + 3 < len(low) and \
                        not sp.toks[j + 3].punct:
                    continue
                c = max((k + 1 for k in range(j) if low[k] in (";", ":")), default=0)
                objs = self._relation_objects(sp)
                # its subject: no other verb stands between it and "is the target" ("The car
                # is not important, the car park is the target")
                m = next((m for m in sp.mentions if c <= m.start < j and m.kind == "generic"
                          and m.cls is not None and m.start not in objs
                          and not any(w in _VERBS_OF_SUBJECT for w in low[m.end:j])), None)
                said = [x for q in self.sp[:si + 1] for x in q.mentions
                        if q is not sp or x.end <= (m.start if m is not None else 0)]
                if m is not None and any(x.head == m.head for x in said):
                    return False  # "The kiosk is the target": the one said before (pointed_by_noun)
                if m is not None and (m is t or t is None or m.cls != t.cls):
                    # stated so, it stays the target (no later rule re-reads it)
                    name = self.s.target_name
                    if m is not t and name is not None and name.end <= m.start:
                        self.s.target_name = None  # a landmark on the way, not its name
                    self.s.target = m
                    return True
        return False

    @staticmethod
    def _apposed_object(sp: SentenceParse, k: int) -> Mention | None:
        """"target is the top level, the white SUV": what "the target is" names first is a part
        of the place before (no object of its own); the object set off by the comma after it is
        the one sought."""
        comma = next((j for j in range(k, min(k + 6, len(sp.toks))) if sp.toks[j].punct), None)
        if comma is None or sp.toks[comma].low != "," or comma + 1 >= len(sp.toks) or \
                sp.toks[comma + 1].low not in ("the", "a", "an"):
            return None
        return mention_at(sp, comma + 1)

    def _pointed_by_noun(self) -> None:
        """"... falls across the plaza in front of X - that plaza is what I'm after": a
        demonstrative with a class noun that points back ("that plaza is what/the one ...")
        names the sought object: the last one of that noun named before, also a relation's
        object."""
        for sp in self.sp:
            low = [x.low for x in sp.toks]
            for m in sp.mentions:
                # "That tennis court is the target", "The kiosk is the target": the statement
                # the other way round names the sought object as well
                stated = m.kind == "generic" and m.det in ("that", "this", "the") and \
                    low[m.end:m.end + 3] in (["is", "the", "target"], ["is", "our", "target"])
                if not stated and (m.kind != "generic" or m.det not in ("that", "this") or
                        low[m.end:m.end + 2] not in (["is", "what"], ["is", "the"], ["'s", "the"])):
                    continue
                if not stated and low[m.end + 1] == "the" and \
                        "one" not in low[m.end + 2:m.end + 4]:
                    continue  # "that plaza is the one", not "that plaza is the market"
                seen = pointed_back(self.sp, sp, m)
                if seen or stated:
                    t = seen or m
                    self.s.target, self.s.target_name = t, None
                    self.s.target_sent = next(k for k, q in enumerate(self.sp)
                                              if t in q.mentions)
                return

    def _placed_against_it(self) -> None:
        """"there is a big church and behind it a small white house", "There is a school on X
        and next to it is the house we want": an object placed against "it" in a clause joined
        to the one that introduced the target is the one the description leads to; the object
        first introduced is its anchor."""
        t = self.s.target
        if t is None:
            return
        sp = self.sp[self.s.target_sent]
        lead = [x.low for x in sp.toks[max(0, t.start - 2):t.start]]
        if not (lead[-1:] == ["there's"] or lead[-2:-1] == ["there"]):
            return  # "this is a black car, ... behind it are ...": "it" is the target itself
        for r in sp.relations:
            if r.start <= t.end or sp.toks[r.start - 1].low != "and":
                continue
            obj = self._object_of(sp, r)
            if obj is None or obj.kind != "pronoun" or obj.head != "it":
                continue
            k = obj.end + (1 if obj.end < len(sp.toks) and sp.toks[obj.end].low in (
                "is", "are", "stands", "sits") else 0)
            m = mention_at(sp, k)
            if m is not None and m.kind == "generic" and (not m.vehicle or t.vehicle):
                self.s.target, self.s.target_name = m, None
                return

    def _pointed_target(self) -> None:
        """"... there is this long low building with a flat roof, that is the one, ...", "...
        a white building with round shape, this is what i search": a clause that points back
        names the sought object, the last one introduced before it (not a relation's object,
        nor a thing it is compared with: "like a temple", "some kind of gym")."""
        for si, sp in enumerate(self.sp):
            low = [x.low for x in sp.toks]
            p = next((i for i in range(1, len(low)) if low[i - 1] == "," and any(
                tuple(low[i:i + len(q)]) == q for q in _POINTERS) or self._dashed(sp, i) and (
                    low[i:i + 2] in (["that", "one"], ["this", "one"]) and (
                        i + 2 >= len(low) or low[i + 2] in (".", "!", ",", ";")) or any(
                        tuple(low[i:i + len(q)]) == q for q in _POINTERS))), None)
            if p is None:
                continue
            objs = self._relation_objects(sp)
            for m in reversed([m for m in sp.mentions if m.end <= p]):
                before = [x.low for x in sp.toks[max(0, m.start - 2):m.start]]
                if m.kind != "generic" or m.start in objs or _negated(sp, m) or any(
                        w in ("of", "like", "as", "with", "or") for w in before[-1:]) \
                        or compared_with(sp, m) \
                        or before[-2:-1] == ["like"] and before[-1:] in (["a"], ["an"]):
                    continue
                if m is not self.s.target:
                    self.s.target, self.s.target_sent, self.s.target_name = m, si, None
                return

    def _dashed(self, sp: SentenceParse, i: int) -> bool:
        """A dash stands before token i (dashes set clauses off but are no tokens)."""
        gap = self.text[sp.toks[i - 1].end:sp.toks[i].start]
        return any(d in gap for d in ("-", "–", "—"))

    def _found_against_it(self) -> None:
        """"There's a tall tower on the corner. Find the smaller building right behind it": a
        later request for an object placed against "it" (the one introduced before) seeks that
        object, also when it is of the same class; the earlier one is its anchor."""
        t = self.s.target
        if t is None:
            return
        for si in range(self.s.target_sent + 1, len(self.sp)):
            sp = self.sp[si]
            low = [x.low for x in sp.toks]
            verb = next((len(v) for v in _REQUESTS if tuple(low[:len(v)]) == v), 0)
            m = mention_at(sp, verb) if verb else None
            if m is None or m.kind != "generic" or m.cls != t.cls:
                continue
            objs = [self._object_of(sp, r) for r in sp.relations if r.start >= m.end]
            if any(o is not None and o.kind == "pronoun" and o.head in ("it", "them")
                   for o in objs):
                self.s.target, self.s.target_sent, self.s.target_name = m, si, None
                return
