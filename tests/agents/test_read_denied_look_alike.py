"""Blind helsinki-unseen-v8 006 (issue 11): "Not the German soldiers' grave -- the Finnish
Soldiers' Grave, also in X": a denial whose one meant does not point back with "it" rules out a
look-alike. Read as written, the denied grave was the target, named, and it won over the grave
meant 44 m off. The denied object is no target nor a place beside it. Invented sentences and
map."""

from __future__ import annotations

import pytest
from shapely.geometry import Point, box

from tests.agents.invented_maps import tagged, world
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.sws.classify import classify_point

DENIED = (
    ("Not the Old Sailors' Memorial -- the Fishermen's Memorial, also in Birch Park.",
     "Fishermen's Memorial", "Old Sailors' Memorial"),
    ("Not the Blue Anchor pub, but the Red Lion on Mill Lane.", "Red Lion", "Blue Anchor pub"),
    # the one meant has its own noun, then "the one on X" in apposition: that "one" is the
    # meant object's, not the denied object's noun
    ("Not the Ada-Lovelace-Statue down by Quay Road -- the other Ada Lovelace statue, the one "
     "on Wren Street.", "Ada Lovelace", "Ada-Lovelace-Statue"),
)


@pytest.mark.parametrize(("text", "target", "denied"), DENIED)
def test_the_denied_look_alike_is_no_target_nor_place(text: str, target: str,
                                                       denied: str) -> None:
    interp, _parse = interpret(text)
    assert interp.target_name == target, interp
    assert all(denied.lower() not in a.phrase.lower() for a in interp.anchors), interp.anchors


def test_the_one_meant_leads_not_the_denied_one() -> None:
    """Before: the denied memorial, named in the instruction as the target, led."""
    sws = world([
        tagged("w:park", box(0, 0, 120, 80), leisure="park", name="Birch Park"),
        tagged("n:sailors", Point(40, 40), classify_point, historic="memorial",
               name="Old Sailors' Memorial"),
        tagged("n:fishers", Point(80, 40), classify_point, historic="memorial",
               name="Fishermen's Memorial"),
    ], "deniedlookalike01")
    text = DENIED[0][0]
    interp, parse = interpret(text)
    for seed in range(3):
        g = ground(interp, parse, sws, seed=seed, instruction=text)
        assert g.candidates[0].object_id == "n:fishers", g.candidates
