# The sixth unseen check set on munich_altstadt: 20 hand-written missions (6 easy / 7 medium /
# 7 hard), the round's END-OF-ROUND generality check (issue 11), kept unmeasured on its branch
# until every fix of the session has landed, then measured once by the lead. Written BLIND to the
# grounding and reading rules (the writer opened nothing under worlds_flow/agents, its tests, or
# the git log of reading fixes). Habits varied away from v3-v5: terse with no verb (001, 002, 014,
# 017, 018); chatty questions (000 'hey, could you...', 003); a hedge (005 'I think', 011 'maybe');
# two sentences (004, 005, 006, 013, 015, 016, 019); a route as turns from a named street (016:
# down Zweibrückenstraße, turn off into Liebherrstraße); typos in names (007 'Orlando-di-Laso-
# Denkmal', 016 'Liebherstraße'); a local name (000 'Alter Peter', the church's loc_name); sizes in
# m2 (006, 007, 009, 010, 011, 016, 019) and against a named object (006, twice the Küchenhof);
# counts (009 six trees, 013 two towers, 014 five courtyards, 015 eight fountains); storey counts
# (012 six, 017 seven, 018 seven); "between" (010, 019); "across X from Y" (011); "facing" (012);
# "at the end of" (007); "next door to" (005); superlatives (013 the north one of two, 014
# smallest of five, 015 closest of eight, 017 tallest on a street). Map-only cues: names (name,
# loc_name); relations (inside, contains, next to, near, along, between, across from, at the corner
# of, at the end of, north of, east of); tags (parking=surface, building=office); sizes; storey
# counts; no colours or appearance. No ordinal ("the second ...") was written: the fact schema has
# no ordinal to check it with.
# Seventeen targets are not of class building (two churches mapped as place_of_worship, four
# fountains, a beer garden, a column, a memorial, two courtyards, three parks, a bell tower, a car
# park, a pedestrian area) and three are buildings (012, 017, 018); none is a target of any earlier
# set on any map. target_xy is worlds_flow.geo.commitment_point(footprint)
# (WorldObject.scoring_point), where CityNav measures success; starts are 180-460 m from the
# target, over the map, at 50 m AGL.
# Every stated fact is checked on the map with a uniqueness check against look-alikes:
#   worlds bench check-missions configs/bench/episodes/munich_altstadt-unseen-v6.json   (20/20)
# and each relation / size / count / superlative by hand over the SWS (gaps are footprint-to-
# footprint metres; a street's gap is to its nearest segment of that name; each line is also the
# mission's meta.verified):
#   000 easy   osm:way/228534603 (place_of_worship, church): area 2386 m2; name Alter Peter; near Marienplatz (gap 9.2 m); start 300 m
#   001 easy   osm:way/225698612 (place_of_worship, cathedral): area 4438 m2; name Liebfrauendom; next_to Frauenplatz (gap 0.0 m); start 280 m
#   002 easy   osm:way/117873670 (water, fountain): area 15 m2; name Fischbrunnen; inside Marienplatz (gap 0.0 m); start 180 m
#   003 easy   osm:way/115852172 (amenity, beer garden): area 531 m2; name Hofbräuhaus; near Platzl (gap 19.2 m); start 320 m
#   004 easy   osm:node/340004718 (poi, column): point; name Mariensäule; inside Marienplatz (gap 0.0 m); start 200 m
#   005 easy   osm:node/6418400853 (poi, memorial): point; name Michael Jackson; near Promenadeplatz (gap 15.0 m); next_to Orlando-di-Lasso-Denkmal (gap 2.3 m); start 270 m
#   006 medium osm:way/46648698 (landuse, courtyard): area 586 m2; inside Residenz (gap 0.0 m); near Kapellenhof (gap 3.8 m); Küchenhof (osm:way/46620403) 306 m2, ratio 1.92; start 330 m
#   007 medium osm:way/158913021 (park, park): area 2265 m2; along Promenadeplatz (gap 5.5 m); at_end_of Maffeistraße (gap 12.2 m); contains Orlando-di-Lasso-Denkmal (gap 0.0 m); start 300 m
#   008 medium osm:node/595733073 (water, fountain): point; name Wittelsbacherbrunnen; inside Brunnenhof (gap 0.0 m); start 280 m
#   009 medium osm:way/378886062 (park, park): area 1675 m2; near Sankt Michael (gap 3.1 m); contains 6 objects (osm:node/3822454261, osm:node/3822454262, osm:node/3822454263, osm:node/3822454264, osm:node/3822454265, osm:node/3822454266; gaps 0.0-0.0 m); start 330 m
#   010 medium osm:way/96712906 (park, park): area 1781 m2; near Isartor (gap 19.3 m); between Frauenstraße (gap 4.7 m); between Westenriederstraße (gap 9.9 m); start 420 m
#   011 medium osm:way/285199781 (water, fountain): area 28 m2; inside Sankt-Jakobs-Platz (gap 0.0 m); across_from Jüdisches Museum (gap 43.9 m); start 310 m
#   012 medium osm:way/34102840 (building, hotel building): area 925 m2; name Hotel Bayerischer Hof; levels 6; across_from park/park osm:way/158913021 (gap 16.9 m); start 300 m
#   013 hard   osm:way/222512591 (landuse, bell tower): area 196 m2; next_to Liebfrauendom (gap 0.0 m); north_of landuse/tower osm:way/222512592 (gap 8.9 m); exactly two landuse=tower objects are next to the Liebfrauendom (osm:way/222512591, osm:way/222512592); start 300 m
#   014 hard   osm:way/46620400 (landuse, courtyard): area 63 m2; inside Residenz (gap 0.0 m); 5 pass before the superlative; by the area min: 63.2m2 (target), 305.9m2, 586.4m2, 2385.8m2, 5499.1m2; start 320 m
#   015 hard   osm:node/358493236 (water, fountain): point; inside Viktualienmarkt (gap 0.0 m); 8 pass before the superlative; by the distance min: 31.2m (target), 73.5m, 104.2m, 119.5m, 138.1m, 162.4m; start 460 m
#   016 hard   osm:way/103398196 (parking, car park): area 171 m2; along Liebherrstraße (gap 4.3 m); start 280 m
#   017 hard   osm:way/87406489 (building, apartment building): area 709 m2; along Utzschneiderstraße (gap 5.0 m); near Reichenbachstraße (gap 8.9 m); levels 7; 1 pass before the superlative; by the levels max: 7.0 (target); 16 buildings along Utzschneiderstraße, 5 with building:levels: 7 (target), 6, 5, 4, 1; 11 with none; start 300 m
#   018 hard   osm:way/55852011 (building, office building): area 335 m2; levels 7; at_corner_of Sendlinger Straße (gap 7.0 m); at_corner_of Herzog-Wilhelm-Straße (gap 5.9 m); start 390 m
#   019 hard   osm:way/603334495 (plaza, pedestrian area): area 4316 m2; east_of Marstallplatz (gap 0.0 m); between Max-Planck-Gesellschaft (gap 0.0 m); between Bayerisches Staatsschauspiel - Marstall (gap 0.0 m); start 320 m
# Map data (c) OpenStreetMap contributors, ODbL.
name: munich-unseen-v6
episodes:
  - episodes/munich_altstadt-unseen-v6.json
arms: [control]
budgets: [200]
workers: 1
executor: local
mission:
  flow: {seed: 0}
  agents: {backend: heuristic}
  contract: {action_budget: 200}
  perception: {scene_extent: reach}
