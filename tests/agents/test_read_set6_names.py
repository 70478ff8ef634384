"""Capitalised non-names and names that run on (issue 11, held-out set 6, class B): a form
label of two words ("Subject vehicle:"), a hedge or a verb of going that opens a sentence
("Roughly", "Walking"), and names that swallowed the word after or before them (a participle,
a word of time, "until X ends"). Invented sentences, one failure class per test."""

from __future__ import annotations

from tests.agents.reading_views import flat_anchors
from worlds_flow.agents.heuristic_interpret import parse_instruction


def _phrases(text: str) -> list[str]:
    return [ph for ph, _r in flat_anchors(text)]


def test_a_two_word_field_label_is_no_name() -> None:
    text = "Subject vehicle: grey van, parked on Oak Road near the post office."
    p = parse_instruction(text)
    assert (p.target_class, p.attributes.get("vehicle_type")) == ("vehicle", "van"), p
    assert p.attributes.get("colour") == "gray", p.attributes
    assert "Subject" not in _phrases(text), _phrases(text)


def test_a_hedge_opening_a_sentence_is_no_name() -> None:
    text = "Roughly 30 m south of the clock tower there is a small wooden hut."
    assert not any(ph.startswith("Roughly") for ph in _phrases(text)), _phrases(text)


def test_a_verb_of_going_in_any_form_opening_a_sentence_is_no_name() -> None:
    text = "Walking along Mill Lane you reach a blue house with a flat roof."
    assert "Walking" not in _phrases(text) and "Mill Lane" in _phrases(text), _phrases(text)


def test_a_participle_after_a_name_is_not_part_of_it() -> None:
    text = "The second house along Via Roma counting from the bridge, a yellow one."
    assert "Via Roma" in _phrases(text), _phrases(text)


def test_a_name_ends_at_its_road_head_and_before_until() -> None:
    text = "Drive on until King Street ends; the red shed at the end of it."
    assert "King Street" in _phrases(text), _phrases(text)


def test_a_word_of_time_after_a_name_is_not_part_of_it() -> None:
    text = "I walked past Elm Park yesterday; the pond beside Elm Park is the one."
    assert "Elm Park" in _phrases(text) and not any("yesterday" in ph for ph in _phrases(text))
