"""Relation phrases (how the target stands to an anchor) and superlatives.

`find_relations` marks every relation phrase of a sentence, longest first; each names a relation
of `records.RELATIONS`, or a superlative ("closest to" -> SUP closest_to). A relation phrase with
no object after it ("to the left", "on the side") is *bare*: it says where the mention BEFORE it
stands to the target ("There is Holford Drive to the left", "with Z on the left").
Counts and positions ("10th from the right in the 10th row") are `ordinals.find_ordinals`'.
"""

from __future__ import annotations

from dataclasses import dataclass

from worlds_flow.agents.reading import vocab as V
from worlds_flow.agents.reading.clock_faces import clock_direction
from worlds_flow.agents.reading.reach import within_distance
from worlds_flow.agents.reading.regional_relations import REGIONAL_RELATION_PHRASES
from worlds_flow.agents.reading.relation_verbs import (
    BEFORE_OR_PAST,
    CLAUSE_OPENINGS,
    FOLLOWING,
    PART_WAY,
    arriving,
    comes_out,
    request_particle,
    speaker_is,
    viewer_goes,
)
from worlds_flow.agents.reading.tokens import Tok
from worlds_flow.agents.reading.words import (
    extent_verb,
    gaze_verb,
    known,
    name_head,
    object_word,
    route_verb,
)

_D = V.DIRECTIONS


def _dir_phrases() -> list[tuple[str, str]]:
    out = []
    for d in _D:
        for ern in ("", "ern"):
            for pre in ("on the", "at the", "to the", "the", "on", "in the", ""):
                # (nothing before it: "West side of X, a yellow car ...", `_OPENING_ONLY`)
                out.append((f"{pre} {d}{ern} side of".lstrip(), f"{d}_of"))
        out += [(f"to the {d} of", f"{d}_of"), (f"{d} of", f"{d}_of"),
                (f"on the {d} of", f"{d}_of")]
    return out


# A compass side with nothing before it places the target only where it opens the sentence
# ("West side of Harcastle Lane, a yellow car"); inside one it ends a phrase that began before
# it ("a bigger garden on the other, east side of the museum": the look-alike's side).
_OPENING_ONLY = frozenset((f"{d}{ern}", "side", "of") for d in _D for ern in ("", "ern"))

_SIDES = [(f"{pre} {side}{s} of", rel) for side, rel in (("left", "left_of"),
                                                         ("right", "right_of"))
          for pre in ("to the", "on the", "at the", "to", "on", "at the very", "off to the")
          for s in (" side", "", " hand side", "-hand side")]

# (phrase, relation). "SUP:" = a superlative; "PART" phrases are handled by the structure.
RELATION_PHRASES: tuple[tuple[str, str], ...] = (
    *_dir_phrases(), *_SIDES, *REGIONAL_RELATION_PHRASES,
    ("left of", "left_of"), ("right of", "right_of"),
    ("across the street from", "across_from"), ("across the road from", "across_from"),
    ("across the intersection with", "across_from"),
    ("across the intersection from", "across_from"),
    ("on the far side of", "across_from"), ("on the other side of", "across_from"),
    ("on the opposite side of", "across_from"),
    # "parked ... on the same side of X (as Y)": on X's kerb by Y, along it (beside a place
    # that is no way: near it)
    ("on the same side of", "along"),
    # the American "kitty-corner from X": diagonally across the crossing from it
    *((f"{w}{sep}corner {p}", "across_from") for w in ("kitty", "catty", "cater")
      for sep in ("-", " ") for p in ("from", "to")),
    ("across from", "across_from"), ("opposite of", "across_from"), ("opposite to", "across_from"),
    ("opposite", "across_from"), ("across", "across_from"),
    ("at the intersection of", "at_corner_of"), ("at the intersection with", "at_corner_of"),
    ("at the junction of", "at_corner_of"), ("at the junction with", "at_corner_of"),
    ("close to the intersection of", "at_corner_of"), ("near the intersection of", "at_corner_of"),
    ("at the corner of", "at_corner_of"), ("on the corner of", "at_corner_of"),
    ("to the corner of", "at_corner_of"),
    ("at the very end of", "at_end_of"), ("at the end of", "at_end_of"),
    ("on the end of", "at_end_of"), ("touching the end of", "at_end_of"),
    ("to the end of", "at_end_of"), ("to the very end of", "at_end_of"),
    ("in the loading area of", "in_parking_of"), ("in the loading bay of", "in_parking_of"),
    ("in the loading yard of", "in_parking_of"), ("in the service yard of", "in_parking_of"),
    ("in the delivery area of", "in_parking_of"),
    # a house's own ground: the target stands behind / in front of the house
    ("in the backyard of", "behind"), ("in the back yard of", "behind"),
    ("in the back garden of", "behind"), ("in the front yard of", "in_front_of"),
    ("in the front garden of", "in_front_of"),
    ("against the wall of", "next_to"), ("against the side of", "next_to"),
    ("up against", "next_to"), ("against", "next_to"),
    ("on top of", "on_top_of"), ("on the roof of", "on_top_of"), ("on the top of", "on_top_of"),
    ("on the side of", "on_side_of"), ("on side of", "on_side_of"),
    ("in the parking lot of", "in_parking_of"), ("in the car park of", "in_parking_of"),
    ("in the parking area of", "in_parking_of"), ("in the parking space of", "in_parking_of"),
    ("in front of", "in_front_of"), ("at the front of", "in_front_of"), ("front of", "in_front_of"),
    ("at the back of", "behind"), ("in the back of", "behind"), ("at the rear of", "behind"),
    ("back side of", "behind"), ("back side from", "behind"),
    ("in between", "between"), ("between", "between"),
    ("next door to", "next_door"), ("right next to", "next_to"), ("next to", "next_to"),
    # where a way comes out ("the footpath ..., it goes through to the park", "an alley that
    # leads to the church"): it meets that place at its end
    # (its participle too, and the way it gets there: "the path leading over to the church",
    # "the footpath that goes over to X", "a track running across to the farm")
    *((f"{verb} {via}{to}", "next_to") for verb in ("leads", "lead", "goes", "runs", "comes out",
                                                    "leading", "running")
      for via in ("", "through ", "down ", "up ", "out ", "over ", "across ", "round ",
                  "along ", "back ") for to in ("to", "onto", "into")
      if not (verb == "comes out" and via == "out ")),
    *((f"{verb} at", "next_to") for verb in ("ends", "ending", "end", "finishes", "finishing")),
    ("adjacent to", "next_to"), ("beside", "next_to"), ("alongside", "along"),
    ("attached to", "attached_to"), ("connected to", "attached_to"), ("joined to", "attached_to"),
    ("joined onto", "attached_to"), ("joined on to", "attached_to"), ("built onto", "attached_to"),
    ("touching", "attached_to"), ("adjoining", "attached_to"), ("touches", "attached_to"),
    ("touch", "attached_to"), ("abutting", "attached_to"),
    ("backing onto", "next_to"), ("backs onto", "next_to"), ("back onto", "next_to"),
    # a building that overlooks a place looks out onto it: it faces it
    ("overlooking", "facing"), ("overlooks", "facing"), ("overlook", "facing"),
    # a tree that leans or hangs over water or a wall grows at its edge, not on top of it
    ("leaning over", "next_to"), ("leans over", "next_to"), ("hanging over", "next_to"),
    ("hangs over", "next_to"), ("overhanging", "next_to"), ("overhangs", "next_to"),
    ("covered by", "under"), ("covered in", "contains"), ("covered with", "contains"),
    ("surrounded by", "near"),
    ("not far from", "near"), ("not too far from", "near"), ("not very far from", "near"),
    ("a short walk from", "near"), ("a short distance from", "near"), ("a few steps from", "near"),
    ("a stone's throw from", "near"), ("within walking distance of", "near"),
    # "set back from Vine Hill": a little way off the street, not on it (a yard behind its
    # frontage)
    ("set back from", "near"), ("set back off", "near"),
    ("in the vicinity of", "near"), ("in the neighbourhood of", "near"),
    ("in the neighborhood of", "near"), ("close by", "near"), ("near by", "near"),
    ("close to", "near"), ("near to", "near"), ("right near", "near"),
    ("just before", "near"), ("just past", "near"), ("just after", "near"), ("before", "near"),
    ("past", "near"), ("after", "near"), ("just beyond", "near"), ("beyond", "near"),
    ("the one closest to", "SUP:closest_to"), ("closest to", "SUP:closest_to"),
    ("nearest to", "SUP:closest_to"), ("farthest from", "SUP:farthest_from"),
    ("the one closer to", "SUP:closest_to"), ("closer to", "SUP:closest_to"),
    ("nearer to", "SUP:closest_to"), ("nearer", "SUP:closest_to"),
    ("the one further from", "SUP:farthest_from"), ("further from", "SUP:farthest_from"),
    ("farther from", "SUP:farthest_from"), ("further away from", "SUP:farthest_from"),
    ("furthest from", "SUP:farthest_from"), ("farthest away from", "SUP:farthest_from"),
    # "halfway down the steps", "midway along X": somewhere along the way, not at one end
    *((f"{w} {p}", "along") for w in ("halfway", "midway", "partway", "part way")
      for p in ("down", "up", "along")),
    # "the grass median down the middle of X Blvd": a strip running the way's length, along it
    *((f"{p} the {w} of", "along") for p in ("down", "up") for w in ("middle", "centre", "center")),
    # "trees either side of the path": a group on both sides of a way lines it
    *((f"{on}{each} side{s} of", "along") for on in ("on ", "") for each, s in (
        ("either", ""), ("each", ""), ("both", "s"))),
    ("along", "along"), ("behind", "behind"), ("inside", "inside"), ("within", "inside"),
    ("near", "near"), ("nearby", "near"), ("by", "near"), ("beneath", "under"),
    ("under", "under"), ("underneath", "under"), ("over", "on_top_of"),
    ("below", "south_of"), ("above", "north_of"),
    # "just off X": a short way from X, not on it ("a square just off Farringdon Street" lies
    # 40 m back from the street); a plain "off X" is on a side of it
    ("just off of", "near"), ("just off", "near"), ("off of", "along"), ("off", "along"),
    ("onto", "on"), ("on", "on"), ("into", "inside"), ("in", "inside"),
    ("at", "at"),
    ("facing", "facing"), ("faces", "facing"), ("face", "facing"), ("towards", "near"),
    # "parked outside the chippy": at its front, on the street side (an open area has none:
    # `norm_relation` reads "outside the car park" as near it)
    ("toward", "near"), ("outside of", "in_front_of"), ("outside", "in_front_of"),
    ("just past", "near"), ("past", "near"),
    ("around", "near"), ("from", "from"),
    ("for", "for"), ("with", "with"), ("include", "contains"), ("includes", "contains"),
    ("including", "contains"),
)
_BARE_SUPERLATIVES = {"nearest": "SUP:closest_to", "closest": "SUP:closest_to",
                      "farthest": "SUP:farthest_from", "furthest": "SUP:farthest_from"}
_STATED = {p for p, _r in RELATION_PHRASES}
# A learner leaves the article out of a relation phrase ("at end of X", "in backyard of X", "on
# corner of X"): each "P the N of" phrase is read without its "the" too.
_ARTICLE_LEFT_OUT = tuple((p.replace(" the ", " ", 1), r) for p, r in RELATION_PHRASES
                          if len(p.split()) >= 4 and p.split()[1] == "the" and
                          p.replace(" the ", " ", 1) not in _STATED)
# A verbless fragment names the place without its preposition (", car park of the Asda off
# X"): after a comma "car park of" / "the car park of" is "in the car park of".
_PREPOSITION_LEFT_OUT = tuple(sorted(
    {w for p, r in RELATION_PHRASES if r == "in_parking_of" and p.startswith("in the ")
     for w in (tuple(p.split()[2:]), tuple(p.split()[1:]))}, key=lambda w: -len(w)))
_BY_FIRST: dict[str, list[tuple[tuple[str, ...], str]]] = {}
for _p, _r in sorted(RELATION_PHRASES + _ARTICLE_LEFT_OUT, key=lambda t: -len(t[0].split())):
    _w = tuple(_p.split())
    _BY_FIRST.setdefault(_w[0], []).append((_w, _r))

# Bare side phrases (no object): the mention before them stands there relative to the target.
BARE_SIDES: tuple[tuple[tuple[str, ...], str], ...] = tuple(
    (tuple(p.split()), r) for p, r in (
        *((f"{pre} {side}{s}", rel) for side, rel in (("left", "left_of"), ("right", "right_of"))
          for pre in ("to the", "on the", "at the", "on its", "at its", "to its", "on their")
          for s in (" side", "", " hand side")),
        ("at one end", "inside"), ("at the other end", "inside"),  # "a playground at one end"
        ("on the side", "next_to"), ("on one side", "next_to"), ("on the other side", "next_to"),
        ("on its side", "next_to"), ("on the front", "in_front_of"),
        ("in the front", "in_front_of"), ("in front", "in_front_of"),
        ("out front", "in_front_of"), ("at the front", "in_front_of"),
        ("on the back", "behind"), ("at the back", "behind"), ("in the back", "behind"),
        ("to the rear", "behind"), ("at the rear", "behind"), ("to the back", "behind"),
        ("round the back", "behind"), ("to the front", "in_front_of"),
        ("behind", "behind"), ("nearby", "near"), ("next to it", "next_to"),
        ("next door", "next_door"),
        ("above", "north_of"), ("below", "south_of"),
        *((f"{pre} {d}{e} side", f"{d}_of") for d in _D for e in ("", "ern")
          for pre in ("on its", "on the", "at its", "on their", "to its", "at the",
                      "at", "on")),  # "at east side": a learner's article left out
        *((f"to the {d}", f"{d}_of") for d in _D), *((f"in the {d}", f"{d}_of") for d in _D)))


@dataclass
class RelOcc:
    start: int
    end: int
    relation: str  # a records relation, "on"/"at"/"from"/"for"/"with", or "SUP:kind"
    words: str


def find_relations(toks: list[Tok], blocked: set[int]) -> list[RelOcc]:
    """Relation phrases of one sentence, longest first, never inside a name (``blocked``)."""
    out: list[RelOcc] = []
    lows = [t.low for t in toks]
    i = 0
    while i < len(toks):
        if i in blocked:
            i += 1
            continue
        clock = clock_direction(lows, i)  # "at 4 o'clock from X": before "at" alone
        hit = None if clock is None else RelOcc(i, clock[0], clock[1], " ".join(lows[i:clock[0]]))
        for words, rel in _BY_FIRST.get(toks[i].low, ()) if hit is None else ():
            n = len(words)
            if tuple(t.low for t in toks[i:i + n]) == words and not any(
                    k in blocked for k in range(i, i + n)) and (i == 0 or
                                                               words not in _OPENING_ONLY):
                hit = RelOcc(i, i + n, rel, " ".join(words))
                break
        if hit and hit.relation in ("along", "on") and comes_out(toks, i):
            hit = RelOcc(i, hit.end, "next_to", hit.words)  # "it comes out halfway along X"
        if hit and hit.words in BEFORE_OR_PAST and (n := arriving(toks, hit.end)):
            hit = RelOcc(i, hit.end + n, hit.relation, hit.words)  # "before you get to X"
        if hit is None and i and toks[i - 1].low == ",":
            words = next((w for w in _PREPOSITION_LEFT_OUT if tuple(
                t.low for t in toks[i:i + len(w)]) == w and not any(
                    k in blocked for k in range(i, i + len(w)))), None)
            if words is not None:  # (from the comma: its nouns start no mention of their own)
                hit = RelOcc(i - 1, i + len(words), "in_parking_of", " ".join(words))
        if hit and hit.relation in ("left_of", "right_of") and i and toks[i - 1].low in (
                "top", "bottom", "upper", "lower"):
            # "Bottom right of the playing fields": a corner of X (a map frame), inside it
            hit = RelOcc(i - 1, hit.end, "inside", f"{toks[i - 1].low} {hit.words}")
        if hit and hit.relation in ("left_of", "right_of") and i >= 3 and \
                [t.low for t in toks[i - 2:i]] == ["from", "the"] and \
                V.UNIT_WORDS.get(toks[i - 3].low) in ("row", "column", "lane", "car", "spot"):
            hit = None  # "the first column from the right of the Aldi car park": the side the
            # line is counted from, and "of" the place that holds the line (no side of it)
        said = within_distance(lows, i) if hit is not None and hit.words == "within" else None
        if said is not None:  # "within about 30 m of X": near X, that far (`reach`)
            hit = RelOcc(i, said[1], "near", " ".join(lows[i:said[1]]))
        if hit and request_particle(toks, i):
            hit = None  # imperative "Look at the tall block", "check on my car": its object
            # is the sought one
        if hit and hit.words == "after" and speaker_is(toks, i):
            hit = None  # "I'm after the building with 9 storeys": what the speaker seeks, no
            # place passed on the way
        if hit and hit.words == "across" and i and extent_verb(toks[i - 1].low):
            # "a footpath that goes across the park", "cuts across the green": through it
            hit = RelOcc(i, i + 1, "inside", "across")
        if hit is None and toks[i].low == "round" and i and extent_verb(toks[i - 1].low) and \
                toks[i + 1:i + 2] and toks[i + 1].low in ("the", "its"):
            hit = RelOcc(i, i + 1, "near", "around")  # "the road that goes round the left side
            # of it": "around" as the British say it (not "a round roof")
        if hit is None and toks[i].low == "crossing" and i and toks[i + 1:i + 2] and \
                toks[i + 1].low in ("the", "a", "an"):
            # "the footpaths crossing the playing field": a way across an area runs inside it
            # (not the noun: "just past the zebra crossing", "the level crossing on X")
            hit = RelOcc(i, i + 1, "inside", "crossing")
        if hit and hit.words == "over" and i and route_verb(toks[i - 1].low):
            hit = RelOcc(i, i + 1, "near", "over")  # "I flew over X": passed it, not on top
        if hit is None and toks[i].low in _BARE_SUPERLATIVES and i + 1 < len(toks) and (
                toks[i + 1].low in ("the", "a", "an") or toks[i + 1].cap) and i not in blocked:
            # "the end one nearest the bridge", "the one closest Mill Lane": a superlative
            # preposition without its "to" (a name may follow; "Nearest" inside one is no word)
            hit = RelOcc(i, i + 1, _BARE_SUPERLATIVES[toks[i].low], toks[i].low)
        if (hit is None or hit.words == "from") and toks[i].low in ("to", "from"):
            hit = _split_superlative(toks, i, blocked) or hit
        if hit is None and _up_or_down_a_way(toks, i):
            # "go down the main road", "looking down Wharf Lane", "walk north up X": along it
            hit = RelOcc(i, i + 1, "along", toks[i].low)
        if hit is None and toks[i].low in FOLLOWING and (
                i == 0 or toks[i - 1].low in CLAUSE_OPENINGS) and i + 1 < len(toks) and (
                toks[i + 1].low in ("the", "this", "that") or toks[i + 1].cap):
            # "Follow Rua X; the car park along the street ...": the way there, near what it
            # leads to (an imperative's object, never the target named first)
            hit = RelOcc(i, i + 1, "near", toks[i].low)
        if hit is None and toks[i].low == "out" and i and route_verb(toks[i - 1].low) and \
                toks[i + 1:i + 2] and toks[i + 1].low == "of" and viewer_goes(toks, i - 1):
            # "If you come out of the station onto X, ...": where the viewer's way (and the
            # count) starts, so the target is near it ("four roads come out of it" is no way
            # of the viewer's: they are the target's own arms)
            hit = RelOcc(i, i + 2, "near", "out of")
        if hit:
            out.append(hit)
            i = hit.end
        else:
            i += 1
    return _crossed_from_origin(toks, out)


_STANDING = ("standing", "stand", "stood")


def _up_or_down_a_way(toks: list[Tok], i: int) -> bool:
    """"go down the main road", "looking down Wharf Lane", "walk north up X", "halfway up X",
    "as you go down crundle hill": "up" / "down" after a verb of going or looking (or a word of
    how far along) before the way's article or name; a name in a text with no capitals is a
    word outside the vocabulary."""
    if toks[i].low not in ("down", "up") or not i or i + 1 >= len(toks):
        return False
    before = toks[i - 1].low
    if not (route_verb(before) or gaze_verb(before) or before in PART_WAY or
            i > 1 and before in _D and route_verb(toks[i - 2].low)):
        return False
    nxt = toks[i + 1]
    return nxt.low in ("the", "a", "this", "that") or nxt.cap or nxt.low.isalpha() and not (
        known(nxt.low) or name_head(nxt.low) is not None)


def _crossed_from_origin(toks: list[Tok], out: list[RelOcc]) -> list[RelOcc]:
    """"Coming out of the bank, it is the house straight across the road", "If you're standing
    at the front of X facing Y Street, it's the tree across the road", "From the doors of X look
    straight across the square": a road or square crossed with no "from" is crossed from where
    the viewer stands, the place they come out of, stand at or start from, so the target is
    across from that place (not only near it); the street they face is the road crossed, so the
    target is next to it."""
    origin = next((k for k, h in enumerate(out) if h.words == "out of" or (
        h.start and toks[h.start - 1].low in _STANDING) or h.words == "from" and (
            h.start == 0 or toks[h.start - 1].low in (".", "!", "?"))), None)
    if origin is None:
        return out
    for k, h in enumerate(out[origin + 1:], origin + 1):
        road = [t.low for t in toks[h.end:h.end + 3]]
        if h.words == "across" and road[:1] == ["the"] and len(road) > 1 and \
                object_word(road[1]) in _CROSSED and road[2:] != ["from"]:
            o = out[origin]
            out[origin] = RelOcc(o.start, o.end, "across_from", o.words)
            for j in range(origin + 1, k):
                f = out[j]
                if f.relation == "facing" and _faces_a_street(toks, f.end):
                    out[j] = RelOcc(f.start, f.end, "next_to", f.words)
            break
    return out


# What a viewer looks or walks straight across from where they stand: a road or a square ("From
# the doors of X look straight across the square": the target is across from X)
_CROSSED = (("road", None), ("plaza", None))


def _faces_a_street(toks: list[Tok], i: int) -> bool:
    """The capitalised name from token i ends in a street word ("facing Hollinsclough
    Street")."""
    k = i
    while k < len(toks) and toks[k].cap and not toks[k].punct:
        k += 1
    return k > i and (name_head(toks[k - 1].low) or (None,))[0] == "road"


def _split_superlative(toks: list[Tok], i: int, blocked: set[int]) -> RelOcc | None:
    """"the closest house to the level crossing", "the furthest bench from the gate": the
    superlative before the noun takes the "to"/"from" after it, and what follows is the anchor
    it is measured from (as in "the house closest to X")."""
    want = {"to": ("closest_to",), "from": ("farthest_from",)}[toks[i].low]
    if i + 1 >= len(toks) or toks[i + 1].punct:
        return None  # (a name may follow: "the closest park to Hale Square" is measured from it)
    for k in range(i - 2, max(-1, i - 6 - _OF_PHRASE_WORDS), -1):
        w = toks[k].low
        if toks[k].punct or k in blocked:
            return None
        if (V.SUPERLATIVE_WORDS.get(w) or _nominal_comparative(toks, k)) in want:
            noun = toks[i - 1].low
            if k >= i - 5 and (object_word(noun) is not None or noun in ("one", "ones")) or \
                    _noun_with_of_phrase(toks, k, i):
                return RelOcc(i, i + 1, f"SUP:{want[0]}", toks[i].low)
            return None  # "the closest I got to it": no noun phrase of the superlative
    return None


_OF_PHRASE_WORDS = 4  # "of that size", "of about that size", "of the same kind"
# Comparatives of distance, read as their superlative where they head a pick of a group
_DISTANCE_COMPARATIVES = {"closer": "closest_to", "nearer": "closest_to",
                          "farther": "farthest_from", "further": "farthest_from"}


def _nominal_comparative(toks: list[Tok], k: int) -> str | None:
    """"the closer of the two to X", "the farther of them from Y": a distance comparative
    standing as the noun of a pick from a group (after "the", before "of") ranks the group as
    its superlative does; the kind, else None."""
    if 0 < k < len(toks) - 1 and toks[k - 1].low == "the" and toks[k + 1].low == "of":
        return _DISTANCE_COMPARATIVES.get(toks[k].low)
    return None


def _noun_with_of_phrase(toks: list[Tok], k: int, i: int) -> bool:
    """The superlative at k heads a noun phrase whose noun carries an "of" phrase before the
    "to"/"from" at i ("the closest park of that size to X", "the nearest one of them to the
    gate"): the noun stands right after the superlative (or one word later), then "of"."""
    for n in (k, k + 1, k + 2):
        # (n == k: the superlative is the noun itself, "the closest of them to the gate")
        if n + 1 < i and toks[n + 1].low == "of" and i - (n + 2) <= _OF_PHRASE_WORDS and (
                n == k or object_word(toks[n].low) is not None or toks[n].low in ("one", "ones")):
            return True
    return False


_BARE_BY_FIRST: dict[str, list[tuple[tuple[str, ...], str]]] = {}
for _w, _r in BARE_SIDES:
    _BARE_BY_FIRST.setdefault(_w[0], []).append((_w, _r))


def bare_side_at(toks: list[Tok], i: int) -> tuple[int, str] | None:
    """(end, relation) of a bare side phrase at i ("to the left", "on the side")."""
    best = None
    if i >= len(toks):
        return None
    for words, rel in _BARE_BY_FIRST.get(toks[i].low, ()):
        n = len(words)
        if tuple(t.low for t in toks[i:i + n]) == words:
            nxt = toks[i + n].low if i + n < len(toks) else "."
            if nxt in ("of", "from"):
                continue
            if best is None or n > best[0] - i:
                best = (i + n, rel)
    return best
