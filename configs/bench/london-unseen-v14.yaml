# The fourteenth unseen check set on london_city: 20 hand-written missions (6 easy / 7 medium /
# 7 hard), the round's END-OF-ROUND generality check (issue 11), kept unmeasured on its branch
# until every fix of the session has landed, then measured once by the lead. Written BLIND to the
# grounding and reading rules (the writer opened nothing under worlds_flow/agents, its tests, or
# the git log of reading fixes). Several annotators' habits: terse (000, 003, 004, 005, 017, 019);
# chatty (001, 009, 010); directions from a street (006 on St John Street, 009 off Mount Pleasant,
# 017 on Montague Street, 018 off Fortune Street); a size against a named object (006, the same
# size as Saint John's Churchyard); sizes in m2 (003, 004, 007, 008, 009, 010, 011, 015); counting
# (012 the one tree, 013 four garden beds, 014 two ponds, 015 five pools, 016 three trees);
# storey counts (002 eight, 009 the eleven-storey anchor, 017 twelve, 018 eleven; 019 the tallest);
# "between" (007, 011); "across X from Y" (010); "facing" (017); "at the end of" (003); "next door
# to" (006); superlatives (largest of four, nearer of two, closest of five, nearest of three,
# tallest). Map-only cues: names; relations (inside, next to, near, along, between, across from,
# at the end of); tags (private access); sizes; storey counts; no colours or appearance. No
# ordinal ("the second ...") was written: the fact schema has no ordinal to check it with.
# Sixteen targets are not buildings (000, 001, 003-016: two memorials, two parks, four gardens,
# two paved plazas, a car park, a lawn, two ponds, two trees) and four are buildings (002, 017,
# 018, 019); none is a target of any earlier set on any map. target_xy is worlds_flow.geo.commitment_point(footprint) (WorldObject.scoring_point),
# where CityNav measures success; starts are 185-457 m from the target, over the map, at 50 m AGL.
# Every stated fact is checked on the map with a uniqueness check against look-alikes:
#   worlds bench check-missions configs/bench/episodes/london_city-unseen-v14.json   (20/20)
# and each relation / size / count / superlative by hand over the SWS (gaps are footprint-to-
# footprint metres; a street's gap is to its nearest segment of that name; each line is also the
# mission's meta.verified):
#   000 easy   osm:node/441950766 (poi, memorial): name The UK Firefighters National Memorial; inside Peter's Hill (gap 0.0 m); start 210 m
#   001 easy   osm:node/441983867 (poi, memorial): name National Submarine War Memorial; near Victoria Embankment (gap 2.5 m); near River Thames (gap 5.7 m); start 363 m
#   002 easy   osm:way/98485723 (building, building): area 3013 m2; name British American Tobacco; levels 8; near Victoria Embankment Gardens (gap 13.2 m); start 256 m
#   003 easy   osm:way/421467896 (plaza, paved court): area 223 m2; at_end_of Warwick Court (gap 0.0 m); start 213 m
#   004 easy   osm:way/30610284 (park, park): area 233 m2; near Holborn Circus (gap 8.1 m); start 432 m
#   005 easy   osm:way/357203210 (park, garden): area 440 m2; inside St Bartholomew's Hospital (gap 0.0 m); start 253 m
#   006 medium osm:way/97553869 (park, park): area 202 m2; near St. John Street (gap 6.9 m); next_to Saint John's Churchyard (gap 0.0 m); Saint John's Churchyard (osm:way/147605754) 202 m2, ratio 1.00; start 334 m
#   007 medium osm:way/581269933 (park, garden): area 115 m2; between Hooper House (gap 0.9 m); between The Big Word (gap 1.1 m); start 226 m
#   008 medium osm:way/627196008 (park, garden): area 70 m2; access=private; next_to Rosebery Square West (gap 0.0 m); start 214 m
#   009 medium osm:way/625129391 (parking, car park): area 86 m2; access=private; next_to Laystall Court (gap 0.0 m); near Mount Pleasant (gap 13.3 m); Laystall Court building:levels 11; the other private car park next to it, osm:way/627196004, is 199 m2; start 454 m
#   010 medium osm:way/246107882 (plaza, open space): area 364 m2; across_from Marx Memorial Library (gap 12.3 m); near Clerkenwell Green (gap 4.9 m); start 457 m
#   011 medium osm:way/172306208 (grass, lawn): area 157 m2; between Saint Andrew (gap 8.8 m); between St Andrew's Vicarage (gap 12.5 m); start 350 m
#   012 medium osm:node/3079326307 (tree, tree): inside Church Yard of St Mary Aldermanbury (gap 0.0 m); the only tree inside the churchyard; start 345 m
#   013 hard   osm:way/317679674 (park, garden): area 38 m2; inside Salisbury Square (gap 0.0 m); 4 pass before the superlative; by the area max: 38.2m2 (target), 34.8m2, 30.9m2, 29.8m2; start 231 m
#   014 hard   osm:way/376650111 (water, pond): area 30 m2; near New Square (gap 18.4 m); 2 pass before the superlative; by the distance min: 27.0m (target), 35.5m; start 234 m
#   015 hard   osm:way/156402711 (water, pool): area 35 m2; next_to Lakeside Terrace (gap 0.0 m); 5 pass before the superlative; by the distance min: 8.5m (target), 19.2m, 29.9m, 40.8m, 51.3m; start 241 m
#   016 hard   osm:node/1046334312 (tree, tree): inside Bow Churchyard (gap 0.0 m); 3 pass before the superlative; by the distance min: 8.0m (target), 12.3m, 20.6m; start 315 m
#   017 hard   osm:way/172180192 (building, building): area 194 m2; levels 12; along Montague Street (gap 0.2 m); near Cross Key Square (gap 8.0 m); start 330 m
#   018 hard   osm:way/61972554 (building, building): area 396 m2; levels 11; near Fortune Street (gap 13.8 m); next_to Fortune Theatre Plaque (gap 1.5 m); start 377 m
#   019 hard   osm:way/470852322 (building, building): area 655 m2; next_to Churchyard of St. Ann Blackfriars (gap 0.0 m); 6 pass before the superlative (1 with no value); by the levels max: 5.0 (target), 4.0, 4.0, 4.0, 3.0; Avanti, 5 storeys; start 185 m
# Map data (c) OpenStreetMap contributors, ODbL.
name: london-unseen-v14
episodes:
  - episodes/london_city-unseen-v14.json
arms: [control]
budgets: [200]
workers: 1
executor: local
mission:
  flow: {seed: 0}
  agents: {backend: heuristic}
  contract: {action_budget: 200}
  perception: {scene_extent: reach}
