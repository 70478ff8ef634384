"""Compact views of a reading that the reading-class tests compare against (one place, so every
test module flattens anchors the same way)."""

from __future__ import annotations

from worlds_flow.agents.heuristic_interpret import parse_instruction


def anchors_of(text: str) -> list[tuple[str, str, str | None]]:
    """(phrase, relation, head class) of each top-level anchor."""
    return [(a.phrase, a.relation, a.head_class) for a in parse_instruction(text).anchors]


def flat_anchors(text: str) -> list[tuple[str, str]]:
    """(phrase, relation) of each anchor, a two-place anchor's second place included."""
    out = []
    for a in parse_instruction(text).anchors:
        out.append((a.phrase, a.relation))
        if a.second is not None:
            out.append((a.second.phrase, a.second.relation))
    return out
