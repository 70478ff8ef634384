"""A pick by contact (issue 11, monaco-unseen-v5): "a few tennis courts ... Take the one right up
against the church" picks the member nearest the church, as "the one closest to" does; read as a
relation it holds for the whole group alike. Invented sentences, one failure class per test."""

from __future__ import annotations

from worlds_flow.agents.heuristic_interpret import parse_instruction


def test_the_one_touching_a_place_picks_the_member_nearest_it() -> None:
    for text in ("Three sheds stand behind the mill. Take the one right next to the barn.",
                 "There are a few courts by the school. I want the one up against the gym, not "
                 "the others."):
        p = parse_instruction(text)
        assert p.superlative is not None and p.superlative[0] == "closest_to", (text, p.superlative)
        at = p.superlative[1]
        assert at is not None and p.anchors[at].phrase in ("barn", "gym"), (text, p.anchors)
    # Guard: a single target touching a place keeps the relation, no pick
    p = parse_instruction("The shed right up against the barn.")
    assert p.superlative is None and [(a.phrase, a.relation) for a in p.anchors] == [
        ("barn", "next_to")], (p.superlative, p.anchors)
    # Guard: a pick said before it stands ("the larger of the two ..., the one right next to X")
    p = parse_instruction("The larger of the two sheds behind the mill, the one right next to "
                          "the barn.")
    assert p.superlative is not None and p.superlative[0] == "largest", p.superlative
