# A fourth unseen check set on london_city: 15 hand-written missions (5 easy, 5 medium, 5 hard;
# map-only cues: names; relations - along, next to, near, inside, between, east of, south of,
# south-west of -; storey counts (8, 10, 18, 42); sizes against real areas ("large"); tags -
# office, residential -; superlatives - closest to, biggest, tallest -; no colours; targets of
# ten kinds: church, garden x3, school grounds, square, building x5, water, car park, tree,
# lawn), none of them a target of london_city-v1 or london-unseen v1-v3, written blind to the
# grounding and reading rules (issue 11) and kept out of rule development. Every stated fact is
# verified on the map with a uniqueness check against look-alikes:
#   worlds bench check-missions configs/bench/episodes/london_city-unseen-v4.json
# Run it rarely (a measurement, not a tuning target):
#   worlds bench run configs/bench/london-unseen-v4.yaml
name: london-unseen-v4
episodes:
  - episodes/london_city-unseen-v4.json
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
