"""Reading classes of issue 11 (sixth round), on invented sentences: "the church of Saint X" is
the church named Saint X (one anchor, not a generic church beside a name); "Find the smallest of
them" picks the target out of the group stated before; a capitalised place name inside a
capitalised run ending in an object noun is a name ("the Golden Lane Pool"); a lower-case
"garden" after a name is part of it; a building "on" a square fronts it."""

from __future__ import annotations

import pytest

from worlds_flow.agents.heuristic_interpret import interpret


def _anchors(text: str) -> list[tuple[str, str | None, bool, str | None]]:
    _i, p = interpret(text)
    return [(a.phrase, a.relation, a.named, a.head_class) for a in p.anchors]


# --- a dedication names the object its noun is ------------------------------------------------
@pytest.mark.parametrize(("text", "name", "rel"), [
    ("The house next to the church of Saint Mary.", "Saint Mary", "next_to"),
    ("The shop beside the chapel of St Anne.", "St Anne", "next_to"),
    ("The tallest block near the school of Saints Peter and Paul.", "Saints Peter and Paul",
     "near"),
])
def test_a_dedication_after_a_noun_is_that_objects_name(text: str, name: str, rel: str) -> None:
    """Before, the generic noun was an anchor of its own, resolved to the nearest object of its
    class (which may be the target itself), beside a classless name."""
    got = _anchors(text)
    assert len(got) == 1, got
    phrase, relation, named, cls = got[0]
    assert (phrase, named) == (name, True)
    assert relation == rel
    assert cls is not None


def test_across_a_street_from_a_dedicated_church() -> None:
    """"across Mill Lane from the church of Saint Andrew": Y is the named church, X the lane."""
    _i, p = interpret("A tall church on High Holborn, across Mill Lane from the church of "
                      "Saint Andrew.")
    across = [a for a in p.anchors if a.relation == "across_from"]
    assert len(across) == 1, p.anchors
    assert (across[0].phrase, across[0].named, across[0].head_class) == (
        "Saint Andrew", True, "place_of_worship")
    assert across[0].second is not None and across[0].second.phrase == "Mill Lane"


def test_a_name_of_another_class_after_of_keeps_both_anchors() -> None:
    """"the gym of Ashby School": the school's name says another class; both locate it."""
    got = _anchors("The house next to the gym of Ashby School.")
    assert [g[0] for g in got] == ["gym", "Ashby School"], got


@pytest.mark.parametrize(("text", "name", "cls"), [
    ("Go to the church St. Jakob am Anger.", "St. Jakob am Anger", "place_of_worship"),
    ("Go to the church of Saint Mary.", "Saint Mary", "place_of_worship"),
    ("Fly to the park Hofgarten.", "Hofgarten", "park"),
])
def test_one_rule_names_the_target_by_the_name_after_its_noun(text: str, name: str,
                                                              cls: str) -> None:
    """A dedication ("the church of Saint Mary") and a name right after the noun ("the park
    Hofgarten") are one rule (`objects.dedication`): the name is the target's own, of the
    noun's class. Before the two were folded, "the park Hofgarten" kept a classless name."""
    interp, parse = interpret(text)
    assert interp.target_name == name, interp
    assert [(a.phrase, a.head_class) for a in parse.anchors] == [(name, cls)], parse.anchors


@pytest.mark.parametrize("text", ["Find the car Elm Street.", "Find the park of Elm Lane."])
def test_a_street_after_the_noun_names_no_target(text: str) -> None:
    """"the car Elm Street" says where the car is; "of" names only what names end in."""
    interp, _parse = interpret(text)
    assert interp.target_name is None, interp


def test_a_street_right_after_the_noun_stays_its_place() -> None:
    """"the church St. Mary Street": the street is where the church is, unless the map names
    a church so (`target._named_right_after`: read as both, grounding decides); it stays the
    anchor, of the street's class."""
    _interp, parse = interpret("Go to the church St. Mary Street.")
    assert [(a.phrase, a.head_class) for a in parse.anchors] == [("St. Mary Street", "road")]


# --- "Find the smallest of them" ---------------------------------------------------------------
@pytest.mark.parametrize(("text", "kind"), [
    ("There are a few sheds near Ashby Park. Find the smallest of them.", "smallest"),
    ("There are three tennis courts near the school. Locate the largest one.", "largest"),
    ("There are two garages here. Find the bigger of the two.", "largest"),
])
def test_find_the_superlative_picks_the_target_from_the_group(text: str, kind: str) -> None:
    interp, _ = interpret(text)
    assert interp.superlative is not None and interp.superlative.kind == kind, interp


# --- a titled name ending in an object noun ---------------------------------------------------
@pytest.mark.parametrize(("text", "phrase", "cls"), [
    ("The house closest to the Golden Lane Pool.", "Golden Lane Pool", "swimming_pool"),
    ("The flats behind the Green Street Market.", "Green Street Market", "building"),
])
def test_a_titled_place_name_inside_a_capitalised_run_is_a_name(text: str, phrase: str,
                                                                 cls: str) -> None:
    """Every word is a vocabulary word ("golden", "lane", "pool"), so the run read as a generic
    pool; a capitalised street word inside it makes it a proper name."""
    got = _anchors(text)
    assert [(g[0], g[2], g[3]) for g in got] == [(phrase, True, cls)], got


def test_a_capitalised_run_of_plain_words_stays_generic() -> None:
    assert all(not g[2] for g in _anchors("The car near the Big Red Van."))


# --- a lower-case garden after a name --------------------------------------------------------
def test_a_garden_after_a_name_is_part_of_it() -> None:
    got = _anchors("The house on the side nearer the Ashby garden.")
    assert [(g[0], g[2], g[3]) for g in got] == [("Ashby garden", True, "park")], got


# --- a building on a square fronts it ----------------------------------------------------------
@pytest.mark.parametrize(("text", "rel"), [
    ("The office block that sits on Wren Square.", "next_to"),
    ("The church at Wren Square.", "next_to"),
    ("The fountain on Wren Square.", "inside"),
])
def test_a_building_on_a_square_stands_beside_it(text: str, rel: str) -> None:
    """A building "on" a square lines it (its footprint is no part of the paving); a fountain
    or a kiosk on it stands inside it."""
    got = _anchors(text)
    assert [(g[0], g[1]) for g in got] == [("Wren Square", rel)], got
