"""Reading classes of issue 11 found by blind london-unseen-v9: an imperative "Fly" read as an
-ly adverb, a name set right after the target's class noun, "the City" as a place of the map,
an area bound kept close to its figure. Invented sentences."""

from __future__ import annotations

import pytest

from tests.agents.reading_views import anchors_of
from worlds_flow.agents.heuristic_interpret import interpret


def test_fly_opening_a_route_is_no_adverb() -> None:
    """Before (v9 010): "Fly" ends in -ly, so it was skipped as the adverb of a relation
    ("Diagonally across X, ..."), the opener ran to the comma and the car park after "just
    south of" was the only object left: no target class ("Go up ..." read fine)."""
    interp, _ = interpret("Fly up Oak Street to the park, just south of the car park.")
    assert interp.target_class == "park", interp
    assert ("car park", "south_of") in [(a.phrase, a.relation) for a in interp.anchors], interp
    assert interpret("Diagonally across Elm Road, just past the bank, there is a small shop."
                     )[0].target_class == "shop"


def test_a_name_set_right_after_the_class_noun_is_the_targets() -> None:
    """Before (v9 012): "the church Saint Nicholas Cole Abbey" gave no target name, the name
    stayed only a "near" anchor and grounding sought a church near that church."""
    text = "Along Elm Street, the church Saint Anne Abbey, across from the Bank building."
    interp, _ = interpret(text)
    assert (interp.target_class, interp.target_name) == ("place_of_worship", "Saint Anne Abbey")
    assert interpret("The church of St Olaf.")[0].target_name == "St Olaf"
    # an anchor so named stays the named anchor, of the noun's class
    assert ("St Olaf", "south_of", "place_of_worship") in anchors_of(
        "The red house south of the church St Olaf.")
    # a name of another class after the noun is another object
    assert interpret("The school Elm Street runs past.")[0].target_name is None


def test_the_city_is_no_place_of_the_map() -> None:
    """Before (v9 011): "in the City" was a named anchor "City", fuzzily matched to "City of
    London Primary Academy"; the Examiner failed the named cathedral on "inside" it and the
    Judge committed a church that was never asked. In lower case it was never an anchor."""
    text = "The biggest church in the City: St Mary's Cathedral."
    interp, _ = interpret(text)
    assert interp.target_name == "St Mary's Cathedral", interp
    assert [a.phrase for a in interp.anchors] == ["St Mary's Cathedral"], interp.anchors
    assert [a.phrase for a in interpret("The biggest church in the city.")[0].anchors] == []
    # a name that only opens with the word stays whole
    assert interpret("Go to the City of London School, on Elm Street."
                     )[0].target_name == "City of London School"
    assert ("City Road", "along", "road") in anchors_of("The bank on City Road.")
    assert ("City Arms", "near", None) in anchors_of("The bank near the City Arms.")


@pytest.mark.parametrize(("text", "area"), [
    ("The four-storey school building on Elm Square, a small one, not much over 100 m2.",
     "100..130"),
    ("The smallest garden, a bit under 600 m2, at the Elm Road end.", "420..600"),
    ("A garden just over 500 m2 beside the church.", "500..650"),
    ("A garden over 500 m2 beside the church.", "500.."),
    ("A garden under 500 m2 beside the church.", "..500"),
])
def test_a_bound_kept_close_to_its_figure(text: str, area: str) -> None:
    """Before (v9 016): "not much over 100 m2" read as at least 100 m2, so a 180 m2 and a 200 m2
    building of the same storeys by the square matched the size as well as the 115 m2 school."""
    assert interpret(text)[0].attributes.get("area") == area
