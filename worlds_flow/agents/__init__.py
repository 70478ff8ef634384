"""The agent roles of WORLDS (Reasoner, Examiner, Judge) and their two backends.

    from worlds_flow.agents import AgentsConfig, make_agents
    agents = make_agents(AgentsConfig())            # heuristic: offline, deterministic
    record = agents.reasoner.plan(text, sws, reasoner_id="r0", seed=0)

See `agents.base` for the protocols, `agents.heuristic*` for the rule backend, `agents.llm` for the
LangChain backend and `agents.geometry` for the deterministic geometric checks.
"""

from worlds_flow.agents.base import (
    AgentBackend,
    AgentsConfig,
    Examiner,
    Judge,
    Reasoner,
    Usage,
    load_agents_config,
    make_agents,
)

__all__ = [
    "AgentBackend",
    "AgentsConfig",
    "Examiner",
    "Judge",
    "Reasoner",
    "Usage",
    "load_agents_config",
    "make_agents",
]
