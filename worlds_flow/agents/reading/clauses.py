"""Clauses of a description: whose clause it is (the target's, a neighbour car's, one fronted by
a relation, a verbless note that goes on describing the target, a pick out of a group), which
mentions are the target itself ("it", "this house"), what "it" names before the target, and view
frames ("If you're facing X ..."). What each relation phrase of a clause is to is read on top of
this, in `objects`."""

from __future__ import annotations

import re

from worlds_flow.agents.reading import vocab as V
from worlds_flow.agents.reading.attributes import FINISHES, ROOF_NOUNS, WALL_NOUNS
from worlds_flow.agents.reading.generics import Mention
from worlds_flow.agents.reading.lead_places import places_what_follows
from worlds_flow.agents.reading.other_kinds import a_narrower_noun
from worlds_flow.agents.reading.predicated import adjective_fragment
from worlds_flow.agents.reading.relations import RelOcc
from worlds_flow.agents.reading.sentence import (
    SentenceParse,
    Structure,
    mention_at,
    parse_sentence,
)
from worlds_flow.agents.reading.tokens import Tok
from worlds_flow.agents.reading.words import colour_of, is_modifier_word, known

_VERBS = {"is", "are", "was", "were", "'s", "has", "have", "there", "it", "it's", "its"}
_CLASS_WORDS = {"place", "one", "thing", "structure", "building"}  # nouns of no one class
# Orders to go somewhere or find something: "Go to / Fly over / Find the one closest to X"
_GOING_TO = (["go", "to"], ["fly", "to"], ["fly", "over"], ["head", "to"], ["head", "for"],
             ["get", "to"], ["move", "to"], ["navigate", "to"], ["find"], ["locate"])
# Orders to take one of a group said before ("Take the one nearest to X", "take the larger of
# the two"): a pick, as an order to go there is (not "take the first left")
_TAKING = (["take"], ["want"])
# Orders to be taken somewhere ("Take me to", "bring us to"): the speaker's going there
_TAKEN_BY = {"take", "bring", "get", "lead", "guide", "fly"}


# Participles that place a thing where it stands ("Parked on X", "Standing outside Y")
_PLACING = {"parked", "stood", "standing", "sitting", "sat", "stopped", "waiting", "located",
            "situated", "pulled", "left"}


def _placing_fragment(sp: SentenceParse) -> bool:
    """A verbless sentence opening with a participle of standing ("Parked 10 m past the bump
    on X", "Standing outside the church") says where the object of the sentence before stands,
    as one that opens with the relation does ("On X"); one with a verb of its own ("Parked
    beside it is a van") places another."""
    low = [t.low for t in sp.toks]
    return bool(low) and low[0] in _PLACING and not any(w in _VERBS for w in low[1:]) and \
        any(0 < r.start <= 6 for r in sp.relations)


def as_going(lead: list[str]) -> list[str]:
    """"Take me to the one closest to X", "bring us to the biggest one": an order to be taken
    somewhere is an order to go there, read as "go to ..." (the words after it unchanged)."""
    if lead[:1] and lead[0] in _TAKEN_BY and lead[1:3] in (["me", "to"], ["us", "to"]):
        return ["go", "to", *lead[3:]]
    return lead


def order_end(lead: list[str]) -> int:
    """Length of an order to go to or find something that opens ``lead`` ("go to", "fly to",
    "take me to", "find"); 0 where none does."""
    taken = as_going(lead)
    verb = next((len(v) for v in _GOING_TO if taken[:len(v)] == v), 0)
    return verb + len(lead) - len(taken) if verb else 0


FRAME_START = {"if", "when", "while", "whilst"}
# Participles that open a view frame without "if" ("Looking at X from Y, this is ...")
VIEW_OPENERS = {"looking", "facing", "viewed", "seen", "standing"}
# Words by which the target's sentence gives it things ("a building ..., with a lot of cars")
_HAVING = {"with", "has", "having"}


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


# Words of age and height that describe a "one" as its modifiers do ("the low red-brick one")
_AGE_AND_HEIGHT = {"low", "old", "new", "older", "newer"}


def one_described(lead: list[str]) -> list[str] | None:
    """The modifiers of "the <modifiers> one" (or "a tall one", "the blue ones") when all of them
    describe (size, colour, material, shape, age: "the low red brick one"); None otherwise."""
    if lead[:1] not in (["the"], ["a"], ["an"]):
        return None
    one = next((k for k in range(2, min(6, len(lead))) if lead[k] in ("one", "ones")), None)
    if one is None:
        return None
    mods = lead[1:one]
    ok = all(is_modifier_word(w) and w not in V.ORDINAL_WORDS and w not in V.NUMBER_WORDS
             or w in _AGE_AND_HEIGHT for w in mods)
    return mods if ok else None


def ordinal_fragment(lead: list[str]) -> bool:
    """A sentence opening with a count of rows or cars ("second row from the top, 7th car ...",
    "3rd spot from the right"): it places the target."""
    w = lead[0] if lead else ""
    return len(lead) > 1 and lead[1] in V.UNIT_WORDS and (
        w in V.ORDINAL_WORDS or bool(re.fullmatch(r"\d+(st|nd|rd|th)", w)) or w in (
            "front", "back", "top", "bottom", "rear"))


def _looked_at(toks: list[Tok], k: int) -> bool:
    """The mention at token k is what a viewer looks at or faces ("looking at the X",
    "facing X", "looking towards the X"), not where they stand."""
    j = k - 1
    while j >= 0 and toks[j].low in ("the", "a", "an"):
        j -= 1
    before = [t.low for t in toks[max(0, j - 1):j + 1]]
    return before[-1:] in (["facing"], ["face"]) or (
        before[-1:] in (["at"], ["towards"], ["toward"]) and before[:1] in (
            ["looking"], ["look"], ["facing"], ["staring"], ["see"]))


def _faced_from(toks: list[Tok]) -> bool:
    """"Facing the Woolpack from Kirkgate, the house ...": an opening "Facing X" that says where
    its subject stands is the viewer's ("If you're facing X from Y"), not the target's own
    participle ("Facing the war memorial, the tall tower ..." faces it)."""
    if not toks or toks[0].low != "facing":
        return False
    comma = next((j for j, t in enumerate(toks) if t.low in (",", ";")), None)
    return comma is not None and any(t.low == "from" for t in toks[1:comma])


def _of_them(lead: list[str]) -> bool:
    """A count of the plural target named before: "3 of them", "both of these", "all of
    them"."""
    if len(lead) < 3 or lead[1] != "of" or lead[2] not in ("them", "these", "those"):
        return False
    w = lead[0]
    return w.isdigit() or w in V.NUMBER_WORDS or w in ("both", "all", "several", "many", "some")


def group_opener_end(low: list[str]) -> int:
    """Where the pick starts after an opener that points back to a group said before ("Of
    those three, go to the largest", "Of these, ..."): the token after its comma, else 0."""
    if low[:1] != ["of"] or "," not in low[1:6]:
        return 0
    k = low.index(",")
    words = low[1:k]
    back = {"those", "these", "them", "the", "all", "both"}
    ok = all(w in back or w in V.NUMBER_WORDS or w.isdigit() for w in words) and any(
        w in ("those", "these", "them") or w in V.NUMBER_WORDS or w.isdigit() for w in words)
    return k + 1 if ok else 0


def _goes_to_the_extreme(lead: list[str]) -> bool:
    """"Go to the largest", "fly to the smaller one", "take the larger of the two": an order to
    go to (or take) a superlative with no noun of its own is a pick out of the group said
    before ("go to the largest building" names another object)."""
    verb = next((len(v) for v in (*_GOING_TO, *_TAKING) if lead[:len(v)] == v), 0)
    if not verb or lead[verb:verb + 1] != ["the"] or len(lead) <= verb + 1:
        return False
    w = lead[verb + 1]
    after = lead[verb + 2:verb + 3]
    return (w in V.SUPERLATIVE_WORDS or w in V.COMPARATIVE_WORDS) and (
        not after or after[0] in ("one", "of", ".", "!", ";", ","))


def _goes_to_it(lead: list[str]) -> bool:
    """"Find it, it's north of X", "Go to it: it stands by Y": an order to go to "it" (the
    object said before) opens a clause about the target; what follows places it."""
    verb = next((len(v) for v in _GOING_TO if lead[:len(v)] == v), 0)
    return bool(verb) and lead[verb:verb + 2] in (["it", ","], ["it", ":"], ["it", ";"],
                                                  ["it", "-"], ["it", "."])


class ClauseReader:
    """Per-sentence parses of one normalised text, and what each clause says of whom."""

    def __init__(self, text: str, sents: list[list[Tok]]) -> None:
        self.text = text
        self.sp = [parse_sentence(text, s) for s in sents]
        self.s = Structure(sentences=self.sp)

    def _dashed(self, sp: SentenceParse, i: int) -> bool:
        """A dash stands before token i (dashes set clauses off but are no tokens)."""
        gap = self.text[sp.toks[i - 1].end:sp.toks[i].start]
        return any(d in gap for d in ("-", "–", "—"))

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
        # its own use) is another object, as is a compound of the class noun ("the church hall")
        return m.det == "the" and same and not [w for w in m.mods if w not in ("very",)] and (
            m.subtype in (None, t.subtype) or (t.subtype is None and m.subtype == "house")) and \
            not m.compound_of_another(t) and not a_narrower_noun(m, t)

    def subject_owns_its(self, si: int, sp: SentenceParse) -> bool:
        """"It has vans parked in the yard on its north side": in a later sentence whose
        subject is the target's pronoun, "its" is the target's own, no earlier object's."""
        toks = sp.toks
        return si > self.s.target_sent and bool(toks) and toks[0].low in (
            "it", "they", "it's") and self.s.target is not None

    def _antecedent(self, sp: SentenceParse) -> Mention | None:
        """What "it" names in "the target is X north of it": the object introduced before the
        target ("there is a fountain"), else the last other object named before it."""
        t = self.s.target
        before: list[tuple[SentenceParse, Mention]] = []
        for q in self.sp:
            for m in q.mentions:
                if q is sp and t is not None and m.start >= t.start:
                    continue
                if m is not t and m.kind in ("generic", "name") and not m.vehicle and not (
                        t is not None and m is self.s.target_name and m.end == t.start):
                    before.append((q, m))  # (not the name that leads the target's noun)
            if q is sp:
                break
        introduced = [m for q, m in before if m.start >= 2 and q.toks[m.start - 2].low == "there"
                      or m.start >= 3 and q.toks[m.start - 3].low == "there"
                      or m.start >= 1 and q.toks[m.start - 1].low == "there's"]
        if introduced:
            return introduced[-1]
        return before[-1][1] if before else None

    def _sentence_subject(self, si: int, sp: SentenceParse) -> tuple[str, Mention | None]:
        """(kind, subject mention): kind target | other | fronted."""
        if si == self.s.target_sent:
            return "target", self.s.target
        toks = sp.toks
        if not toks:
            return "other", None
        if si + 1 == self.s.target_sent and places_what_follows(sp):
            return "target", None  # "Right by X. It's a bench": where the target is
        if any(r.start == 0 for r in sp.relations) and toks[0].low not in ("with",):
            low = [t.low for t in toks]
            if "is" in low or "are" in low or "there" in low:
                return "fronted", None
            return "target", None  # a fragment that goes on describing the target
        if si > self.s.target_sent and _placing_fragment(sp):
            return "target", None  # "Blue car. Parked 10 m past the bump on X": where it stands
        picked = [t.low for t in toks]
        picked = as_going(picked[group_opener_end(picked):])
        if self._picks_the_target(picked[:4]) or _goes_to_the_extreme(picked[:6]) or \
                ordinal_fragment(picked[:2]) or _goes_to_it(picked[:4]):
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
        held = m if m is not None or [t.low for t in toks[k:k + 2]] != ["the", "parked"] else \
            mention_at(sp, k + 2)  # "The parked cars are above X"
        if held is not None and self._its_vehicles(held):
            return "target", held  # "..., with cars parked on its ground. The parked cars are"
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
        if len(head) < 2 or not all(is_modifier_word(w) or w in FINISHES for w in head[:-1]):
            return None
        if head[-1] in ROOF_NOUNS or head[-1] in WALL_NOUNS - {"front", "brick", "bricks"}:
            # "Brown roof.", "Grey slate roof.", "White siding.": a surface of the target's,
            # said alone (its colour and finish with it)
            return head if any(colour_of(w) or w in V.ROOF_SHAPE_WORDS for w in head) else None
        return head[:-1] if head[-1] in _CLASS_WORDS else None

    @staticmethod
    def _picks_the_target(lead: list[str]) -> bool:
        """A sentence that picks the sought object out of a group stated before: "The one we
        want is the smallest of them", "We want the largest", "Pick the smaller one"."""
        if lead[:2] == ["the", "one"] or lead[:1] in (["pick"], ["choose"], ["select"]):
            return True
        if lead[:1] in _TAKING and lead[1:3] in (["the", "one"], ["the", "ones"]):
            return True  # "Take the one that is nearest to X" (not "take the first left")
        verb = next((len(v) for v in _GOING_TO if lead[:len(v)] == v), 0)
        if verb and lead[verb:verb + 2] in (["the", "one"], ["the", "ones"]):
            return True  # "Go to the one closest to X": the flight's goal is the pick
        if lead[:1] in (["find"], ["locate"]) and lead[1:2] == ["the"] and lead[2:3] and (
                lead[2] in V.SUPERLATIVE_WORDS or lead[2] in V.COMPARATIVE_WORDS):
            return True  # "Find the smallest of them": a pick out of the group, not a new object
        if one_with_modifiers(lead) is not None:
            return True  # "the school. the big one with the track behind it"
        if lead[:1] == ["the"] and lead[1:2] and (lead[1] in V.SUPERLATIVE_WORDS or lead[1] in
                                                  V.COMPARATIVE_WORDS) and lead[2:3] == ["of"]:
            return True  # "The bigger of the two is the one I mean": a pick out of the group
        if lead[:1] and (lead[0] in V.SUPERLATIVE_WORDS or lead[0] in V.COMPARATIVE_WORDS) and \
                lead[1:3] in (["of", "them"], ["of", "these"], ["of", "those"]):
            return True  # "Smallest of them.": a verbless pick out of the group
        return lead[:1] in (["we"], ["you"], ["i"]) and len(lead) > 1 and lead[1] in (
            "want", "need", "seek", "mean", "are", "'re", "am", "'m") and (
            lead[1] not in ("are", "'re", "am", "'m") or lead[2:3] == ["looking"])

    def _frame_first(self, sp: SentenceParse) -> Mention | None:
        """The first mention of a view-frame opener ("If you're facing X from Y, ...", "Looking
        at X from Y, ..."): what the viewer looks at, so what "it" names after it."""
        if sp.toks and (sp.toks[0].low in FRAME_START or sp.toks[0].low in VIEW_OPENERS):
            end = self._opener_end(sp) or len(sp.toks)
            ms = [m for m in sp.mentions if m.end <= end and not self.target_ref(m)]
            # "standing at X looking at Y": the viewer looks at Y; X is only where they stand
            seen = [m for m in ms if _looked_at(sp.toks, m.start)]
            return (seen or ms)[0] if ms else None
        return None

    def _in_frame(self, sp: SentenceParse, k: int) -> bool:
        """Token k lies in a view frame: after "if / when / while", "viewed", "looking", in
        an opening "Facing X from Y," (`_faced_from`) or "Standing in front of X," (where the
        viewer stands), up to the frame's comma."""
        toks = sp.toks
        if k == 0 and _faced_from(toks):
            return True
        for j in range(k - 1, -1, -1):
            if toks[j].low in (",", ";"):
                return False
            if toks[j].low in FRAME_START or toks[j].low in ("viewed", "looking") or (
                    j == 0 and (_faced_from(toks) or toks[0].low == "standing")):
                return True
        return False

    def _its_vehicles(self, m: Mention) -> bool:
        """m restates the vehicles a target the map holds is said to have ("a large building
        ..., with a fair amount of cars parked on the ground. The parked cars are above X"):
        they stand on it, so where they stand is where it stands."""
        t = self.s.target
        if t is None or t.vehicle or m.kind != "generic" or not m.vehicle or not m.plural:
            return False
        sp = self.sp[self.s.target_sent]
        return any(v.vehicle and v.head == m.head and v.start > t.end and _HAVING & {
            x.low for x in sp.toks[max(v.start - 5, t.end):v.start]} for v in sp.mentions)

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
