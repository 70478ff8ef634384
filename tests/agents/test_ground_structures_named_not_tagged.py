"""A structure the map names but does not tag: a palace's yards drawn with their names only
(tourism=attraction) beside yards tagged man_made=courtyard whose names end in the same word
("-hof") are courtyards too, learnt from the map's own tagged names (blind munich-unseen-v7
005, issue 11: the Comitéhof, north of the court church inside the Residenz, was no
candidate of "the courtyard"). Invented map, objects classified by the loader's own rule."""

from __future__ import annotations

from shapely.geometry import box

from tests.agents.invented_maps import tagged, world
from worlds_flow.agents.grounding.structure_names import named_as, structure_heads
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret


def _burg(*extra):
    return [
        tagged("osm:relation/1", box(0, 0, 300, 300), tourism="attraction", historic="castle",
               name="Alte Burg"),
        tagged("osm:way/2", box(120, 120, 170, 150), amenity="place_of_worship",
               building="church", religion="christian", name="Marktkirche"),
        tagged("osm:way/10", box(20, 120, 70, 170), man_made="courtyard", name="Brunnenhof"),
        tagged("osm:way/11", box(120, 20, 170, 70), man_made="courtyard", name="Gartenhof"),
        # untagged, named with the tagged yards' word, on the church's north side
        tagged("osm:way/12", box(130, 170, 160, 195), tourism="attraction", name="Kanzleihof"),
        *extra,
    ]


def test_a_yard_named_like_the_tagged_ones_is_a_courtyard() -> None:
    sws = world(_burg(), "burg-hof1", origin=(48.1, 11.6))
    text = "The courtyard on the north side of the Marktkirche, inside the Alte Burg."
    interp, parse = interpret(text)
    g = ground(interp, parse, sws, seed=0, instruction=text)
    ids = [c.object_id for c in g.candidates]
    assert ids and ids[0] == "osm:way/12", g.candidates


def test_the_word_is_learnt_from_two_tagged_names_only() -> None:
    sws = world(_burg(tagged("osm:way/13", box(130, 200, 160, 220), tourism="attraction",
                             name="Schatzkammer")), "burg-hof2", origin=(48.1, 11.6))
    heads = structure_heads(sws, "courtyard")
    assert "hof" in heads and "tenhof" not in heads  # Brunnenhof / Gartenhof: up to "-enhof"
    assert named_as(sws.get("osm:way/12"), heads)
    assert not named_as(sws.get("osm:way/13"), heads)  # no "-hof": no courtyard
    lone = world([tagged("osm:way/10", box(0, 0, 50, 50), man_made="courtyard",
                         name="Brunnenhof"),
                  tagged("osm:way/12", box(60, 0, 90, 30), tourism="attraction",
                         name="Kanzleihof")], "burg-hof3", origin=(48.1, 11.6))
    assert structure_heads(lone, "courtyard") == frozenset()  # one tagged name: no word
