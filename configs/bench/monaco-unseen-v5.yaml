# The fifth unseen check set on monaco: 15 hand-written missions (5 easy / 5 medium / 5 hard),
# measured once mid-round by the lead (issue 11), then fixed. Written BLIND to the grounding and
# reading rules (the writer opened nothing under worlds_flow/agents, its tests, or the git log of
# reading fixes). Openings differ from monaco-unseen v2-v4. Annotators' habits: terse (001, 006,
# 008); chatty (003, 010); a question (000 "Where's ...?", 010 "Can you spot ...?"); hedges (000
# "I believe", 008 "maybe", 009 "I think"); a route as turns from a named street (007, off Avenue
# Hugues Savorani into Avenue Jacques Abba); a wrong place corrected (005 "Église Saint-Charles -
# no, sorry, I mean ..."); local/short names only (001 "Beaumarchais", 004 "Petite Afrique");
# typos in names (000 "Fransiscains", 007 "Jacques" for the map's "Jaques", 001 "Hotel" without
# its accent, 012 "Cœur" for the map's "Coeur"); two sentences (000, 008, 010, 012, 013, 014); two
# anchors in one sentence (001, 004, 006, 007, 009, 010, 013); sizes in m2 (003, 007, 008, 010)
# and against a named object (010, under half the Petite Afrique gardens); counts (010 the park
# with four ponds, 011 the biggest of those four, 014 seven trees); "between" (006); "across X
# from Y" (001); "facing ... across the road" (008); superlatives (biggest of four, closest of
# five, nearest of three, closest of seven). Map-only cues: names, relations (near, next to,
# along, inside, between, across from), sizes, counts; no colours or appearance. No storey count
# was written: on this extract building:levels is set on one building of 23,299 (v3, v4 say the
# same). No ordinal ("the second ...") was written: the fact schema has no ordinal to check it
# with; no "at the end of" / "next door to" either (the pairs that read so on this map fail the
# next_to / at_end_of checks or would be odd phrasing).
# No target is of class building: eleven are not buildings at all (gardens/parks 001, 004, 006, 007,
# 010, a dog park 008, a pedestrian promenade 002, a pond 011, two trees 012, 014, a tennis court
# 013) and four are places of worship mapped as church buildings (000, 003, 005, 009); none is a
# target of any earlier set on any map. target_xy is worlds_flow.geo.commitment_point(footprint)
# (WorldObject.scoring_point), where CityNav measures success; starts are 198-446 m from the
# target, over the map, at 50 m AGL.
# Every stated fact is checked on the map with a uniqueness check against look-alikes:
#   worlds bench check-missions configs/bench/episodes/monaco-unseen-v5.json   (15/15)
# and each relation / size / count / superlative by hand over the SWS (gaps are footprint-to-
# footprint metres; a street's gap is to its nearest segment of that name; each line is also the
# mission's meta.verified):
#   000 easy   osm:way/94400104 (place_of_worship, church): name Église des Franciscains; near Avenue de Roqueville (gap 5.5 m); start 336 m
#   001 easy   osm:way/25723255 (park, garden): name Square Beaumarchais; across Avenue Princesse Alice (gap 6.7 m) from Hôtel de Paris (gap 12.5 m); start 390 m
#   002 easy   osm:way/331652511 (plaza, promenade): name Promenade Honoré II; along Boulevard Charles III (gap 0.0 m); start 446 m
#   003 easy   osm:way/143210871 (place_of_worship, church): name Sanctuaire Saint-Joseph; area 1005 m2; near Avenue de Verdun (gap 5.6 m); inside Beausoleil (gap 0.0 m); start 318 m
#   004 easy   osm:way/157719659 (park, park): name Jardins de la Petite Afrique; next_to Office du Tourisme de Monaco (gap 0.0 m); near Boulevard des Moulins (gap 5.5 m); start 368 m
#   005 medium osm:way/334846659 (place_of_worship, church): name Église des Carmes; near Boulevard d'Italie (gap 14.3 m); near École des Carmes (gap 13.5 m); start 440 m
#   006 medium osm:way/156248742 (park, park): near Place du Casino (gap 5.1 m); between Hôtel de Paris (gap 13.1 m); between Cafe de Paris (gap 13.6 m); start 272 m
#   007 medium osm:way/257071658 (park, park): name Square Bellandro de Castro; area 441 m2; near Avenue Jaques Abba (gap 4.1 m); near Avenue Hugues Savorani (gap 47.8 m); start 335 m
#   008 medium osm:way/360063228 (park, dog park): area 146 m2; near Avenue Pasteur (gap 2.3 m); across Avenue Pasteur (gap 2.3 m) from Le Millenium (gap 6.6 m); start 408 m
#   009 medium osm:way/94399781 (place_of_worship, place of worship): name Temple Antoiniste; near Boulevard du Jardin Exotique (gap 4.7 m); near L'Edelweiss (gap 3.4 m); start 226 m
#   010 hard   osm:way/156248745 (park, park): area 4015 m2; near Allées des Boulingrins (gap 1.7 m); near Jardins de la Petite Afrique (gap 4.8 m); 4 water polygons inside it (131, 109, 105, 30 m2); the other ~4,000 m2 park by the Boulingrins (osm:way/157719704, 4145 m2) has none; 4015 m2 = 0.43 x Jardins de la Petite Afrique 9288 m2; start 428 m
#   011 hard   osm:way/156248743 (water, pond): inside the unnamed park osm:way/156248745 (gap 0.0 m); 4 pass before the superlative; by the area max: 131.5m2 (target), 108.6m2, 104.6m2, 30.2m2; start 417 m
#   012 hard   osm:node/1097220476 (tree, tree): near Église du Sacré Coeur (gap 9.5 m); 5 pass before the superlative; by the distance min: 9.5m (target), 18.7m, 21.7m, 23.0m, 24.3m; start 272 m
#   013 hard   osm:way/358591605 (pitch, tennis court): near Eglise Saint-Joseph (gap 0.0 m); near Cimetière (gap 7.5 m); 3 pass before the superlative; by the distance min: 0.0m (target), 21.7m, 36.9m; start 198 m
#   014 hard   osm:node/3803778568 (tree, tree): inside Parc de la Roseraie (gap 0.0 m); 7 pass before the superlative; by the distance min: 35.5m (target), 54.0m, 66.8m, 82.7m, 113.0m, 116.7m; start 211 m
# Map data (c) OpenStreetMap contributors, ODbL.
name: monaco-unseen-v5
episodes:
  - episodes/monaco-unseen-v5.json
arms: [control]
budgets: [200]
workers: 1
executor: local
mission:
  flow: {seed: 0}
  agents: {backend: heuristic}
  contract: {action_budget: 200}
  perception: {scene_extent: reach}
