# The first unseen check set on another city: 15 hand-written missions on vancouver (map-only cues:
# names; relations - next to, across from, between streets, along, near -; storey counts; tags;
# superlatives; no colours; North-American phrasing), written blind to the grounding and reading
# rules (issue 11: are the grounding gains general on a city the rules were never developed on?)
# and kept out of rule development, like the london unseen sets. Every stated fact is verified on
# the map with a uniqueness check against look-alikes:
#   worlds bench check-missions configs/bench/episodes/vancouver-unseen-v1.json
# Run it rarely (a measurement, not a tuning target):
#   worlds bench run configs/bench/vancouver-unseen.yaml
name: vancouver-unseen
episodes:
  - episodes/vancouver-unseen-v1.json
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
  # The city is 18 x 14 km: furnish only what the budget can reach and see around each start
  # (worlds_flow/sim/window.py), not the whole map per scene seed (~2 min and ~1.3 GB each).
  perception: {scene_extent: reach}
