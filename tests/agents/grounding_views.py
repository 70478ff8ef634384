"""What grounding makes of a text on an invented map, in the few shapes the grounding tests
compare, so each test file states its map and its expectation, not the plumbing."""

from __future__ import annotations

from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.sws.state import StructuredWorldState


def lead_of(text: str, sws: StructuredWorldState, seed: int = 0) -> str:
    """The id of the candidate grounding ranks first for ``text`` (there must be one)."""
    interp, parse = interpret(text)
    g = ground(interp, parse, sws, seed=seed, instruction=text)
    assert g.candidates, g
    return g.candidates[0].object_id


def leads_of(text: str, sws: StructuredWorldState, seeds: int = 3) -> list[str]:
    """The first-ranked candidate's id at each of the first ``seeds`` Reasoner seeds."""
    return [lead_of(text, sws, seed=seed) for seed in range(seeds)]
