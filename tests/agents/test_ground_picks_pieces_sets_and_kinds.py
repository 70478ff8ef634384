"""Reading and grounding classes of issue 11 left by blind london-unseen-v13 and
vancouver-unseen-v7. Invented sentences on invented maps, one rule per test:

- "Take the bigger of the two": an order to take a comparative with no noun of its own picks
  out of the group said before, as "go to the bigger of the two" does (the whole sentence was
  lost, its street too);
- "three strips of grass": a plural measure noun before "of" is a group of the object after it
  (the park that "has" them was sought);
- a superlative is asked only of the members of the set it ranks: a lake that misses the stated
  kind and area but lies nearer the anchor is not "the one nearest to it" (asked against the lone
  pond that meets them, it passed, and the Judge committed it); with no full match that set is
  the leading band of the objects sought, never a place that locates them;
- "the garden nearest to X": where the map has leisure=garden, those are the gardens (the
  nearest park of any kind was taken), a park stays one where none is mapped; a kind every
  candidate's map confirms tells none apart and is left out of the score (read30).
"""

from __future__ import annotations

import pytest
from shapely.geometry import LineString, box

from tests.agents.invented_maps import mapped, world
from worlds_flow.agents.geometric_requests import parse_geo
from worlds_flow.agents.geometry import geometric_verdicts
from worlds_flow.agents.heuristic_ask import ask
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.records import Anchor, Candidate, Outcome
from worlds_flow.sws.state import StructuredWorldState


def _leads(sws: StructuredWorldState, text: str) -> list[str]:
    interp, parse = interpret(text)
    return [ground(interp, parse, sws, seed=s, instruction=text).candidates[0].object_id
            for s in range(3)]


@pytest.fixture(scope="module")
def courts() -> StructuredWorldState:
    """Two plazas by the Oak Court flats: the bigger one (1600 m2) on Birch Street, a smaller one
    (900 m2) beside it, away from the street."""
    objs = [
        mapped("w:flats", box(0, 0, 120, 80), {"landuse": "residential", "name": "Oak Court"}),
        mapped("w:big", box(0, 80, 40, 120), {"highway": "pedestrian", "area": "yes"}),
        mapped("w:small", box(80, 80, 110, 110), {"highway": "pedestrian", "area": "yes"}),
        mapped("w:birch", LineString([(-20, 125), (60, 125)]),
               {"highway": "residential", "name": "Birch Street"}),
    ]
    return world(objs, "read29-courts")


def test_take_the_bigger_of_the_two_picks_from_the_group(courts: StructuredWorldState) -> None:
    """Before: "Take the bigger of the two, ..." was no pick (only "take the one ..." was), so
    its superlative and street were lost and the two plazas tied (london v13 013)."""
    text = "Two plazas stand beside Oak Court. Take the bigger of the two, the one on Birch Street."
    interp, _ = interpret(text)
    assert interp.superlative is not None and interp.superlative.kind == "largest", interp
    assert ("Birch Street", "along") in [(a.phrase, a.relation) for a in interp.anchors]
    assert _leads(courts, text) == ["w:big"] * 3


def test_take_a_road_is_no_pick() -> None:
    """Guard: "take the nearest road" names its own noun, a route, not a pick."""
    interp, _ = interpret("Take the nearest road to the school; the house is on it.")
    assert interp.target_class == "road", interp


@pytest.fixture(scope="module")
def strips() -> StructuredWorldState:
    """Elm Park with three strips of grass in it, at 10, 50 and 90 m from Ash Hall east of it."""
    objs = [
        mapped("w:elm", box(0, 0, 200, 100), {"leisure": "park", "name": "Elm Park"}),
        mapped("w:hall", box(210, 20, 240, 60), {"building": "yes", "name": "Ash Hall"}),
        mapped("w:near", box(170, 10, 200, 90), {"landuse": "grass"}),
        mapped("w:mid", box(130, 10, 160, 90), {"landuse": "grass"}),
        mapped("w:far", box(90, 10, 120, 90), {"landuse": "grass"}),
    ]
    return world(objs, "read29-strips")


@pytest.mark.parametrize("text", [
    "Elm Park has three strips of grass in it; go to the one closest to Ash Hall.",
    "Elm Park has patches of lawn; I want the one closest to Ash Hall.",
])
def test_plural_pieces_of_grass_are_the_group(strips: StructuredWorldState, text: str) -> None:
    """Before: "strips" / "patches" were no measure nouns (only the singulars were), so the park
    that has them was sought and committed (london v13 016)."""
    interp, _ = interpret(text)
    assert (interp.target_class, interp.target_name) == ("grass", None), interp
    assert ("Elm Park", "inside") in [(a.phrase, a.relation) for a in interp.anchors]
    assert _leads(strips, text) == ["w:near"] * 3


def test_a_plural_measure_noun_makes_a_plural_mention() -> None:
    """"two patches of grass" is a group of two, as "two lawns" is."""
    interp, _ = interpret("Fly to the two patches of grass next to the church.")
    assert (interp.target_class, interp.count) == ("grass", 2), interp


@pytest.fixture(scope="module")
def ponds() -> StructuredWorldState:
    """Mill Lake; a 506 m2 pond south-east of it (38 degrees off east: east, but not squarely,
    so no full match); a 4900 m2 lake just east of it, nearer; a tiny pond further east."""
    objs = [
        mapped("w:mill", box(0, 0, 200, 200),
               {"natural": "water", "water": "lake", "name": "Mill Lake"}),
        mapped("w:pond", box(320, -90, 342.5, -67.5), {"natural": "water", "water": "pond"}),
        mapped("w:lake", box(230, 110, 300, 180),
               {"natural": "water", "water": "lake", "name": "Reed Lake"}),
        mapped("w:tiny", box(420, 60, 428, 68), {"natural": "water", "water": "pond"}),
    ]
    return world(objs, "read29-ponds")


def test_a_superlative_is_asked_of_its_set_only(ponds: StructuredWorldState) -> None:
    """Before: the lake and the tiny pond, outside the set the superlative ranks (the pond that
    meets kind and area), were asked "the closest of the candidates?" against that pond alone;
    the lake, nearer, passed on the graph, three Reasoners over, and was committed (vancouver
    v7 005)."""
    text = "The little pond east of Mill Lake, the one nearest to the lake, about 500 m2."
    interp, parse = interpret(text)
    g = ground(interp, parse, ponds, seed=0, instruction=text)
    assert g.candidates[0].object_id == "w:pond"
    reqs = ask(interp, tuple(g.anchors), g.candidates, ponds, reasoner_id="r0")
    asked = {r.object_id for r in reqs}
    # nor looked at: outside the set and under its member on the map facts, neither can be
    # the one nearest (test_ask_superlative_outsiders)
    assert asked == {"w:pond"}, reqs
    for r in reqs:
        geo = parse_geo(r.question)
        assert geo is None or geo[0] != "closest_to" or r.object_id == "w:pond", r
        v = geometric_verdicts(r, ponds)
        assert v is None or v.outcome is not Outcome.PASS or r.object_id == "w:pond", r


def _gardens(with_garden: bool) -> StructuredWorldState:
    """Birch Square; an unnamed leisure=park 40 m off it and, 410 m off, a leisure=garden; a
    playground; a church with a park against it."""
    objs = [
        mapped("w:square", box(0, 0, 40, 40),
               {"highway": "pedestrian", "area": "yes", "name": "Birch Square"}),
        mapped("w:park", box(80, 0, 140, 60), {"leisure": "park"}),
        mapped("w:play", box(60, 80, 80, 100), {"leisure": "playground"}),
        mapped("w:church", box(-100, 0, -70, 30),
               {"amenity": "place_of_worship", "religion": "christian", "building": "church"}),
        mapped("w:yard", box(-140, 0, -102, 30), {"leisure": "park"}),
    ]
    if with_garden:
        objs.append(mapped("w:garden", box(450, 0, 490, 40), {"leisure": "garden"}))
    return world(objs, f"read29-gardens-{with_garden}")


def test_the_garden_nearest_is_a_mapped_garden() -> None:
    """Before: "garden" read any park, so the park nearest to the square was taken over the
    leisure=garden further off (vancouver v7 011)."""
    text = "Find the garden closest to Birch Square."
    interp, _ = interpret(text)
    assert (interp.target_class, interp.target_subtype) == ("park", "garden"), interp
    assert _leads(_gardens(True), text) == ["w:garden"] * 3


@pytest.mark.parametrize(("text", "want"), [
    ("Find the garden closest to Birch Square.", "w:park"),
    ("The small garden right next to the church.", "w:yard"),
])
def test_a_park_is_a_garden_where_none_is_mapped(text: str, want: str) -> None:
    """Guard: with no leisure=garden about, the park is the garden; and a park that meets the
    stated relation stays the garden beside a leisure=garden that does not."""
    assert _leads(_gardens(False), text) == [want] * 3
    if want == "w:yard":
        assert _leads(_gardens(True), text) == [want] * 3


def test_a_garden_places_a_park_where_gardens_are_mapped() -> None:
    """"a small park west of the garden", no place named: where the map tags gardens, the
    garden anchor is one of them and places the park west of it; the parks its word leaves
    open would be any neighbour of any park (`test_ground_unnamed_anchors` keeps the map with
    no garden: there it places nothing)."""
    objs = [
        mapped("w:garden", box(0, 0, 100, 100), {"leisure": "garden"}),
        mapped("w:west", box(-60, 20, -10, 80), {"leisure": "park"}),
        mapped("w:by", box(3000, 0, 3050, 50), {"leisure": "park"}),
        mapped("w:other", box(3060, 0, 3110, 50), {"leisure": "park"}),
    ]
    text = "there's a small park on the west side of the garden. head there please"
    assert _leads(world(objs, "read29-garden-anchor"), text) == ["w:west"] * 3


def test_a_place_that_locates_them_is_no_member_of_the_set() -> None:
    """"In Elm Inn there are two gardens; I want the bigger one": with no full match, the set a
    superlative ranks is the leading band of the objects sought, never the place the reading
    locates them by, though it is a candidate by its name. Before: the band was the Inn's park
    alone, so the two gardens were asked nothing of their size and the small one, placed a
    little better, was committed (london-unseen-v6 014, once a superlative was asked only of its
    set; before that both were asked "largest of [the Inn]")."""
    sws = world([
        mapped("w:inn", box(0, 0, 60, 45), {"leisure": "park", "name": "Elm Inn"}),
        mapped("w:big", box(100, 0, 160, 61), {"leisure": "garden"}),
        mapped("w:small", box(170, 0, 188, 18), {"leisure": "garden"}),
    ], "read29-inn")
    interp, _ = interpret("In Elm Inn there are two gardens; I want the bigger one.")
    assert interp.superlative is not None and interp.superlative.kind == "largest", interp
    cands = (Candidate(object_id="w:inn", score=0.73, justification="named in the instruction"),
             Candidate(object_id="w:big", score=0.53, justification="its map subtype is garden"),
             Candidate(object_id="w:small", score=0.51, justification="its map subtype is garden"))
    inn = Anchor(phrase="Elm Inn", relation="inside", object_ids=("w:inn",), named=True)
    reqs = ask(interp, (inn,), cands, sws, reasoner_id="r0")
    sizes = {r.object_id: (parse_geo(r.question), geometric_verdicts(r, sws)) for r in reqs
             if (g := parse_geo(r.question)) is not None and g[0] == "largest_of"}
    assert set(sizes) == {"w:big", "w:small"}, reqs
    assert sizes["w:big"][0][1] == ("w:small",) and sizes["w:small"][0][1] == ("w:big",)
    assert sizes["w:big"][1].outcome is Outcome.PASS and sizes["w:small"][1].outcome is \
        Outcome.FAIL


def test_a_kind_every_candidate_confirms_is_left_out_of_the_score() -> None:
    """Four gardens by Elm House, all leisure=garden: the kind tells none apart, so "garden"
    ranks them as "park" does (no kind stated). Before (the garden kinds of 3b32764): a fact at
    1.0 in every mean flattened the gaps the relation and area make, an 89 m2 garden came into
    the asked band and the stated area went unasked (porto-unseen-v4 006, lost)."""
    sws = world([
        mapped("w:house", box(0, 0, 30, 30), {"building": "yes", "name": "Elm House"}),
        mapped("w:target", box(-40, 50, -7, 84), {"leisure": "garden"}),    # 1122 m2, 34 off
        mapped("w:north", box(0, 45, 27, 72), {"leisure": "garden"}),       # 729 m2, north
        mapped("w:south", box(20, -60, 50, -30), {"leisure": "garden"}),    # 900 m2, south
        mapped("w:tiny", box(20, 50, 29, 60), {"leisure": "garden"}),       # 90 m2, north
    ], "read30-gardens")

    def scores(text: str) -> dict[str, float]:
        interp, parse = interpret(text)
        g = ground(interp, parse, sws, seed=0, instruction=text)
        return {c.object_id: round(c.score, 6) for c in g.candidates}

    said = scores("small garden just north of Elm House, roughly 1,100 m2")
    assert said == scores("small park just north of Elm House, roughly 1,100 m2"), said
    assert max(said, key=said.__getitem__) == "w:target", said
