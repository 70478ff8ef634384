"""Attributes said where the reader did not look (issue 11, held-out set 7): a verbless later
sentence that describes the target ("Small brick place, flat roof."), "its a ..." for "it's a",
a restatement ("the pond, the little one I mean"), and the target restated after a ruled-out
look-alike ("not the X on Y, the big Z behind W"). Invented sentences, one failure class per
test."""

from __future__ import annotations

from worlds_flow.agents.heuristic_interpret import parse_instruction


def test_a_verbless_later_sentence_describes_the_target() -> None:
    p = parse_instruction("Look for the shop behind the bus depot. Small brick place, flat roof.")
    assert p.attributes.get("size") == "small" and p.attributes.get("material") == "brick", \
        p.attributes
    p = parse_instruction("The farmhouse past the ford. Three storeys under a green roof.")
    assert p.attributes.get("levels") == "3" and p.attributes.get("roof_colour") == "green", \
        p.attributes
    # Guard: a sentence with a verb about something else is no description of the target
    p = parse_instruction("The garage beside the church. Small cars are parked on the road.")
    assert "size" not in p.attributes, p.attributes


def test_its_before_an_article_is_it_is() -> None:
    p = parse_instruction("the shed at the end of the garden its a little wooden shed")
    assert p.attributes.get("size") == "small" and p.attributes.get("material") == "wood", \
        p.attributes


def test_a_restatement_with_i_mean_describes_the_target() -> None:
    p = parse_instruction("The pond, the tiny one I mean, lies east of the mill.")
    assert p.attributes.get("size") == "small", p.attributes
    p = parse_instruction("The water, the little pond I mean, south of the church.")
    assert p.attributes.get("size") == "small", p.attributes


def test_the_target_restated_after_a_ruled_out_lookalike() -> None:
    p = parse_instruction("We want the church - not the chapel on Elm Road, the tall church "
                          "behind the market.")
    assert p.attributes.get("size") == "tall", p.attributes
    assert [a.phrase for a in p.anchors] == ["market"], p.anchors


def test_its_the_described_one_in_a_later_sentence_is_the_target() -> None:
    p = parse_instruction("The chapel on Mill Lane. It's the old grey stone one behind the pub.")
    assert (p.attributes.get("material"), p.attributes.get("colour")) == ("stone", "gray"), \
        p.attributes
    # Guard: an ordinal "one" is a pick, no description
    p = parse_instruction("The cars by the shop. It's the second one from the left.")
    assert "colour" not in p.attributes, p.attributes
