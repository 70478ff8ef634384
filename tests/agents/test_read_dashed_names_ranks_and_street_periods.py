"""Reading leftovers of the porto-unseen-v8 / munich-unseen-v8 round (issue 11): a name set off
by a free-standing dash after the sought object names it (and ends the anchor before the dash);
"the Nth of the M <kind>" is a rank among M of the kind sought, trees by their kind too; a street
type shortened with its period before a lower-case word ends no sentence. Invented sentences,
one failure class per test."""

from __future__ import annotations

import pytest

from worlds_flow.agents.heuristic_interpret import interpret, parse_instruction
from worlds_flow.agents.reading.tokens import normalise, tokenise


@pytest.mark.parametrize("dash", [" -- ", " - ", " \u2013 ", " \u2014 "])
def test_a_name_set_off_by_a_dash_after_the_sought_object_names_it(dash: str) -> None:
    text = f"Not the Lindmark chapel itself, the garden beside it{dash}Lindmark Green, about 900 m2"
    interp, parsed = interpret(text)
    assert interp.target_class == "park", interp
    assert interp.target_name == "Lindmark Green", interp
    phrases = [a.phrase for a in parsed.anchors]  # (the name may stay an anchor too)
    chapel = [p for p in phrases if p.startswith("Lindmark chapel")]
    assert chapel and all("Green" not in p for p in chapel), phrases


def test_a_dash_ends_the_anchor_phrase_before_it() -> None:
    interp, parsed = interpret("the small garden next to the Orrin Library -- Orrin Court, "
                               "some 300 m2")
    phrases = [a.phrase for a in parsed.anchors]
    assert "Orrin Library" in phrases, phrases  # (not "Orrin Library -- Orrin Court")
    assert interp.target_name == "Orrin Court", interp


@pytest.mark.parametrize("text, n", [
    ("the third of the five maples along Quillon Street", 3),
    ("the second of the three oaks by the Harwick Fountain", 2),
    ("the fourth of the six birches along Quillon Street", 4),
])
def test_the_nth_of_the_m_trees_is_a_rank_among_them(text: str, n: int) -> None:
    interp, _p = interpret(text)
    assert interp.target_class == "tree", interp
    assert [o.n for o in interp.ordinals] == [n], interp.ordinals
    assert interp.count == 1, interp


@pytest.mark.parametrize("text", [
    "The bakery on Lindauer Str. a few doors down from the church.",
    "The kiosk on Orsino Pl. right beside the fountain.",
    "The florist on Tamar Ave. a little way past the school.",
])
def test_a_shortened_street_type_before_a_lower_case_word_ends_no_sentence(text: str) -> None:
    toks = tokenise(normalise(text))
    assert {t.sent for t in toks[:-1]} == {0}, [(t.text, t.sent) for t in toks]
    street = parse_instruction(text).anchors[0]
    assert street.head_class == "road" and street.phrase.endswith("."), street


@pytest.mark.parametrize("text", [
    "The Elmfield's two ponds sit round the bandstand.",
    "Larkmoor Park's little lawn, right behind the Orrin Library.",
])
def test_a_possessive_name_before_the_sought_noun_is_its_owner_not_its_name(text: str) -> None:
    interp, parsed = interpret(text)
    assert interp.target_name is None, interp  # (as gold reads "X Lane's east side": X Lane)
    assert interp.target_class in ("water", "grass"), interp
    assert any(a.phrase.rstrip("s").rstrip("'") in ("Elmfield", "Larkmoor Park")
               for a in parsed.anchors), parsed.anchors
