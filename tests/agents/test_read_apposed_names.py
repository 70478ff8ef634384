"""A name set off by commas right after a generic anchor names it (issue 11): "next to the
church, St Aidan's, on Elm Road" is one anchor, St Aidan's (a church), next to the target; a
clause after the comma is no apposition. Invented sentences."""

from __future__ import annotations

from tests.agents.reading_views import anchors_of


def test_an_apposed_name_names_the_generic_anchor() -> None:
    anchors = anchors_of("the red van next to the church, St Aidan's, on Elm Road")
    assert anchors[0] == ("St Aidan's", "next_to", "place_of_worship"), anchors
    assert [p for p, _r, _c in anchors] == ["St Aidan's", "Elm Road"], anchors


def test_a_clause_after_the_comma_is_no_apposition() -> None:
    anchors = anchors_of("the red van next to the church, Elm Road is behind it")
    assert anchors[0][:2] == ("church", "next_to"), anchors
