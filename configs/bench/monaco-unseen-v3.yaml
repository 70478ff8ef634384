# A third unseen check set on monaco: 15 hand-written missions (5 easy, 5 medium, 5 hard) in the
# voices of five imagined annotators (terse; chatty; directions from a street; sizes compared;
# counting), map-only cues: names (French, one written without its accent: "Hotel de Paris"),
# relations - near, next to, next door, at the end of, northeast of, south of, between -, sizes
# against real footprint areas, tags - private, tennis, soccer, helipad, the pad number -,
# superlatives - bigger of two, nearest, closest, the last of a counted row -; no colours and no
# storey counts (this extract has building:levels on one building only, already used). 13 of the
# 15 targets are not buildings (church, gardens x2, public pool, park, helipad, squares x2, tennis
# court, football pitch, car park, tree, private pool). None is a target of monaco-unseen-v1/v2;
# written blind to the grounding and reading rules (issue 11) and kept out of rule development.
# Each target_xy is worlds_flow.geo.commitment_point(footprint). Every stated fact holds and
# singles out its target (`worlds bench check-missions configs/bench/episodes/monaco-unseen-v3.json`);
# the directional, between and superlative facts were also measured by hand over the SWS (each
# mission's meta.verified keeps its figures), among them:
#   009 Stade Municipal -> target bearing 50 deg, 172 m; the one nearer soccer pitch (30,737 m2) is
#       excluded by the stated ~7,500 m2 (target 7,461 m2)
#   010 car park 43 m off the cemetery - Jardin Exotique centroid line at 0.46 of its length; the
#       only other car park passing "between" is 272 m2 (target 1,066 m2)
#   011 seven trees north to south 71.4 ... 34.6, 27.7 m from the steps: the southernmost is closest
#   012 Lycee Albert 1er -> square bearing 156 deg, 36 m between centroids, 3.7 m gap
#   013 buildings by Eglise Saint-Charles: 2.7 m gap (target), next 8.9 m
#   014 pools nearest the 4,182 m2 Monte Carlo Bay block: 80.1 m (target), 142.1 m, 196.4 m
#   008 the only two tennis courts within 200 m of the Cap d'Ail beach: 1,864 vs 1,198 m2, 3.4 m apart
# Run it rarely (a measurement, not a tuning target):
#   worlds bench run configs/bench/monaco-unseen-v3.yaml
name: monaco-unseen-v3
episodes:
  - episodes/monaco-unseen-v3.json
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
