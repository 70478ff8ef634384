# The second unseen check set on vancouver: 15 hand-written missions (5 easy / 5 medium / 5 hard)
# with map-only cues (names; relations - along, on the corner of, near, inside, next to,
# south-west of -; storey counts; tags: access, sport, building; sizes; superlatives closest to
# and biggest; no colours), targets beyond buildings (pools, a plaza, a lake, a parkade, tennis
# courts, a baseball diamond, churches) and none reused from vancouver-unseen-v1. Written blind
# to the grounding and reading rules (issue 11) and kept out of rule development. Every stated
# fact is verified on the map with a uniqueness check against look-alikes:
#   worlds bench check-missions configs/bench/episodes/vancouver-unseen-v2.json
# Run it rarely (a measurement, not a tuning target):
#   worlds bench run configs/bench/vancouver-unseen-v2.yaml
name: vancouver-unseen-v2
episodes:
  - episodes/vancouver-unseen-v2.json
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
