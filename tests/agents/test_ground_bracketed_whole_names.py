"""Grounding (issue 11, blind porto-unseen-v5), on an invented map: a name written with its
bracketed other part ("the Elm Wharf (Ash Tower) building") that the map holds whole is the
object both halves stand for, before a namesake of the first half alone. Before: "Elm Wharf"
was the small plaza of that exact name far off, every relation failed for the car park that
backs onto the building, and the tour ran out of budget (porto-unseen-v5 007)."""

from __future__ import annotations

from shapely.geometry import box

from tests.agents.invented_maps import mapped, world
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret


def _sws(with_whole: bool):
    objs = [
        mapped("w:plaza", box(600, 0, 612, 12),
               {"highway": "pedestrian", "area": "yes", "name": "Elm Wharf"}),
        mapped("w:tower", box(0, 0, 80, 60), {"building": "yes", "name": (
            "Elm Wharf (Ash Tower)" if with_whole else "Ash Tower")}),
        mapped("w:target", box(80, 0, 130, 60), {"amenity": "parking",
                                                 "parking": "multi-storey"}),
        mapped("w:other", box(560, 0, 598, 30), {"amenity": "parking",
                                                 "parking": "multi-storey"}),
    ]
    return world(objs, f"read30-bracketed-{with_whole}")


TEXT = "The multi-storey car park backing onto the Elm Wharf (Ash Tower) building."


def test_a_bracketed_name_the_map_holds_whole_is_that_object() -> None:
    interp, parse = interpret(TEXT)
    for seed in range(3):
        g = ground(interp, parse, _sws(True), seed=seed, instruction=TEXT)
        ids = {a.phrase: a.object_ids[:1] for a in g.anchors if a.named}
        assert ids and set(ids.values()) == {("w:tower",)}, ids
        assert g.candidates[0].object_id == "w:target", g.candidates


def test_without_the_whole_name_each_half_stands_as_before() -> None:
    """Guard: where the map holds no "A (B)" name, the halves resolve as they did (the exact
    "Elm Wharf" plaza, and the tower by its own name, which the other half then shares)."""
    interp, parse = interpret(TEXT)
    g = ground(interp, parse, _sws(False), seed=0, instruction=TEXT)
    ids = {a.phrase: a.object_ids[:1] for a in g.anchors if a.named}
    assert ids.get("Ash Tower") == ("w:tower",), ids
