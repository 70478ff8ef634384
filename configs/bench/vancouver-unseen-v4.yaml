# The fourth unseen check set on vancouver: 15 hand-written missions (5 easy / 5 medium / 5 hard)
# in five annotators' habits (terse; chatty; directions from a street; sizes compared with real
# areas; counting), map-only cues: names; relations - next to, at the corner of, inside, along,
# near, east of, west of -; storey counts (30, 34, 36); tags (sport); sizes against real areas
# (m², "half the size of Cathedral Square"); superlatives (biggest, smaller, first/closest,
# tallest); counts ("two plots", "three pitches"); no colours. Twelve targets beyond buildings
# (two community-garden plots and one more, a garden, a park, four marina areas, three pitches)
# and none reused from vancouver-unseen v1/v2/v3. Written blind to the grounding and reading
# rules (issue 11) and kept out of rule development. target_xy is
# worlds_flow.geo.commitment_point(footprint), where CityNav measures success.
# Every stated fact is verified on the map with a uniqueness check against look-alikes:
#   worlds bench check-missions configs/bench/episodes/vancouver-unseen-v4.json
# and each directional / superlative / count / size fact by hand over the SWS (gaps are
# footprint-to-footprint metres, offsets are commitment-point dx, dy in the local frame, +y north):
#   000 Coal Harbour Marina - Cardero Park gap 1.1 m (next to).
#   001 Victory Square gaps 3.3 m to Cambie St, 2.2 m to W Hastings St, which meet (corner); 5949 m².
#   002 Strathcona Community Garden: 100 % of it inside Strathcona Park; 17.5 m from Prior St.
#   003 Heather Civic Marina - Leg-in-boot Square gap 20.1 m.
#   004 Davie Village Community Garden 1555 m², Cathedral Square 3011 m² (ratio 0.52); 14 m from
#       Burrard St, 11 m from St. Paul's Hospital.
#   005 the only 36-level building within 2.5 km; 19.5 m from Thurlow St, 20.8 m from W Pender St
#       (they meet); it rises from the 4-level Marriott Pinnacle Downtown footprint.
#   006 Emily Carr Elementary holds one pitch only (soccer, 4272 m²).
#   007 John Oliver Secondary holds three pitches: tennis 1823 m² (007), 2909 m², 9477 m² (010,
#       the biggest of the three).
#   008 marinas west of Heather Civic Marina (dx < 0): Spruce Harbour gap 484 m (dx -630, dy 2),
#       next an unnamed one at 689 m, then Burrard Civic's two pieces at 1179 / 1250 m; the one
#       east of it (dx +108) is not west.
#   009 Pine Street plot 1580 m², dx +174 / dy -4 from Cypress Community Garden (gap 24 m), whose
#       plots are 1409 and 1521 m² (smaller); the next plot east is 943 m².
#   011 Pine Street Community Garden has two plots: 1580 m² at x 765 and 943 m² at x 907 (the
#       target: smaller, under 1000 m², eastern).
#   012 Burrard Civic Marina has two pieces: 59513 m² and 18492 m² (the target, the smaller).
#   013 buildings along Pendrell St and near Stanley Park with levels: 7 and 30 (target); three
#       more there have no levels in OSM.
#   014 buildings near Coastal Church and Alberni St with levels: 17, 18, 34 (target).
# Run it rarely (a measurement, not a tuning target):
#   worlds bench run configs/bench/vancouver-unseen-v4.yaml
name: vancouver-unseen-v4
episodes:
  - episodes/vancouver-unseen-v4.json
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
