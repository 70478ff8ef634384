# The embedded default: deterministic, offline agents (lexicon/rule Reasoners, perception-based
# Examiner, weighted-verdict Judge). Fields are worlds_flow.agents.base.AgentsConfig.
backend: heuristic
interpreter: heuristic   # heuristic | llm (the llm backend's Interpret step; needs model, base_url)
examiner: true          # false = the no-Examiner ablation
max_candidates: 8
max_requests: 12
search_radius_m: 120
grounding_turns: 60     # the paper's turn caps (also bound the heuristic's Find calls)
stop_turns: 6
examiner_turns: 16
