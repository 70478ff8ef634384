"""One place named twice: "On X, the Y walking street, five trees stand in a row. The one
closest to A": the apposition restates the place (X and Y are its two languages' names) and says
its kind (a walking street is a pedestrian street). Blind helsinki-unseen-v7 011 (issue 11): the
apposition became a name of its own ('walking street') and the target's name, and the kind was
sought away from the street both names hold, so the superlative ranked every tree along the
street, not the five on its pedestrian piece. Invented sentences and map."""

from __future__ import annotations

from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.agents.reading.restated import restated_places

TEXT = ("On Strandgatan, the Rantakatu walking street, four trees stand in a row. The one "
        "closest to Kauppahalli, please.")


def test_the_apposition_restates_the_place_and_says_its_kind() -> None:
    interp, parse = interpret(TEXT)
    assert interp.target_class == "tree" and interp.target_name is None
    kinds = {(a.phrase, a.named, a.head_class, a.head_subtype) for a in parse.anchors}
    assert ("walking street", False, "plaza", "pedestrian") in kinds, parse.anchors
    assert {"Strandgatan", "Rantakatu"} <= {a.phrase for a in parse.anchors if a.named}


def test_only_an_apposition_of_a_name_and_a_kind_is_a_restatement() -> None:
    for text in ("On Elm Street, the Green Cafe sits next to a red car.",
                 "The car on Main Street, the Bond Street end, is red.",
                 "Near the hotel, the Ritz bar, a tree."):
        assert restated_places(text) == text
