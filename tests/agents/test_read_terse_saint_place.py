"""A terse lower-case label 'NAME CLASS, PLACE' whose place opens with a saint's title ("hallam
statue, st brannocks churchyard"): in a text written wholly in lower case, "st" before a name
word is the saint's, the first word of the place's name (as "St Brannocks Churchyard" is), not a
road head that leaves the item no name; and the place's item keeps its class word after a comma
as it does after "in" ("tallmark park", not "tallmark"). Before, the label was not read as one:
the statue's name and its place were both lost and any point of interest nearby led (issue 11,
blind london-unseen-v16 000). Invented sentences and map."""

from __future__ import annotations

import pytest
from shapely.geometry import Point, box

from tests.agents.invented_maps import tagged, world
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.sws.classify import classify_area, classify_point

LABELS = (
    ("hallam statue, st brannocks churchyard", "hallam", "statue", "st brannocks churchyard"),
    ("edda voss fountain, st kellens park", "edda voss", "fountain", "st kellens park"),
    ("vellmor statue, tallmark park", "vellmor", "statue", "tallmark park"),
)


@pytest.mark.parametrize(("text", "name", "noun", "place"), LABELS)
def test_the_label_names_the_target_and_its_saints_place(text: str, name: str, noun: str,
                                                         place: str) -> None:
    interp, _parse = interpret(text)
    assert interp.target_name == name, interp
    assert interp.target == noun, interp
    assert place in {a.phrase for a in interp.anchors}, interp.anchors


def test_the_named_statue_leads() -> None:
    sws = world([
        tagged("w:yard", box(0, 0, 80, 60), classify_area, leisure="garden",
               name="St Brannock's Churchyard"),
        tagged("n:hallam", Point(30, 30), classify_point, tourism="artwork",
               artwork_type="statue", name="Hallam"),
        tagged("n:other", Point(60, 20), classify_point, tourism="artwork",
               artwork_type="statue", name="Saint Brannock"),
        tagged("n:shop", Point(90, 70), classify_point, shop="bakery", name="Crumbs"),
    ], "tersesaint001")
    text = LABELS[0][0]
    interp, parse = interpret(text)
    g = ground(interp, parse, sws, seed=0, instruction=text)
    assert g.candidates[0].object_id == "n:hallam", g.candidates


@pytest.mark.parametrize(("text", "name", "cls"), [
    ("bench, st kellens close", "st kellens close", "road"),
    ("the oak on st brannocks way by the pond", "st brannocks way", "road"),
    ("the car park behind st wendrons school", "st wendrons school", "school"),
])
def test_a_lower_case_saint_name_keeps_its_title(text: str, name: str, cls: str) -> None:
    """A lower-case place opening with a saint's title and ending in a head ("st kellens close",
    a street; "st wendrons school") is one named place, the title its first word. Before, "st"
    (a street word too) was left out: "kellens close" was read, or the school was no name."""
    i, _ = interpret(text)
    said = [(a.phrase, a.cls, a.named) for a in i.anchors]
    assert (name, cls, True) in said, said
