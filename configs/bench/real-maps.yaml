# The real-map mission suite (issue 11): 43 hand-written missions on munich_altstadt, porto_centre
# and helsinki_centre, CityRefer-style with map-only cues (names, relations, storey counts, sizes,
# superlatives; no colours). Each mission's stated facts are verified on the map, with a uniqueness
# check against look-alikes: `worlds bench check-missions configs/bench/episodes/real-maps-v1.json`.
#   worlds bench run configs/bench/real-maps.yaml      (SR@20 m, identity, candidate recall)
# london_city is kept apart as the unseen check (configs/bench/london-unseen.yaml).
name: real-maps-v1
episodes:
  - episodes/real-maps-v1.json
arms: [control]
budgets: [200]
workers: 1
executor: local
mission:
  flow: {seed: 0}
  agents: {backend: heuristic}
  # The policy plans its sensing under the budget it is scored at (budgets[0]): tours drop the
  # stops over the lowest-ranked candidates and the Judge skips extensions that would leave too
  # little for the commitment leg (worlds_flow/planning/budget.py).
  contract: {action_budget: 200}
