"""The heuristic reading pipeline (tokens -> mentions -> relations -> structure -> attributes);
`worlds_flow.agents.heuristic_interpret` assembles it into the Interpret step."""
