"""A name led by a class word of another language ("Jardin X") says what its giver called the
place, not how the map classes it (issue 11, monaco-unseen-v8 002 and 003). Before: the
leading word made the target a park, so a zoo named "Le Jardin Floral" (said "le jardin floral",
without its article) was only an anchor and unnamed gardens were the candidates; and a bare name
point "Jardin des Cerisiers" by the stated stadium lost to a park "Le Jardin des Cerisiers" in
a town 3 km off, and once the stated places chose the point, the Judge still sought a park
there (its view of grass failed) and committed an unnamed garden. Invented sentences on an
invented map."""

from __future__ import annotations

import pytest
from shapely.geometry import Point, box

from tests.agents.invented_maps import tagged, world
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.sws.classify import classify_point
from worlds_flow.sws.state import StructuredWorldState


@pytest.fixture(scope="module")
def town() -> StructuredWorldState:
    """A zoo point named Le Jardin Floral among two unnamed gardens; a bare name point Jardin
    des Cerisiers 30 m from the Stade Louvel, a bus stop named after it; a park Le Jardin des
    Cerisiers 3 km away."""
    objs = [tagged("n:zoo", Point(0, 0), classify_point, tourism="zoo",
                   name="Le Jardin Floral"),
            tagged("w:g1", box(60, 0, 120, 60), leisure="garden"),
            tagged("w:g2", box(-120, -60, -60, 0), leisure="garden"),
            tagged("w:stade", box(500, 500, 600, 580), leisure="stadium", name="Stade Louvel"),
            tagged("n:label", Point(520, 610), classify_point, name="Jardin des Cerisiers"),
            tagged("w:park", box(3500, 500, 3540, 540), leisure="park",
                   name="Le Jardin des Cerisiers"),
            tagged("w:g3", box(650, 650, 700, 700), leisure="garden"),
            tagged("n:stop", Point(505, 590), classify_point, highway="bus_stop",
                   name="Jardin des Cerisiers")]
    return world(objs, "nameled01", origin=(43.7, 7.4))


@pytest.mark.parametrize(("text", "target"), [
    ("le jardin floral (the flower garden)", "n:zoo"),
    ("In Tolly, near the Stade Louvel: Jardin des Cerisiers, the cherry garden", "n:label"),
])
def test_the_object_carrying_a_name_led_by_a_class_word_is_the_target(
        town: StructuredWorldState, text: str, target: str) -> None:
    reading, parse = interpret(text, seed=0)
    for seed in range(2):
        g = ground(reading, parse, town, seed=seed, instruction=text)
        assert g.candidates and g.candidates[0].object_id == target, g.candidates[:3]
        # its views are checked for what the map holds (a zoo, a name point), not a park
        assert g.target_class == "poi", g.target_class
        # (the bus stop named after the garden, nearer the stadium, is no namesake: it ranks
        # below the named point, asserted first above)
