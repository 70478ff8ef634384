"""The target stated or pointed at after the first reading ("the target is the grassy patch north
of it", "the one I mean is ...", "..., that is the one", "that plaza is what I'm after", "... and
next to it is the house we want", "Find the smaller building right behind it"): what these name
replaces the first object found, which becomes its anchor. Apart from `sought` because they
re-read the whole description once the first target is known, where `sought` finds that one."""

from __future__ import annotations

from worlds_flow.agents.reading.clauses import one_described, order_end
from worlds_flow.agents.reading.generics import Mention
from worlds_flow.agents.reading.sentence import (
    SentenceParse,
    compared_with,
    mention_at,
    pointed_back,
)
from worlds_flow.agents.reading.sought import SPEAKERS, TargetReader, negated
from worlds_flow.agents.reading.target import name_of_target
from worlds_flow.agents.reading.words import known

# Requests that name the sought object ("Find the ...", "Look for the ...")
_REQUESTS = (("find",), ("locate",), ("look", "for"), ("search", "for"), ("show", "me"),
             ("i", "want"), ("we", "want"), ("pick",))
# What sets a requested object against a ruled-out one ("the pool itself, not the statue")
_AGAINST = (("itself",), ("not",), (",", "not"), ("rather", "than"), (",", "rather", "than"),
            ("instead", "of"), (",", "instead", "of"))


def _set_against(after: list[str]) -> bool:
    """The words right after a requested object stress it or set it against another."""
    return any(tuple(after[:len(a)]) == a for a in _AGAINST)


# Verbs whose subject a mention before them is (so it is not the subject of a later one)
_VERBS_OF_SUBJECT = {"is", "are", "was", "were", "'s", "has", "have"}
# Clauses that point back at the sought object ("..., that is the one", "..., this is what I
# search"): the object named right before them is sought.
_POINTERS = (("that", "is", "the", "one"), ("this", "is", "the", "one"), ("that's", "the", "one"),
             ("this", "is", "what"), ("that", "is", "what"), ("this", "is", "the", "building"),
             ("that", "is", "the", "building"), ("this", "is", "it"), ("that", "is", "it"))
# A comma or a dash sets such a clause off ("..., that is the one"); a bare "that one" points
# back only after a dash, at the clause's end ("... with a flat roof - that one.")

# The words between the one who means it (`sought.SPEAKERS`) and the copula ("the one I'm
# after is", "the one we are looking for is")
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
    if low[k:k + 1] and low[k] in SPEAKERS:
        for j in range(k + 1, min(k + 2 + _STATING_GAP, len(low))):
            if low[j] == "is":
                return j + 1 - i if j > k + 1 else 0
            if low[j] in (",", ";", ":", ".", "?", "!", "the", "a", "an"):
                return 0
    return 0


def _classless_noun(w: str) -> bool:
    """A lower-case noun of no map class and no word of the reading's ("gap", "patch")."""
    return w.isalpha() and not known(w)


def _covered(sp: SentenceParse, a: int, b: int) -> bool:
    """Whether a mention of the sentence covers any token in [a, b)."""
    return any(m.start < b and a < m.end for m in sp.mentions)


class StatedTargetReader(TargetReader):
    """Replaces `Structure.target` by the object a later statement or pointer names."""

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
        if self._meant_of_the_name() or self._itself_not_the_other() or \
                self._target_by_copula_after(t):
            return
        self._found_against_it()
        self._requested_of_the_listed()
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
                        if (q is not sp or x.end <= (m.start if m is not None else 0))
                        and not negated(q, x)]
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

    def _meant_of_the_name(self) -> bool:
        """"Take me over to Lincoln's Inn? I mean the little park itself, ...": a name read as
        the sought object, then a later "I mean the <X>": the name stays the target's own, and
        X says which of its namesakes is sought (its class, its size), not the class the name's
        head word reads as ("Inn": a pub). Only X itself: "I mean the pond in it" seeks another
        object, at the named one."""
        t, name = self.s.target, self.s.target_name
        if t is None or name is None or (name.start, name.end) != (t.start, t.end):
            return False
        for si in range(self.s.target_sent + 1, len(self.sp)):
            sp = self.sp[si]
            low = [x.low for x in sp.toks]
            if low[:2] != ["i", "mean"]:
                continue
            m = mention_at(sp, 3 if low[2:3] == [","] else 2)
            if m is not None and m.kind == "generic" and m.cls not in (None, t.cls) and \
                    not m.vehicle and (m.end >= len(low) or low[m.end] == "itself"
                                       or sp.toks[m.end].punct):
                self.s.target, self.s.target_sent = m, si
                return True
        return False

    def _itself_not_the_other(self) -> bool:
        """"X stands in a little fountain pool ... Go to the pool itself, not the statue": a
        request for an object "itself" or set against a ruled-out one ("not the Y", "rather
        than the Y") names the sought object: the one of its noun said before (with its
        words), else itself; what it is set against is no target. The name read as the target
        goes with it unless it is that object's own."""
        for sp in self.sp:
            low = [x.low for x in sp.toks]
            verb = order_end(low) or next((len(v) for v in (*_REQUESTS, ("i", "mean"))
                                           if tuple(low[:len(v)]) == v), 0)
            # (a plain look-up: `mention_at` gives "the X named Y" the noun's class)
            m = next((x for x in sp.mentions if x.start == verb), None) if verb else None
            if m is None or m.kind != "generic" or m.cls is None or \
                    not _set_against(low[m.end:m.end + 4]):
                continue
            x = pointed_back(self.sp, sp, m) or m
            if x is self.s.target:
                return False
            xi = next(k for k, q in enumerate(self.sp) if any(y is x for y in q.mentions))
            self.s.target, self.s.target_sent, self.s.target_name = x, xi, None
            name_of_target(self.s, self.sp[xi])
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
        object; so does "that <modifiers> one is the <noun>" (`_pointing_one`)."""
        for sp in self.sp:
            low = [x.low for x in sp.toks]
            one = self._pointing_one(sp)
            for m in ([one] if one is not None else sp.mentions):
                # "That tennis court is the target", "The kiosk is the target": the statement
                # the other way round names the sought object as well
                stated = m.kind == "generic" and m.det in ("that", "this", "the") and \
                    low[m.end:m.end + 3] in (["is", "the", "target"], ["is", "our", "target"])
                if not stated and (m.kind != "generic" or m.det not in ("that", "this") or
                        low[m.end:m.end + 2] not in (["is", "what"], ["is", "the"], ["'s", "the"])):
                    continue
                if not stated and m is not one and low[m.end + 1] == "the" and \
                        "one" not in low[m.end + 2:m.end + 4]:
                    continue  # "that plaza is the one", not "that plaza is the market"
                seen = pointed_back(self.sp, sp, m)
                if seen is not None and m is one:
                    seen.subtype = one.subtype  # "... is the shed I mean": the kind meant
                if seen or stated:
                    t = seen or m
                    if t is not self.s.target:  # pointing back at the target keeps its name
                        self.s.target_name = None
                    self.s.target = t
                    self.s.target_sent = next(k for k, q in enumerate(self.sp)
                                              if t in q.mentions)
                return

    def _pointing_one(self, sp: SentenceParse) -> Mention | None:
        """"There's a long brick one by the canal and it's not that. Across the water from it
        there's a small one with white walls. That white one is the building I mean": "that
        <modifiers> one is the <noun>" at a clause's start points back as "that <noun>" does,
        and its noun says the kind of every "one" said before it (ones of a kind, told apart by
        what describes them): those become mentions of that kind, among which `pointed_back`
        finds the one meant. The pointer as a mention ("that white one", of the noun's class);
        None where the sentence has no such clause."""
        low = [x.low for x in sp.toks]
        for k in range(len(low) - 3):
            if low[k] not in ("that", "this") or k and low[k - 1] not in (",", ";", "and", "-"):
                continue
            mods = one_described(["the", *low[k + 1:k + 6]])
            if mods is None or low[k + 1 + len(mods)] != "one":
                continue
            j = k + 2 + len(mods)
            noun = mention_at(sp, j + 1) if low[j:j + 2] in (["is", "the"], ["'s", "the"]) \
                else None
            if noun is None or noun.kind != "generic" or noun.cls is None or \
                    noun.end < len(low) and low[noun.end] not in SPEAKERS and \
                    not sp.toks[noun.end].punct:
                continue
            for q in self.sp:
                if q is sp:
                    break
                self._give_ones(q, noun)
            phrase = " ".join(x.text for x in sp.toks[k:j])
            return Mention(k, j, "generic", phrase, noun.cls, noun.subtype, low[k], mods, "one")
        return None

    @staticmethod
    def _give_ones(sp: SentenceParse, kind: Mention) -> None:
        """Each "a / the <describing words> one" of the sentence that no mention covers becomes
        a mention of ``kind``'s class ("a long red brick one", "a small one"); its subtype only
        the one meant takes."""
        low = [x.low for x in sp.toks]
        for k in range(len(low) - 1):
            mods = one_described(low[k:k + 6])
            if mods is None or low[k + 1 + len(mods)] != "one" or \
                    any(m.start <= k + 1 + len(mods) and k < m.end for m in sp.mentions):
                continue
            end = k + 2 + len(mods)
            phrase = " ".join(x.text for x in sp.toks[k + 1:end])
            sp.mentions.append(Mention(k, end, "generic", phrase, kind.cls, None, low[k], mods,
                                       "one"))
        sp.mentions.sort(key=lambda m: m.start)

    def placed_by_pointer(self) -> None:
        """"After the garage on the corner there's a gap between the houses. The little lane
        going through that gap ... is the one": "that <noun>" in the target's own sentence
        points back, as "that plaza" does (`pointed_back`), to "a <noun>" said in a sentence
        before; a noun of no map class (a gap, a patch) is no object to find, so where that
        sentence puts it locates the target (`Structure.placed`, as for "it")."""
        t, si = self.s.target, self.s.target_sent
        if t is None or self.s.placed is not None or not 0 < si < len(self.sp):
            return
        sp = self.sp[si]
        low = [x.low for x in sp.toks]
        for k in range(len(low) - 1):
            w = low[k + 1]
            if low[k] not in ("that", "this") or not _classless_noun(w) or \
                    _covered(sp, k, k + 2):
                continue
            for q in self.sp[:si]:
                ql = [x.low for x in q.toks]
                for j in range(len(ql) - 1):
                    if ql[j] in ("a", "an") and ql[j + 1] == w and not _covered(q, j, j + 2):
                        q.mentions.append(Mention(j, j + 2, "generic", q.toks[j + 1].text,
                                                  det=ql[j], head=w))
                        q.mentions.sort(key=lambda m: m.start)
            pointer = Mention(k, k + 2, "generic", sp.toks[k + 1].text, det=low[k], head=w)
            seen = pointed_back(self.sp, sp, pointer)
            if seen is not None:
                qi = next(i for i, q in enumerate(self.sp) if any(x is seen for x in q.mentions))
                self.s.placed = (qi, seen)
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
                if m.kind != "generic" or m.start in objs or negated(sp, m) or any(
                        w in ("of", "like", "as", "with", "or") for w in before[-1:]) \
                        or compared_with(sp, m) \
                        or before[-2:-1] == ["like"] and before[-1:] in (["a"], ["an"]):
                    continue
                if m is not self.s.target:
                    self.s.target, self.s.target_sent, self.s.target_name = m, si, None
                return

    def _requested_of_the_listed(self) -> None:
        """"There are a soccer pitch and tennis courts side by side here; I want the tennis
        courts, ...": objects of one class but of two kinds were set out, and a later request
        names the other kind; that one is sought, the first is its anchor."""
        t = self.s.target
        if t is None:
            return
        said = [m for q in self.sp[:self.s.target_sent + 1] for m in q.mentions if m is not t]
        for si in range(self.s.target_sent + 1, len(self.sp)):
            sp = self.sp[si]
            low = [x.low for x in sp.toks]
            verb = next((len(v) for v in _REQUESTS if tuple(low[:len(v)]) == v), 0)
            m = mention_at(sp, verb) if verb else None
            if m is None or m.kind != "generic" or m.cls != t.cls or m.subtype in (
                    None, t.subtype) or not any(x.cls == m.cls and x.subtype == m.subtype
                                                for x in said):
                continue
            self.s.target, self.s.target_sent, self.s.target_name = m, si, None
            return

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
                self.s.placed = (self.s.target_sent, t)
                self.s.target, self.s.target_sent, self.s.target_name = m, si, None
                return
