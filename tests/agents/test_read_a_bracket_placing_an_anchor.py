"""A bracket right after an anchor that says which of its name it is ("out of the four in
Lindenhof Garden (the one on Quittengasse)") places that anchor, not the target: the target is
near the street, as for any anchor of an anchor, not along it. Before, the bracket's "on" put the
target along the street (within 15 m), which failed the tree of the four nearest the passage.
Issue 11 (london-unseen-v15 011). Invented sentences on an invented map."""

from __future__ import annotations

from shapely.geometry import LineString, Point, box

from tests.agents.invented_maps import mapped, tagged, world
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.sws.classify import classify_point

_TEXT = ("I want the tree nearest Birnengang, out of the four in Lindenhof Garden (the one on "
         "Quittengasse).")


def _relations(text: str) -> dict[str, str]:
    interp, _parse = interpret(text)
    return {a.phrase: a.relation for a in interp.anchors}


def test_the_bracket_places_the_garden_not_the_tree() -> None:
    assert _relations(_TEXT) == {"Birnengang": "near", "Lindenhof Garden": "inside",
                                 "Quittengasse": "near"}


def test_a_street_the_target_is_on_still_holds_it() -> None:
    """(as before) no bracket: the tree is on the street."""
    rel = _relations("The tree in Lindenhof Garden on Quittengasse nearest Birnengang.")
    assert rel.get("Quittengasse") != "near", rel


def test_the_tree_of_the_four_nearest_the_passage_leads() -> None:
    """Four trees in the garden 'Lindenhof Garden' (60 x 45 m) along the street 'Quittengasse';
    the one nearest the passage 'Birnengang' (east of the garden) stands 40 m from the street.
    Before: it failed 'along Quittengasse' and a tree by the street led."""
    objs = [mapped("w:street", LineString([(-50, 0), (150, 0)]),
                   {"highway": "tertiary", "name": "Quittengasse"}),
            mapped("w:garden", box(0, 5, 60, 50), {"leisure": "garden",
                                                   "name": "Lindenhof Garden"}),
            mapped("w:passage", LineString([(75, -10), (75, 80)]),
                   {"highway": "footway", "name": "Birnengang"}),
            tagged("n:t1", Point(10, 9), classify_point, natural="tree"),
            tagged("n:t2", Point(30, 10), classify_point, natural="tree"),
            tagged("n:t3", Point(20, 35), classify_point, natural="tree"),
            tagged("n:t4", Point(56, 40), classify_point, natural="tree"),
            tagged("n:out", Point(-20, 4), classify_point, natural="tree")]
    town = world(objs, "bracket01", origin=(51.5, -0.1))
    interp, parse = interpret(_TEXT)
    leads = {ground(interp, parse, town, seed=s, instruction=_TEXT).candidates[0].object_id
             for s in range(3)}
    assert leads == {"n:t4"}, leads
