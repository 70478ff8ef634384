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


def test_a_name_led_by_a_square_word_is_a_square() -> None:
    """(class F) "the statue in Piazza Navona": the name says a square, so the statue stands in
    it; "Temple Place" stays a street, "Place" is a square only before the French article."""
    from tests.agents.reading_views import anchors_of

    anchors = anchors_of("A small red kiosk next to the statue in Place de la Concorde.")
    assert ("Place de la Concorde", "inside", "plaza") in anchors, anchors
    assert ("Piazza Navona", "inside", "plaza") in anchors_of(
        "The white van parked in Piazza Navona near the church."), anchors
    assert ("Marienplatz", "near", "plaza") in anchors_of("the cafe near Marienplatz")
    assert ("Temple Place", "along", "road") in anchors_of("the pub on Temple Place")


def test_a_kiosk_is_a_small_building_and_a_named_kiosk_stays_a_name() -> None:
    p = parse_instruction("About 20 m west of the pond there is a green kiosk.")
    assert (p.target_class, p.target_subtype) == ("building", "kiosk"), p.target
    assert [a.phrase for a in parse_instruction("a red car parked next to the Kiosk").anchors] \
        == ["Kiosk"]


def test_a_texting_interjection_is_not_part_of_a_name() -> None:
    text = "its the lil yellow shed behind the Royal Oak pub lol"
    assert "Royal Oak pub" in _phrases(text), _phrases(text)
