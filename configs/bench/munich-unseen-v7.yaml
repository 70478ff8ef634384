# The seventh unseen check set on munich_altstadt: 15 hand-written missions (5 easy / 5 medium /
# 5 hard), issue 11's generality check, measured once mid-round by the lead, then fixed. Written
# BLIND to the grounding and reading rules (the writer opened nothing under worlds_flow/agents, its
# tests, or the git log of reading fixes). Openings differ from munich-unseen v4-v6 (and from
# monaco-unseen v3-v5, helsinki-unseen-v7, vancouver-unseen-v8). Annotators' habits: terse, lower
# case (000); a street number (001 'Number 9 on Hochbrückenstraße', 013 'number 38'); English or
# unaccented names (002 'St John Nepomuk church', 'Sendlinger Strasse'; 004 'the Frauen church';
# 007 'All Saints church' for Allerheiligenkirche; 009 'St Benno fountain'); a typo (003 'Leibig'
# for Liebig); a size as 'roughly as big as a football pitch' (004); a target by what it is part
# of or a side of a named object (005 the courtyard on the north side of the Allerheiligen
# Hofkirche, inside the Residenz; 010 the northern of the two towers of the Theatinerkirche); a
# relation to the river edge (006 the park on the Isar's edge, 014 the tree at the water's edge);
# a route as turns from a named street (006 down Steinsdorfstraße to the Ludwigsbrücke; 008 along
# Maximilianstraße towards the river, before the ring road); a hedge (009 'I think'); a
# self-correction (011 'the one by the Kartoffelbrunnen -- no, sorry, ... closest to the
# Schrannenhalle'); two sentences (001, 006, 012, 013); sizes in m2 (006, 008, 012); counts (011
# eight fountains, 012 four patches, 013 two seven-storey buildings, 010 two towers); a storey
# count (013 seven); "next door to" (007); superlatives (011 closest of eight, 012 largest of
# four, 014 closest to the water). Map-only cues: names; relations (inside, along, near, next
# to, north of); tags (addr:street / addr:housenumber); sizes; storey counts; no colours or
# appearance. Fourteen targets are not buildings (000, 009, 011 fountains; 001 a multi-storey car
# park; 002, 007 churches mapped as place_of_worship; 003 a memorial; 004 a plaza; 005 a
# courtyard; 006, 012 parks; 008 a lawn; 010 a church tower; 014 a tree) and one is a building
# (013); none is a target of any earlier set on any map.
# target_xy is worlds_flow.geo.commitment_point(footprint) (WorldObject.scoring_point), where
# CityNav measures success; starts are 198-437 m from the target, over the map, at 50 m AGL.
# Every stated fact is checked on the map with a uniqueness check against look-alikes:
#   worlds bench check-missions configs/bench/episodes/munich_altstadt-unseen-v7.json   (15/15)
# and each relation / size / count / superlative by hand over the SWS (gaps are footprint-to-
# footprint metres; a street's gap is to its nearest segment of that name; each line is also the
# mission's meta.verified):
#   000 easy   osm:node/603690546 (water, fountain): name Kartoffelbrunnen; inside Viktualienmarkt (osm:relation/7431621, gap 0.0 m); start 414 m
#   001 easy   osm:node/261030697 (parking, multi-storey): addr:street=Hochbrückenstraße; addr:housenumber=9; start 338 m
#   002 easy   osm:way/47515468 (place_of_worship, christian): area 316 m2; name Sankt Johann Nepomuk; along Sendlinger Straße (osm:way/463526810, gap 3.7 m); start 198 m
#   003 easy   osm:node/699687227 (poi, memorial): name Justus Liebig; near Maximiliansplatz (osm:way/57376702, gap 33.9 m); start 384 m
#   004 easy   osm:relation/1539953 (plaza, pedestrian): area 6201 m2; name Frauenplatz; a football pitch (105 x 68 m) is 7140 m2, ratio 0.87; the only plaza named Frauenplatz; start 211 m
#   005 medium osm:way/46652653 (poi, attraction): area 403 m2; inside Residenz (osm:relation/7456359, gap 0.0 m); north_of Allerheiligen Hofkirche (osm:way/388187792, gap 24.4 m); 3 poi courtyards inside the Residenz (Comitéhof, Kapellenhof, Königsbauhof); Comitéhof the only one north of the Hofkirche; start 230 m
#   006 medium osm:way/426916354 (park, park): area 1090 m2; along Steinsdorfstraße (osm:way/350873892, gap 6.2 m); near Ludwigsbrücke (osm:way/360824419, gap 11.2 m); next_to water river (osm:relation/1698420, gap 1.2 m); the other Isar-bank park at the Ludwigsbrücke, osm:way/426914882 (1014 m2), is 25.8 m from Steinsdorfstraße, on the Erhardtstraße side; start 426 m
#   007 medium osm:way/48605346 (place_of_worship, christian): area 318 m2; along Kreuzstraße (osm:way/3927541, gap 5.9 m); near Blaschke Haus (osm:way/26707102, gap 4.4 m); start 366 m
#   008 medium osm:way/247827182 (grass, grass): area 767 m2; along Maximilianstraße (osm:way/38333187, gap 1.5 m); near Museum Fünf Kontinente (osm:way/25695553, gap 14.8 m); near Thomas-Wimmer-Ring (osm:way/91874690, gap 22.9 m); start 303 m
#   009 medium osm:node/649286246 (water, fountain): name St. Benno-Brunnen; inside Frauenplatz (osm:relation/1539953, gap 0.0 m); the only fountain inside Frauenplatz; start 437 m
#   010 hard   osm:way/312008156 (landuse, tower): area 91 m2; next_to Theatinerkirche St. Kajetan (osm:way/25514390, gap 0.0 m); north_of Theatinerkirche Südturm (osm:way/312008157, gap 33.1 m); start 350 m
#   011 hard   osm:node/358497644 (water, fountain): inside Viktualienmarkt (osm:relation/7431621, gap 0.0 m); 8 pass before the superlative; by the distance min: 42.5m (target), 67.0m, 94.9m, 95.2m, 111.3m, 118.1m; the eight fountains inside the Viktualienmarkt; the Kartoffelbrunnen (the corrected-away one) is second closest at 67.0 m; start 391 m
#   012 hard   osm:way/124911340 (park, park): area 268 m2; near Kriegerdenkmal (osm:node/292910962, gap 12.0 m); 4 pass before the superlative; by the area max: 267.6m2 (target), 250.0m2, 43.3m2, 41.2m2; the two big Hofgarten parks near the memorial are 2535 and 2563 m2; start 230 m
#   013 hard   osm:way/55802912 (building, yes): area 391 m2; levels 7; along Oberanger (osm:way/3812369, gap 2.6 m); near Oberangertheater (osm:node/944696737, gap 6.4 m); addr:housenumber=38; the two seven-storey buildings along Oberanger: the target and osm:way/55852011, 68.8 m from the Oberangertheater; start 201 m
#   014 hard   osm:node/7059885885 (tree, tree): near Ludwigsbrücke (osm:way/360824419, gap 10.1 m); near Museumsinsel (osm:way/3811831, gap 9.1 m); 1 pass before the superlative; by the distance min: 1.7m (target); start 220 m
# Map data (c) OpenStreetMap contributors, ODbL.
name: munich-unseen-v7
episodes:
  - episodes/munich_altstadt-unseen-v7.json
arms: [control]
budgets: [200]
workers: 1
executor: local
mission:
  flow: {seed: 0}
  agents: {backend: heuristic}
  contract: {action_budget: 200}
  perception: {scene_extent: reach}
