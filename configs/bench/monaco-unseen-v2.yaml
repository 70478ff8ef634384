# A second unseen check set on monaco: 12 hand-written missions (4 easy, 4 medium, 4 hard;
# map-only cues: names; relations - along, near, next to, inside, north of, south of -; sizes -
# "small", "large", "big" as footprint areas -; tags - soccer, private pool -; superlatives -
# biggest, closest to, nearest -; no colours, no storeys; targets of nine kinds: cathedral,
# football pitch, square, school, building x2, garden, pool x2, car park x2, tree), none of them a
# target of monaco-unseen-v1, written blind to the grounding and reading rules (issue 11) and
# kept out of rule development. Every stated fact is verified on the map with a uniqueness check
# against look-alikes:
#   worlds bench check-missions configs/bench/episodes/monaco-unseen-v2.json
# Run it rarely (a measurement, not a tuning target):
#   worlds bench run configs/bench/monaco-unseen-v2.yaml
name: monaco-unseen-v2
episodes:
  - episodes/monaco-unseen-v2.json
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
