"""Clauses of a description: whose clause it is (the target's, a neighbour car's, one fronted by
a relation), the object of a relation phrase through part and row chains ("at the end of X"), the
relation a part word implies, coordination ("X and Y"), view frames and route directions."""

from __future__ import annotations

import re

from worlds_flow.agents.reading import vocab as V
from worlds_flow.agents.reading.attributes import adjective_fragment
from worlds_flow.agents.reading.generics import Mention
from worlds_flow.agents.reading.relations import RelOcc, bare_side_at
from worlds_flow.agents.reading.sentence import (
    SentenceParse,
    Structure,
    mention_at,
    parse_sentence,
)
from worlds_flow.agents.reading.tokens import Tok
from worlds_flow.agents.reading.words import (
    colour_of,
    extent_verb,
    is_modifier_word,
    known,
    name_head,
)

# A house's own ground ("in the back garden of my house"): on the way to the house, whose side
# the part word before it says (behind it)
_YARDS = {"garden", "gardens", "yard", "yards"}
_VERBS = {"is", "are", "was", "were", "'s", "has", "have", "there", "it", "it's", "its"}
_CLASS_WORDS = {"place", "one", "thing", "structure", "building"}  # nouns of no one class
# Classes whose objects bear a dedication or title after "of" (churches, schools, halls).
_DEDICATED = ("place_of_worship", "school", "building")
FRAME_START = {"if", "when", "while", "whilst"}
# Participles that open a view frame without "if" ("Looking at X from Y, this is ...")
VIEW_OPENERS = {"looking", "facing", "viewed", "seen", "standing"}


def dedication(sp: SentenceParse, m: Mention) -> Mention | None:
    """The name of "the church of Saint Andrew", "the chapel of St Anne": a dedication or
    title after a definite noun that proper names end in is the name of that very object, so
    the name (with the noun's class) is the one object meant; None when ``m`` bears none. "the
    gym of Ashby School", whose name says another class, keeps both (`AnchorReader._owner_of`)."""
    k = m.end
    if m.kind != "generic" or m.det != "the" or m.part or m.plural or \
            m.cls not in _DEDICATED or name_head(m.head) is None or k + 1 >= len(sp.toks) \
            or sp.toks[k].low != "of":
        return None
    y = mention_at(sp, k + 1)
    return y if y is not None and y.kind == "name" and y.cls in (None, m.cls) else None
_JUNCTION_NOUNS = {"corner", "junction", "intersection", "crossroads"}
_MEASURE_NOUNS = {"footprint", "size", "area", "height", "length", "width", "shape"}
# The levels of a building ("on the top deck of the car park", "the third floor of X"): a part
_LEVELS = {"deck", "decks", "level", "floor", "storey"}
# The rows of an area ("in the front row of the car park"): the word before says which row, and
# every row lies inside the area
_ROWS = {"row", "rows", "line", "lines", "column", "columns", "aisle", "lane"}
_PART_REL = {"end": "at_end_of", "corner": "at_corner_of", "front": "in_front_of",
             "back": "behind", "rear": "behind", "top": "on_top_of", "roof": "on_top_of",
             "rooftop": "on_top_of",
             "driveway": "next_to", "middle": "inside", "center": "inside", "centre": "inside",
             "intersection": "at_corner_of", "junction": "at_corner_of"}


def one_with_modifiers(lead: list[str]) -> list[str] | None:
    """The modifiers of a leading "the big one" / "the red one": a pick of the target by its
    attributes (None if the sentence does not open so)."""
    if lead[:1] != ["the"] or "one" not in lead[2:4]:
        return None
    mods = lead[1:lead.index("one")]
    ok = all(w in V.SIZE_WORDS or colour_of(w) is not None or w in V.COMPARATIVE_WORDS
             or w in V.SUPERLATIVE_WORDS or w in V.SHAPE_WORDS or w in V.MATERIAL_WORDS
             for w in mods)  # "the red brick one"
    return mods if ok else None


def ordinal_fragment(lead: list[str]) -> bool:
    """A sentence opening with a count of rows or cars ("second row from the top, 7th car ...",
    "3rd spot from the right"): it places the target."""
    w = lead[0] if lead else ""
    return len(lead) > 1 and lead[1] in V.UNIT_WORDS and (
        w in V.ORDINAL_WORDS or bool(re.fullmatch(r"\d+(st|nd|rd|th)", w)) or w in (
            "front", "back", "top", "bottom", "rear"))


def _of_them(lead: list[str]) -> bool:
    """A count of the plural target named before: "3 of them", "both of these", "all of
    them"."""
    if len(lead) < 3 or lead[1] != "of" or lead[2] not in ("them", "these", "those"):
        return False
    w = lead[0]
    return w.isdigit() or w in V.NUMBER_WORDS or w in ("both", "all", "several", "many", "some")


def _side_phrase_end(sp: SentenceParse, k: int) -> int:
    """The end of "on one side" / "on the one side" / "to one side" at token k (k if none):
    the side A lies on, no relation of its own."""
    low = [t.low for t in sp.toks[k:k + 4]]
    for n, words in ((3, ["on", "one", "side"]), (4, ["on", "the", "one", "side"]),
                     (3, ["to", "one", "side"])):
        if low[:n] == words:
            return k + n
    return k


class ClauseReader:
    """Per-sentence parses of one normalised text, and what each clause says of whom."""

    def __init__(self, text: str, sents: list[list[Tok]]) -> None:
        self.text = text
        self.sp = [parse_sentence(text, s) for s in sents]
        self.s = Structure(sentences=self.sp)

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
        toks = sp.toks
        if m is not None and m.kind == "generic" and m.head in _JUNCTION_NOUNS and \
                m.end < len(toks) and toks[m.end].low in ("where", "with", "of"):
            # "at the junction where A crosses B", "closest to the junction with A": A
            return mention_at(sp, m.end + 1) or m
        if m is not None:
            return self._dedicated(sp, self._appositive_name(sp, self._past_street(sp, m)))
        named = self._name_by_its_head(sp, k)
        if named is not None:
            return named
        j = k
        while j < len(toks) and j - k < 9 and not toks[j].punct:
            w = toks[j].low
            if w in ("of", "for") and j > k:
                if [t.low for t in toks[k:j]] in (["that"], ["those"]) and r.start > 0 and \
                        toks[r.start - 1].low in _MEASURE_NOUNS:
                    # "a footprint close to that of a pitch": a comparison of sizes ("that" is
                    # the footprint); the pitch is no place the target is near.
                    return None
                y = mention_at(sp, j + 1)
                return y if y is None else self._past_street(sp, y)
            if w == "where" and any(t.low in _JUNCTION_NOUNS for t in toks[k:j]):
                return mention_at(sp, j + 1)  # "on the corner where A meets B": A (and B)
            if j > k and all(t.low in ("both", "either", "the", "a", "an") for t in toks[k:j]):
                m = mention_at(sp, j)
                if m is not None:
                    return m  # "adjoining both the Old Mill and ..."
            if (w in V.DETERMINERS or w in V.PART_NOUNS or w in V.UNIT_WORDS or w in _LEVELS
                    or w in V.ORDINAL_WORDS or w in V.SIDE_WORDS or w in V.EXTREME_WORDS
                    or w in V.DIRECTIONS
                    or w in V.FEATURE_NOUNS or w in V.NUMBER_WORDS or w in _YARDS
                    or w in ("intersection", "junction", "point", "crossing", "bank", "banks")
                    or w in ("from", "far", "very", "back", "left", "right", "one", "other",
                             "first", "middle", "both") or w[:1].isdigit()):
                j += 1
                continue
            return None
        return None

    def _name_by_its_head(self, sp: SentenceParse, k: int) -> Mention | None:
        """"look for Plaisterers' Hall; the target is the garden just south of the hall": a
        definite "the <word>" that is no object noun, where a name said before ends in that
        word, is that name (the last one so named)."""
        toks = sp.toks
        if k + 1 >= len(toks) or toks[k].low not in ("the", "that") or toks[k + 1].punct or (
                k + 2 < len(toks) and not toks[k + 2].punct):
            return None
        head = toks[k + 1].low
        named = [x for q in self.sp for x in q.mentions if x.kind == "name" and x.head == head
                 and len(x.phrase.split()) > 1 and (q is not sp or x.end <= k)]
        return named[-1] if named else None

    @staticmethod
    def street_before(sp: SentenceParse, m: Mention) -> Mention | None:
        """The street whose name stands before a generic noun as its modifier ("the Canterbury
        Road warehouses", "the High Street shops"): the objects are on that street."""
        if m.kind != "generic" or m.vehicle or m.cls in ("parking", "road"):
            return None
        return next((x for x in sp.mentions if x.end == m.start and x.kind == "name"
                     and x.cls == "road"), None)

    def _past_street(self, sp: SentenceParse, m: Mention) -> Mention:
        """The object of "behind the Canterbury Road warehouses" is the warehouses."""
        if m.kind != "name" or m.cls != "road":
            return m
        nxt = next((x for x in sp.mentions if x.start == m.end), None)
        return nxt if nxt is not None and self.street_before(sp, nxt) is m else m

    @staticmethod
    def _appositive_name(sp: SentenceParse, m: Mention) -> Mention:
        """The name of "south of the church St Olaf", "by the square Torget": a name set right
        after a definite class noun names that very object, so the name (with the noun's class)
        is the relation's object; the bare noun is no reference back to the target, however
        alike their classes ("the small plaza north of the square Torget")."""
        if m.kind != "generic" or m.det != "the" or m.part or m.plural or m.vehicle:
            return m
        y = mention_at(sp, m.end)
        if y is None or y.kind != "name" or y.start != m.end or y.cls not in (None, m.cls):
            return m
        if y.cls is None:
            y.cls, y.subtype = m.cls, m.subtype
        return y

    @staticmethod
    def _dedicated(sp: SentenceParse, m: Mention) -> Mention:
        """The name of "the church of Saint Andrew" stands for the church (`dedication`)."""
        y = dedication(sp, m)
        if y is None:
            return m
        if y.cls is None:
            y.cls, y.subtype = m.cls, m.subtype
        return y

    @staticmethod
    def possessive_part_end(sp: SentenceParse, r: RelOcc) -> int | None:
        """Where the part words of "along its east edge" / "on their north side" end, when the
        relation's object is a part of "its" / "their" with no "of" after it."""
        toks = sp.toks
        k = r.end
        if k >= len(toks) or toks[k].low not in ("its", "their"):
            return None
        j = k + 1
        while j < len(toks) and (toks[j].low in V.PART_NOUNS or toks[j].low in V.DIRECTIONS
                                 or toks[j].low in ("far", "near", "other")):
            j += 1
        if j == k + 1 or j < len(toks) and not toks[j].punct:
            return None
        return j

    def subject_owns_its(self, si: int, sp: SentenceParse) -> bool:
        """"It has vans parked in the yard on its north side": in a later sentence whose
        subject is the target's pronoun, "its" is the target's own, no earlier object's."""
        toks = sp.toks
        return si > self.s.target_sent and bool(toks) and toks[0].low in (
            "it", "they", "it's") and self.s.target is not None

    def _possessed_part(self, sp: SentenceParse, r: RelOcc) -> tuple[Mention, int] | None:
        """"the tree line along its east edge": a relation to a part of "its" with no "of" is
        to the object "its" names (the one introduced before the target), and where the part
        words end."""
        j = self.possessive_part_end(sp, r)
        if j is None:
            return None
        ante = self._antecedent(sp)
        return None if ante is None or self.target_ref(ante) else (ante, j)

    def _part_relation(self, sp: SentenceParse, r: RelOcc, obj: Mention,
                       end: int | None = None) -> str:
        words = [t.low for t in sp.toks[r.end:obj.start if end is None else end]]
        rel = r.relation
        if rel == "between":
            return rel  # "between the back of A and B": between A and B, whichever side
        # "in the north corner of the park": a corner of one area, inside it (a corner of two
        # streets, "in the corner of A and B", is their junction)
        area_corner = rel == "inside" and obj.cls != "road" and [
            t.low for t in sp.toks[obj.end:obj.end + 1]] != ["and"]
        for i, w in enumerate(words):
            if w in _PART_REL and not (w == "corner" and area_corner) and \
                    words[i + 1:i + 2] not in ([x] for x in _ROWS):
                rel = _PART_REL[w]
        if "side" in words and not (rel == "attached_to" and r.end < obj.start and
                                    sp.toks[r.end].low == "the"):
            for w in words:
                if w in ("left", "right"):
                    rel = f"{w}_of"
                if w in V.DIRECTIONS:
                    rel = f"{w}_of"
        if "back" in words and "side" in words:
            rel = "behind"
        if ("edge" in words or "border" in words) and self.s.target is not None and \
                not self.s.target.vehicle and rel in ("on", "at", "near", "along", "inside"):
            rel = "next_to"  # "a building on the edge of the square" borders it
        if rel == "on_top_of" and r.relation != "on_top_of" and "top" in words and (
                obj.cls == "road" or obj.head in ("hill", "rise", "brow") or
                obj.kind == "name" and obj.cls is None):
            rel = "at_end_of"  # "at the top of Oak Street / Castle Hill / Northgate": its end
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
                      or m.start >= 3 and q.toks[m.start - 3].low == "there"
                      or m.start >= 1 and q.toks[m.start - 1].low == "there's"]
        if introduced:
            return introduced[-1]
        return before[-1][1] if before else None

    def _second(self, sp: SentenceParse, m: Mention) -> Mention | None:
        """B of "between A and B" / "the corner of A and B" (A may carry "with ..." words)."""
        toks = sp.toks
        side = _side_phrase_end(sp, m.end)  # "between A on one side and B on the other"
        for j in range(side, min(len(toks), side + 12)):
            if toks[j].low == "and" or toks[j].low in V.JUNCTION_VERBS and j == m.end:
                b = mention_at(sp, j + 1)
                return b if b is not None and b.kind != "pronoun" else None
            if toks[j].low in (";", ".", "that", "which") or any(
                    r.start == j and r.relation not in ("with",) for r in sp.relations):
                return None
            if toks[j].low == "," and not (j + 1 < len(toks) and toks[j + 1].low == "and"):
                return None
        return None

    def _span_end(self, sp: SentenceParse, r: RelOcc, obj: Mention) -> Mention | None:
        """B of "(a path that runs / goes) from A to B": a way stated from A to B lies between
        them. Only after a verb of going or extent, and never when B is the target ("fly from
        the church to the red car" is a route to it)."""
        toks = sp.toks
        if r.words != "from" or obj.end + 1 >= len(toks) or toks[obj.end].low != "to" or \
                not any(extent_verb(t.low) for t in toks[max(0, r.start - 6):r.start]):
            return None
        b = mention_at(sp, obj.end + 1)
        if b is None or b.kind == "pronoun" or b.vehicle or self.target_ref(b):
            return None
        return b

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
        if self._picks_the_target([t.low for t in toks[:4]]) or ordinal_fragment(
                [t.low for t in toks[:2]]):
            return "target", None
        lead = [t.low for t in toks[:3]]
        labelled = toks[0].low in V.LOCATION_LABELS | V.ATTRIBUTE_LABELS and lead[1:2] == [":"]
        if labelled or lead[:2] == ["target", "is"] or lead == ["the", "target", "is"]:
            # "Location: 3rd spot ...", "Colour: blue.", "Target is the lot on ..."
            return "target", None
        k = 0
        if toks[0].low == "there" and len(toks) > 1 and toks[1].low in ("is", "are", "'s"):
            k = 2
        m = mention_at(sp, k)
        if m is None and k == 0 and toks[0].low in ("it's", "its"):
            return "target", None
        low = [t.low for t in toks]
        if m is None and _of_them(low[k:k + 4]):
            return "target", None  # "There are 3 of them, green, ...", "Both of them are ..."
        if k == 0 and self._roof_said(low, m):
            return "target", None  # "The roof is red.", "Roof is flat.", "Building roof is flat"
        if m is None and k == 0 and adjective_fragment(low):
            return "target", None  # "Long and narrow, mostly lawn."
        if k == 0 and self.describing_fragment(low, m) is not None:
            return "target", None  # "Small stone place, slate roof.", "Two storeys under ..."
        if m is None:
            return "other", None
        if self.target_ref(m) or (m.kind == "pronoun" and m.head in ("they", "these")):
            return "target", m
        if m.kind == "generic" and m.vehicle and m.det in ("these", "those") or (
                m.kind == "generic" and m.head in ("cars",) and m.det in ("these", "the", "they")
                and self.s.target is not None and self.s.target.vehicle and m.det != "the"):
            return "target", m
        return "other", m

    def _roof_said(self, low: list[str], m: Mention | None) -> bool:
        """A sentence predicating the roof: "The roof is red.", "Roof is flat." and, in a terse
        note, "Building roof is flat" (the target's class noun before it)."""
        t = self.s.target
        k = 1 if low[:1] == ["the"] else 0
        if t is not None and m is not None and m.start == k and m.kind == "generic" and \
                m.cls == t.cls and not m.mods and m.part in ("roof", "roofs"):
            return low[m.end:m.end + 1] in (["is"], ["are"])  # "Building roof is ..."
        return len(low) > k + 1 and low[k] in ("roof", "roofs") and low[k + 1] in ("is", "are")

    def describing_fragment(self, low: list[str], m: Mention | None) -> list[str] | None:
        """A verbless sentence after the target's that describes it: a storey count ("Two
        storeys under a red roof."), or modifiers before a bare noun of its class or a noun of
        no class ("Small stone place, slate roof.", "Brick building, flat roof."). Returns the
        modifiers of its opening noun (none for a storey count); None if it is no such one."""
        t = self.s.target
        if t is None or not low:
            return None
        end = next((k for k, w in enumerate(low) if w in (",", ".", ";", "!", "?")), len(low))
        head = low[:end]
        if any(w in _VERBS for w in head):
            return None
        if len(head) >= 2 and (head[0] in V.NUMBER_WORDS or head[0].isdigit()) and \
                head[1] in V.LEVEL_WORDS:
            return []
        if m is not None and m.start == 0 and m.kind == "generic":
            # "Brick building, flat roof.", and in a typed note the noun then where it is:
            # "black bmw on Elm Road" (a participle after it, "Black car parked on its left",
            # is a neighbour's clause)
            nxt = low[m.end] if m.end < end else ""
            ok = m.det is None and m.cls == t.cls and any(is_modifier_word(w) for w in m.mods) \
                and all(is_modifier_word(w) or not known(w) for w in m.mods) and \
                not nxt.endswith(("ed", "ing"))  # (a model's name is no word: "red transit van")
            return m.mods if ok else None
        if len(head) < 2 or not all(is_modifier_word(w) for w in head[:-1]):
            return None
        return head[:-1] if head[-1] in _CLASS_WORDS else None

    @staticmethod
    def _picks_the_target(lead: list[str]) -> bool:
        """A sentence that picks the sought object out of a group stated before: "The one we
        want is the smallest of them", "We want the largest", "Pick the smaller one"."""
        if lead[:2] == ["the", "one"] or lead[:1] in (["pick"], ["choose"], ["select"]):
            return True
        if lead[:1] in (["take"], ["want"]) and lead[1:3] in (["the", "one"], ["the", "ones"]):
            return True  # "Take the one that is nearest to X" (not "take the first left")
        if lead[:1] in (["find"], ["locate"]) and lead[1:2] == ["the"] and lead[2:3] and (
                lead[2] in V.SUPERLATIVE_WORDS or lead[2] in V.COMPARATIVE_WORDS):
            return True  # "Find the smallest of them": a pick out of the group, not a new object
        if one_with_modifiers(lead) is not None:
            return True  # "the school. the big one with the track behind it"
        return lead[:1] in (["we"], ["you"], ["i"]) and len(lead) > 1 and lead[1] in (
            "want", "need", "seek", "mean", "are", "'re", "am", "'m") and (
            lead[1] not in ("are", "'re", "am", "'m") or lead[2:3] == ["looking"])

    def _frame_first(self, sp: SentenceParse) -> Mention | None:
        """The first mention of a view-frame opener ("If you're facing X from Y, ...", "Looking
        at X from Y, ..."): what the viewer looks at, so what "it" names after it."""
        if sp.toks and (sp.toks[0].low in FRAME_START or sp.toks[0].low in VIEW_OPENERS):
            end = self._opener_end(sp) or len(sp.toks)
            ms = [m for m in sp.mentions if m.end <= end and not self.target_ref(m)]
            return ms[0] if ms else None
        return None

    def _in_frame(self, sp: SentenceParse, k: int) -> bool:
        toks = sp.toks
        for j in range(k - 1, -1, -1):
            if toks[j].low in (",", ";"):
                return False
            if toks[j].low in FRAME_START or toks[j].low in ("viewed", "looking"):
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

    def _route_direction(self, sp: SentenceParse, r: RelOcc, obj: Mention) -> str | None:
        if r.relation != "from":
            return None
        words = [t.low for t in sp.toks[obj.end:obj.end + 4]]
        if words and words[0] in ("go", "head", "walk", "drive", "fly", "travel", "continue"):
            d = next((w for w in words[1:] if w in V.DIRECTIONS), None)
            return f"{d}_of" if d else "near"
        return None

    def _coordinated(self, sp: SentenceParse, m: Mention) -> list[Mention]:
        """Mentions joined to m by "and" (past a bare side phrase: "X on one side and Y")."""
        out: list[Mention] = []
        k = m.end
        while k < len(sp.toks):
            side = bare_side_at(sp.toks, k)
            if side is not None:
                k = side[0]
                continue
            if sp.toks[k].low == "," and self._listed(sp, k, m):
                out.append(b := mention_at(sp, k + 1))  # "Elm St, Oak St and 3rd Avenue"
                k = b.end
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

    @staticmethod
    def _listed(sp: SentenceParse, k: int, m: Mention) -> bool:
        """The comma at k joins a list that ends in "and X": names of m's class ("bounded by
        Elm St, Oak St and 3rd Avenue") or things each with an article ("a pond, a cafe and a
        playground"); a comma before a new clause does not."""
        while k < len(sp.toks) and sp.toks[k].low in (",", "and"):
            b = mention_at(sp, k + 1)
            names = b is not None and b.kind == "name" and m.named and b.cls == m.cls
            # "there is a pond, a cafe and a playground": objects each with an article
            things = b is not None and b.kind == "generic" and not m.named and b.det is not None \
                and m.det is not None and not b.vehicle
            if not (names or things):
                return False
            if sp.toks[k].low == "and":
                return True
            k = b.end
        return False

    def _copula_name(self, sp: SentenceParse, after: Mention) -> Mention | None:
        """"The road in front of the building is Regent Street": the subject's name."""
        toks = sp.toks
        for j in range(after.end, len(toks) - 1):
            if toks[j].low in ("is", "are"):
                m = mention_at(sp, j + 1)
                return m if m is not None and m.kind == "name" else None
        return None
