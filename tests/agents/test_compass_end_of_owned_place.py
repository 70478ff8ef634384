""""At the east end of the cathedral steps" (issue 11, blind helsinki-unseen-v8/015: the landing
sought tied with the landing at the steps' west end, and "the cathedral steps" was any steps on
the map). Two classes: a way's end named by its compass side is at_end_of X refined by that side
(`reading.compass_ends`; the golds read "the north end of X" as north_of X, at_end_of accepted),
and a class noun before an anchor's own noun names what the anchor belongs to: the steps by a
cathedral (`grounding.belonging`; the reading keeps the one phrase, as the golds do). Invented
map."""

from __future__ import annotations

from shapely.geometry import box

from tests.agents.invented_maps import tagged, world
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret

_TEXT = "The little landing at the east end of the cathedral steps."


def test_the_side_of_an_end_refines_it() -> None:
    """Before: only at_end_of, the side lost."""
    for text, side in ((_TEXT, "east_of"), ("The bench at the north-east end of Quillan Lane.",
                                            "northeast_of"),
                       ("The kiosk at the western end of the pier.", "west_of")):
        interp, _parse = interpret(text)
        rels = [a.relation for a in interp.anchors]
        assert rels == ["at_end_of", side], interp.anchors
    interp, _parse = interpret("The kiosk at the end of the pier.")
    assert [a.relation for a in interp.anchors] == ["at_end_of"], interp.anchors


def test_the_landing_at_the_east_end_of_the_steps_by_the_cathedral() -> None:
    """Before: both landings of the cathedral's steps (and the landing east of the other steps,
    far from any cathedral) were tied at the end of "steps"."""
    sws = world([
        tagged("w:cathedral", box(0, 20, 60, 60), building="cathedral",
               amenity="place_of_worship", religion="christian"),
        tagged("w:steps", box(10, 0, 50, 18), area="yes", highway="steps"),
        tagged("w:east", box(50, 2, 60, 16), area="yes", highway="pedestrian"),
        tagged("w:west", box(0, 2, 10, 16), area="yes", highway="pedestrian"),
        tagged("w:steps2", box(300, 300, 340, 318), area="yes", highway="steps"),
        tagged("w:east2", box(340, 302, 350, 316), area="yes", highway="pedestrian"),
    ], "cathsteps001")
    interp, parse = interpret(_TEXT)
    for seed in range(3):
        g = ground(interp, parse, sws, seed=seed, instruction=_TEXT)
        assert g.candidates[0].object_id == "w:east", g.candidates
        assert g.candidates[0].score > max(c.score for c in g.candidates[1:]), g.candidates
