# The ninth unseen check set on vancouver: 20 hand-written missions (6 easy / 7 medium / 7 hard),
# the round's END-OF-ROUND generality check (issue 11), kept unmeasured on its branch until every
# fix of the session has landed, then measured once by the lead. Written BLIND to the grounding
# and reading rules (the writer opened nothing under worlds_flow/agents, its tests, or the git log
# of reading fixes, and ran no mission). Openings differ from vancouver-unseen v1-v8 and
# porto-unseen-v7 / helsinki-unseen-v8 (no first three words shared with any earlier set on any
# map); no target of any earlier set is reused. Annotators' habits, mostly ones earlier sets have
# few of: terse, lower case (000, 009); chatty (007, 008, 011); two sentences (001, 007); a question (001
# 'Trout Lake Beach -- can you find it?'); a hedge at the end (005 '-- I think'); a street number
# (004 'Number 700 West Pender Street'); storey counts in words above ten (004 'seventeen storeys',
# 018 'Fourteen storeys'); 'just off X' (006 West Hastings Street, 015 the Stanley Park Seawall,
# 017 East 10th Avenue) and 'set back from X' (014 NW Marine Drive); 'where A meets B' (010
# Salsbury Drive / East 1st Avenue, 019 East 2nd Avenue / Woodland Drive); 'on the far side of X
# from Y' (016 across Nelson Street from St. Andrew's-Wesley); 'overlooking X' (015 Siwash Rock);
# a relative clause (014 'the garden that sits on top of the Rose Garden Parkade'); a parenthesis
# (008 '(the ones by the water park)'); two anchors joined by 'and' (012 'near Ogden Avenue and
# Cypress Street', 005 'the corner of Fraser Street and East 10th Avenue'); anchors known only by
# their class (008 'the children's playground beside them', 017 'the Hastings Park one', 010 'the
# Calvary Baptist church'); sizes as a fraction of a named object (008 'a bit over half the size
# of the children's playground', 017 'about a third the size of the Hastings Park one'), in
# hectares (003 half a hectare, 007 two hectares, 009 1.2 hectares), in m2 (011, 014) and as
# 'about 40 by 50 metres' (019); a count with an ordinal-like pick (013 'Of the six trees in
# Norman McKenzie Square, the one nearest Blenz Coffee'); "between" (000); a height tag in words
# (012 'hundred-foot', height=100 ft); informal names (007 'VanDusen garden' for Van Dusen
# Botanical Garden, 016 'First Baptist', 'St. Andrew's-Wesley', 003 'the pitch and putt'); a
# target by its class only (006, 007, 010, 011, 015, 017, 019). No direction from the start.
# Map-only cues: names; relations (inside, along, near, next to, between, across from, at the
# corner of, on top of, contains); tags (addr:housenumber / addr:street, historic, monument,
# height, tourism, sport); storey counts (building:levels); sizes; no colours or appearance.
# Eighteen targets are not of class building: three parks (000, 014, 019), a beach (001), two
# trees (002, 013), a meadow (003), a lawn (007), a memorial (006), a totem-pole monument (012), a
# viewpoint (015), two pitches (008 bike polo, 017 skateboard), a pond (009), a pool (011) and
# three places of worship (005 synagogue, 010 Buddhist temple, 016 church; mapped with
# building=yes); two are buildings (004, 018). target_xy is
# worlds_flow.geo.commitment_point(footprint) (WorldObject.scoring_point), where CityNav measures
# success; starts are 199-452 m from the target, over land (a building within 120 m and a mapped
# object within 30 m), at 50 m AGL. Every stated fact is checked on the map with a uniqueness
# check against look-alikes:
#   worlds bench check-missions configs/bench/episodes/vancouver-unseen-v9.json   (20/20)
# and each relation / size / count / superlative by hand over the SWS (gaps are footprint-to-
# footprint metres; a street's gap is to its nearest segment of that name; each line is also the
# mission's meta.verified):
#   000 easy   osm:way/26378677 (park, park): area 14604 m2; name Oppenheimer Park; between Powell Street (osm:way/4489491, gap 0.0 m); between East Cordova Street (osm:way/74269427, gap 0.0 m); start 400 m
#   001 easy   osm:way/52250419 (landuse, beach): area 2567 m2; name Trout Lake Beach; inside John Hendry Park (osm:way/31235598, gap 0.0 m); next_to Trout Lake (osm:way/23102375, gap 0.0 m); start 405 m
#   002 easy   osm:node/2410285536 (tree, None): name Hollow Tree; inside Stanley Park (osm:way/37063023, gap 0.0 m); near Stanley Park Drive (osm:way/120254680, gap 8.4 m); start 419 m
#   003 easy   osm:way/49547893 (grass, meadow): area 5081 m2; name Ceperly Meadow; inside Stanley Park (osm:way/37063023, gap 0.0 m); near Stanley Park Pitch & Putt (osm:way/49547890, gap 21.7 m); half a hectare = 5000 m2 vs 5081 m2; start 385 m
#   004 easy   osm:way/138646507 (building, yes): area 2223 m2; addr:housenumber=700; addr:street=West Pender Street; levels 17; near Howe Street (osm:way/74226324, gap 10.7 m); start 304 m
#   005 easy   osm:way/292259768 (place_of_worship, jewish): area 248 m2; name Or Shalom Synagogue; along Fraser Street (osm:way/74402629, gap 10.9 m); along East 10th Avenue (osm:way/37000479, gap 16.7 m); start 320 m
#   006 medium osm:node/338846665 (poi, memorial): historic=memorial; inside Victory Square (osm:way/30637354, gap 0.0 m); near West Hastings Street (osm:way/70202020, gap 20.1 m); start 284 m
#   007 medium osm:way/316009465 (grass, grass): area 20047 m2; inside Van Dusen Botanical Garden (osm:way/316008597, gap 0.0 m); near Heather Pond (osm:way/315695807, gap 37.8 m); two hectares = 20000 m2 vs 20047 m2; start 251 m
#   008 medium osm:way/211400191 (pitch, pitch): area 727 m2; name Bike Polo Courts; inside Grandview Park (osm:way/28841984, gap 0.0 m); near Water park (osm:way/238085355, gap 37.3 m); near Children's Playground (osm:way/211400193, gap 22.1 m); the Children's Playground (osm:way/211400193) is 1201 m2, ratio 0.61 ('a bit over half'); gap to it 22.1 m; start 330 m
#   009 medium osm:way/42462941 (water, pond): area 11894 m2; name Sanctuary Pond; inside Hastings Park (osm:way/36903185, gap 0.0 m); near Playland / PNE (osm:way/41769219, gap 37.5 m); 1.2 hectares = 12000 m2 vs 11894 m2; start 239 m
#   010 medium osm:way/303262090 (place_of_worship, buddhist): area 538 m2; along East 1st Avenue (osm:way/44816488, gap 8.1 m); at_corner_of Salsbury Drive (osm:way/28903186, gap 3.1 m); near Grandview Calvary Baptist Church (osm:way/303262089, gap 16.0 m); the temple's own street number is 1795 East 1st Avenue, the church's 1803; start 371 m
#   011 medium osm:way/71493603 (swimming_pool, None): area 4012 m2; inside New Brighton Park (osm:way/36809269, gap 0.0 m); near Trans Canada Trail (osm:way/337685829, gap 4.1 m); start 326 m
#   012 medium osm:node/660080581 (poi, monument): monument=totem_pole; height=100 ft; inside Hadden Park (osm:way/23198538, gap 0.0 m); near Ogden Avenue (osm:way/36696025, gap 27.5 m); near Cypress Street (osm:way/4855463, gap 28.4 m); height=100 ft ('hundred-foot'); start 231 m
#   013 hard   osm:node/1369634148 (tree, None): inside University of British Columbia (osm:relation/1424987, gap 0.0 m); inside Norman McKenzie Square (osm:way/122614222, gap 0.0 m); six trees inside Norman McKenzie Square; gaps to Blenz Coffee 12.1 (target), 19.3, 26.6, 32.2, 35.5, 40.0 m; start 343 m
#   014 hard   osm:way/36810502 (park, park): area 2154 m2; inside University of British Columbia (osm:relation/1424987, gap 0.0 m); on_top_of Rose Garden Parkade (osm:way/99575357, gap 0.0 m); near NW Marine Drive (osm:way/255865853, gap 24.6 m); 2116 of the garden's 2154 m2 lie over the parkade's footprint; start 329 m
#   015 hard   osm:node/1856357128 (poi, viewpoint): tourism=viewpoint; near Siwash Rock (osm:way/117393635, gap 28.9 m); near Stanley Park Seawall (osm:way/116530429, gap 13.0 m); start 452 m
#   016 hard   osm:way/228646469 (place_of_worship, christian): area 1279 m2; name First Baptist Church; across_from Saint Andrews Wesley Church (osm:way/228646470, gap 23.2 m); along Nelson Street (osm:way/10905033, gap 13.1 m); along Burrard Street (osm:way/74096518, gap 16.6 m); the line between the two churches' centroids crosses Nelson Street (not Burrard Street): across Nelson; start 289 m
#   017 hard   osm:way/289144527 (pitch, skateboard): area 536 m2; sport=skateboard; inside China Creek Park South (osm:way/36767250, gap 0.0 m); near East 10th Avenue (osm:way/37000479, gap 21.7 m); the Hastings skateboard park (osm:way/336181474) is 1478 m2, ratio 0.36 ('about a third'); start 320 m
#   018 hard   osm:way/143682539 (building, yes): area 1501 m2; levels 14; contains Pan Pacific (osm:node/912958393, gap 0.0 m); near Canada Place (osm:way/119264859, gap 17.1 m); start 296 m
#   019 hard   osm:way/36767248 (park, park): area 1960 m2; along East 2nd Avenue (osm:way/30284553, gap 9.3 m); along Woodland Drive (osm:way/37183357, gap 9.9 m); 40 x 50 m = 2000 m2 vs 1960 m2; unnamed in the text (it is Alice Townley Park); start 199 m
# Map data (c) OpenStreetMap contributors, ODbL.
name: vancouver-unseen-v9
episodes:
  - episodes/vancouver-unseen-v9.json
arms: [control]
budgets: [200]
workers: 1
executor: local
mission:
  flow: {seed: 0}
  agents: {backend: heuristic}
  contract: {action_budget: 200}
  perception: {scene_extent: reach}
