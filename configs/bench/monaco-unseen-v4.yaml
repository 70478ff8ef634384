# The fourth unseen check set on monaco: 15 hand-written missions (5 easy / 5 medium / 5 hard),
# measured once by the lead. Annotators' habits: terse (000, 003, 012; 008 lower-case notes);
# chatty (001, 004, 005); directions from a street (002, 008, 010, 011); sizes against real areas
# (002 against Parc de la Roseraie, 009 against the Roseraie Princesse Grace; m2 in 001, 002, 007,
# 008, 011, 014); counting (005 two courts by two pools, 007 two parks, 014 two ponds); 006 and
# 013 are plain one-liners. No storey counts: on this extract building:levels is set on one
# building of 23,299. Map-only cues: names; relations - next to, near, inside, between, across
# from, west of -; tags (sport, parking=surface, playground, fountain); superlatives (bigger of
# the two, biggest surface car park, western of two); no colours. All 15 targets are not
# buildings (gardens, parks, a playground, pitches, a fountain, a pond, plazas, churches, a car
# park) and none is a target of any earlier set (monaco-unseen v1-v3 or any other map).
# Written blind to the grounding and reading rules (issue 11). target_xy is
# worlds_flow.geo.commitment_point(footprint), where CityNav measures success.
# Every stated fact is checked on the map with a uniqueness check against look-alikes:
#   worlds bench check-missions configs/bench/episodes/monaco-unseen-v4.json   (15/15)
# and each relation / count / size fact by hand over the SWS (gaps are footprint-to-footprint
# metres, offsets commitment-point dx, dy in the local frame, +y north; each line is also in the
# mission's meta.verified):
#   000 Jardins de Saint-Martin 12818 m2, next_to Musee Oceanographique (osm:way/23715051): gap
#       0.0 m; name unique.
#   001 Parc Princesse Antoinette way 13577 m2 (the playground node of the same name is ruled out
#       by area); Boulevard de Belgique gap 0.0 m.
#   002 garden 3507 m2 lies 100 % inside Parc de la Roseraie (34543 m2, 9.9x); the only
#       park/garden inside it; Avenue des Papalins gap 12.3 m.
#   003 Fontaine Japonaise 276 m2, Rond-Point du Portier gap 9.4 m.
#   004 Eglise Saint-Charles 970 m2, name unique among places of worship.
#   005 Route de la Tete de Chien gap 63.5 m; tennis 1270 m2 (target) and 1166 m2, gap 8.4 m, each
#       within 9 m of the 74 m2 pool and within 17 m of the 179 m2 pool; the third court (714 m2) is
#       65.9 m from the pools.
#   006 Stade Municipal 7888 m2 between Stade Louis II (gap 23.2 m) and Espace Saint-Antoine (gap
#       11.5 m).
#   007 unnamed parks 4145 m2 (target) and 4015 m2, gap 5.7 m, target dx -52 dy -22 (the western);
#       Boulevard des Moulins gap 4.5 / 5.4 m.
#   008 Square Theodore Gastaud 1024 m2; Rue Louis Notari gap 1.7 m; across_from Surete Publique
#       gap 42.1 m (target dx -20 dy -64 from it).
#   009 Place du Campanin 2212 m2 = 0.63 x Roseraie Princesse Grace 3507 m2; west_of it: gap 53.3
#       m, dx -89 dy +61.
#   010 surface parking 5088 m2 (target) vs 1362 m2, the two surface lots by Avenue Prince Albert
#       Ier de Monaco (gaps 12.6 / 3.0 m); La Turbie village node 74.7 m.
#   011 playground 835 m2; Boulevard du Larvotto gap 24.4 m; Place Moulins road gap 32.2 m.
#   012 Place de la Liberation 1074 m2; Boulevard de la Republique gap 6.3 m; inside Beausoleil
#       boundary (gap 0.0).
#   013 Eglise du Sacre Coeur gap 6.4 m to Stade des Moneghetti; the only place of worship within
#       200 m of it.
#   014 pond 719 m2, 100 % inside Jardin Japonais; the other pond 409 m2 is 0 % inside, 23.5 m
#       away, dy +72 (north).
name: monaco-unseen-v4
episodes:
  - episodes/monaco-unseen-v4.json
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
  # Furnish only what the budget can reach and see around each start (worlds_flow/sim/window.py),
  # not the whole map per scene seed. All 15 missions share one scene seed (1), as the generated
  # sets do.
  perception: {scene_extent: reach}
