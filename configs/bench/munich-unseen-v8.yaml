# The eighth unseen check set on munich_altstadt: 15 hand-written missions (5 easy / 5 medium /
# 5 hard), issue 11's MID-ROUND generality check, measured once by the lead after it is written.
# Written BLIND to the grounding and reading rules (the writer opened nothing under
# worlds_flow/agents, tests/agents or prompts, read no git log of reading or grounding fixes, and
# ran no mission, bench run, interpret or ground). Openings differ from every earlier set on any
# map (no first three words shared); no target of any earlier set is reused. Annotators' habits,
# mostly those of German-speaking annotators writing English and ones earlier sets have few of:
# terse, lower case (000 'wittelsbacher brunnen on lenbachplatz'); a German name split in two
# (001 'Marien Platz' for Marienplatz); umlauts written out (006, 014 'Ludwigsbruecke'), ß as ss
# (013 'Franz-Josef-Strauss-Ring'); German abbreviations 'Str.' / 'Pl.' / 'St.-' (002
# 'Prannerstr.', 004 'Max-Joseph-Pl.', 003 'St.-Anna-Klosterkirche', 008 'Sendlinger Str.', 012
# 'Max-Joseph-Str.', 014 'Steinsdorfstr.' / 'Erhardtstr.'); a German generic part in English
# (000 'Brunnen'), an English one for a German name (005 'the Ida Schumacher fountain' for the
# Ida-Schumacher-Brunnen); a question (002 'Is the Grottenbrunnen the one on ...? That's the
# fountain I mean.'); a hedge (012 '-- I believe'); "a stone's throw from X" (005 the
# Kartoffelbrunnen); 'a few doors down from X' (008 the Asamkirche); 'hard by X' (006 the
# Ludwigsbrücke); 'built right up against X' (003 the Franziskanerkloster); 'in front of X' (004
# the Nationaltheater); 'the NE corner of X' and 'where A meets B' (013 the Staatskanzlei,
# Karl-Scharnagl-Ring / Franz-Josef-Strauß-Ring); 'at the corner of X' (002); 'due south of the
# other' (010); 'the only X with Y' (012 the only seven-storey building with a Max-Joseph-Straße
# address); 'not the one by A but the one by B' (014 not the Steinsdorfstraße-side park of the
# Ludwigsbrücke but the Erhardtstraße-side one); a numbered two-part note (007 '1) a memorial 2)
# to Friedrich von Schiller, ...'); a parenthesis (011 '(some 500 square feet each)'); two
# sentences (010); sizes in hectares (001 0.8 ha, 010 a quarter hectare), acres (009 'well over
# an acre', 014 'about a quarter of an acre'), square feet (011) and m2 (004, 006, 013); storey
# counts in words (008 five, 012 seven); counts and picks (010 'the smaller of the two', 011 'four
# little ponds ... the one farthest from the Tambosi beer garden', 009 'the largest courtyard of
# the Residenz'); anchors known by class only (007 'the long park on Maximiliansplatz', 010 'the
# other', 014 'the river bank'); a target by its class only (009, 010, 011, 013, 014). No
# direction from the start. Map-only cues: names; relations (inside, near, next_to, along,
# at_corner_of, northeast_of, south_of); tags (addr:street); storey counts (building:levels);
# sizes; no colours or appearance. Twelve targets are not buildings: four fountains / water
# features (000, 002, 005 fountains; 011 a pond), two squares (001, 004), three parks (006, 010,
# 014), a memorial (007), a courtyard (009), a surface car park (013); three are buildings: a
# church mapped as place_of_worship with building=church (003) and two buildings (008, 012).
# target_xy is worlds_flow.geo.commitment_point(footprint) (WorldObject.scoring_point), where
# CityNav measures success; starts are 203-426 m from the target, over land (a building within
# 120 m and a mapped object within 30 m), at 50 m AGL. Every stated fact is checked on the map
# with a uniqueness check against look-alikes:
#   worlds bench check-missions configs/bench/episodes/munich_altstadt-unseen-v8.json   (15/15)
# and each relation / size / count / superlative by hand over the SWS (gaps are footprint-to-
# footprint metres; a street's gap is to its nearest segment of that name; each line is also the
# mission's meta.verified):
#   000 easy   osm:node/3043955632 (water, fountain): name Wittelsbacher Brunnen; near Lenbachplatz (osm:way/148687407, gap 28.6 m); the Residenz's Wittelsbacherbrunnen (osm:node/595733073) is named without the space and lies far from Lenbachplatz; the Lenbachplatz basin osm:way/26558545 is water=water, not a fountain; start 225 m
#   001 easy   osm:relation/7366154 (plaza, pedestrian): area 8369 m2; name Marienplatz; 0.8 ha = 8000 m2 vs 8369 m2; 'Marien Platz' for Marienplatz; start 399 m
#   002 easy   osm:node/691084299 (water, fountain): name Grottenbrunnen; near Maximiliansplatz (osm:way/57376702, gap 4.1 m); at_corner_of Prannerstraße (osm:way/144928575, gap 14.7 m); 'Prannerstr.' for Prannerstraße; start 330 m
#   003 easy   osm:way/27910913 (place_of_worship, christian): area 720 m2; name Sankt-Anna-Klosterkirche; inside Lehel (osm:way/5219104, gap 0.0 m); next_to Franziskanerkloster München (osm:way/27910914, gap 0.0 m); 'St.-Anna' for Sankt-Anna; mapped building=church; start 426 m
#   004 easy   osm:way/24061814 (plaza, pedestrian): area 3449 m2; name Max-Joseph-Platz; near Bayerisches Nationaltheater (osm:way/23458583, gap 19.1 m); 'Max-Joseph-Pl.' for Max-Joseph-Platz; start 305 m
#   005 medium osm:node/430234743 (water, fountain): name Ida-Schumacher-Brunnen; inside Viktualienmarkt (osm:relation/7431621, gap 0.0 m); near Kartoffelbrunnen (osm:node/603690546, gap 29.5 m); 'Ida Schumacher fountain' for Ida-Schumacher-Brunnen; start 321 m
#   006 medium osm:way/17952908 (park, park): area 392 m2; name Auf der Insel; next_to Ludwigsbrücke (osm:way/360824419, gap 0.9 m); near Isar (osm:way/41480144, gap 22.3 m); 'Ludwigsbruecke' for Ludwigsbrücke; 400 m2 vs 392 m2; start 203 m
#   007 medium osm:node/658947409 (poi, memorial): name Friedrich von Schiller; inside park (park) (osm:way/144135886, gap 0.0 m); near Jungfernturmstraße (osm:way/55684667, gap 33.1 m); the long park is osm:way/144135886 (Maximiliansplatz lawns); start 358 m
#   008 medium osm:way/55800831 (building, apartments): area 164 m2; name Frauen-Insel; levels 5; along Sendlinger Straße (osm:way/3793492, gap 6.4 m); near Asamkirche (osm:way/463526806, gap 21.1 m); addr Sendlinger Straße 30; five storeys; start 330 m
#   009 medium osm:way/25567598 (landuse, courtyard): area 5499 m2; inside Residenz (osm:relation/7456359, gap 0.0 m); unnamed in the text (it is the Apothekenhof, 5499 m2); an acre = 4047 m2; every court inside the Residenz by area: Apothekenhof 5499, Kaiserhof (yard) 3514, Brunnenhof 2386, Königsbauhof 1425, Kapellenhof 691, Grottenhof 586, Comitéhof 403, Küchenhof 306, Puderhöfchen 63 m2; start 245 m
#   010 hard   osm:way/124911356 (park, park): area 2535 m2; near Kriegerdenkmal (osm:node/292910962, gap 23.6 m); south_of park (park) (osm:way/124911352, gap 23.8 m); the pair: osm:way/124911356 (2535 m2, target) and osm:way/124911352 (2563 m2); a quarter hectare = 2500 m2; the other parks near the memorial are 41-455 m2 and the whole Hofgarten (31326 m2); start 309 m
#   011 hard   osm:way/150797555 (water, water): area 48 m2; near Dianatempel (osm:way/150797475, gap 38.2 m); four 48 m2 ponds (517 sq ft) 38-39 m from the Dianatempel, the only water inside the Hofgarten (osm:way/150797532); gaps to Tambosi Hofgarten 149.7 (target), 136.9, 81.0, 54.6 m; start 244 m
#   012 hard   osm:way/85421442 (building, commercial): area 1985 m2; levels 7; addr:street=Max-Joseph-Straße; name Haus der Bayerischen Wirtschaft; three buildings carry addr:street=Max-Joseph-Straße (osm:way/43040855 and osm:way/239015980 have no levels); by geometry a second seven-storey building, osm:way/83612854, lies along the street but has no address on it, hence 'with a Max-Joseph-Str. address'; start 238 m
#   013 hard   osm:way/3791938 (parking, surface): area 153 m2; northeast_of Bayerische Staatskanzlei (osm:way/124911353, gap 15.3 m); at_corner_of Karl-Scharnagl-Ring (osm:way/35881800, gap 0.0 m); near Franz-Josef-Strauß-Ring (osm:way/167443079, gap 7.8 m); 'Strauss' for Strauß; start 372 m
#   014 hard   osm:way/426914882 (park, park): area 1014 m2; near Ludwigsbrücke (osm:way/360824419, gap 12.4 m); along Erhardtstraße (osm:way/350873888, gap 0.0 m); next_to water (river) (osm:relation/1698420, gap 1.7 m); a quarter acre = 1012 m2 vs 1014 m2; the Steinsdorfstraße-side park osm:way/426916354 (v7's target, 1090 m2) is 25.8 m from Erhardtstraße; start 415 m
# Map data (c) OpenStreetMap contributors, ODbL.
name: munich-unseen-v8
episodes:
  - episodes/munich_altstadt-unseen-v8.json
arms: [control]
budgets: [200]
workers: 1
executor: local
mission:
  flow: {seed: 0}
  agents: {backend: heuristic}
  contract: {action_budget: 200}
  perception: {scene_extent: reach}
