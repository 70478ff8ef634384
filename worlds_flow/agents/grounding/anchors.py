"""Anchors: resolve each named phrase of the reading to map objects by its name (every part of a
street or square: `grounding.parts`; a generic one near the named ones: `grounding.generic`),
and the target's own name."""

from __future__ import annotations

import random
from collections.abc import Sequence
from dataclasses import replace

from worlds_flow.agents.geometry import fraction_inside, place_reach
from worlds_flow.agents.grounding.generic import extent_rank, gap_to, resolve_generic
from worlds_flow.agents.grounding.kinds import UMBRELLA_CLASSES, of_kind, uses_of
from worlds_flow.agents.grounding.names import (
    linked_namesakes,
    name_match,
    name_words_kept,
    own_names,
)
from worlds_flow.agents.grounding.parts import (
    LINE_CLASSES,
    STREET_SEGMENTS,
    pedestrian_stretches,
    ringing_roads,
    spelled_otherwise,
    stops_of,
    street_part,
)
from worlds_flow.agents.heuristic_interpret import Parse, ParsedAnchor
from worlds_flow.agents.reading.name_heads import NAME_HEADS, ROAD_HEADS
from worlds_flow.agents.reading.streets import is_square_name
from worlds_flow.agents.reading.words import known, object_word
from worlds_flow.sws.model import WorldObject
from worlds_flow.sws.names import normalize_name
from worlds_flow.sws.state import StructuredWorldState
from worlds_flow.tools.sws import find_objects

TIE_MARGIN = 0.06


def resolve_named(sws: StructuredWorldState, a: ParsedAnchor, rng: random.Random,
                   turns: list[int], keep: int | None = STREET_SEGMENTS,
                   corner_second: bool = False) -> list[WorldObject]:
    """The object the name stands for (the seed picks among equally good ones), with every
    segment of a street (``keep`` of them; None: all the name search returns).
    ``corner_second``: ``a`` is B of "the corner of A and B" (a street)."""
    tied, hits = named_ties(sws, a, turns, corner_second)
    if not tied:
        return []
    lead = tied[rng.randrange(min(len(tied), 3))] if len(tied) > 1 else tied[0]
    if lead.cls in LINE_CLASSES:
        # A street is many segments sharing one name: keep them all (bounded).
        same_name = [o for o, _s in hits if o.name == lead.name and o.cls == lead.cls]
        rest = [o for o in same_name if o is not lead]
        rest = [*rest, *pedestrian_stretches(same_name, [o for o, _s in hits])]
        kept = [lead, *(rest if keep is None else rest[:keep - 1])]
        # (and the pieces of it the map spells otherwise: "Funicular de X" of "... dos X")
        return [*kept, *spelled_otherwise(
            kept, [o for o, _s in find_objects(sws, name=a.phrase, limit=40)])]
    return [lead]


PIECES = 3  # at most this many areas of one kind sharing a name are one place's pieces


def pieces_of(sws: StructuredWorldState, a: ParsedAnchor, lead: WorldObject,
              turns: list[int]) -> list[WorldObject]:
    """A place the map holds in a few pieces of one kind that share its name (a quay mapped as
    two pedestrian areas 140 m apart): with nothing else to tell them apart, every piece is the
    anchor, as every segment of a street is, the lead first; the seed no longer decides which
    one the target is sought by. More than ``PIECES`` such areas are namesakes (the branches of
    a bank), and the seed still picks. A place named by points only is its stops (`stops_of`)."""
    if lead.cls in LINE_CLASSES:
        return [lead]
    if extent_rank(lead) == 2:
        return [lead, *stops_of(lead, [o for o, _s in named_ties(sws, a, turns)[1]])]
    if lead.footprint.geom_type not in ("Polygon", "MultiPolygon"):
        return [lead]
    tied, hits = named_ties(sws, a, turns)
    if lead.cls == "plaza" and a.relation == "inside":
        return [lead, *ringing_roads(lead, [o for o, _s in hits])]
    roads = ringing_roads(lead, [o for o, _s in hits]) \
        if a.head_class == "plaza" and lead.cls != "plaza" else []
    if roads:
        # "the school building on Charterhouse Square": the map names the square on the garden
        # in its middle and on the roads that ring it; the square is all of them
        return [lead, *roads]
    same = [o for o in tied if o.cls == lead.cls and o.subtype == lead.subtype
            and o.name == lead.name and o.footprint.geom_type in ("Polygon", "MultiPolygon")]
    if len(same) > PIECES or len(same) < 2:
        return [lead]
    return [lead, *(o for o in same if o.id != lead.id)]


def named_ties(sws: StructuredWorldState, a: ParsedAnchor, turns: list[int],
               corner_second: bool = False,
               ) -> tuple[list[WorldObject], list[tuple[WorldObject, float]]]:
    """Every object the name fits about equally well (two buildings both named "Shaw Tower", the
    HSBC branches of a city), the class the words say first, footprints before points, largest
    first; and all name hits."""
    hits = name_match(sws, a.phrase, turns)
    if not hits and len(a.phrase.split()) > 1:
        # "Police Custody Suite parking" -> try without the generic last word(s).
        words = a.phrase.split()
        for k in range(len(words) - 1, 0, -1):
            if not name_words_kept(words, k):
                break
            hits = name_match(sws, " ".join(words[:k]), turns)
            if hits:
                break
    if a.head_class is not None and not any(of_said_class(o, a) for o, _s in hits):
        # "Pc. Almeida Garrett": the square "Praça de Almeida Garrett", not the board on a wall
        # named exactly as written; the class the words say beats the letters of the name
        kin = linked_namesakes(sws, a.phrase, lambda o: of_said_class(o, a), turns)
        if kin:
            ids = {o.id for o, _s in kin}
            hits = [*kin, *((o, s - 2 * TIE_MARGIN) for o, s in hits if o.id not in ids)]
    if not hits:
        return [], []
    if a.relation == "at_corner_of" and a.head_class in (None, "road") and (
            a.second is not None and a.second.named or corner_second):
        # "the corner of Burrard and Georgia": a corner of two named places is one of two
        # streets, "Burrard" the street, not the building called just that
        hits = [(o, s) for o, s in hits if o.cls == "road"] or _street_of(sws, a.phrase, turns) \
            or hits
    if a.head_class is not None:
        same = [(o, s + 0.05) for o, s in hits if said_kind(o, a)]
        hits = sorted(same + [(o, s) for o, s in hits if not said_kind(o, a)],
                      key=lambda t: (-t[1], t[0].id))
    best = hits[0][1]
    tied = [o for o, s in hits if s >= best - TIE_MARGIN]
    # The class the words say comes first ("Keskuskatu" is the street, not the pedestrian area
    # of that name beside it); then a place is named by its footprint: stops and stands named
    # after it (points) come last; among equally good footprints the seed picks which leads.
    if a.head_class is not None and any(said_kind(o, a) for o in tied):
        tied = _held_points([o for o in tied if said_kind(o, a)], tied)
    kinds = [extent_rank(o) for o in tied]
    top = min(kinds)
    tied = [o for o, k in zip(tied, kinds, strict=True) if k == top]
    # Of points, a place's node is the place its name stands for: the station and the
    # city-limit sign named "Cap d'Ail" carry the village's name
    tied = [o for o in tied if place_reach(o) is not None] or tied
    tied.sort(key=lambda o: (-o.area, o.id))
    if top == 0:
        # A square inside the market it is named after is a part of that place, and a 43 m2
        # tram platform or footway named after a 2 ha market is a stop or a path at it: neither
        # is the place ("inside the Viktualienmarkt" is inside the market). An area lying
        # within a larger one of the ties, or a sliver of the largest, gives way to it.
        # (Only of one name: a statue in the square that a phrase matches as well as the
        # square's own name is an object of its own.)
        tied = [o for i, o in enumerate(tied)
                if not any(b.name == o.name and (o.area < PART_SHARE * b.area or fraction_inside(
                    o.footprint, b.footprint) >= PART_INSIDE) for b in tied[:i] if b.area > o.area)]
    if named_after(a, tied):
        return [], hits
    return tied, hits


# Kinds of point that mark the place one stands at, not an object standing in it: the map's
# viewpoint node inside a terrace is the terrace (a drinking fountain in a park stays itself)
_PLACE_MARKS = {"viewpoint"}


def _held_points(kind: list[WorldObject], tied: Sequence[WorldObject]) -> list[WorldObject]:
    """"the Miradouro X viewpoint": a point of the kind said that marks a place to stand
    (`_PLACE_MARKS`) inside an area named as well as it (the viewpoint node inside the terrace
    "Miradouro X") marks that area; the area, its footprint, is the place named."""
    return list(dict.fromkeys(next((b for b in tied if b not in kind and b.area > 0 and
                                    b.footprint.covers(o.footprint)), o)
                              if o.area == 0 and o.subtype in _PLACE_MARKS else o for o in kind))


def named_after(a: ParsedAnchor, tied: Sequence[WorldObject]) -> bool:
    """"inside Granville Island" where the map holds no island of that name but a market, a
    hotel and a brewery named "Granville Island ...": a place's name that leads the names of
    several different objects, none of the kind the words say, is the place they are named
    after, and none of them is it (the words' own kind before a name's mere words)."""
    if a.head_class is None or len(tied) < 2 or any(said_kind(o, a) for o in tied):
        return False
    want = normalize_name(a.phrase).removeprefix("the ")
    names = {normalize_name(o.name or "") for o in tied}
    return len(names) >= 2 and all(n.startswith(want + " ") for n in names)


def said_kind(o: WorldObject, a: ParsedAnchor) -> bool:
    """The object is of the class the words give the name; of an umbrella class (amenity, poi,
    shop), of the kind said too: "the Arden Gardens bench" is no drinking fountain named so."""
    if not o.is_a(a.head_class or ""):
        return False
    return a.head_class not in UMBRELLA_CLASSES or a.head_subtype is None or \
        o.subtype == a.head_subtype or a.head_subtype in uses_of(o)


def of_said_class(o: WorldObject, a: ParsedAnchor) -> bool:
    """`said_kind`, or a square said and a road named as one (`square_named`)."""
    return said_kind(o, a) or a.head_class == "plaza" and square_named(o)


def square_named(o: WorldObject) -> bool:
    """A road whose name says it is a square ("Praça de X", "Place du Marché", "New Square"):
    the map draws the square as the roads that ring it, so it is of the class square."""
    words = (o.name or "").lower().split()
    return o.cls == "road" and bool(words) and (
        is_square_name(words) or NAME_HEADS.get(words[-1]) == ("plaza", None))


PART_INSIDE = 0.9  # share of an area within a larger namesake that makes it that place's part
PART_SHARE = 0.02  # an area this much smaller than its largest namesake is no rival of it


def _street_of(sws: StructuredWorldState, phrase: str,
               turns: list[int]) -> list[tuple[WorldObject, float]]:
    """The streets a bare name stands for at a corner: "Burrard" is Burrard Street, a road whose
    name is the phrase and a street-type word."""
    turns[0] += 1
    want = normalize_name(phrase)
    return [(o, 1.0) for o, _s in find_objects(sws, cls="road", name=phrase, limit=40)
            if o.name and normalize_name(o.name).startswith(want + " ")
            and normalize_name(o.name).split()[-1] in ROAD_HEADS
            and len(normalize_name(o.name).split()) == len(want.split()) + 1]


def same_named(sws: StructuredWorldState, a: ParsedAnchor, lead: WorldObject, cls: str,
               turns: list[int]) -> list[WorldObject]:
    """The objects of class ``cls`` that carry the target's own name as well as ``lead`` does
    (the other HSBC, the other piece of a tower mapped in two parts): the name alone cannot tell
    them apart, so each stays a candidate for the stated facts to separate (all of them, as many
    as the name search returns: which one lies by the anchors is for the facts to say)."""
    tied, _hits = named_ties(sws, replace(a, head_class=cls), turns)
    return [lead, *[o for o in tied if o.id != lead.id and o.is_a(cls) and o.cls == lead.cls]]


def _proper_words(phrase: str) -> set[str]:
    """The words of a name that are no class noun or article ("london" of "The London medical
    school")."""
    return {w for w in normalize_name(phrase).split()
            if len(w) > 2 and w not in ("the", "and") and object_word(w) is None}


def joined_name(sws: StructuredWorldState, a: ParsedAnchor, b: ParsedAnchor, instruction: str,
                rng: random.Random, turns: list[int]) -> list[WorldObject]:
    """The object named "A and B" when the reading split one name at its "and" ("south of the
    Barts and The London medical school": one school, not a hospital called Barts and another
    school): the two stand so in the text with one relation, and one object's own name holds
    proper words of both halves. [] when no such object is mapped."""
    if not (a.named and b.named) or a.relation != b.relation or a.second or b.second:
        return []
    phrase = f"{a.phrase} and {b.phrase}"
    if phrase.lower() not in instruction.lower():
        return []
    objs = resolve_named(sws, replace(a, phrase=phrase, head_class=b.head_class), rng, turns)
    if not objs:
        return []
    words = {w for n, _w in own_names(objs[0]) for w in n.split()}
    left, right = _proper_words(a.phrase), _proper_words(b.phrase)
    return objs if left & words and right & words else []


def second_objects(sws: StructuredWorldState, a: ParsedAnchor, first: WorldObject | None,
                   rng: random.Random, turns: list[int], radius: float) -> list[WorldObject]:
    """The second object of a two-place relation: B of "between A and B" (named, or a generic
    one near A); X of "across X from Y" and B of "the corner of A and B", every segment when it
    is a street."""
    b = a.second
    if a.relation not in ("between", "across_from", "at_corner_of") or b is None:
        return []
    if b.named:
        objs = resolve_named(sws, replace(b, relation=a.relation), rng, turns, keep=None,
                             corner_second=a.relation == "at_corner_of")
        # "the corner of A and B": the part of B at A
        objs = street_part(objs, [first] if first is not None else [])
    else:
        objs = resolve_generic(sws, b, [first], turns, radius) if first is not None else []
    objs = [o for o in objs if first is None or o.id != first.id]
    return objs[:1] if a.relation == "between" else objs


def other_places(sws: StructuredWorldState, a: ParsedAnchor, parse: Parse,
                  turns: list[int]) -> list[WorldObject]:
    """The lead objects of the other named places of the description (not streets): where the
    part of street ``a`` it is about lies."""
    out: list[WorldObject] = []
    for b in parse.anchors:
        if b is a or not b.named or b.phrase == a.phrase:
            continue
        objs = resolve_named(sws, b, random.Random(0), turns, keep=1)  # the seed stays unspent
        if objs and objs[0].cls not in LINE_CLASSES:
            out.append(objs[0])
    return out


def street_by_the_places(sws: StructuredWorldState, a: ParsedAnchor, objs: list[WorldObject],
                         parse: Parse, radius: float, turns: list[int]) -> list[WorldObject]:
    """"First Baptist ..., at Burrard": a bare name (no class word) that with a street-type word
    is a street's name (`_street_of`: Burrard Street) is that street when the description's
    other places lie within ``radius`` of it and the object named exactly so (a hospital
    building "Burrard" 200 m off) lies farther: people name a street bare. ``objs`` else, and
    for the target's own name ("Find Templeton pool": the pool, no street Templeton Drive)."""
    if not objs or objs[0].cls in LINE_CLASSES or a.head_class is not None \
            or a.relation == "at_corner_of" or a.phrase == parse.target_name:
        return objs
    streets = [o for o, _s in _street_of(sws, a.phrase, turns)]
    if not streets:
        return objs
    refs = other_places(sws, a, parse, turns)
    if refs and min(gap_to(o, refs) for o in streets) <= radius < gap_to(objs[0], refs):
        return streets
    return objs


def by_the_other_places(sws: StructuredWorldState, a: ParsedAnchor, lead: WorldObject,
                        refs: Sequence[WorldObject], radius: float,
                        turns: list[int]) -> WorldObject:
    """A name two far-apart places carry (the Wittelsbacherbrunnen of the Residenz courtyard, a
    point, and the one at Lenbachplatz, an area 690 m off): the one by the description's other
    places ("Inside the Residenz ... the Wittelsbacherbrunnen fountain") is meant, whatever its
    extent. ``lead`` stays when it lies within ``radius`` of one of them, or no other does.
    The namesakes are those the name resolved among (`named_ties`: "the Temple Bar gateway" is
    Temple Bar). Within ``radius``, a piece that holds one of them ("the John Stuart Mill
    monument in Victoria Embankment Gardens": the garden piece the statue stands in, not the
    pedestrian piece of that name 90 m off) is meant over a lead that only lies beside them.
    The same idea for the target's own name is `by_the_places`."""
    if not refs:
        return lead
    gap = gap_to(lead, refs)
    if gap <= 0.0:
        return lead
    same = [o for o, s in named_ties(sws, a, turns)[1] if s >= 1.0 and o.id != lead.id
            and o.cls not in LINE_CLASSES and all(r.id != o.id for r in refs)]
    if gap <= radius:
        holding = sorted((o for o in same if o.footprint.geom_type in (
            "Polygon", "MultiPolygon") and gap_to(o, refs) <= 0.0), key=lambda o: o.id)
        return holding[0] if holding else lead
    near = sorted((g, o.id, o) for o in same if (g := gap_to(o, refs)) <= radius)
    return near[0][2] if near else lead


def said_again(a: ParsedAnchor, named: Sequence[tuple[ParsedAnchor, WorldObject]],
               instruction: str) -> WorldObject | None:
    """"Walk up to Église Saint-Charles; ... the building pressed against the church": a
    definite generic anchor said after a name whose object is of its class is that named object
    again (the name's own words need not say its class), not another object of the class near
    it. None when no name said before it is of its class."""
    if a.head_class is None or a.second is not None:
        return None
    low = instruction.lower()
    said = [i for det in ("the", "that", "this")
            for i in _at_words(low, f"{det} {a.phrase.lower()}")]
    if not said:
        return None
    # A word that qualifies the noun and is no word of the name ("the botanical garden" after
    # Kaisaniemi Park) says another object of the class, not the named one again.
    qualifiers = {w for w in normalize_name(a.phrase).split()[:-1] if not known(w)}
    for b, lead in named:
        i = low.find(b.phrase.lower())
        if 0 <= i < said[-1] and of_kind(lead, a.head_class, a.head_subtype) and _of_the_use(
                lead, a) and qualifiers <= {w for n, _w in own_names(lead) for w in n.split()}:
            return lead
    return None


def _of_the_use(o: WorldObject, a: ParsedAnchor) -> bool:
    """A word of an umbrella class names a use ("the public market": amenity=marketplace): the
    named object is that noun again only when its tags say that use, not any other use of the
    class (a brewery's restaurant, amenity=restaurant, is no market)."""
    return a.head_class not in UMBRELLA_CLASSES or a.head_subtype is None or \
        a.head_subtype in {o.subtype, *uses_of(o)}


def _at_words(low: str, phrase: str) -> list[int]:
    """Where ``phrase`` stands in ``low`` as whole words."""
    out: list[int] = []
    i = low.find(phrase)
    while i >= 0:
        end = i + len(phrase)
        if (i == 0 or not low[i - 1].isalnum()) and (end >= len(low) or not low[end].isalnum()):
            out.append(i)
        i = low.find(phrase, i + 1)
    return out


# How much farther from the other places named than the nearest namesake an object carrying the
# target's name may lie and still be meant (one namesake across town is another place)
NAMESAKE_SPREAD_M = 1000.0


def by_the_places(own: Sequence[WorldObject],
                  places: Sequence[Sequence[WorldObject]]) -> list[WorldObject]:
    """The objects carrying the target's own name that lie by the other places the description
    names, the nearest first ("the garden above Fontvieille, the Jardin Exotique": the Jardin
    Exotique by Fontvieille, not the park of that name in a town 4 km off): the places said
    together are near one another, where a compass fact fades with the distance and leaves the
    namesakes tied. Unchanged when it names no other place or one object carries the name.
    The same idea for an anchor's name is `by_the_other_places`."""
    if len(own) < 2 or not places:
        return list(own)
    gaps = {o.id: gap_to(o, [x for objs in places for x in objs]) for o in own}
    nearest = min(gaps.values())
    kept = [o for o in own if gaps[o.id] <= nearest + NAMESAKE_SPREAD_M]
    return sorted(kept, key=lambda o: (gaps[o.id], o.id)) if len(kept) < len(own) else list(own)


def bracketed_aliases(sws: StructuredWorldState, named: Sequence[ParsedAnchor],
                      anchor_objects: dict[str, list[WorldObject]], instruction: str,
                      turns: list[int]) -> None:
    """"next to the Prince's Palace (Palais Princier)": a name in brackets after another is
    the same object's other name; when only one of the two is a name the map holds exactly,
    both stand for its object (the other, matched only loosely, found a street "Rue des
    Princes"). An object whose own name is the whole "A (B)" as written ("the Cais de Gaia
    (Teleférico de Gaia) building") is the one both stand for, before a namesake of A alone (a
    plaza "Cais de Gaia" 550 m off), as `joined_name` takes "A and B" whole. In place."""
    low = instruction.lower()
    for a, b in zip(named, named[1:], strict=False):
        if f"{a.phrase} ({b.phrase})".lower() not in low:
            continue
        whole = normalize_name(f"{a.phrase} ({b.phrase})")
        held = [o for o, _s in name_match(sws, f"{a.phrase} ({b.phrase})", turns)
                if any(n == whole for n, _w in own_names(o))]
        if held:
            anchor_objects[a.phrase] = anchor_objects[b.phrase] = held
            continue
        exact = {x.phrase: bool(x.phrase in anchor_objects and _exactly_named(sws, x, turns))
                 for x in (a, b)}
        if exact[a.phrase] != exact[b.phrase]:
            held, loose = (a, b) if exact[a.phrase] else (b, a)
            anchor_objects[loose.phrase] = anchor_objects[held.phrase]


def _exactly_named(sws: StructuredWorldState, a: ParsedAnchor, turns: list[int]) -> bool:
    """The map holds an object whose own name is the phrase (not only a loose match)."""
    want = normalize_name(a.phrase)
    return any(n == want for o, _s in name_match(sws, a.phrase, turns)[:5]
               for n, _w in own_names(o))
