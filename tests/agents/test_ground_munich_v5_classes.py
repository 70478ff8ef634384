"""Reading and grounding classes of issue 11 found by blind munich-unseen-v5. Invented sentences
on an invented map, one rule per test:

- a spoken opener that is a sentence of its own ("Hi! Could you ...") is no name;
- a German compound name ending in a class word ("Löwenbrunnen": a fountain) says its class,
  and a longer name leading with one ("Amtsgebäude Lindenstraße": a building) is not the street
  it is named for;
- a measure noun of the vocabulary ("a patch of grass") is no slip of another noun ("path").
"""

from __future__ import annotations

import pytest
from shapely.geometry import LineString, Point, box

from tests.agents.invented_maps import building, mapped, world
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret, parse_instruction
from worlds_flow.sws.state import StructuredWorldState


@pytest.fixture(scope="module")
def town() -> StructuredWorldState:
    """The street 'Marktgasse' with the fountain 'Löwenbrunnen' 12 m north of it and an unnamed
    fountain 5 m south; the buildings 'Amtsgebäude Lindenstraße, Grundbuchamt' and 'Amtsgebäude
    Birkenstraße' with a 1200 m2 grass patch 6 m from each between them; 300 m east the streets
    'Lindenstraße' and 'Birkenstraße' with another 1200 m2 grass patch between them."""
    objs = [
        mapped("w:markt", LineString([(-200, 500), (200, 500)]),
               {"highway": "residential", "name": "Marktgasse"}),
        mapped("n:loewe", Point(60, 512), {"amenity": "fountain", "name": "Löwenbrunnen"}),
        mapped("n:plain", Point(-40, 495), {"amenity": "fountain"}),
        building("w:amt1", box(0, 0, 40, 30), "government",
                 name="Amtsgebäude Lindenstraße, Grundbuchamt"),
        building("w:amt2", box(80, 0, 120, 30), "government", name="Amtsgebäude Birkenstraße"),
        mapped("w:grass", box(46, 0, 74, 43), {"landuse": "grass"}),
        mapped("w:linden", LineString([(300, -100), (300, 200)]),
               {"highway": "residential", "name": "Lindenstraße"}),
        mapped("w:birken", LineString([(400, -100), (400, 200)]),
               {"highway": "residential", "name": "Birkenstraße"}),
        mapped("w:decoy", box(320, 0, 380, 20), {"landuse": "grass"}),
    ]
    return world(objs, "munichv5a01", origin=(48.1, 11.5))


def _leads(sws: StructuredWorldState, text: str) -> list[str]:
    interp, parse = interpret(text)
    return [ground(interp, parse, sws, seed=s, instruction=text).candidates[0].object_id
            for s in range(3)]


def test_an_opener_of_its_own_sentence_is_no_name(town: StructuredWorldState) -> None:
    """Before: "Hi!" read a place named "Hi" as the target's name, and the fountain named in the
    next sentence was lost."""
    text = ("Hi! Could you fly over to the Löwenbrunnen? It's a little fountain right by the "
            "street called Marktgasse.")
    p = parse_instruction(text)
    assert p.target_name == "Löwenbrunnen"
    assert "Hi" not in [a.phrase for a in p.anchors]
    assert _leads(town, text) == ["n:loewe"] * 3


@pytest.mark.parametrize(("name", "cls"), [
    ("Löwenbrunnen", ("water", "fountain")), ("Liesl-Karlstadt-Brunnen", ("water", "fountain")),
    ("Marienkirche", ("place_of_worship", None)),
    ("Amtsgebäude Lindenstraße", ("building", None))])
def test_a_german_compound_says_the_class_of_its_name(name: str,
                                                      cls: tuple[str, str | None]) -> None:
    """Before: a name ending in -brunnen or -kirche had no class, and "Amtsgebäude Lindenstraße"
    read a street (its last word's -straße)."""
    a = parse_instruction(f"the tree near the {name}").anchors[0]
    assert (a.phrase, a.head_class, a.head_subtype) == (name, *cls)


def test_a_street_compound_stays_a_street() -> None:
    """A compound street name with a class word inside it is still the street."""
    a = parse_instruction("the tree near the Brunnenstraße").anchors[0]
    assert a.head_class == "road"


@pytest.mark.parametrize("text", ["the patch of grass near Marktgasse",
                                  "a patch of lawn near Marktgasse"])
def test_a_measure_noun_is_no_slip(text: str) -> None:
    """Before: "patch", outside the known words, was read as a slip of "path": a footway was
    sought and the grass became an anchor."""
    assert interpret(text)[0].target_class == "grass"


def test_grass_between_two_buildings_named_for_streets(town: StructuredWorldState) -> None:
    """Before: the target read "path" (a footway, the grass an anchor), so no grass was sought;
    the grass between the two buildings, not the one between their streets, is meant."""
    text = ("the patch of grass, about 1200 m2, lying between the Amtsgebäude Lindenstraße and "
            "the Amtsgebäude Birkenstraße")
    assert _leads(town, text) == ["w:grass"] * 3
