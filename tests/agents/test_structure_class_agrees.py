"""A structure the map tags man_made=<noun> (a mast, a chimney) is read in the class the loader
gives it (`sws.classify.man_made_class`): read as a poi (as the gold readings class it), "a
12-metre mast" with no anchor found no candidate of its class, the masts being loaded as landuse
objects of the SWS. Invented sentences and
an invented map."""

from __future__ import annotations

from shapely.geometry import box

from tests.agents.invented_maps import building, mapped, world
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.sws.classify import classify_area


def test_the_reader_and_the_loader_class_a_mast_and_a_chimney_alike() -> None:
    for word, value in (("mast", "mast"), ("chimney", "chimney")):
        interp, _ = interpret(f"the tall {word} by the works")
        loaded = classify_area({"man_made": value})
        assert loaded is not None
        assert (interp.target_class, interp.target_subtype) == loaded[:2], (word, interp)


def test_a_mast_of_a_stated_height_is_found_without_an_anchor() -> None:
    """Before: 'mast' read as poi/mast, the map's masts were landuse, and no candidate came."""
    sws = world([
        building("w:b1", box(580, 0, 595, 15)), building("w:b2", box(600, 0, 615, 15)),
        mapped("w:low", box(570, 30, 574, 34), {"man_made": "mast", "height": "12"}),
        mapped("w:high", box(470, 30, 474, 34), {"man_made": "mast", "height": "40"}),
    ], "structure-class01")
    text = "a 12-metre mast"
    interp, parse = interpret(text)
    g = ground(interp, parse, sws, seed=0, instruction=text)
    assert [c.object_id for c in g.candidates[:1]] == ["w:low"], g.candidates
