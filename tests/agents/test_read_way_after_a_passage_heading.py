"""Reading class of issue 11 (blind monaco-unseen-v6 017): a way said with no verb, after a
heading of where it passes ("Through the old town: up A, then turn onto B; the church on that
street"), tells the way, not the sought object. Invented sentences, names and maps."""

from __future__ import annotations

import pytest
from shapely.geometry import LineString, box

from tests.agents.invented_maps import tagged, world
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.sws.classify import classify_line


@pytest.mark.parametrize("text", [
    "Through the old town: up Rue Haute, then turn onto Rue du Four; the church on that street.",
    "Up Rue Haute, then turn onto Rue du Four; the church on that street.",
    "Across the old quarter: along Elm Road, then right onto Oak Lane; the church there.",
])
def test_a_way_after_a_passage_heading_tells_the_way(text: str) -> None:
    """Before: "Through the old town:" before the way, or "onto" for "into", left the way read
    as the sought object (the whole sentence the target, no class) and "Through" a name; the
    church is sought, along the street turned onto."""
    interp, _ = interpret(text)
    assert interp.target_class == "place_of_worship", interp
    anchors = [(a.phrase, a.relation) for a in interp.anchors]
    assert ("Rue du Four", "along") in anchors or ("Oak Lane", "along") in anchors, interp
    assert not any(a.phrase.lower() in ("through", "across") for a in interp.anchors), interp


def test_a_passage_heading_with_no_way_after_it_is_no_way() -> None:
    """Guard: "Through the gate: the church on Rue du Four." has no way after its colon."""
    interp, _ = interpret("Through the gate: the church on Rue du Four.")
    assert interp.target_class == "place_of_worship", interp


def test_a_way_after_a_passage_heading_grounds_the_church_on_the_last_street() -> None:
    """Before: no target class, so the parking by the first street ranked first; the church
    along the street turned onto is the target."""
    sws = world([
        tagged("osm:way/1", LineString([(0, 0), (0, 200)]), classify_line,
               highway="pedestrian", name="Rue Haute"),
        tagged("osm:way/2", LineString([(0, 200), (200, 200)]), classify_line,
               highway="pedestrian", name="Rue du Four"),
        tagged("osm:way/3", box(100, 202, 130, 230), amenity="place_of_worship",
               building="church", name="Eglise Sainte-Claire"),
        tagged("osm:way/4", box(5, 60, 30, 90), amenity="parking"),
        tagged("osm:way/5", box(400, 0, 430, 30), amenity="place_of_worship",
               building="church", name="Chapelle du Port"),
    ], "fourway00001")
    text = "Through the old town: up Rue Haute, then turn onto Rue du Four; the church on " \
           "that street."
    interp, parse = interpret(text)
    g = ground(interp, parse, sws, seed=0, instruction=text)
    assert g.candidates and g.candidates[0].object_id == "osm:way/3", g.candidates
