# The eighth unseen check set on vancouver: 20 hand-written missions (6 easy / 7 medium / 7 hard),
# the round's END-OF-ROUND generality check (issue 11), kept unmeasured on its branch until every
# fix of the session has landed, then measured once by the lead. Written BLIND to the grounding
# and reading rules (the writer opened nothing under worlds_flow/agents, its tests, or the git log
# of reading fixes). Habits varied away from vancouver-unseen-v5..v7 (and porto-unseen-v6 /
# monaco-unseen-v5): no opening of theirs reused. Terse, lower case (003, 005); chatty (002, 010,
# 012); questions (002 'Is ... right on ...?', 012 'What's ...?', 016 'Which of ...?'); two
# sentences (002, 007, 012, 013, 015, 016, 019), two of them with the class only in the second
# (007 '... The kids' water playground there', 019 '... It's a paved square'); hedges (002 'Either
# way', 010 'I'm fairly sure', 019 'maybe'); a route as turns from a named street (017: westbound
# on West Georgia Street, right before the causeway); the street it is on and the corner it is at
# (000 on Spruce Street at the corner of West 7th Avenue); a landmark by what it is NOT (001 not
# Shaughnessy Lake, 011 the plaza, not the theatre); a target named only by what it is next to
# plus its size (006, 007, 018); a typo in a name (003 'Tzedek' for Tzedeck) and a spelling
# variant (001 'VanDusen' for Van Dusen); sizes in m2 (006-008, 010-012, 015, 017-019) and against
# a named object (013, a bit over twice the Sea Otters pool); counts (013 three pools, 014 three
# buildings, 015 three lawns, 016 four trees, 018 two playgrounds); a storey count with a
# superlative (014 seven storeys, the tallest of three); "between" (012, 018); "across X from Y"
# (009 across Richards Street from Holy Rosary Cathedral); "facing" (011, checked as near Hamilton
# Street); "next door to" (008); superlatives (013 biggest of three, 014 tallest of three, 015
# biggest of three, 016 closest of four). Map-only cues: names; relations (inside, next to, near,
# along, between, across from, at the corner of); a tag (denomination Anglican); sizes; storey
# counts; no colours or appearance; no direction from the start. No ordinal was written: the fact
# schema has no ordinal to check it with; no "at the end of" either (none found that read naturally).
# Nineteen targets are not buildings (000-013, 015-019: four parks, two places of worship, a
# lighthouse, a dog park, a playground, a water playground, a roof lawn, a lawn, two plazas, a lake,
# a pond, a small pool, an aquarium pool, a tree) and one is a building (014); none is a target
# of any earlier set on any map. target_xy is worlds_flow.geo.commitment_point(footprint)
# (WorldObject.scoring_point), where CityNav measures success; starts are 187-456 m from the
# target, over the map, at 50 m AGL. Every stated fact is checked on the map with a uniqueness
# check against look-alikes:
#   worlds bench check-missions configs/bench/episodes/vancouver-unseen-v8.json   (20/20)
# and each relation / size / count / superlative by hand over the SWS (gaps are footprint-to-
# footprint metres; a street's gap is to its nearest segment of that name; each line is also the
# mission's meta.verified):
#   000 easy   osm:way/37055184 (park, park): name Choklit Park; along Spruce Street (gap 7.7 m); at_corner_of West 7th Avenue (gap 8.0 m); start 256 m
#   001 easy   osm:way/315700524 (water, lake): name Forest Lake; inside Van Dusen Botanical Garden (gap 0.0 m); start 210 m
#   002 easy   osm:node/1309734989 (landuse, lighthouse): name Brockton Point Lighthouse; near Stanley Park Seawall (gap 18.5 m); start 454 m
#   003 easy   osm:way/272488770 (place_of_worship, synagogue): name Congregation Schara Tzedeck; near Oak Street (gap 19.9 m); start 377 m
#   004 easy   osm:way/296974313 (place_of_worship, church): name St. Paul's Church; denomination=Anglican; near Jervis Street (gap 12.1 m); near Pendrell Street (gap 13.2 m); start 329 m
#   005 easy   osm:way/37057499 (park, park): name Wendy Poole Park; near Main Street (gap 11.2 m); near Alexander Street (gap 8.2 m); start 322 m
#   006 medium osm:way/241416707 (park, dog park): inside Emery Barnes Park (gap 0.0 m); near Seymour Street (gap 13.7 m); area 732 m2; start 429 m
#   007 medium osm:way/223936055 (park, water playground): inside Harbour Green Park (gap 0.0 m); near Seawall (gap 9.3 m); area 398 m2; start 456 m
#   008 medium osm:way/223634909 (grass, green roof lawn): name The Living Roof; next_to Cactus Club Cafe (gap 0.0 m); near Jack Poole Plaza (gap 4.9 m); area 844 m2; start 366 m
#   009 medium osm:way/37056022 (park, park): name Cathedral Square; across_from Holy Rosary Cathedral (gap 25.9 m); near Richards Street (gap 8.7 m); start 353 m
#   010 medium osm:way/301323869 (park, pocket park): name Minipark; near Ontario Street (gap 0.8 m); near East 18th Avenue (gap 4.0 m); area 339 m2; start 366 m
#   011 medium osm:relation/4011775 (plaza, plaza): next_to Queen Elizabeth Theatre (gap 1.5 m); near Hamilton Street (gap 14.6 m); area 2450 m2; start 291 m
#   012 medium osm:way/136558147 (water, pool): between Vancouver Art Gallery (gap 20.2 m); between West Georgia Street (gap 30.1 m); area 177 m2; start 187 m
#   013 hard   osm:way/89121114 (water, aquarium pool): name Dolphins; inside Vancouver Aquarium (gap 0.0 m); area 224 m2; 1 pass before the superlative; by the area max: 224.2m2 (target); Dolphins pools 224, 136, 79 m2; Sea Otters (osm:way/92137597) 100 m2, ratio 2.24; start 346 m
#   014 hard   osm:way/90042513 (building, building): along Cranberry Drive (gap 8.3 m); 3 pass before the superlative; by the levels max: 7.0 (target), 4.0, 1.0; 7 storeys (building:levels 7); start 364 m
#   015 hard   osm:way/90085973 (grass, lawn): inside Rosemary Brown Park (gap 0.0 m); area 316 m2; 1 pass before the superlative; by the area max: 315.7m2 (target); the three lawns in Rosemary Brown Park: 316, 106, 71 m2; start 207 m
#   016 hard   osm:node/969761319 (tree, tree): inside Seaforth Peace Park (gap 0.0 m); 4 pass before the superlative; by the distance min: 25.6m (target), 94.4m, 111.2m, 133.0m; start 329 m
#   017 hard   osm:way/5405086 (water, pond): inside Devonian Harbour Park (gap 0.0 m); near West Georgia Street (gap 40.4 m); near Stanley Park Causeway (gap 56.5 m); area 2576 m2; start 188 m
#   018 hard   osm:way/168938492 (park, playground): inside David Lam Park (gap 0.0 m); between the unnamed pitch osm:way/109922282 (gap 4.6 m); between the unnamed pitch osm:way/109922283 (gap 35.0 m); area 225 m2; the other playground in David Lam Park, osm:way/302752528, is 1218 m2; start 246 m
#   019 hard   osm:way/98947001 (plaza, plaza): next_to Granville Island Public Market (gap 0.0 m); across_from Arts Club Theatre Company (gap 17.8 m); area 1641 m2; start 379 m
# Map data (c) OpenStreetMap contributors, ODbL.
name: vancouver-unseen-v8
episodes:
  - episodes/vancouver-unseen-v8.json
arms: [control]
budgets: [200]
workers: 1
executor: local
mission:
  flow: {seed: 0}
  agents: {backend: heuristic}
  contract: {action_budget: 200}
  perception: {scene_extent: reach}
