"""Reading and grounding classes of issue 11 (blind helsinki-unseen-v2). Invented sentences."""

from __future__ import annotations

import pytest

from worlds_flow.agents.heuristic_interpret import interpret


@pytest.mark.parametrize("text", [
    "The biggest pier on this stretch of shore, roughly 300 m2.",
    "A small jetty east of Birch Beach.",
    "The smaller of the two piers next to Alder Harbour.",
])
def test_a_pier_reads_as_the_map_tags_it(text: str) -> None:
    """Before: "pier" and "jetty" were no object nouns, so the target had no class and nothing
    was sought; the map tags both man_made=pier, a landuse area of the SWS."""
    interp, _ = interpret(text)
    assert (interp.target_class, interp.target_subtype) == ("landuse", "pier"), interp


@pytest.mark.parametrize(("text", "cls"), [
    ("Elm Square has a fountain and benches around it. The one I mean is the bench closest to "
     "the fountain.", "amenity"),
    ("In Birch Square there's the old statue of Mary Hale, with trees dotted around it. The one "
     "I'm after is the tree nearest the statue.", "tree"),
    ("There is a big car park behind Ash Hall; the one we are looking for is the small park "
     "south of it.", "park"),
])
def test_the_one_i_mean_is_states_the_target(text: str, cls: str) -> None:
    """Before: only "the target is ..." stated the sought object; "The one I mean is the tree
    ..." after a sentence setting out a square and its statue left the square (or the statue)
    sought, with the tree never a candidate."""
    interp, _ = interpret(text)
    assert interp.target_class == cls, interp


def test_the_noun_repeating_a_statue_of_someone_is_that_statue() -> None:
    """Before: "the statue" after "the old statue of Mary Hale" was any statue near the other
    anchors, so "the tree nearest the statue" ranked the trees by another statue."""
    interp, _ = interpret("In Birch Square there's the old statue of Mary Hale, with trees "
                          "around it. The one I mean is the tree nearest the statue.")
    sup = interp.superlative
    assert sup is not None and sup.kind == "closest_to" and sup.anchor is not None, interp
    lead = interp.anchors[sup.anchor]
    assert lead.named and lead.phrase == "Mary Hale", interp
    assert not any(a.phrase == "statue" for a in interp.anchors), interp


@pytest.mark.parametrize(("text", "name"), [
    ("There is only one covered market in the old town: Oak Market Hall.", "Oak Market Hall"),
    ("Just one playground in this park: Elm Play Corner, the small one.", "Elm Play Corner"),
    ("Just 1 market hall in this part of town: Birch Hall, the old market hall.", "Birch Hall"),
])
def test_a_name_after_a_colon_names_the_counted_target(text: str, name: str) -> None:
    """Before: the name the colon sets after "only one N ..." was a landmark near the target,
    so the one market hall of the map was never sought by its name."""
    interp, _ = interpret(text)
    assert interp.target_name == name, interp
