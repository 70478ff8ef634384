"""Issue 11, london-unseen-v12 006 / 010 / 011, four classes. Where every object of the kind
stands ("the pier on the river") tells none apart; a column is a monument's form ("a tall
column standing in the square"), not the unit a car park's rows are counted in; "Find it, it's
north of X" places the target (no restart of "it" in "it, it's"); a name the map gives to a few
pieces, or one resolved without its class word ("the X Bar gateway"), is the piece by the other
places, the piece that holds one of them first. Invented sentences and maps."""

from __future__ import annotations

from types import MappingProxyType

from shapely.geometry import LineString, Point, box

from tests.agents.invented_maps import building, mapped
from tests.agents.reading_views import anchors_of
from worlds_flow.agents.grounding.kinds import subtype_fact
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.agents.reading.speech import fluent
from worlds_flow.geo import LocalFrame
from worlds_flow.sws.model import WorldObject
from worlds_flow.sws.prior import PriorLayer
from worlds_flow.sws.state import StructuredWorldState

SEEDS = (0, 7919, 15838, 23757, 31676)  # the five Reasoners' seeds


def _world(objs: list[WorldObject], tag: str) -> StructuredWorldState:
    return StructuredWorldState(PriorLayer.from_objects(objs, LocalFrame(51.51, -0.1),
                                                        source=f"memory:{tag}", content_hash=tag))


def _line(oid: str, cls: str, sub: str, geom, name: str) -> WorldObject:
    return WorldObject(id=oid, cls=cls, subtype=sub, footprint=geom, also=(),
                       names=MappingProxyType({"name": name}),
                       tags=MappingProxyType({"name": name}))


def _leads(sws: StructuredWorldState, text: str) -> list[str]:
    out = []
    for seed in SEEDS:
        interp, parse = interpret(text, seed=seed)
        g = ground(interp, parse, sws, seed=seed, instruction=text)
        out.append(g.candidates[0].object_id)
    return out


def _anchor_ids(sws: StructuredWorldState, text: str, phrase: str) -> list[tuple[str, ...]]:
    out = []
    for seed in SEEDS:
        interp, parse = interpret(text, seed=seed)
        g = ground(interp, parse, sws, seed=seed, instruction=text)
        out.append(next(a.object_ids for a in g.anchors if a.phrase == phrase))
    return out


# --- a pier on the river ------------------------------------------------------------------------
def _piers() -> StructuredWorldState:
    stream = _line("w:fleet", "waterway", "river", LineString([(0, 0), (0, 300)]), "The Fleet")
    big = mapped("w:big", box(20, -10, 60, 4), {"man_made": "pier", "area": "yes"})  # 560 m²
    mid = mapped("w:mid", box(400, -10, 417, 0), {"man_made": "pier", "area": "yes"})  # 170 m²
    tiny = mapped("w:tiny", box(600, -10, 604, -6), {"man_made": "pier", "area": "yes"})
    shop = mapped("w:shop", box(10, 40, 23, 53), {"landuse": "retail"})  # 169 m², by the stream
    return _world([stream, big, mid, tiny, shop], "piers-v12")


def test_the_pier_on_the_river_is_sought_by_its_size_not_by_a_stream() -> None:
    """Before: "the river" was the one waterway the map holds (a buried stream), every pier
    but the large one lay beyond reach of it, and the landuse plots by the stream led."""
    text = "find the pier on the river that is roughly 170 square metres"
    assert _leads(_piers(), text) == ["w:mid"] * len(SEEDS)


def test_a_named_river_still_places_the_pier() -> None:
    """Guard: a named river is a place the words choose, not what a pier is."""
    interp, parse = interpret("the pier on The Fleet")
    g = ground(interp, parse, _piers(), seed=0, instruction="the pier on The Fleet")
    assert [a.object_ids for a in g.anchors] == [("w:fleet",)]


# --- a column -----------------------------------------------------------------------------------
def test_a_column_standing_in_a_square_is_sought() -> None:
    """Before: "column" was no object word, and "the square" it stands in was the target."""
    interp, _p = interpret("In Elm Square there's a tall column standing in the square.")
    assert (interp.target_class, interp.target_subtype) == ("poi", "column")
    assert [(a.phrase, a.relation) for a in interp.anchors] == [("Elm Square", "inside")]


def test_a_counted_column_of_cars_is_no_monument() -> None:
    """Guard: the column a car park's rows are counted in, and a portico's columns."""
    for text in ("red car at the top of the 3rd column from the left in the car park of the "
                 "Elm Tavern", "the blue car in the leftmost column of cars in the parking lot",
                 "It's the parking lot for the church. The church is the white one with the "
                 "columns."):
        assert all(a[2] != "poi" for a in anchors_of(text)), text


def test_a_column_is_a_monument_of_that_form() -> None:
    """Its form tag confirms the word (memorial=column, artwork_type=column); a monument whose
    form the map leaves unsaid is an open match; a museum is none."""
    def poi(tags: dict[str, str]) -> WorldObject:
        return mapped("n:x", Point(0, 0), {"name": "X", **tags})
    assert subtype_fact(poi({"historic": "memorial", "memorial": "column"}), "column") == 1.0
    assert subtype_fact(poi({"tourism": "artwork", "artwork_type": "column"}), "column") == 1.0
    assert subtype_fact(poi({"historic": "monument"}), "column") == 0.5
    assert subtype_fact(poi({"tourism": "museum"}), "column") < 0.5


# --- "Find it, it's north of X" -----------------------------------------------------------------
def test_it_said_twice_is_no_restart() -> None:
    """Before: "it, it's" read as the restart "it, it" and left "Find it's north of X"."""
    assert fluent("Find it, it's north of Elm Bar.") == "Find it, it's north of Elm Bar."
    assert fluent("the, the red car") == "the red car"


def test_a_request_for_it_opens_a_clause_about_the_target() -> None:
    """Before: "Find it, it's north of X" was a sentence of another subject: no anchor."""
    got = anchors_of("There's a statue. Find it, it's north of Elm Bar.")
    assert ("Elm Bar", "north_of") in [a[:2] for a in got], got


# --- a name in pieces, a name resolved without its class word ----------------------------------
def _gardens() -> StructuredWorldState:
    park = mapped("w:park", box(0, 0, 60, 45), {"leisure": "park",
                                                "name": "Elm Embankment Gardens"})
    paved = mapped("w:paved", box(150, 0, 180, 27), {"highway": "pedestrian", "area": "yes",
                                                    "name": "Elm Embankment Gardens"})
    ada = mapped("n:ada", Point(30, 20), {"historic": "monument", "name": "Ada Lovelace"})
    other = mapped("n:other", Point(45, 30), {"historic": "monument", "name": "Other Person"})
    return _world([park, paved, ada, other], "gardens-v12")


def test_the_piece_of_a_name_that_holds_the_named_target_is_the_anchor() -> None:
    """Before: the seed chose between the garden the statue stands in and the paved piece of
    the same name 90 m off, the statue failed "along" the paved piece, and the Judge committed
    another statue of the garden."""
    text = "the Ada Lovelace monument in Elm Embankment Gardens"
    assert _anchor_ids(_gardens(), text, "Elm Embankment Gardens") == [("w:park",)] * len(SEEDS)
    assert _leads(_gardens(), text) == ["n:ada"] * len(SEEDS)


def _gateway() -> StructuredWorldState:
    square = mapped("w:sq", box(0, 0, 80, 60), {"highway": "pedestrian", "area": "yes",
                                                "name": "Elm Square"})
    here = building("w:bar", box(30, -15, 45, -5), name="Harrow Bar")
    far = building("w:bar2", box(900, 0, 920, 30), name="Harrow Bar")
    column = mapped("n:col", Point(38, 30), {"historic": "monument", "name": "Elm Column"})
    west = mapped("n:west", Point(5, 5), {"historic": "monument", "name": "Shepherd"})
    return _world([square, here, far, column, west], "gateway-v12")


def test_a_name_resolved_without_its_class_word_is_the_one_by_the_other_places() -> None:
    """Before: "the Harrow Bar gateway" matched no name as written, so the namesakes by the
    other places were never looked for and the seed kept the one 900 m off."""
    text = "the monument in Elm Square just north of the Harrow Bar gateway"
    assert _anchor_ids(_gateway(), text, "Harrow Bar gateway") == [("w:bar",)] * len(SEEDS)
    assert _leads(_gateway(), text) == ["n:col"] * len(SEEDS)
