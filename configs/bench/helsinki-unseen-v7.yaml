# The seventh unseen check set on helsinki_centre: 15 hand-written missions (5 easy / 5 medium /
# 5 hard), issue 11's generality check, measured once mid-round by the lead. Written BLIND to the
# grounding and reading rules (the writer opened nothing under worlds_flow/agents, its tests, or
# the git log of reading fixes). Habits varied away from v4-v6 (no opening of theirs, nor of
# porto-unseen-v6's or monaco-unseen-v5's, reused):
# terse, lower case (000, 014); a question (001 'is that ...?'); two short sentences with the
# class only in the second (002 '... It's a memorial sculpture.'); two sentences (001, 008, 010,
# 011, 013); a hedge (008 '..., I think.'); a route as turns from a named street (012: north on Unioninkatu,
# right into Rauhankatu); the street it is on and the corner it is at (007 on Mannerheimintie at the
# corner of Pohjoisesplanadi); a landmark by what it is NOT (005 not Kamppi Chapel, 013 not the
# church); a target named only by what it is next to plus its size (004, 006, 012); names without
# diacritics (000 'lonnrot', 'lonnrotinpuistikko'; 003 'Yrjonkatu'); anchors in their Swedish
# spelling, the map's name:sv (001 Södra Kajen = Eteläranta, 006 Brunngatan = Kaivokatu, 008 Eero
# Erkkos gata, 009 John Stenbergs strand, 011 Centralgatan = Keskuskatu); a typo in a name (013
# 'Kolminaisuden' for Kolminaisuuden); an English name the map has as name:en (003 Seamonster and
# the Mermaid); sizes in m2 (004-009, 012); counts (010 two lawns, one tree; 011 five trees in a
# row; 013 three lawns); a storey count with a superlative (014 seven storeys, the tallest on the
# street); superlatives (011 closest of five, 013 biggest of three, 014 tallest of five). Map-only
# cues: names; relations (inside, next to, near, along, at the corner of); sizes; storey counts;
# no colours or appearance; no direction from the start. No ordinal was written: the fact schema
# has no ordinal to check it with. A target's own Swedish name (name:sv) is not written: the map's
# name fields (sws.classify.NAME_KEYS) hold no name:sv, so it could not be a checked name fact.
# Fourteen targets are not buildings (000-013: two memorials, a sculpture, a harbour basin, seven
# lawns, a car park, two trees) and one is a building (014); none is a target of any earlier set
# on any map. target_xy is worlds_flow.geo.commitment_point(footprint) (WorldObject.scoring_point),
# where CityNav measures success; starts are 183-453 m from the target, over the map, at 50 m AGL.
# Every stated fact is checked on the map with a uniqueness check against look-alikes:
#   worlds bench check-missions configs/bench/episodes/helsinki_centre-unseen-v7.json   (15/15)
# and each relation / size / count / superlative by hand over the SWS (gaps are footprint-to-
# footprint metres; a street's gap is to its nearest segment of that name; each line is also the
# mission's meta.verified):
#   000 easy   osm:node/60133671 (poi, memorial): name Elias Lönnrot; inside Lönnrotinpuistikko (gap 0.0 m); start 399 m
#   001 easy   osm:node/379182204 (water, harbour basin): name Kolera-allas; near Eteläranta (gap 30.2 m); start 281 m
#   002 easy   osm:node/297278238 (poi, memorial): name Menneet ritarit; near Mannerheimintie (gap 26.0 m); start 183 m
#   003 easy   osm:node/311922148 (poi, sculpture): name Seamonster and the Mermaid; near Yrjönkatu (gap 11.5 m); start 281 m
#   004 easy   osm:way/28936191 (grass, lawn): next_to Ateneum (gap 0.0 m); near Mikonkatu (gap 15.5 m); area 413 m2; start 227 m
#   005 medium osm:way/638833782 (grass, lawn): inside Simonpuistikko (gap 0.0 m); near Kampin kappeli (gap 10.7 m); area 254 m2; start 183 m
#   006 medium osm:way/27572901 (parking, car park): along Kaivokatu (gap 6.6 m); next_to Kompassitaso (gap 2.3 m); area 181 m2; start 285 m
#   007 medium osm:way/28330071 (grass, lawn): along Mannerheimintie (gap 12.2 m); at_corner_of Pohjoisesplanadi (gap 10.7 m); near Svenska Teatern (gap 3.4 m); area 184 m2; start 415 m
#   008 medium osm:way/652070411 (grass, lawn): near Eero Erkon katu (gap 9.8 m); near Helsingin keskustakirjasto Oodi (gap 12.0 m); area 235 m2; start 224 m
#   009 medium osm:way/82184838 (grass, lawn): near John Stenbergin ranta (gap 8.2 m); next_to Pitkäsilta (gap 0.0 m); area 737 m2; start 398 m
#   010 hard   osm:node/6138118833 (tree, tree): inside the unnamed grass osm:way/30287444 (gap 0.0 m); near Helsingin päärautatieasema (gap 12.1 m); start 453 m
#   011 hard   osm:node/6329449898 (tree, tree): inside Keskuskatu (gap 0.0 m); 5 pass before the superlative; by the distance min: 30.4m (target), 37.8m, 45.0m, 51.5m, 58.8m; start 188 m
#   012 hard   osm:way/536083869 (grass, lawn): along Rauhankatu (gap 7.9 m); next_to Suomen Pankki (gap 0.0 m); area 129 m2; start 337 m
#   013 hard   osm:way/536083871 (grass, lawn): next_to Suomen Pankki (gap 0.0 m); next_to Pyhän Kolminaisuuden kirkko (gap 0.0 m); 1 pass before the superlative; by the area max: 2759.1m2 (target); the three lawns next to Suomen Pankki: 2759 m2 (target), 192 m2 (osm:way/536083870), 129 m2 (osm:way/536083869); only the target is next to the church; start 245 m
#   014 hard   osm:way/122869922 (building, building): along John Stenbergin ranta (gap 6.4 m); 5 pass before the superlative; by the levels max: 7.0 (target), 2.0, 1.0; 7 storeys (building:levels 7); start 199 m
# Map data (c) OpenStreetMap contributors, ODbL.
name: helsinki-unseen-v7
episodes:
  - episodes/helsinki_centre-unseen-v7.json
arms: [control]
budgets: [200]
workers: 1
executor: local
mission:
  flow: {seed: 0}
  agents: {backend: heuristic}
  contract: {action_budget: 200}
  perception: {scene_extent: reach}
