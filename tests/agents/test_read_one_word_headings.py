"""Issue 11 (helsinki-unseen-v9 005's class, munich-unseen-v6 017's too): a one-word proper
name before a colon at a sentence start, one whose letters say it is a name ("Zörblatt: the
sculpture in ...", "Wendlerstrasse: the tallest building on it"), is a name, not a form's
field label ("Target:", "TASK:", "Drop-off:", "Destination:"): the sought object's own (an
anchor that grounding finds to be the target itself) or the street the target is on. Before, a
heading of one word that named no object, with an object word after the colon, was read as a
label and dropped. Invented sentences and map (`test_ground_sculptures`)."""

from __future__ import annotations

from tests.agents.grounding_views import lead_of
from tests.agents.test_ground_sculptures import ZORBLAT, _gardens
from worlds_flow.agents.heuristic_interpret import interpret


def test_the_sculpture_named_before_a_colon_is_the_candidate() -> None:
    assert lead_of("Zörblatt: the sculpture inside Quimby Gardens.", _gardens()) == ZORBLAT


def test_a_one_word_name_before_a_colon_is_read() -> None:
    interp, _p = interpret("Zörblatt: the sculpture inside Quimby Gardens.")
    assert any(a.phrase == "Zörblatt" for a in interp.anchors), interp.anchors
    assert (interp.target_class, interp.target_subtype) == ("poi", "sculpture")


def test_a_one_word_street_before_a_colon_is_the_street() -> None:
    interp, _p = interpret("Wendlerstrasse: the tallest building on it, six storeys.")
    assert any(a.phrase == "Wendlerstrasse" for a in interp.anchors), interp.anchors


def test_form_labels_before_a_colon_stay_labels() -> None:
    for text, target in (("TASK: inspect. TARGET: barn next to the pond.", "barn"),
                         ("Drop-off: grey van outside the bakery on Lark Lane.", "van"),
                         ("Destination: the small park by Lark Lane.", "park"),
                         ("Target: the red car behind the school.", "car")):
        interp, _p = interpret(text)
        assert interp.target_name is None, text
        assert interp.target.endswith(target), (text, interp.target)
        assert not any(a.phrase.split()[0] in ("TASK", "Drop-off", "Destination", "Target")
                       for a in interp.anchors), (text, interp.anchors)
