# An unseen check set on a third city: 12 hand-written missions on monaco (4 easy, 4 medium, 4 hard;
# map-only cues: names; relations - next to, across from, at the corner of, between streets,
# along, near, west of -; the one storey count the map holds (building:levels); tags - museum,
# stadium, hotel, surface parking, private pool -; superlatives - largest, closest to -; no
# colours; French names), written blind to the grounding and reading rules (issue 11: do the
# grounding gains generalise to a city the rules were never developed on?) and kept out of rule
# development, like the london and vancouver unseen sets. Every stated fact is verified on the map
# with a uniqueness check against look-alikes:
#   worlds bench check-missions configs/bench/episodes/monaco-unseen-v1.json
# Run it rarely (a measurement, not a tuning target):
#   worlds bench run configs/bench/monaco-unseen.yaml
name: monaco-unseen
episodes:
  - episodes/monaco-unseen-v1.json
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
  # Monaco's extract spans 11 x 6 km: furnish only what the budget can reach and see around each
  # start (worlds_flow/sim/window.py), not the whole map per scene seed.
  perception: {scene_extent: reach}
