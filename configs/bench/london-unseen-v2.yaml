# The second unseen check set: 26 hand-written missions on london_city (map-only cues: names,
# relations, storey counts, sizes, tags, superlatives; no colours), written blind to the grounding
# rules and kept out of rule development, like london-unseen.yaml (v1). Every stated fact is verified
# on the map with a uniqueness check against look-alikes:
#   worlds bench check-missions configs/bench/episodes/london_city-unseen-v2.json
# Run it rarely (a measurement, not a tuning target):
#   worlds bench run configs/bench/london-unseen-v2.yaml
name: london-unseen-v2
episodes:
  - episodes/london_city-unseen-v2.json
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
