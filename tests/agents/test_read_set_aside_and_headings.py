"""A look-alike set aside and a heading from the start (issue 11, blind monaco-unseen-v3 009:
"From the Stade Municipal in Fontvieille, head northeast: skip the huge stadium pitch of about 3
hectares; the nearest ordinary football pitch in that direction (about 7,500 m2, ...), an
unnamed one, is the target."): what "skip" / "ignore" / "forget" takes is not sought and its
measure is not the target's; "From X, head <direction>" places the target that way of X, also
with the comma and X's own place between. Invented sentences, one failure class per test."""

from __future__ import annotations

import pytest

from worlds_flow.agents.heuristic_interpret import parse_instruction


@pytest.mark.parametrize(("text", "head", "size"), [
    ("Skip the big pitch by the river; the nearest small pitch is the target.", "pitch",
     "small"),
    ("Walk past the church: ignore the large car park, the small one behind it is the target.",
     "car park", "small"),
    ("Forget the tall tower on the corner; the low building beside it is the target.",
     "building", None),
])
def test_a_look_alike_set_aside_is_not_sought(text: str, head: str, size: str | None) -> None:
    """Before: the first generic of the sentence was sought, the one set aside (and "Skip"
    opening the sentence was a name)."""
    p = parse_instruction(text)
    assert p.target.endswith(head.split()[-1]), p.target
    assert p.attributes.get("size") == size, p.attributes
    assert not any(a.phrase.lower() in ("skip", "forget") for a in p.anchors), p.anchors


def test_the_measure_of_a_look_alike_set_aside_is_not_the_targets() -> None:
    """Before: the first area stated was the target's (about 3 ha, 21000..39000 m2)."""
    p = parse_instruction("Skip the huge pitch of about 3 hectares; the nearest pitch (about "
                          "7,500 m2) is the target.")
    assert p.attributes.get("area") == "5250..9750", p.attributes
    # Guard: a measure in a clause that sets nothing aside stays the target's
    p = parse_instruction("The pitch of about 3 hectares beside the river.")
    assert p.attributes.get("area") == "21000..39000", p.attributes


@pytest.mark.parametrize(("text", "rel", "anchor"), [
    ("From the town hall, go north to the bakery.", "north_of", "town hall"),
    ("From St Aldric in Westbury, head northeast: the nearest pitch in that direction is the "
     "target.", "northeast_of", "St Aldric"),
])
def test_a_heading_from_the_start_places_the_target_that_way(
        text: str, rel: str, anchor: str) -> None:
    """Before: the start's own place ("in Westbury") ended the way, so the start was near (the
    comma alone is main's rule for "Coming from X, go south")."""
    p = parse_instruction(text)
    assert (anchor, rel) in [(a.phrase, a.relation) for a in p.anchors], p.anchors
