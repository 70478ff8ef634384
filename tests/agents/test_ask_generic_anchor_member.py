"""A check against a generic anchor the phrase found several objects for (issue 11, blind
munich-unseen-v6/009: "a small park ... with six trees in it" asked the true park whether it
held the first tree found, which stood in the park next door, so the Examiner failed it). Any
of the objects will do: the request names the one that bears the relation for that candidate.
Invented map."""

from __future__ import annotations

from shapely.geometry import Point, box

from tests.agents.invented_maps import mapped, world
from worlds_flow.agents.heuristic_ask import ask
from worlds_flow.records import Anchor, Candidate, Interpretation


def test_a_contains_check_names_a_tree_the_candidate_holds() -> None:
    """Before: both parks were asked about tree 10 (in the east park), so the west park, which
    holds trees 11 and 12, failed its check."""
    sws = world([
        mapped("osm:way/1", box(0, 0, 40, 40), {"leisure": "park"}),
        mapped("osm:way/2", box(45, 0, 85, 40), {"leisure": "park"}),
        mapped("osm:node/10", Point(60, 20), {"natural": "tree"}),
        mapped("osm:node/11", Point(10, 10), {"natural": "tree"}),
        mapped("osm:node/12", Point(30, 30), {"natural": "tree"}),
    ], "trees0000001")
    trees = Anchor(phrase="trees", relation="contains", named=False, cls="tree",
                   object_ids=("osm:node/10", "osm:node/11", "osm:node/12"))
    interp = Interpretation(target="park", target_class="park", anchors=(trees,))
    cands = (Candidate(object_id="osm:way/1", score=0.7, justification=""),
             Candidate(object_id="osm:way/2", score=0.6, justification=""))
    reqs = ask(interp, (trees,), cands, sws, reasoner_id="r0")
    asked = {r.object_id: r.question for r in reqs if "contain" in r.question}
    assert "osm:node/11" in asked["osm:way/1"] or "osm:node/12" in asked["osm:way/1"], asked
    assert "osm:node/10" in asked["osm:way/2"], asked
