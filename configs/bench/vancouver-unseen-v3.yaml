# The third unseen check set on vancouver: 15 hand-written missions (5 easy / 5 medium / 5 hard)
# with map-only cues (names; relations - inside, next to, along, near, at the corner of, west of,
# south of, on top of, between -; storey counts (8, 13, 19, 22); tags: sport, building; a size
# against a real area ("big"); superlatives closest to, smaller, biggest, tallest; no colours),
# eleven targets beyond buildings (two lakes, a cricket ground, a plaza, a pool, a church, a car
# park, tennis courts x2, a soccer pitch, a tree) and none reused from vancouver-unseen v1/v2.
# Written blind to the grounding and reading rules (issue 11) and kept out of rule development.
# Every stated fact is verified on the map with a uniqueness check against look-alikes:
#   worlds bench check-missions configs/bench/episodes/vancouver-unseen-v3.json
# Run it rarely (a measurement, not a tuning target):
#   worlds bench run configs/bench/vancouver-unseen-v3.yaml
name: vancouver-unseen-v3
episodes:
  - episodes/vancouver-unseen-v3.json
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
  # (worlds_flow/sim/window.py), not the whole map per scene seed. All 15 missions share one
  # scene seed (1), as the generated sets do.
  perception: {scene_extent: reach}
