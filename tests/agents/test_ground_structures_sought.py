"""A target of a structure word the map tags man_made=<noun> (issue 11, munich-unseen-v6/013:
"The X has two towers. Go to the north one.", the cathedral's towers drawn as man_made=tower
building parts, so landuse objects of the SWS that the word's class, building, never finds):
the structures the map tags so near the anchors are candidates whatever their class, as a
generic anchor of that word already is (`grounding.generic`). Invented sentences and maps."""

from __future__ import annotations

import pytest
from shapely.geometry import box

from tests.agents.invented_maps import building, mapped, world
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.sws.state import StructuredWorldState


def _grounded(text: str, sws: StructuredWorldState, seed: int = 0):
    interp, parse = interpret(text)
    return ground(interp, parse, sws, seed=seed, instruction=text)


@pytest.fixture(scope="module")
def abbey() -> StructuredWorldState:
    """The church "Saint Ortwin Abbey" (80 x 30 m) with two tower parts at its west end
    (man_made=tower + building:part=tower, 10 x 10 m each, one by the north wall, one by the
    south), plain buildings and a house around it, and a chimney (man_made=chimney) drawn as
    a building part by a works hall north of the square ("Tanner Square"), and a radio mast
    (man_made=mast, drawn as a small area) beside it."""
    return world([
        mapped("w:abbey", box(0, 0, 80, 30), {"amenity": "place_of_worship",
                                              "religion": "christian", "building": "church",
                                              "name": "Saint Ortwin Abbey"}),
        mapped("w:north", box(1, 19, 11, 29), {"man_made": "tower", "building:part": "tower"}),
        mapped("w:south", box(1, 1, 11, 11), {"man_made": "tower", "building:part": "tower"}),
        building("w:b1", box(-30, 40, -15, 55)), building("w:b2", box(90, 0, 105, 15)),
        building("w:b3", box(-30, -25, -15, -10)), building("w:h1", box(20, 45, 32, 57),
                                                             use="house"),
        mapped("w:sq", box(500, 0, 560, 60), {"place": "square", "name": "Tanner Square"}),
        building("w:works", box(500, 80, 560, 110), use="industrial"),
        mapped("w:chimney", box(548, 98, 552, 102), {"man_made": "chimney",
                                                     "building:part": "yes"}),
        building("w:b4", box(580, 0, 595, 15)),
        mapped("w:mast", box(570, 30, 574, 34), {"man_made": "mast"}),
    ], "ground35-structures")


@pytest.mark.parametrize(("text", "want"), [
    ("Saint Ortwin Abbey has two towers. Go to the north one.", "w:north"),
    ("Saint Ortwin Abbey has two towers. Go to the south one.", "w:south"),
    ("Saint Ortwin Abbey has two towers; take the southern one.", "w:south")])
def test_a_tower_part_of_a_church_is_a_tower_sought(abbey: StructuredWorldState, text: str,
                                                    want: str) -> None:
    """Before: 'tower' read as a building, so only the plain buildings around were
    candidates and neither tower part (landuse/tower) was ever asked about."""
    for seed in range(3):
        g = _grounded(text, abbey, seed)
        ids = [c.object_id for c in g.candidates]
        assert {"w:north", "w:south"} <= set(ids), g.candidates
        assert ids[0] == want, g.candidates


def test_a_building_word_the_map_never_tags_man_made_stays_buildings(
        abbey: StructuredWorldState) -> None:
    """"the house next to Saint Ortwin Abbey": no man_made=house, so the tower parts stay out
    and the house leads."""
    g = _grounded("the house next to Saint Ortwin Abbey", abbey)
    ids = [c.object_id for c in g.candidates]
    assert not {"w:north", "w:south"} & set(ids), g.candidates
    assert ids[0] == "w:h1", g.candidates


@pytest.mark.parametrize(("text", "want"), [("the mast next to Tanner Square", "w:mast"),
                                            ("the chimney north of Tanner Square", "w:chimney")])
def test_other_structure_words_find_their_structures(abbey: StructuredWorldState, text: str,
                                                     want: str) -> None:
    """A mast drawn as an area, a structure of its word: before, none
    was a candidate (and the chimney part, of the class its word reads, stays found)."""
    g = _grounded(text, abbey)
    assert g.candidates and g.candidates[0].object_id == want, g.candidates


def test_the_judge_commits_to_a_tower_part_the_reasoners_ask_about(
        abbey: StructuredWorldState) -> None:
    """Before: both tower parts passed their checks, yet the Judge kept only objects of the
    class the word reads (building) and committed to a plain building no one asked about."""
    from worlds_flow.agents.base import make_agents
    from worlds_flow.records import Outcome, ReasonerRecord, Verdict

    text = "Saint Ortwin Abbey has two towers. Go to the north one."
    recs = []
    for k in range(3):
        g = _grounded(text, abbey, k)
        interp, _ = interpret(text)
        recs.append(ReasonerRecord(reasoner_id=f"r{k}", seed=k, interpretation=interp,
                                   candidates=tuple(g.candidates)))
    vs = [Verdict(request_id=f"r{k}:q{n}", object_id=oid, observation_ref="p0s0",
                  outcome=Outcome.PASS, confidence=1.0, source="geometric")
          for k in range(3) for n, oid in enumerate(("w:north", "w:south"), 1)]
    d = make_agents().judge.decide(instruction=text, records=recs, verdicts=vs, sws=abbey,
                                   pass_index=0, extensions_left=2)
    assert d.action == "commit" and d.target_id == "w:north", d.ranking
