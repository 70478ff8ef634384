# The unseen check set: 10 hand-written missions on london_city (map-only cues), kept apart from
# the suite the grounding rules were developed on (configs/bench/real-maps.yaml). Run it rarely:
#   worlds bench run configs/bench/london-unseen.yaml
name: london-unseen-v1
episodes:
  - episodes/london_city-unseen-v1.json
arms: [control]
budgets: [200]
workers: 1
executor: local
mission:
  flow: {seed: 0}
  agents: {backend: heuristic}
  # Same policy settings as the suite (configs/bench/real-maps.yaml): sensing planned under the
  # budget it is scored at. (Measured once each way at 6a6c685: SR 55.6 % without, 66.7 % with.)
  contract: {action_budget: 200}
