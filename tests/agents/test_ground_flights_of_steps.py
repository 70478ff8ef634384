"""A flight of steps is what the map tags highway=steps: a line up its middle, and for a broad
flight the steps' own area (landuse=steps); "the steps", "a flight of stairs" are one flight, no
count; a figure said in words of thousands ("roughly a thousand square metres") is a stated
area (issue 11, helsinki_centre-unseen-v8 008: the steps' area was no candidate, and the
cathedral the steps run up to was committed). Invented map."""

from __future__ import annotations

from shapely.geometry import LineString, box

from tests.agents.invented_maps import tagged, world
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.agents.reading.measures import read_area
from worlds_flow.sws.classify import classify_line


def _world():
    return world([
        tagged("w:square", box(0, 0, 80, 60), highway="pedestrian", area="yes",
               name="Torget Lund"),
        tagged("w:church", box(0, 120, 60, 170), amenity="place_of_worship",
               religion="christian", building="cathedral", name="Lunds domkyrka"),
        tagged("w:flight", box(5, 64, 45, 88), landuse="steps"),  # 960 m2
        tagged("w:line", LineString([(25, 62), (25, 118)]), classify_line, highway="steps"),
        tagged("w:small", box(100, 64, 110, 74), landuse="steps"),  # 100 m2, off to the side
    ], "steps01")


def test_a_thousand_in_words_is_a_stated_area() -> None:
    """Before: no area read (the figure was no number)."""
    assert read_area("the steps, roughly a thousand square metres")[1] == "700..1300"
    assert read_area("a lawn of about two hundred m2")[1] == "140..260"
    assert read_area("Ten Acre Wood")[1] is None


def test_the_steps_are_one_flight_of_the_steps_class() -> None:
    """Before: no class (steps no noun), the target read as the cathedral."""
    text = ("The big flight of steps that runs up from Torget Lund to the cathedral, roughly a "
            "thousand square metres of stairs.")
    interp, _parse = interpret(text)
    assert (interp.target_class, interp.target_subtype) == ("road", "steps")
    assert interp.count in (None, 1), interp.count


def test_the_area_of_the_steps_leads() -> None:
    """Before: the cathedral was the only candidate; the steps' area none."""
    text = ("The big flight of steps that runs up from Torget Lund to the cathedral, roughly a "
            "thousand square metres of stairs.")
    sws = _world()
    interp, parse = interpret(text)
    for seed in range(2):
        g = ground(interp, parse, sws, seed=seed, instruction=text)
        assert g.candidates[0].object_id == "w:flight", g.candidates
        assert "w:church" not in [c.object_id for c in g.candidates[:1]]


def test_the_judge_commits_to_the_area_of_the_steps() -> None:
    """Before: every Reasoner led the steps' area and its check passed, yet the Judge kept only
    objects of the class the word reads (road) and committed a line of steps."""
    from worlds_flow.agents.base import make_agents
    from worlds_flow.records import Outcome, ReasonerRecord, Verdict

    text = ("The big flight of steps that runs up from Torget Lund to the cathedral, roughly a "
            "thousand square metres of stairs.")
    sws = _world()
    recs = []
    for k in range(3):
        interp, parse = interpret(text)
        g = ground(interp, parse, sws, seed=k, instruction=text)
        recs.append(ReasonerRecord(reasoner_id=f"r{k}", seed=k, interpretation=interp,
                                   candidates=tuple(g.candidates)))
    vs = [Verdict(request_id=f"r{k}:q1", object_id="w:flight", observation_ref="p0s0",
                  outcome=Outcome.PASS, confidence=0.85, source="geometric") for k in range(3)]
    d = make_agents().judge.decide(instruction=text, records=recs, verdicts=vs, sws=sws,
                                   pass_index=0, extensions_left=2)
    assert d.action == "commit" and d.target_id == "w:flight", d.ranking
