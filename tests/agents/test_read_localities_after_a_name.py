"""The town or district set after a named target as in an address ("place de la liberation,
beausoleil, on boulevard de la republique"): the locality it lies in, an anchor inside that named
place, neither the target's name nor a second target. Issue 11, blind monaco-unseen-v4 012.
Invented sentences and maps."""

from __future__ import annotations

import pytest
from shapely.geometry import LineString, box

from tests.agents.invented_maps import mapped, world
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret


@pytest.mark.parametrize(("text", "town"), [
    ("place de la liberation, beausoleil, on boulevard de la republique", "beausoleil"),
    ("St Mary church, Islington, on Upper Street", "Islington"),
    ("Elm Gardens, Kensington, next to Ladbroke Road", "Kensington"),
])
def test_a_locality_between_commas_after_the_name_is_an_anchor_inside_it(text: str,
                                                                         town: str) -> None:
    """Before: the locality went unread (dropped, no anchor)."""
    interp, _ = interpret(text)
    hit = [a for a in interp.anchors if a.phrase == town]
    assert [(a.relation, a.named) for a in hit] == [("inside", True)], interp.anchors
    assert interp.target_name is not None and town not in interp.target_name


@pytest.mark.parametrize("text", [
    "The Red Lion, a pub, on Mill Road",  # what it is, not where
    "Tesco, two-storey, on Mill Road",
    "Hotel Alpha, Kiasma, and Elm Road",  # a list: no relation after the second comma
    "the loading dock behind the Safeway, on Fifteenth Avenue",  # no name opens the sentence
])
def test_no_locality_where_the_words_between_commas_say_something_else(text: str) -> None:
    interp, _ = interpret(text)
    assert all(a.relation != "inside" for a in interp.anchors), interp.anchors


def _two_squares():
    """Two squares named Place de la Liberation on one boulevard: one inside the town of
    Beausoleil, one outside it."""
    return world([
        mapped("r:town", box(0, 0, 200, 200), {"place": "town", "name": "Beausoleil"}),
        mapped("w:road", LineString([(-300, 100), (300, 100)]),
               {"highway": "tertiary", "name": "Boulevard de la Republique"}),
        mapped("w:in", box(90, 105, 120, 130), {"place": "square",
                                               "name": "Place de la Liberation"}),
        mapped("w:out", box(-260, 105, -230, 130), {"place": "square",
                                                   "name": "Place de la Liberation"}),
    ], "locality-squares")


def test_the_square_in_the_town_said_is_the_one_sought() -> None:
    text = "place de la liberation, beausoleil, on boulevard de la republique"
    interp, parse = interpret(text)
    g = ground(interp, parse, _two_squares(), seed=0, instruction=text)
    assert g.candidates[0].object_id == "w:in", g.candidates
