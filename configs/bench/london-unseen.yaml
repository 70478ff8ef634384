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
