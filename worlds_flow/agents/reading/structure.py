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

from worlds_flow.agents.reading import vocab as V
from worlds_flow.agents.reading.mentions import Mention
from worlds_flow.agents.reading.relations import RelOcc, bare_side_at
from worlds_flow.agents.reading.sentence import (
    Found,
    SentenceParse,
    Structure,
    mention_at,
    mention_before,
    norm_relation,
    parse_sentence,
)
from worlds_flow.agents.reading.target import name_of_target, named_target, vehicle_by_cue
from worlds_flow.agents.reading.tokens import Tok

_FRAME_START = {"if", "when", "while", "whilst"}
_ROUTE_VERBS = {"go", "walk", "head", "drive", "fly", "follow", "continue", "travel", "move"}
_PARTICIPLES = {"hidden", "tucked", "set", "built", "sat", "stood"}
_PART_REL = {"end": "at_end_of", "corner": "at_corner_of", "front": "in_front_of",
             "back": "behind", "rear": "behind", "top": "on_top_of", "roof": "on_top_of",
             "driveway": "next_to", "middle": "inside", "center": "inside", "centre": "inside",
             "intersection": "at_corner_of", "junction": "at_corner_of"}


class Reader:
    """Reads one normalised text (its sentences) into a `Structure`."""

    def __init__(self, text: str, sents: list[list[Tok]]) -> None:
        self.text = text
        self.sp = [parse_sentence(text, s) for s in sents]
        self.s = Structure(sentences=self.sp)

    # ------------------------------------------------------------------ target ------------------
    def _opener_end(self, sp: SentenceParse) -> int:
        """End of a locating opener: "On the north side of X," / "If you're facing X ..."."""
        toks = sp.toks
        if not toks:
            return 0
        first = toks[0].low
        starts_rel = any(r.start == 0 for r in sp.relations) and first not in ("with",)
        if first in _FRAME_START or starts_rel or first == "with":
            for k, t in enumerate(toks):
                if k and (t.low == "," or t.low in ("this", "there") and k > 1):
                    return k + (1 if t.low == "," else 0)
                if k > 1 and t.low == "you" and k + 1 < len(toks) and toks[k + 1].low in (
                        "will", "'ll", "can", "should", "find", "see", "'ll", "would"):
                    return k  # "On the east side of X you will find a small house"
        if first in _ROUTE_VERBS or first in _PARTICIPLES or (
                len(first) > 4 and first.endswith(("ed", "ing"))):
            # "Parked beside the shed in the yard of X there is a red van", "Go to the end of
            # X, there you will see a van": what "there is / you will see" introduces is sought
            for k in range(2, len(toks) - 1):
                nxt = toks[k + 1].low
                if toks[k].low == "there" and nxt in ("is", "are", "'s", "you", "stands", "sits"):
                    return k
                if toks[k].low == "you" and nxt in ("will", "'ll", "can", "should", "see", "find"):
                    return k
        return 0

    def _relation_objects(self, sp: SentenceParse) -> set[int]:
        objs: set[int] = set()
        for r in sp.relations:
            if r.relation in ("for",):
                continue  # "I'm looking for a building ..."
            m = self._object_of(sp, r)
            if m is not None:
                objs.add(m.start)
        for k, t in enumerate(sp.toks):
            if t.low in ("named", "called", "as", "than"):
                m = mention_at(sp, k + 1)
                if m:
                    objs.add(m.start)
        return objs

    def find_target(self) -> None:
        self.s.target_sent = 0  # with no sought object found, the first sentence is still read
        for si, sp in enumerate(self.sp):
            start = self._opener_end(sp)
            objs = self._relation_objects(sp)
            cands = [m for m in sp.mentions if m.start >= start and m.kind == "generic"
                     and m.start not in objs]
            # "The centre part of The Bridge of Sighs": a part of a named object is sought
            lead = [t.low for t in sp.toks[:4]]
            if not cands and any(w in V.PART_NOUNS for w in lead) and "of" in lead:
                named = [m for m in sp.mentions if m.kind == "name"]
                if named and named[0].cls:
                    whole = named[0]
                    part = Mention(whole.start, whole.end, "generic", whole.phrase, whole.cls,
                                   whole.subtype, "the", [], whole.head)
                    self.s.target, self.s.target_sent = part, si
                    self.s.anchors.append(Found(whole, "inside"))  # the part is inside the whole
                    return
            if not cands:
                # a generic after "of" at the start: "A row of storage units"
                cands = [m for m in sp.mentions if m.kind == "generic" and m.start >= start
                         and sp.toks[m.start - 1].low == "of" and m.start <= 4] if sp.toks else []
            if not cands and si == 0:
                typo = vehicle_by_cue(sp)
                if typo is not None:
                    cands = [typo]
            named = named_target(self.s, sp, start, objs, cands)
            if named is not None:
                self.s.target_sent = si
                return
            if cands:
                self.s.target, self.s.target_sent = cands[0], si
                name_of_target(self.s, sp)
                return

    # ------------------------------------------------------------------ helpers -----------------
    def target_ref(self, m: Mention | None) -> bool:
        """Is this mention the target itself ("it", "this house", "the car")?"""
        t = self.s.target
        if m is None or t is None:
            return False
        if m is t:
            return True
        if m.kind == "pronoun":
            return m.head in ("it", "this", "these", "they", "them", "itself")
        if m.kind != "generic":
            return False
        same = m.cls == t.cls or (t.cls == "grass" and m.head in ("area", "ground"))
        if m.det in ("this", "these", "its", "that") and same:
            return True
        # "the building" / "the house" refer back to it; "the hospital" (a kind of building with
        # its own use) is another object
        return m.det == "the" and same and not [w for w in m.mods if w not in ("very",)] and (
            m.subtype in (None, t.subtype) or (t.subtype is None and m.subtype == "house"))

    def _object_of(self, sp: SentenceParse, r: RelOcc) -> Mention | None:
        """The object mention of a relation phrase, through part / row chains ("at the end of
        X", "in the 3rd row from the west of the parking lot", "the parking lot of X")."""
        k = r.end
        m = mention_at(sp, k)
        if m is not None:
            return m
        toks = sp.toks
        j = k
        while j < len(toks) and j - k < 9 and not toks[j].punct:
            w = toks[j].low
            if w in ("of", "for") and j > k:
                return mention_at(sp, j + 1)
            if j > k and all(t.low in ("both", "either", "the", "a", "an") for t in toks[k:j]):
                m = mention_at(sp, j)
                if m is not None:
                    return m  # "adjoining both the Old Mill and ..."
            if (w in V.DETERMINERS or w in V.PART_NOUNS or w in V.UNIT_WORDS
                    or w in V.ORDINAL_WORDS or w in V.SIDE_WORDS or w in V.EXTREME_WORDS
                    or w in V.FEATURE_NOUNS or w in V.NUMBER_WORDS
                    or w in ("intersection", "junction", "point", "crossing")
                    or w in ("from", "far", "very", "back", "left", "right", "one", "other",
                             "first", "middle", "both") or w[:1].isdigit()):
                j += 1
                continue
            return None
        return None

    def _part_relation(self, sp: SentenceParse, r: RelOcc, obj: Mention) -> str:
        words = [t.low for t in sp.toks[r.end:obj.start]]
        rel = r.relation
        for w in words:
            if w in _PART_REL:
                rel = _PART_REL[w]
        if "side" in words:
            for w in words:
                if w in ("left", "right"):
                    rel = f"{w}_of"
                if w in V.DIRECTIONS:
                    rel = f"{w}_of"
        if "back" in words and "side" in words:
            rel = "behind"
        if rel == "on_top_of" and r.relation != "on_top_of" and "top" in words and (
                obj.cls == "road" or obj.head in ("hill", "rise", "brow")):
            rel = "at_end_of"  # "at the top of Oak Street / Castle Hill": its upper end
        return rel

    def _antecedent(self, sp: SentenceParse) -> Mention | None:
        """What "it" names in "the target is X north of it": the object introduced before the
        target ("there is a fountain"), else the last other object named before it."""
        t = self.s.target
        before: list[tuple[SentenceParse, Mention]] = []
        for q in self.sp:
            for m in q.mentions:
                if q is sp and t is not None and m.start >= t.start:
                    continue
                if m is not t and m.kind in ("generic", "name") and not m.vehicle:
                    before.append((q, m))
            if q is sp:
                break
        introduced = [m for q, m in before if m.start >= 2 and q.toks[m.start - 2].low == "there"
                      or m.start >= 3 and q.toks[m.start - 3].low == "there"]
        if introduced:
            return introduced[-1]
        return before[-1][1] if before else None

    # ------------------------------------------------------------------ anchors -----------------
    def _add(self, f: Found, replace: bool = False) -> None:
        if f.mention.vehicle or (f.second is not None and f.second.vehicle):
            self.s.context.append(f.mention.phrase)
            return
        if replace:  # "in the parking lot in front of it": the stated side wins over "in"
            for i, g in enumerate(self.s.anchors):
                if g.mention is f.mention:
                    self.s.anchors[i] = f
                    return
        self.s.anchors.append(f)

    def _second(self, sp: SentenceParse, m: Mention) -> Mention | None:
        """B of "between A and B" / "the corner of A and B" (A may carry "with ..." words)."""
        toks = sp.toks
        for j in range(m.end, min(len(toks), m.end + 12)):
            if toks[j].low == "and":
                b = mention_at(sp, j + 1)
                return b if b is not None and b.kind != "pronoun" else None
            if toks[j].low in (";", ".", "that", "which") or any(
                    r.start == j and r.relation not in ("with",) for r in sp.relations):
                return None
            if toks[j].low == "," and not (j + 1 < len(toks) and toks[j + 1].low == "and"):
                return None
        return None

    def _sentence_subject(self, si: int, sp: SentenceParse) -> tuple[str, Mention | None]:
        """(kind, subject mention): kind target | other | fronted."""
        if si == self.s.target_sent:
            return "target", self.s.target
        toks = sp.toks
        if not toks:
            return "other", None
        if any(r.start == 0 for r in sp.relations) and toks[0].low not in ("with",):
            low = [t.low for t in toks]
            if "is" in low or "are" in low or "there" in low:
                return "fronted", None
            return "target", None  # a fragment that goes on describing the target
        k = 0
        if toks[0].low == "there" and len(toks) > 1 and toks[1].low in ("is", "are", "'s"):
            k = 2
        m = mention_at(sp, k)
        if m is None and k == 0 and toks[0].low in ("it's", "its"):
            return "target", None
        if m is None:
            return "other", None
        if self.target_ref(m) or (m.kind == "pronoun" and m.head in ("they", "these")):
            return "target", m
        if m.kind == "generic" and m.vehicle and m.det in ("these", "those") or (
                m.kind == "generic" and m.head in ("cars",) and m.det in ("these", "the", "they")
                and self.s.target is not None and self.s.target.vehicle and m.det != "the"):
            return "target", m
        return "other", m

    def _frame_first(self, sp: SentenceParse) -> Mention | None:
        """The first mention of a view-frame opener ("If you're facing X from Y, ...")."""
        if sp.toks and sp.toks[0].low in _FRAME_START:
            end = self._opener_end(sp) or len(sp.toks)
            ms = [m for m in sp.mentions if m.end <= end and not self.target_ref(m)]
            return ms[0] if ms else None
        return None

    def _in_frame(self, sp: SentenceParse, k: int) -> bool:
        toks = sp.toks
        for j in range(k - 1, -1, -1):
            if toks[j].low in (",", ";"):
                return False
            if toks[j].low in _FRAME_START or toks[j].low in ("viewed", "looking"):
                return True
        return False

    def _vehicle_clause(self, sp: SentenceParse, r: RelOcc) -> bool:
        """A relation inside a relative clause of a neighbour car ("the blue car that is parked
        on the curb at ...") describes that car."""
        toks = sp.toks
        for m in reversed(sp.mentions):
            if m.end > r.start or m.kind == "pronoun":
                continue
            between = [t.low for t in toks[m.end:r.start]]
            if "," in between or ";" in between:
                return False
            if m.vehicle and not self.target_ref(m):
                return any(w in ("that", "which", "who") for w in between)
            return False
        return False

    def anchors_of_sentence(self, si: int, sp: SentenceParse) -> None:
        kind, subj = self._sentence_subject(si, sp)
        frame_obj = self._frame_first(sp)
        used: set[int] = set()
        if kind == "other" and subj is not None and subj.vehicle:
            self.s.context.append(" ".join(t.text for t in sp.toks)[:80])
            return
        if kind == "fronted":
            r = sp.relations[0]
            obj = self._object_of(sp, r)
            rest = [t.low for t in sp.toks]
            k = next((j for j in range(r.end, len(rest)) if rest[j] in ("is", "are")), None)
            if obj is not None and self.target_ref(obj) and k is not None:
                x = mention_at(sp, k + 1)
                if x is not None and not self.target_ref(x):
                    rel = V.INVERSE.get(self._part_relation(sp, r, obj), r.relation)
                    self._add(Found(x, norm_relation(rel, x, self.s.target)))
            return
        if kind == "other":
            for r in sp.relations:
                obj = self._object_of(sp, r)
                if obj is not None and self.target_ref(obj) and subj is not None:
                    rel = V.INVERSE.get(self._part_relation(sp, r, obj),
                                        self._part_relation(sp, r, obj))
                    named = self._copula_name(sp, obj)
                    self._add(Found(named or subj, norm_relation(rel, named or subj,
                                                                  self.s.target)))
                    break
            self._bare_sides(sp, set())
            return
        # --- a clause about the target ---------------------------------------------------------
        self.s.target_clauses.append([t.low for t in sp.toks])
        for r in sp.relations:
            if r.relation in ("with", "for") or self._vehicle_clause(sp, r):
                continue
            obj = self._object_of(sp, r)
            if obj is None or obj is self.s.target:
                continue
            if r.relation.startswith("SUP:"):
                ref = self._coref(obj)
                if ref is None and not self.target_ref(obj):
                    self._add(Found(obj, "near"))
                    ref = obj
                self.s.superlative = (r.relation[4:], ref)
                used.add(obj.start)
                continue
            if obj.kind == "pronoun" or self.target_ref(obj):
                if frame_obj is not None and obj.kind == "pronoun" and obj.head == "it":
                    self._add(Found(frame_obj, self._part_relation(sp, r, obj)))
                    continue
                prev = mention_before(sp, r.start)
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
                if prev is not None and not self.target_ref(prev):
                    rel = self._part_relation(sp, r, obj)
                    rel = V.INVERSE.get(rel, rel)
                    named = self._copula_name(sp, obj) if prev.kind == "generic" else None
                    x = named or prev
                    self._add(Found(x, norm_relation(rel, x, self.s.target)), replace=True)
                    used.add(prev.start)
                continue
            route = self._route_direction(sp, r, obj)
            if route is not None:  # "From the cathedral go south until ...": south of it
                self._add(Found(obj, route))
                used.add(obj.start)
                continue
            if r.relation == "from" and obj.kind != "name":
                continue
            if obj.kind == "generic" and self._coref(obj) is not None and obj.det == "the":
                used.add(obj.start)
                continue
            rel = self._part_relation(sp, r, obj)
            nxt_m = mention_at(sp, obj.end)
            if obj.kind == "name" and nxt_m is not None and nxt_m.kind == "generic" and \
                    nxt_m.cls == "parking" and (rel in ("inside", "on", "at", "near") or any(
                        t.low in ("row", "rows", "section") for t in sp.toks[r.end:obj.start])):
                # "in the Custody Suite parking lot", "in the back row of the Tesco car park"
                self._add(Found(obj, "in_parking_of"))
                used.update({obj.start, nxt_m.start})
                continue
            # "the parking lot of X" / "... for X": X's parking
            if obj.cls == "parking" and obj.kind == "generic":
                nxt = sp.toks[obj.end].low if obj.end < len(sp.toks) else ""
                owner = mention_at(sp, obj.end + 1) if nxt in ("of", "for") else None
                if owner is not None and owner.cls != "parking" and not owner.vehicle:
                    self._add(Found(owner, "in_parking_of"))
                    used.update({obj.start, owner.start})
                    continue
            if rel == "across_from" and obj.end + 1 < len(sp.toks) and \
                    sp.toks[obj.end].low == "from":
                y = mention_at(sp, obj.end + 1)
                if y is not None:
                    self._add(Found(y, "across_from", second=obj))
                    used.update({obj.start, y.start})
                    continue
            second = self._second(sp, obj) if rel in ("between", "at_corner_of") else None
            f = Found(obj, norm_relation(rel, obj, self.s.target), weak=self._in_frame(
                sp, r.start), second=second)
            self._add(f)
            used.add(obj.start)
            if second is not None:
                used.add(second.start)
            else:
                for other in self._coordinated(sp, obj):  # "next to X and a tree"
                    self._add(Found(other, norm_relation(rel, other, self.s.target)))
                    used.add(other.start)
        self._bare_sides(sp, used)
        if si == self.s.target_sent:
            self._seen_on_the_way(sp)
        # named mentions stated without a relation: "these cars are on X", "... as the X"
        for m in sp.mentions:
            if m.kind == "name" and m.start not in used and m is not self.s.target and not any(
                    f.mention is m or f.second is m for f in self.s.anchors):
                prev = sp.toks[m.start - 1].low if m.start else ""
                if prev in ("named", "called") and m is not self.s.target_name:
                    continue
                if prev == "," and m.start >= 2 and any(f.mention.end == m.start - 1
                                                        for f in self.s.anchors):
                    continue
                self._add(Found(m, "near", weak=True))

    def _route_direction(self, sp: SentenceParse, r: RelOcc, obj: Mention) -> str | None:
        if r.relation != "from":
            return None
        words = [t.low for t in sp.toks[obj.end:obj.end + 4]]
        if words and words[0] in ("go", "head", "walk", "drive", "fly", "travel", "continue"):
            d = next((w for w in words[1:] if w in V.DIRECTIONS), None)
            return f"{d}_of" if d else "near"
        return None

    def _seen_on_the_way(self, sp: SentenceParse) -> None:
        """"... until you see a long car park beside the river, the target is the red van": the
        place seen before the target is named holds it (a vehicle) or is near it."""
        t = self.s.target
        if t is None:
            return
        for k, tk in enumerate(sp.toks[:t.start]):
            if tk.low not in ("see", "find", "reach", "spot", "notice"):
                continue
            m = mention_at(sp, k + 1)
            if m is None or m.kind != "generic" or m.vehicle or m is t:
                continue
            inside = t.vehicle and m.cls in ("parking", "road", "plaza")
            self._add(Found(m, "inside" if inside else "near"))

    def _coordinated(self, sp: SentenceParse, m: Mention) -> list[Mention]:
        """Mentions joined to m by "and" (past a bare side phrase: "X on one side and Y")."""
        out: list[Mention] = []
        k = m.end
        while k < len(sp.toks):
            side = bare_side_at(sp.toks, k)
            if side is not None:
                k = side[0]
                continue
            if sp.toks[k].low != "and":
                break
            b = mention_at(sp, k + 1)
            if b is None or b.kind == "pronoun" or (b.end < len(sp.toks)
                                                    and sp.toks[b.end].low in ("is", "are")):
                break
            out.append(b)
            k = b.end
        return out

    def _copula_name(self, sp: SentenceParse, after: Mention) -> Mention | None:
        """"The road in front of the building is Regent Street": the subject's name."""
        toks = sp.toks
        for j in range(after.end, len(toks) - 1):
            if toks[j].low in ("is", "are"):
                m = mention_at(sp, j + 1)
                return m if m is not None and m.kind == "name" else None
        return None

    def _bare_sides(self, sp: SentenceParse, used: set[int]) -> None:
        for k in range(len(sp.toks)):
            hit = bare_side_at(sp.toks, k)
            if hit is None or any(r.start == k and self._object_of(sp, r) for r in sp.relations):
                continue
            if k + 1 < len(sp.toks) and sp.toks[k + 1].low in ("its", "their") and \
                    self.s.anchors and hit[1].endswith("_of") and hit[1] not in (
                        "left_of", "right_of"):
                # "next to X, the white cathedral, on its east side": the target is on X's side
                last = next((f for f in reversed(self.s.anchors) if f.mention.named),
                            self.s.anchors[-1])
                self._add(Found(last.mention, hit[1], refine=True))
                continue
            if any(f.mention is mention_before(sp, k) for f in self.s.anchors):
                continue  # "next to X on the left side": qualifies the stated relation
            prev = mention_before(sp, k)
            if prev is None or self.target_ref(prev) or prev.start in used or prev.kind == \
                    "pronoun":
                continue
            rel = V.INVERSE.get(hit[1], hit[1])  # "There is Elm Drive to the left": right_of
            self._add(Found(prev, rel, weak=self._in_frame(sp, k)))
            used.add(prev.start)

    def _coref(self, m: Mention) -> Mention | None:
        """An earlier anchor a definite bare generic refers to ("the building" after "the One
        Stop building")."""
        if m.kind != "generic" or m.det not in ("the", "that") or [
                w for w in m.mods if w not in ("very",)]:
            return None
        for f in self.s.anchors:
            if f.mention.cls == m.cls and f.mention is not m:
                return f.mention
            if m.cls == "parking" and f.relation == "in_parking_of":
                return f.mention  # "the parking lot" after "the parking lot of X"
        return None

    def ordinals(self) -> None:
        for sp in self.sp:
            for o in sp.ordinals:
                anchor = mention_at(sp, o.anchor_tok) if o.anchor_tok is not None else None
                if anchor is None and o.anchor_tok is not None:
                    anchor = next((m for m in sp.mentions if m.start >= o.anchor_tok), None)
                self.s.ordinals.append((o, anchor))

    def _stated_target(self) -> None:
        """"...there is a fountain; the target is the grassy patch north of it": what "the
        target is" names is sought, so the anchors are read against it, not the fountain."""
        t = self.s.target
        for sp in self.sp:
            low = [x.low for x in sp.toks]
            for i in range(len(low) - 3):
                if low[i:i + 3] == ["the", "target", "is"] and low[i + 3] in ("the", "a", "an"):
                    m = mention_at(sp, i + 3)
                    if m is not None and m.kind == "generic" and t is not None and m is not t \
                            and m.cls != t.cls:
                        self.s.target = m
                        return

    def read(self) -> Structure:
        self.find_target()
        self._stated_target()
        t = self.s.target
        if t is not None:
            sp = self.sp[self.s.target_sent]
            end = next((r.start for r in sp.relations if r.start >= t.end and r.relation not in (
                "with",)), len(sp.toks))
            self.s.post_words = [x.low for x in sp.toks[t.end:end]]
        for si, sp in enumerate(self.sp):
            if si < self.s.target_sent:
                continue
            self.anchors_of_sentence(si, sp)
            kind, _subj = self._sentence_subject(si, sp)
            if kind == "target" and si > self.s.target_sent:
                for j, tk in enumerate(sp.toks):
                    if tk.low in ("is", "'s", "it's", "are") and j + 1 < len(sp.toks):
                        m = mention_at(sp, j + 1)
                        if m is not None and m.kind == "generic" and not m.vehicle or (
                                m is not None and m.vehicle and t is not None and t.vehicle):
                            self.s.copula.append(m)
            if kind == "target" and t is not None:
                # apposition: "this is a car in that row, a black car, parked ..."
                for j, tk in enumerate(sp.toks):
                    if tk.low in (",", "'s", "it's") and j + 1 < len(sp.toks) and j > t.end:
                        m = mention_at(sp, j + 1)
                        if m is not None and m.cls == t.cls and m.det in ("a", "an"):
                            self.s.copula.append(m)
        self._with_phrases()
        self.ordinals()
        return self.s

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
            prev = mention_before(sp, k)
            if prev is not None and not self.target_ref(prev) and prev.kind != "pronoun":
                continue
            end = k + 1
            while end < len(toks) and not toks[end].punct and not any(
                    r.start == end and r.relation not in ("with",) for r in sp.relations):
                end += 1
            self.s.with_words.append([t.low for t in toks[k:end]])
