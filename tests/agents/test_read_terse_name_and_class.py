"""Reading class of issue 11 (blind monaco-unseen-v6 000): a terse lower-case label whose first
item is a name then the class word of what it names ("kettle statue, place du vallon"), the
rest its places. Invented sentences, names and maps."""

from __future__ import annotations

import pytest
from shapely.geometry import Point, box

from tests.agents.invented_maps import tagged, world
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.sws.classify import classify_point


@pytest.mark.parametrize(("text", "name", "place"), [
    ("kettle statue, place du vallon", "kettle", "place du vallon"),
    ("brindle fountain, ashby", "brindle", "ashby"),
    ("kettle statue, place du vallon.", "kettle", "place du vallon"),
])
def test_a_terse_label_name_then_class_names_the_target(text: str, name: str,
                                                        place: str) -> None:
    """Before: "kettle statue, place du vallon" read no name in the first item (a class word in
    it made the label no terse one), so only the class was sought; the words before the class
    word name the object, as "Kettle statue, Place du Vallon" does."""
    interp, _ = interpret(text)
    phrases = [a.phrase for a in interp.anchors]
    assert name in phrases and place in phrases, interp


def test_a_lower_case_sentence_with_a_class_word_opens_no_name() -> None:
    """Guard: "hey, could you find the statue" is no terse label ("hey" names nothing)."""
    interp, _ = interpret("hey, could you find the statue")
    assert not any(a.phrase == "hey" for a in interp.anchors), interp


def test_a_terse_label_name_then_class_grounds_the_named_statue() -> None:
    """Before: the statues in the square ranked by their distance alone (no name read), a
    memorial first; the statue the map names Kettle is the target."""
    sws = world([
        tagged("osm:way/1", box(0, 0, 80, 60), place="square", highway="pedestrian",
               area="yes", name="Place du Vallon"),
        tagged("osm:node/2", Point(40, 30), classify_point, tourism="artwork",
               artwork_type="statue", name="Kettle Statue"),
        tagged("osm:node/3", Point(20, 20), classify_point, tourism="artwork",
               artwork_type="statue", name="Other Statue"),
        tagged("osm:node/4", Point(60, 40), classify_point, historic="memorial",
               memorial="statue", name="Brass Memorial"),
        tagged("osm:relation/5", box(30, 20, 50, 40), historic="castle", name="Palais du Vallon"),
    ], "vallon000001")
    text = "kettle statue, place du vallon"
    interp, parse = interpret(text)
    g = ground(interp, parse, sws, seed=0, instruction=text)
    assert g.candidates and g.candidates[0].object_id == "osm:node/2", g.candidates
