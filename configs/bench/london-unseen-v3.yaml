# The third unseen check set: 20 hand-written missions on london_city (map-only cues: names,
# relations - next to, across from, between, at the corner of, at the end of, along, compass
# directions -, storey counts, sizes against real areas, tags, superlatives; no colours), written
# blind to the grounding and reading rules (issue 11: are the grounding gains general?) and kept out
# of rule development, like london-unseen.yaml (v1) and london-unseen-v2.yaml. No target is shared
# with those sets or with london_city-v1. Every stated fact is verified on the map with a
# uniqueness check against look-alikes:
#   worlds bench check-missions configs/bench/episodes/london_city-unseen-v3.json
# Run it rarely (a measurement, not a tuning target):
#   worlds bench run configs/bench/london-unseen-v3.yaml
name: london-unseen-v3
episodes:
  - episodes/london_city-unseen-v3.json
arms: [control]
budgets: [200]
workers: 1
executor: local
mission:
  flow: {seed: 0}
  agents: {backend: heuristic}
  # The CityNav protocol budget, the same as the suite (configs/bench/real-maps.yaml): the policy
  # plans its sensing under the budget it is scored at (worlds_flow/planning/budget.py).
  contract: {action_budget: 200}
