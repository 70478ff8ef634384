"""One sentence as the structure sees it: its mentions, relation phrases and ordinals, the
lookups between them, and the class-dependent reading of the weak prepositions."""

from __future__ import annotations

from dataclasses import dataclass, field

from worlds_flow.agents.reading.attributes import names_roof
from worlds_flow.agents.reading.discourse import SET_ASIDE
from worlds_flow.agents.reading.generics import Mention
from worlds_flow.agents.reading.mentions import Chunker
from worlds_flow.agents.reading.modifiers import COMPARATIVE_WORDS
from worlds_flow.agents.reading.ordinals import OrdOcc, find_ordinals
from worlds_flow.agents.reading.relations import RelOcc, find_relations
from worlds_flow.agents.reading.tokens import Tok

_PARTICIPLES = {"parked", "located", "situated", "sitting", "standing", "found", "placed",
                "is", "are", "was", "were", "that", "which", "directly", "right", "just", "also",
                "pulled", "up", "straight", "ahead", "into", "being", "covered", "mostly",
                "accessible"}

# Roads with an inner area a non-vehicle can stand in (a roundabout's island)
_ROAD_AREAS = {"roundabout", "roundabouts"}
# Open ground with no front: "outside the car park" is just beyond its edge, near it
_OPEN_AREAS = {"parking", "park", "grass", "forest", "plaza", "landuse", "water", "waterway",
               "railway", "road"}


def roofless(m: Mention, words: list[str]) -> bool:
    """"the building across the road with a flat grey roof": open ground has no roof, so a
    roof said right after it is the target's, not the ground's."""
    return m.cls in _OPEN_AREAS and names_roof(words)


# "in this part of the City", "this area of town": the part of the map the speaker is in, which is
# the mission's reach; the place after "of" is no anchor of the target
_REGION_NOUNS = {"part", "area", "bit", "section", "quarter", "district", "neighbourhood",
                 "neighborhood"}


def in_the_region_said(toks: list[Tok], m: Mention) -> bool:
    """Is ``m`` the X of "this part of (the) X": the region the mission ranges over, no place
    the target is related to ("Of all the patches of grass in this part of the City ...")."""
    k = m.start - 1
    if k >= 0 and toks[k].low == "the":
        k -= 1
    return k >= 2 and toks[k].low == "of" and toks[k - 1].low in _REGION_NOUNS and \
        toks[k - 2].low in ("this", "these")


# Points the map files under roads: one waits at them, nobody goes along them
ROAD_POINTS = {"bus_stop"}
# Where roads meet or leave one another: what lies "off" one is beside it, not along a street
_JUNCTION_HEADS = {"exit", "junction", "roundabout", "crossroads", "intersection", "interchange"}
# Where ways cross (no area of their own, as a roundabout's island is): "at" one is at a corner
_CROSSINGS = {"crossroads", "junction", "intersection"}


@dataclass
class Found:
    """An anchor as the structure found it (before de-duplication)."""

    mention: Mention
    relation: str
    weak: bool = False  # from a view frame or a bare mention: loses to a stated relation
    refine: bool = False  # "X, on its east side": a second relation to the same anchor
    second: Mention | None = None
    context: bool = False


@dataclass
class SentenceParse:
    toks: list[Tok]
    mentions: list[Mention]
    relations: list[RelOcc]
    ordinals: list[OrdOcc]


@dataclass
class Structure:
    target: Mention | None = None
    target_sent: int = -1
    target_name: Mention | None = None  # "Find the X, a six-storey building", "the park called X"
    anchors: list[Found] = field(default_factory=list)
    context: list[str] = field(default_factory=list)
    superlative: tuple[str, Mention | None] | None = None
    ordinals: list[tuple[OrdOcc, Mention | None]] = field(default_factory=list)
    target_clauses: list[list[str]] = field(default_factory=list)  # words of clauses about it
    copula: list[Mention] = field(default_factory=list)  # "it is a large block", "it's a red car"
    post_words: list[str] = field(default_factory=list)  # what follows the target head
    with_words: list[list[str]] = field(default_factory=list)  # "..., with a grey roof"
    sentences: list[SentenceParse] = field(default_factory=list)
    # the object a later request is set against, and its sentence ("On the corner of A and B
    # there's a tall tower. Find the smaller building right behind it": the tower, sentence 0)
    placed: tuple[int, Mention] | None = None


def parse_sentence(text: str, toks: list[Tok]) -> SentenceParse:
    blocked = {i for i, t in enumerate(toks) if t.cap and i > 0
               and toks[i - 1].low not in {".", "!", "?"} and t.low not in ("in", "on", "at")}
    rels = find_relations(toks, blocked)
    starts = {r.start for r in rels if r.relation not in ("with", "for", "from")}
    spans = {k for r in rels if r.relation not in ("with", "for", "from")
             for k in range(r.start, r.end)}
    mentions = [m for m in Chunker(text, toks, lambda k: k in starts,
                                   lambda k: k in spans).mentions()
                if not in_the_region_said(toks, m)]
    inside = set()
    for m in mentions:
        inside.update(range(m.start, m.end))
    rels = [r for r in rels if r.start not in inside]
    return SentenceParse(toks, mentions, rels, find_ordinals(toks))


def mention_at(sp: SentenceParse, k: int) -> Mention | None:
    """The mention starting at token k (a lower-case article before a name is skipped), seen
    through "the road named X" to the name."""
    m = next((m for m in sp.mentions if m.start == k), None)
    if m is None and k < len(sp.toks) and sp.toks[k].low in ("the", "a", "an"):
        m = next((x for x in sp.mentions if x.start == k + 1 and x.kind == "name"), None)
    if m is not None and m.kind == "generic" and m.end + 1 < len(sp.toks) and \
            sp.toks[m.end].low in ("named", "called"):
        name = next((x for x in sp.mentions if x.start in (m.end + 1, m.end + 2)
                     and x.kind == "name"), None)
        if name is not None:
            if name.cls is None or name.cls == "building" and m.cls != "building":
                name.cls, name.subtype = m.cls, m.subtype
            return name
    return m


def also_called(sp: SentenceParse, m: Mention) -> Mention | None:
    """"the Prince's Palace (Palais Princier)": a name in brackets right after a mention is
    the same object's other name (its own language's, the map's), no object of its own."""
    toks = sp.toks
    k = m.end
    if k + 2 >= len(toks) or toks[k].low != "(":
        return None
    alias = next((x for x in sp.mentions if x.start == k + 1 and x.kind == "name"), None)
    return alias if alias is not None and alias.end < len(toks) and \
        toks[alias.end].low == ")" else None


def mention_before(sp: SentenceParse, k: int) -> Mention | None:
    """The mention ending right before token k, skipping participles ("a black car parked")."""
    j = k
    while j > 0 and sp.toks[j - 1].low in _PARTICIPLES:
        j -= 1
    return next((m for m in reversed(sp.mentions) if m.end == j), None)


def negated(sp: SentenceParse, m: Mention) -> bool:
    """"Not the church itself, the garden beside it", "not a house but the shed", "skip the big
    pitch", "neither of the blue vans": a look-alike the description rules out is never the
    sought object (its words before the head are its own: "Not the Royal Mail van", "not the
    front garden")."""
    k = phrase_start(sp, m)
    if k > 1 and sp.toks[k - 1].low == "of" and sp.toks[k - 2].low in ("neither", "none"):
        return True  # "Neither of the blue vans by the gate; it's the green one"
    return k > 0 and sp.toks[k - 1].low in ("not", "never", *SET_ASIDE)


def types_a_ruled_out(sp: SentenceParse, m: Mention) -> bool:
    """m is a name that types a ruled-out look-alike ("Not the Royal Mail van, the silver one"):
    a word of that van, no place of the target's."""
    return m.kind == "name" and any(
        x.kind == "generic" and x.start == m.end and phrase_start(sp, x) <= m.start and
        negated(sp, x) for x in sp.mentions)


# Words of a noun phrase before its head that are no modifier words: its article and the side
# of its owner it is on ("the front garden", "the back one")
_LEADS = {"the", "a", "an", "that", "this", "front", "back", "rear"}


def phrase_start(sp: SentenceParse, m: Mention) -> int:
    """First token of the noun phrase m heads: back over its article, side words and a name
    that types it ("the Royal Mail van")."""
    k = m.start
    while k > max(0, m.start - 6):
        name = next((x for x in sp.mentions if x.kind == "name" and x.end == k), None)
        if name is not None:
            k = name.start
        elif sp.toks[k - 1].low in _LEADS:
            k -= 1
        else:
            break
    return k


def pointed_back(sents: list[SentenceParse], sp: SentenceParse, m: Mention) -> Mention | None:
    """"... there's a soccer field, ..., please find that field": the mention a demonstrative
    "that/this <noun>" points back to, the last one of its head said before it (of its own
    kind where several are: "that tennis court" after a tennis and a basketball court), not one
    ruled out ("skip the big pitch; the small pitch is the target")."""
    k = next((i for i, q in enumerate(sents) if q is sp), len(sents) - 1)
    seen = [x for q in sents[:k + 1] for x in q.mentions if (q is not sp or x.end <= m.start)
            and x.kind == "generic" and x.head == m.head and x is not m and not negated(q, x)]
    seen = [x for x in seen if m.subtype in (None, x.subtype) and set(m.mods) <= set(x.mods)
            ] or seen
    if not seen and m.head == "one":
        seen = _member_described(sents[:k + 1], sp, m)
    return seen[-1] if seen else None


def _member_described(sents: list[SentenceParse], sp: SentenceParse, m: Mention) -> list[Mention]:
    """"A silver car and a black car are parked by X. The black one is the car": a described
    "one" of a noun's class points back to the member of that class said before with its words
    (its colour, its material), not to another member; none where no member has them all."""
    return [x for q in sents for x in q.mentions if (q is not sp or x.end <= m.start)
            and x.kind == "generic" and x.cls == m.cls and m.cls is not None and m.mods
            and not x.plural and set(m.mods) <= set(x.mods) and not negated(q, x)]


def restated_by_it(sents: list[SentenceParse], si: int, t: Mention) -> Mention | None:
    """"... go past the hospital toward the multi-storey parkade; it is the parking structure
    just north of X": the target stated by "it is the <noun>" restates the object "it" names,
    the last one said before "it" (of the target's class, its subtype not another): that one is
    the target itself, no anchor beside it."""
    sp = sents[si] if 0 <= si < len(sents) else None
    if sp is None or not any(x is t for x in sp.mentions):
        return None  # a target found in another sentence (a vehicle named later)
    j = t.start - (t.start > 0 and sp.toks[t.start - 1].low == "the")  # its article
    if t.det != "the" and j == t.start:
        return None
    lead = [x.low for x in sp.toks[max(0, j - 2):j]]
    if lead == ["it", "is"]:
        k = j - 2
    elif lead[-1:] == ["it's"]:
        k = j - 1
    else:
        return None
    before = [x for x in sp.mentions if x.end <= k]
    if k == 0 and si > 0:
        before = list(sents[si - 1].mentions)
    elif any(not x.punct for x in sp.toks[before[-1].end:k]) if before else True:
        return None  # "it" follows its object only across a clause break ("...; it is")
    m = before[-1] if before else None
    if m is None or m.kind != "generic" or m.cls != t.cls or \
            m.subtype not in (None, t.subtype) and t.subtype is not None:
        return None
    return m


# Targets that stand around an open square, not on its paving.
_BUILT = ("building", "place_of_worship")
# Things that stand on a place (a tree, a statue) or are marked out on its ground (a cricket
# pitch on a common), not areas beside it.
_STANDING = ("tree", "poi", "pitch")


_COMPARED_GAP = 3  # words between "than" and the mention: "than the little X courtyard"
_SIZE_WORDS = {"big", "large", "small", "wide", "long"}  # "as big as X"


# Nouns of a size a mention is measured against ("half the size of X"; not "area": "an area of
# grass" is the target itself)
_SIZE_NOUNS = {"size"}


def restates_ground(m: Mention, t: Mention) -> bool:
    """"The bowling green ..., it's the big green lawn": a noun of the target's class, or of
    the grass a pitch is marked out on, says the target again (its colour is the target's)."""
    return m.cls == t.cls or (m.cls, t.cls) == ("grass", "pitch")


def compared_with(sp: SentenceParse, m: Mention) -> bool:
    """The mention is what the target is compared with ("far smaller than St. Michael", "so much
    bigger than the little X courtyard"): a look-alike set against the target, not a place it
    stands by nor the target itself; so is what its size is stated against ("half the size of
    Nelson Park", "as big as X"). Only the article and describing words of the compared noun
    phrase stand between "than" (or "size of", "as big as") and it."""
    for k in range(m.start - 1, max(-1, m.start - 2 - _COMPARED_GAP), -1):
        t = sp.toks[k]
        if t.low == "than" or t.low in ("of", "as") and k and sp.toks[k - 1].low in _SIZE_NOUNS:
            return True  # "well under half the size of X", "the same size as X"
        if t.low == "as" and k >= 2 and sp.toks[k - 1].low in _SIZE_WORDS and \
                sp.toks[k - 2].low == "as":
            return True  # "as big as X"
        if t.punct or not t.low.isalpha() or any(r.start <= k < r.end for r in sp.relations):
            return False
    return False


def compared_extreme(sp: SentenceParse, t: Mention) -> str | None:
    """"a bit smaller than the congress centre car park that it touches", "much bigger than the
    little X courtyard": the target is set against a look-alike of its own class, so of the
    candidates that meet every stated fact it is the smaller (larger) one; the superlative kind
    of the comparative, else None (a thing of another class says nothing of the target's set)."""
    for m in sp.mentions:
        if m is t or m.kind != "generic" or m.cls is None or m.cls != t.cls or \
                not compared_with(sp, m) or _restates_a_name(sp, m):
            continue
        k = next((k for k in range(m.start - 1, -1, -1) if sp.toks[k].low == "than"), 0)
        kind = COMPARATIVE_WORDS.get(sp.toks[k - 1].low) if k else None
        if kind in ("largest", "smallest"):
            return kind
    return None


def _restates_a_name(sp: SentenceParse, m: Mention) -> bool:
    """"left of Penwortham Hotel, ... more small than hotel": a bare noun that is the head of
    a name said before it is that one named object (a yardstick), no set of look-alikes."""
    return not m.mods and any(n.kind == "name" and n.end <= m.start and
                              n.phrase.lower().split()[-1] == m.head for n in sp.mentions)


def norm_relation(rel: str, m: Mention, target: Mention | None, words: str = "") -> str:
    """Class-dependent readings of the weak prepositions (on / at / in / off / from).

    ``words``: the relation phrase as written, where it decides: "on the left side of X Road"
    is on its kerb (along it), but "to the left of the path" places the target beside it."""
    cls = m.cls
    vehicle_target = target is not None and target.vehicle
    if rel == "in_front_of" and words.split()[:1] == ["outside"] and cls in _OPEN_AREAS:
        return "near"
    if cls == "road" and rel in ("left_of", "right_of") and words.split()[:1] == ["to"]:
        return rel
    if cls == "road" and rel == "inside" and m.head in _ROAD_AREAS and not vehicle_target:
        return "inside"  # "a kiosk in the middle of the roundabout": on its island
    if cls == "road" and m.kind == "generic" and m.head in _JUNCTION_HEADS and \
            words == "off":
        return "next_to"  # "right off the interstate exit": beside the exit
    if cls == "road" and m.kind == "generic" and m.head in _CROSSINGS and rel in ("on", "at"):
        return "at_corner_of"  # "the cottage at the crossroads": on a corner of the meeting ways
    if cls == "road" and m.subtype in ROAD_POINTS and rel in ("on", "at", "inside", "along"):
        return "near"  # "waiting at the bus stop": beside the stop, not along a road
    if cls == "road" and rel in ("on", "at", "inside", "along", "left_of", "right_of",
                                 "on_side_of"):
        return "along"  # "on the side of Kiln Road": by the kerb, not on a wall
    if words == "around" and rel == "near" and cls in ("plaza", "park", "grass") and \
            target is not None and target.cls in _BUILT:
        return "next_to"  # "the buildings around the square" ring it: they border it
    if rel in ("on", "at") and cls == "plaza" and target is not None and \
            target.cls in _BUILT:
        return "next_to"  # "the office block on New Square": it fronts the square, not in it
    if rel == "on":
        if cls == "parking":
            return "inside"
        if cls == "building" and vehicle_target:
            return "on_top_of"
        # "on the industrial estate", "on the farm": within the land it names
        if cls in ("grass", "park", "plaza", "landuse"):
            return "inside"
        if cls is None and m.named and target is not None and target.cls in _STANDING:
            # "the tree on the Miradouro X", "a statue on the Y Esplanade": a name the words
            # give no class is a place such a thing stands on (a terrace, a pier, a square);
            # inside a street or a point it is still only a distance
            # (`geometry._inside_no_area`). An area "on" it ("the car park right on the Cais
            # X") lies along it, not in it: near.
            return "inside"
        return "near"
    if rel == "at":
        return "inside" if cls in ("parking", "park", "plaza", "grass") else "near"
    if rel == "along" and words in ("up", "down") and m.named:
        return "along"  # "come up Moss Bank", "walking down Moss Side": a name one goes up is a way
    if rel == "along" and cls not in ("road", "waterway", "railway", "grass"):
        return "near"
    if rel in ("from", "for"):
        return "near"
    return rel
