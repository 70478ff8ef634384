# The eighth unseen check set on helsinki_centre: 20 hand-written missions (6 easy / 7 medium /
# 7 hard), the round's END-OF-ROUND generality check (issue 11), kept unmeasured on its branch
# until every fix of the session has landed, then measured once by the lead. Written BLIND to the
# grounding and reading rules (the writer opened nothing under worlds_flow/agents, its tests, or
# the git log of reading fixes). Openings differ from helsinki-unseen v1-v7 (and monaco-unseen-v6,
# munich-unseen-v7); no target of theirs is reused. Annotators' habits: terse, lower case (001);
# a polite question (002 'Could you find ...?'); a name in the local language with an English
# class word (000 'the Kolme seppää statue', 003 'the Tuomiokirkon krypta -- the crypt', 005 'the
# Helsingin pörssi stock exchange', 011 'the Taru ja totuus memorial'); English names the map has
# as name:en (001 Freemason's Grave, 002 the Bank of Finland, 004 the Twelve Apostles, 006
# Finnish Soldiers' Grave); two short sentences with the class only in the second (003 'Right
# under the cathedral, off Kirkkokatu. It's the ... crypt.', 014 'Right by the Ateneum. It's a
# tram stop ...'); where it is NOT (006 'Not the German soldiers' grave -- the Finnish ...');
# relative to a stair (008 the cathedral steps themselves, 015 the landing at their east end), a
# bridge (010 the south end of Pitkäsilta) and tram stops (013, 014 as targets); vague short
# distances (009 'right by', 011 'just a stone's throw from' = 32 m, 012 'a couple of minutes'
# walk down from' = 34 m); 'the last X before Y along Z' (019 the last tree along Eteläinen
# Makasiinikatu before Fabianinkatu); a storey count as 'a six-floor block' (016); an area in
# hectares (017 'roughly three quarters of a hectare' = 0.76 ha) and in m2 (007, 010, 015, 008
# 'roughly a thousand square metres'); a target on a named street given by what is on both sides
# (018 the optician on Bulevardi between the pharmacy and the Levant restaurant); counts with 'one
# of the N ... --' (007 two basins, 013 three Kauppatori stops; 009 two car parks, 017 three heath
# patches); 'at the corner of A and B' (016); "between" (010, 018); "at the end of" (013; 015 "at the
# east end of" is east of + next to);
# "in front of" (002, 009); superlatives (007 closest to Hei vaan, 009 nearer Aleksanterinkatu,
# 013 nearest the end of Pohjoisesplanadi, 014 nearest the Ateneum, 017 largest, 019 last = closest
# to the corner). No ordinal (the fact schema has no ordinal to check it with), no direction from
# the start. Map-only cues: names; relations (inside, near, next to, along, between, south of,
# east of, at the corner of, at the end of); tags (surface cobblestone / sett, the parking
# maxstay of 2 h, financial stock_exchange); sizes; a storey count; no colours or appearance.
# Nineteen targets are not buildings (two artworks, four memorials, the crypt, the stock-exchange
# point, a fountain basin, the cathedral steps, a car park, a lawn, a pier, two tram stops, a
# plaza, a heath, an optician's shop, a tree) and one is a building (016); none is a target of any
# earlier set on any map (ids checked against configs/bench/episodes/*.json).
# target_xy is worlds_flow.geo.commitment_point(footprint) (WorldObject.scoring_point), where
# CityNav measures success; starts are 198-449 m from the target, over the map (a building within
# 120 m), at 50 m AGL. Every stated fact is checked on the map with a uniqueness check against
# look-alikes:
#   worlds bench check-missions configs/bench/episodes/helsinki_centre-unseen-v8.json   (20/20)
# and each relation / size / count / superlative by hand over the SWS (gaps are footprint-to-
# footprint metres; a street's gap is to its nearest segment of that name; each line is also the
# mission's meta.verified):
#   000 easy   osm:node/1380976595 (poi, artwork): name Kolme seppää; near Kolmensepänaukio (osm:relation/2919196, gap 2.6 m); start 285 m
#   001 easy   osm:node/398501150 (poi, memorial): name Freemason's Grave; inside Kaisaniemen puisto (osm:relation/6627217, gap 0.0 m); start 206 m
#   002 easy   osm:node/2636487758 (poi, memorial): name Johan Vilhelm Snellman; near Suomen Pankki (osm:way/17359600, gap 15.7 m); start 304 m
#   003 easy   osm:node/4371604494 (poi, attraction): name Tuomiokirkon krypta; near Helsingin tuomiokirkko (osm:way/419479428, gap 5.2 m); near Kirkkokatu (osm:way/36730359, gap 13.5 m); start 287 m
#   004 easy   osm:node/5297652324 (poi, artwork): name The Twelve Apostles; near Helsingin tuomiokirkko (osm:way/419479428, gap 0.0 m); start 377 m
#   005 easy   osm:node/711709371 (poi, poi): name Helsingin pörssi; financial=stock_exchange; along Fabianinkatu (osm:way/74307865, gap 12.1 m); near Pörssitalo (osm:way/123550797, gap 0.0 m); start 434 m
#   006 medium osm:node/464729814 (poi, memorial): name Finnish Soldiers' Grave; inside Vanha kirkkopuisto (osm:way/28238099, gap 0.0 m); the German one, Saksalaisten sotilaiden hauta (osm:node/319920233, name:en German soldiers' grave), is also a memorial inside Vanha kirkkopuisto, 44.0 m from the target; start 252 m
#   007 medium osm:way/546837681 (water, basin): area 27 m2; inside Esplanadinpuisto (osm:way/28328802, gap 0.0 m); 2 pass before the superlative; by the distance min: 0.3m (target), 33.6m; the two basins inside Esplanadinpuisto (osm:way/546837681 27 m2, osm:way/546837790 27 m2): Hei vaan is 0.3 m from the target, 33.6 m from the other, which holds Leikki II / Aallottaria (0.0 m); start 406 m
#   008 medium osm:way/33084561 (landuse, steps): area 1031 m2; near Senaatintori (osm:relation/2919121, gap 10.8 m); near Helsingin tuomiokirkko (osm:way/419479428, gap 11.3 m); start 449 m
#   009 medium osm:way/33185672 (parking, surface): area 180 m2; along Unioninkatu (osm:way/149118541, gap 0.0 m); near Senaatintori (osm:relation/2919121, gap 10.1 m); next_to Helsingin yliopiston päärakennus (osm:relation/1320784, gap 3.0 m); surface=cobblestone; parking:condition:area:maxstay=2 h; 2 pass before the superlative; by the distance min: 18.0m (target), 62.5m; start 427 m
#   010 medium osm:way/81151966 (grass, grass): area 133 m2; between Pitkäsilta (osm:way/34140075, gap 8.2 m); between Siltavuorenranta (osm:way/75391521, gap 12.4 m); south_of Pitkäsilta (osm:way/34140075, gap 8.2 m); start 421 m
#   011 medium osm:node/298277933 (poi, memorial): name Taru ja totuus; inside Esplanadinpuisto (osm:way/28328802, gap 0.0 m); near Svenska Teatern (osm:way/122965398, gap 32.3 m); start 198 m
#   012 medium osm:way/23123898 (landuse, pier): area 72 m2; near John Stenbergin ranta (osm:way/81149143, gap 18.0 m); near Hilton Helsinki Strand (osm:node/55211772, gap 34.0 m); start 244 m
#   013 hard   osm:node/264012893 (poi, tram_stop): name Kauppatori; at_end_of Pohjoisesplanadi (osm:way/24336395, gap 10.8 m); 1 pass before the superlative; by the distance min: 10.8m (target); the three tram stops named Kauppatori: osm:node/264012893 (target), osm:node/159708942 and osm:node/277878607 (7 m apart, 38-43 m south-west of the target); start 397 m
#   014 hard   osm:node/315151659 (poi, tram_stop): name Mikonkatu; along Mikonkatu (osm:way/14472965, gap 4.4 m); 3 pass before the superlative; by the distance min: 28.9m (target), 37.3m, 99.8m; start 255 m
#   015 hard   osm:way/643455988 (plaza, pedestrian): area 307 m2; next_to steps (osm:way/33084561, gap 0.0 m); east_of steps (osm:way/33084561, gap 0.0 m); surface=sett; start 321 m
#   016 hard   osm:way/22465899 (building, yes): area 812 m2; building:levels 6; at_corner_of Fabianinkatu (osm:way/60753085, gap 7.9 m); at_corner_of Pohjoinen Makasiinikatu (osm:way/62382996, gap 7.5 m); start 280 m
#   017 hard   osm:way/631582732 (landuse, heath): area 7640 m2; 1 pass before the superlative; by the area max: 7640.0m2 (target); the three heath patches of the map (within 2.5 km), gap to Alvar Aallon katu in brackets: 7640 m2 (target, 89.8 m), 5272 m2 (osm:way/579278045, 35.8 m), 3700 m2 (osm:way/631582733, 37.2 m); 0.76 ha; start 362 m
#   018 hard   osm:node/4858188414 (shop, optician): along Bulevardi (osm:way/333061573, gap 15.8 m); between Apteekki Bulevardia (osm:node/1377222624, gap 15.3 m); between Levant (osm:node/4622594691, gap 15.7 m); Apteekki Bulevardia is 15.3 m one side (dx +13 dy +9), Levant 15.7 m the other (dx -13 dy -9); addr Bulevardi 13; start 393 m
#   019 hard   osm:node/6057673559 (tree, tree): along Eteläinen Makasiinikatu (osm:way/60754206, gap 8.1 m); 8 pass before the superlative; by the distance min: 15.6m (target), 23.7m, 31.5m, 39.7m, 47.5m, 72.7m; the eight trees along Eteläinen Makasiinikatu run x 215-289 m; the target is the easternmost, 15.6 m from the Fabianinkatu segment at the corner; start 248 m
# Map data (c) OpenStreetMap contributors, ODbL.
name: helsinki-unseen-v8
episodes:
  - episodes/helsinki_centre-unseen-v8.json
arms: [control]
budgets: [200]
workers: 1
executor: local
mission:
  flow: {seed: 0}
  agents: {backend: heuristic}
  contract: {action_budget: 200}
  perception: {scene_extent: reach}
