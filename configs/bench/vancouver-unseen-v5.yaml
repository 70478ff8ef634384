# The fifth unseen check set on vancouver: 20 hand-written missions (6 easy / 7 medium / 7 hard),
# the session's final generality check, measured once by the coordinator. Five annotators' habits:
# terse (000, 005, 007, 011, 019); chatty (001, 008, 012, 015); directions from a street (009,
# 016, 018); sizes against real areas (004, 010, 013); counting (003, 006, 014, 017; 002 is a plain
# one-liner). Map-only cues: names; relations - west of, north of, south of, inside, near, next
# to, between, across the street -; storey counts (41, 22); tags (sport, parking type); sizes in
# m² and against Nelson Park; superlatives (biggest, bigger of the two, largest, closest to,
# western of two); counts (one diamond, two plazas, four lawns); no colours. Eighteen targets are
# not buildings (parks, a garden, pitches, parking, a marina, a lawn, a plaza, a pool, a pond,
# churches) and none is a target of any earlier set (vancouver-unseen v1-v4 or any other map).
# Written blind to the grounding and reading rules (issue 11). target_xy is
# worlds_flow.geo.commitment_point(footprint), where CityNav measures success.
# Every stated fact is checked on the map with a uniqueness check against look-alikes:
#   worlds bench check-missions configs/bench/episodes/vancouver-unseen-v5.json   (20/20)
# and each directional / between / superlative / count / size fact by hand over the SWS (gaps are
# footprint-to-footprint metres, offsets commitment-point dx, dy in the local frame, +y north;
# each mission's line is also in its meta.verified):
#   001 Saint Andrews Wesley west_of First Baptist Church: gap 23.2 m, dx -52 dy -37.
#   004 Emery Barnes Park 9294 m²; Nelson Park 23233 m² (ratio 0.40, "well under half").
#   005 Sun Yat-Sen Gardens north_of Andy Livingstone Park: gap 21.9 m, dx +59 dy +118.
#   006 Oppenheimer Park holds one pitch only (baseball, 3553 m²).
#   007 Andy Livingstone Park holds one pitch only (soccer, 15092 m²).
#   008 David Lam Park holds tennis 1352 m² (target) and basketball 1187 m².
#   009 Parkade north_of and near Davie Village Community Garden: gap 16.4 m, dx +25 dy +59;
#       12.1 m from the Burrard hospital building; 68.6 m from Burrard St.
#   010 Trillium Park holds two soccer pitches, 7700 m² (target) and 7696 m²; target dx -79 dy +20
#       from the other (the western one), gap 11.7 m.
#   011 22 levels; south_of Harbour Green Park: gap 19.0 m, dx +30 dy -98.
#   012 pond 200 m², touching the Provincial Law Courts footprint (gap 0.0 m).
#   013 marinas west of HMCS Discovery within 2.5 km: 75929 m² (target, gap 3.3 m, dx -267),
#       32007, 16980, 2613 m².
#   014 lawns near Coal Harbour Marina: four, 1732 m² (target, gap 45.4 m), 349, 149, 139 m².
#   015 plazas near the Vancouver Public Library: 4096 m² (target, touching) and 2450 m² (41.9 m,
#       across_from); the third plaza within 400 m (201 m away) is not near.
#   016 pool between Cardero Park (gap 76.5 m) and the Seawall (gap 9.4 m).
#   017 tennis: the only pitch inside school osm:way/311645541; south_of and near the soccer pitch
#       osm:way/241201328: gap 9.6 m, dx -20 dy -52.
#   018 church 253 m², 29.8 m from Oak Street, 16.5 m from West 8th Avenue; unique there.
#   019 churches by distance to Barclay Heritage Square: Guardian Angels 350.9 m (target),
#       St. Paul's 384.5 m, Central Presbyterian 608.7 m.
# Run it once (a measurement, not a tuning target):
#   worlds bench run configs/bench/vancouver-unseen-v5.yaml
name: vancouver-unseen-v5
episodes:
  - episodes/vancouver-unseen-v5.json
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
  # (worlds_flow/sim/window.py), not the whole map per scene seed. All 20 missions share one
  # scene seed (1), as the generated sets do.
  perception: {scene_extent: reach}
