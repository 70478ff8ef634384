"""The structure of a description: which mention is sought, and how every anchor relates to it.

Per sentence: mentions (`mentions.Chunker`) and relation phrases (`relations.find_relations`).
The *sought object* is the first generic mention of the first sentence that has one, skipping a
locating opener ("On the north side of X, ...", "If you're facing X, ...") and every mention that
is the object of a relation. A clause's *subject* decides whose relations it states: clauses about
the target (its own sentence, "It ...", "This ...", "These cars ...") give anchors; clauses about
a neighbour car ("There is a blue car parked in front of it") give visual context; a clause that
places something relative to the target ("There is Holford Drive to the left", "Next to this
building is X", "It has a tree behind it") gives that thing as an anchor with the inverse
relation.
"""

from __future__ import annotations

from dataclasses import replace

from worlds_flow.agents.reading import vocab as V
from worlds_flow.agents.reading.anchors import AnchorReader
from worlds_flow.agents.reading.clauses import one_described, one_with_modifiers
from worlds_flow.agents.reading.compass_ends import compass_ends
from worlds_flow.agents.reading.generics import Mention
from worlds_flow.agents.reading.lead_places import places_what_follows
from worlds_flow.agents.reading.sentence import (
    SentenceParse,
    Structure,
    mention_at,
    restates_ground,
)
from worlds_flow.agents.reading.street_corners import street_corners
from worlds_flow.agents.reading.target import numbered_member
from worlds_flow.agents.reading.way import first_met, opens_a_way, way_anchors, way_start

# Open grounds the map tells apart by their use (a park, a lawn, a pitch, a square): a
# description that restates one as another ("the top playground, an artificial pitch") says
# which the map holds.
_OPEN_GROUNDS = {"park", "grass", "pitch", "plaza"}


def _restated(sp: SentenceParse, m: Mention) -> bool:
    """"The water, the small lake I mean, ...": the mention restates the one before it."""
    low = [x.low for x in sp.toks[m.end:m.end + 2]]
    return low == ["i", "mean"]


def _restating_copula(sp: SentenceParse, j: int) -> bool:
    """", it's the ...", ", it is the ...": a clause of its own about the target (not "next to
    it is X", where "it" is a relation's object)."""
    low = [x.low for x in sp.toks]
    if low[j] == "it's":
        return j > 0 and low[j - 1] == ","
    return low[j] in ("is", "'s") and j > 1 and low[j - 1] == "it" and low[j - 2] == ","


class Reader(AnchorReader):
    """Reads one normalised text (its sentences) into a `Structure`: the target first, then the
    anchors of each sentence from the target's on, then "with" phrases and ordinals."""

    def read(self) -> Structure:
        self.find_target()
        self._stated_target()
        numbered_member(self.s)
        self._another_one()
        self.placed_by_pointer()
        t = self.s.target
        if t is not None:
            sp = self.sp[self.s.target_sent]
            end = next((r.start for r in sp.relations if r.start >= t.end and r.relation not in (
                "with",)), len(sp.toks))
            self.s.post_words = [x.low for x in sp.toks[t.end:end]]
            said = self._copula_of_target(sp, t)
            if said is not None:  # "The building is a large grey building with ...": its own
                self.s.copula.append(said)
        for si, sp in enumerate(self.sp):
            if si < self.s.target_sent and not self._heads_the_form(si) and not (
                    si + 1 == self.s.target_sent and places_what_follows(sp)):
                continue  # (a location heading before it places the target: "Location: X.",
                # as a place said alone does: "Right in the middle of X. It's the fountain")
            self.anchors_of_sentence(si, sp)
            kind, _subj = self._sentence_subject(si, sp)
            frag = self.describing_fragment([x.low for x in sp.toks], mention_at(sp, 0)) \
                if si > self.s.target_sent and t is not None else None
            if frag:  # "Small stone place, slate roof.": its modifiers are the target's
                self.s.copula.append(Mention(0, len(frag) + 1, "generic", " ".join(frag), t.cls,
                                             t.subtype, None, frag, "place"))
            mods = one_with_modifiers([x.low for x in sp.toks[:4]])
            if kind == "target" and si > self.s.target_sent and mods and t is not None:
                # "the school. the big one with ...": what "the big one" says is the target's
                self.s.copula.append(Mention(1, 1 + len(mods) + 1, "generic", "one", t.cls,
                                             t.subtype, "the", mods, "one"))
            if kind == "target" and t is not None and (si > self.s.target_sent or t.end < len(
                    sp.toks)):
                for j, tk in enumerate(sp.toks):
                    if si == self.s.target_sent and j < t.end:
                        continue  # in the target's own sentence, only what follows it
                    if tk.low in ("is", "'s", "it's", "are") and j + 1 < len(sp.toks):
                        if j and sp.toks[j - 1].low == "there":
                            continue  # "there is a much bigger garden ...": a new object
                        m = mention_at(sp, j + 1)
                        mods = one_described([x.low for x in sp.toks[j + 1:j + 8]])
                        if mods and m is not None and m.end == j + 2 + len(mods):
                            m = None  # "the oval one": a shape word read as a noun before "one"
                        if m is None and mods and t is not None:
                            # "It's the low red-brick one two doors down": said of the target
                            self.s.copula.append(Mention(j + 1, j + 3 + len(mods), "generic",
                                                         "one", t.cls, t.subtype, "the", mods,
                                                         "one"))
                        if si == self.s.target_sent and not (
                                m is not None and m.kind == "generic" and
                                restates_ground(m, t) and _restating_copula(sp, j)):
                            continue  # its own sentence's copula is _copula_of_target's, but
                            # "the cricket oval ..., it's the big green oval" restates it
                        if m is not None and m.kind == "generic" and not m.vehicle or (
                                m is not None and m.vehicle and t is not None and t.vehicle):
                            self.s.copula.append(m)
            if kind == "target" and t is not None:
                # apposition: "this is a car in that row, a black car, parked ..."
                for j, tk in enumerate(sp.toks):
                    dash = j + 1 < len(sp.toks) and self._dashed(sp, j + 1)
                    if (tk.low in (",", "'s", "it's") and j >= t.end or dash and
                            j >= t.end - 1) and j + 1 < len(sp.toks):
                        m = mention_at(sp, j + 1)
                        lead = [x.low for x in sp.toks[j + 1:j + 8]]
                        mods = one_with_modifiers(lead) if tk.low == "," or dash else None
                        after = [w for w in lead[len(mods) + 2:len(mods) + 5] if w != ","] \
                            if mods else []
                        bare = lead[:1] not in (["the"], ["a"], ["an"], ["not"])
                        described = one_described(["the", *lead] if bare else lead) \
                            if tk.low == "," and lead[:1] != ["a"] else None
                        if described and m is not None and m.end == j + 2 - bare + len(
                                described):
                            m = None  # "the pool, the oval one": "oval" is no noun here
                        if m is None and described and j >= t.end:
                            # "the park, the small one, with ...", "the courts, the blue
                            # ones", "..., long blue one with 8 lanes": a restated target;
                            # "not the square one" is a look-alike
                            self.s.copula.append(Mention(j + 1, j + 3 - bare + len(described),
                                                         "generic", "one", t.cls, t.subtype,
                                                         "the", described, "one"))
                        if m is None and mods and after[:2] == ["i", "mean"]:
                            # "the pond, the tiny one I mean, ...", "the square - the small
                            # one, I mean, ..."
                            self.s.copula.append(Mention(j + 1, j + 3 + len(mods), "generic",
                                                         "one", t.cls, t.subtype, "the", mods,
                                                         "one"))
                        if tk.low not in (",", "'s", "it's"):
                            continue
                        if m is not None and m.cls == t.cls and (m.det in ("a", "an") or (
                                m.det is None and m.head == t.head and tk.low == ",") or (
                                tk.low == "," and _restated(sp, m))):
                            # "..., a black car, parked", "Bus parked at X, yellow school bus",
                            # "the pond, the small one I mean, ..."
                            self.s.copula.append(m)
                        elif m is not None and tk.low == "," and j == t.end and m.det in (
                                "a", "an") and m.cls != t.cls and {m.cls, t.cls} <= _OPEN_GROUNDS:
                            # "The school's top playground, an artificial pitch of about 1,600
                            # m2": the appositive says which open ground the map holds
                            t.cls, t.subtype = m.cls, m.subtype
                            self.s.copula.append(m)
                        elif m is not None and tk.low == "," and m.kind == "generic" and \
                                self._after_a_lookalike(sp, j) and not m.vehicle:
                            # "the school - not the primary school on X, the big secondary
                            # school behind Y": what follows the ruled-out one is the target
                            self.s.copula.append(m)
        self._anchors_of_the_placed()
        self._way_before()
        self._apposed_names()
        self.route_ends()
        for f in compass_ends(self.sp, self.s.anchors, self.s.target):  # "at the east end of X"
            self._add(f)
        self._with_phrases()
        street_corners(self.sp, self.s.anchors)  # "the corner house at A Close and B Road"
        self.ordinals()
        return self.s

    def _another_one(self) -> None:
        """"The single storey building ... behind the three storey one": "the <modifiers> one"
        after a relation is another object of the target's kind, told by what describes it (a
        storey count too), and an anchor like any; a vehicle's neighbour car is context."""
        t = self.s.target
        if t is None or t.vehicle:
            return
        for sp in self.sp:
            for r in sp.relations:
                k = r.end
                if r.relation == "with" or any(m.start <= k < m.end for m in sp.mentions):
                    continue
                lead = [x.low for x in sp.toks[k:k + 6]]
                one = next((j for j in range(2, min(5, len(lead))) if lead[j] == "one"), None)
                if lead[:1] != ["the"] or one is None:
                    continue
                mods = lead[1:one]
                storeys = len(mods) == 2 and (mods[0] in V.NUMBER_WORDS or mods[0] == "single") \
                    and mods[1] in V.LEVEL_WORDS
                if not storeys and one_described(lead) != mods or any(
                        w in V.COMPARATIVE_WORDS or w in V.SUPERLATIVE_WORDS for w in mods):
                    continue  # "behind the bigger one": a pick of two, no anchor of its own
                phrase = " ".join(x.text for x in sp.toks[k + 1:k + one + 1])
                sp.mentions.append(Mention(k, k + one + 1, "generic", phrase, t.cls, t.subtype,
                                           "the", mods, "one"))
            sp.mentions.sort(key=lambda m: m.start)

    def _way_before(self) -> None:
        """"Head to the corner of A and B. The little park on that corner ...": a route
        directive before the target's sentence says where the target is (`way`); "the first
        marina you come to" after "Start from X and go west" is the one nearest to X."""
        t = self.s.target
        for sp in self.sp[:max(self.s.target_sent, 0)]:
            if not opens_a_way(sp):
                continue
            for f in way_anchors(sp):
                if t is not None and t.cls == "road" and f.relation == "along" and \
                        f.mention.cls == "road":
                    f = replace(f, relation="next_to")  # a lane off the road walked meets it,
                    # it does not run along it
                self._add(f)
                said = next((g for g in self.s.anchors if g is not f and
                             self._coref(g.mention) is f.mention), None)
                if f.second is not None or f not in self.s.anchors or said is None:
                    continue
                # "Walk down A to the Heilig Geist church. The tree ... closest to the church":
                # the church said again is the named one the way leads to (the target's
                # sentence, read first, could not know it); its own relation stays.
                self.s.anchors.remove(f)
                if self.s.superlative is not None and self.s.superlative[1] is said.mention:
                    self.s.superlative = (self.s.superlative[0], f.mention)
                said.mention = f.mention
            start = way_start(sp)
            if t is not None and start is not None and self.s.superlative is None and \
                    first_met(self.sp[self.s.target_sent], t) and any(
                        f.mention is start for f in self.s.anchors):
                self.s.superlative = ("closest_to", start)

    def _apposed_names(self) -> None:
        """"next to the high school, Lincoln High, on ...": a name set off by commas right after
        a generic anchor names that anchor (the generic's relation and class, the name's
        words), and is no second anchor."""
        for sp in self.sp:
            for m in sp.mentions:
                f = next((g for g in self.s.anchors if g.mention is m), None)
                if f is None or m.kind != "generic" or m.end + 1 >= len(sp.toks) or \
                        sp.toks[m.end].low != ",":
                    continue
                n = mention_at(sp, m.end + 1)
                if n is None or n.kind != "name" or n.cls not in (None, m.cls) or (
                        n.end < len(sp.toks) and not sp.toks[n.end].punct):
                    continue
                g = next((x for x in self.s.anchors if x.mention is n), None)
                if g is not None and g.relation not in ("near", "at"):
                    continue
                if g is not None:
                    self.s.anchors.remove(g)
                f.mention = replace(n, cls=m.cls, subtype=m.subtype)
                if self.s.superlative is not None and self.s.superlative[1] is m:
                    # "the one closest to the church, Vanha kirkko": the pick is by the named one
                    self.s.superlative = (self.s.superlative[0], f.mention)

    @staticmethod
    def _copula_of_target(sp: SentenceParse, t: Mention) -> Mention | None:
        """"The building is a large grey building", "This building is an L-shaped school": a
        copula right after the target's head, in its own sentence, predicates a noun phrase of
        it, whose modifiers are the target's (a neighbour vehicle is no predicate of a place)."""
        if t.end + 1 >= len(sp.toks) or sp.toks[t.end].low not in ("is", "are", "'s"):
            return None
        m = mention_at(sp, t.end + 1)
        if m is None or m.kind != "generic" or m.vehicle and not t.vehicle:
            return None
        return m

    @staticmethod
    def _after_a_lookalike(sp: SentenceParse, comma: int) -> bool:
        """The comma at token `comma` closes a ruled-out look-alike ("not the primary school on
        Elm Grove,"): "not" and a determiner open the clause it ends."""
        for k in range(comma - 1, max(comma - 9, -1), -1):
            low = sp.toks[k].low
            if low in (",", ";", ":"):
                return False
            if low == "not":
                return k + 1 < comma and sp.toks[k + 1].low in ("the", "a", "an", "that")
        return False
