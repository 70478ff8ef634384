"""Grounding of a reading on the SWS (heuristic backend), by concept: names, anchors, candidate
pools, map facts, set predicates. `worlds_flow.agents.heuristic_ground.ground` composes them."""
