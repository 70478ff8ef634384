"""A rank in a group counted from a place picks one member (issue 11, held-out set 29): "the
second of the four houses on X, counting from the pub end" seeks one house, as "the second from
the right" does; a number of objects counted from a place ("two doors down from X") still
leaves a plural target its count. Invented sentences."""

from __future__ import annotations

from worlds_flow.agents.heuristic_interpret import parse_instruction


def test_a_rank_counted_from_a_place_seeks_one_member() -> None:
    p = parse_instruction("the second of the four houses on Rudd Lane, counting from the pub end")
    assert (p.count, [o.n for o in p.ordinals]) == (1, [2]), (p.count, p.ordinals)
    # Guard: a plural target placed by a number of doors keeps its count
    p = parse_instruction("two houses two doors down from the pub on Rudd Lane")
    assert p.count == 2, p.count
