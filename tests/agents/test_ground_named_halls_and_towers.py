"""A name apposed to a definite target noun names it, with the whole it is part of between
("the clock tower of the central station, NAME"), and what "you reach" after a way is sought;
grounding takes that name's object as the target when the map draws it under another class (a
swimming hall as a sports centre for swimming, a tower as a building part). Issue 11, helsinki
v4 003 and 006. Invented sentences and maps."""

from __future__ import annotations

from worlds_flow.agents.heuristic_interpret import interpret

_HALL = ("Coming along Tammikatu you reach the old indoor swimming hall, Tammikadun uimahalli. "
         "I'd like to see that one.")
_TOWER = "take me to the clock tower of the central railway station, Aseman kellotorni"


def test_words_of_age_and_setting_make_no_lower_case_name() -> None:
    """Before: "the old indoor swimming hall" read as a lower-case name (two words outside the
    vocabulary before the name head "hall"), an anchor matched to the map's Old Market Hall."""
    interp, _ = interpret("the old indoor swimming hall")
    assert interp.target_name is None and not interp.anchors, interp
    assert interp.target_class == "swimming_pool", interp


def test_what_you_reach_along_a_street_is_sought_and_named_by_its_apposition() -> None:
    """Before: "Coming along X you reach the hall, NAME" ended its opener at the comma, so the
    sought object was the whole sentence (no class) and the hall an anchor."""
    interp, _ = interpret(_HALL)
    assert interp.target_class == "swimming_pool", interp
    assert interp.target_name == "Tammikadun uimahalli", interp
    interp, _ = interpret("Along Elm Road you reach the church, St Mary's.")
    assert interp.target_class == "place_of_worship", interp


def test_a_name_after_the_whole_the_target_is_part_of_names_the_target() -> None:
    """Before: the name after "the clock tower of the central railway station," was only a
    place near a building sought."""
    interp, _ = interpret(_TOWER)
    assert (interp.target, interp.target_name) == ("clock tower", "Aseman kellotorni"), interp


def test_a_name_of_no_class_after_an_undetermined_target_still_says_where() -> None:
    """Guard: "Tallest building, Canary Wharf." names no building."""
    assert interpret("Tallest building, Canary Wharf.")[0].target_name is None

