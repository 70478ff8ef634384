"""A way told with its verb left out ("Through the old village: up X, then turn onto Y; the church
on that street") passes through its first street as "Head up X, then turn onto Y;" does
(`way.walked_before_a_turn`): X is left at the turn, only Y is the target's street (issue 11,
monaco-unseen-v6 017 kept "near Rue Principale"). The CityNav golds mark a route's earlier
street optional (heldout5 #8, heldout26 #24): dropping it is a right reading. Invented
sentences and map."""

from __future__ import annotations

import pytest
from shapely.geometry import LineString, box

from tests.agents.invented_maps import tagged, world
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.sws.classify import classify_line


def _anchors(text: str) -> set[tuple[str, str | None]]:
    interp, _parse = interpret(text)
    return {(a.phrase, a.relation) for a in interp.anchors}


@pytest.mark.parametrize("text", [
    "Up Elm Road, then turn left into Mill Lane; the pub on that street.",
    "Through the old town: up Elm Road, then turn onto Mill Lane; the pub on that street.",
    "Down Elm Road and turn right onto Mill Lane: the pub there.",
    "Along Elm Road, then right into Mill Lane; the pub there.",  # (before: along Elm Road)
    "Down Elm Road and left into Mill Lane; the pub on it.",
])
def test_the_street_of_a_verbless_way_before_its_turn_is_passed(text: str) -> None:
    """Before: Elm Road was a (weak) near anchor."""
    assert _anchors(text) == {("Mill Lane", "along")}, _anchors(text)


@pytest.mark.parametrize("text", [
    "Up Elm Road, past the church; the pub there.",  # no turn: the way stays on Elm Road
    "The pub up Elm Road, then turn left into Mill Lane.",  # no way opens the sentence
])
def test_a_street_with_no_turn_off_it_or_no_way_stays(text: str) -> None:
    assert ("Elm Road", "near") in _anchors(text), _anchors(text)


def test_the_pub_far_along_the_street_turned_into_leads() -> None:
    """Elm Road up to Mill Lane; a pub 450 m along Mill Lane (the only one on it) and one at the
    corner, 25 m back from Mill Lane on Elm Road. Before: the corner pub, near Elm Road, led."""
    objs = [tagged("w:elm", LineString([(0, 0), (0, 400)]), classify_line,
                   highway="residential", name="Elm Road"),
            tagged("w:mill", LineString([(0, 400), (600, 400)]), classify_line,
                   highway="residential", name="Mill Lane"),
            tagged("w:far", box(445, 405, 455, 415), amenity="pub"),
            tagged("w:corner", box(4, 370, 14, 380), amenity="pub")]
    town = world(objs, "verbless01")
    text = "Up Elm Road, then turn left into Mill Lane; the pub on that street."
    interp, parse = interpret(text)
    leads = {ground(interp, parse, town, seed=s, instruction=text).candidates[0].object_id
             for s in range(3)}
    assert leads == {"w:far"}, leads
