# The tenth unseen check set on vancouver: 20 hand-written missions (6 easy / 7 medium / 7 hard),
# the round's START-OF-ROUND generality check (issue 11), measured once by the lead at the round's
# starting code. Written BLIND to the grounding and reading rules (the writer opened nothing under
# worlds_flow/agents, tests/agents or prompts, read no git log of reading or grounding fixes, and
# ran no mission, bench run, interpret or ground call). Openings differ from vancouver-unseen v1-v9
# and every earlier set on any map (no first three words shared); no target of any earlier set is
# reused. Annotators' habits, mostly the North-American register earlier sets have few of: a
# name plus a class only (000 'Gastown Steam Clock, the clock'); terse, lower case (001, 008,
# 016); a question (004 'Can you get to ...?'); a hedge (018 '-- I think it's that one', 019
# 'should be'); a second sentence that corrects the first (012 'Actually it's the smaller one of
# the two'); a run-on sentence without commas (008); 'off of X' (001 W Hastings St, 010 W 33rd
# Ave, 017 Manitoba St); 'a stone's throw from X' (008 the Dairy Queen, 015); 'right by' (003
# Trout Lake, 009 the McDonald's); 'catty-corner from X' (014 Christ Church Cathedral at Burrard &
# Melville); 'a couple blocks east of X' (006 St. Paul's Church); 'across X from Y' (007 across E
# 10th Ave from Unity Yoga); an intersection written 'X & Y' (006 Comox & Bute, 009 Terminal &
# Quebec, 014 Burrard & Melville) or 'X and Y' (008 School Ave and College St, 016 Mainland and
# Nelson); a list 'X, Y, and Z' (015 'Pine St, the community garden, and Grace Vancouver
# Church'); street abbreviations without periods (W/E, St, Ave, Dr) and numbered streets (E 15th
# / E 16th Ave, E 10th Ave, W 33rd Ave, W 14th Ave, W 6th Ave); feet (007 'about 170 ft from
# Commercial Dr'); acres (002 three-quarters, 003 seven and a half, 006 two-thirds, 010 'close to
# an acre'); hectares (005 2.5); m2 (013 450 m2); '20 by 26 metres' (017); a size as a fraction
# of a named object (016 'a bit over half the size of Tea Swamp Park'); 'stories' spelling with
# the count in words (011 'a twelve-story apartment tower', 015 'an eleven-story apartment
# building'); 'the lot' (009), 'the field' (005), 'the diamond' (010), 'the dog park' (003, 006),
# 'the community garden' (001, 012, 015); superlatives and picks (009 'two lots ... the bigger
# one', 012 'the smaller one of the two', 019 'Three trees ...; the one nearest Burrard St ...
# the middle one going north to south'); "between" (002, 014); anchors known by class only (015
# 'the community garden'); informal names (012 'the old Arbutus rail corridor' for CP Rail -
# Arbutus Corridor, 005 'the old Empire Field'). No direction from the start.
# Map-only cues: names; relations (inside, near, next to, between, across from); tags (leisure
# dog_park, sport, amenity, religion, landuse allotments); storey counts (building:levels); sizes;
# no colours or appearance. Eighteen targets are not buildings: a clock (000), two community
# gardens (001, 012: landuse=allotments), four parks (002, 014, 016, 017), two dog parks (003,
# 006), a monument (004, the 2010 Olympic Flame), two pitches (005 soccer, 010 baseball), three
# places of worship (007 mosque, 008 Buddhist temple, 018 church; mapped with building=yes), a car
# park (009), a fountain (013) and a tree (019); two are buildings (011, 015). target_xy is
# worlds_flow.geo.commitment_point(footprint) (WorldObject.scoring_point), where CityNav measures
# success; starts are 180-450 m from the target, over land (a building within 120 m and a mapped
# object within 30 m, not inside water), at 50 m AGL. Every stated fact is checked on the map with
# a uniqueness check against look-alikes:
#   worlds bench check-missions configs/bench/episodes/vancouver-unseen-v10.json   (20/20)
# and each relation / size / count / superlative by hand over the SWS (gaps are footprint-to-
# footprint metres; a street's gap is to its nearest segment of that name; each line is also the
# mission's meta.verified):
#   000 easy   osm:node/703754423 (amenity, clock): name Gastown Steam Clock; start 300 m
#   001 easy   osm:way/224056915 (landuse, allotments): area 2614 m2; name Hastings Urban Farm; near West Hastings Street (osm:way/257380852, gap 9.1 m); start 250 m
#   002 easy   osm:way/37058243 (park, park): area 2929 m2; name Tea Swamp Park; between East 15th Avenue (osm:way/36895715, gap 6.1 m); between East 16th Avenue (osm:way/36895716, gap 9.8 m); three-quarters of an acre = 3035 m2 vs 2929 m2; start 350 m
#   003 easy   osm:way/52250411 (park, dog_park): area 30988 m2; inside John Hendry Park (osm:way/31235598, gap 0.0 m); next_to Trout Lake (osm:way/23102375, gap 0.0 m); seven and a half acres = 30351 m2 vs 30988 m2; start 200 m
#   004 easy   osm:node/648735254 (poi, attraction): name 2010 Olympic Flame; inside Jack Poole Plaza (osm:way/88418220, gap 0.0 m); start 400 m
#   005 easy   osm:way/89367584 (pitch, soccer): area 25540 m2; inside Hastings Park - Empire Fields (osm:way/36903187, gap 0.0 m); 2.5 hectares = 25000 m2 vs 25540 m2; start 180 m
#   006 medium osm:way/124591585 (park, dog_park): area 2688 m2; inside Nelson Park (osm:way/37056025, gap 0.0 m); near Comox Street (osm:way/221532058, gap 5.6 m); near Bute Street (osm:way/29110361, gap 7.2 m); two-thirds of an acre = 2698 m2 vs 2688 m2; St. Paul's Church (osm:way/296974313) centroid is 239 m west (dy -17 m) of the target's: a couple of West End blocks east of it; start 180 m
#   007 medium osm:way/292259770 (place_of_worship, muslim): area 221 m2; near East 10th Avenue (osm:way/293259726, gap 12.6 m); across_from Unity Yoga (osm:node/2611725501, gap 33.2 m); near Commercial Drive (osm:way/110567213, gap 52.5 m); 170 ft = 52 m vs 52.5 m to Commercial Drive; the segment between the mosque and Unity Yoga crosses East 10th Avenue; start 300 m
#   008 medium osm:way/328894429 (place_of_worship, buddhist): area 578 m2; near School Avenue (osm:way/30256740, gap 8.9 m); near College Street (osm:way/74623550, gap 9.8 m); near Dairy Queen (osm:way/328894317, gap 25.6 m); near Kingsway (osm:way/74623558, gap 26.2 m); start 200 m
#   009 medium osm:way/85123382 (parking, surface): area 2404 m2; near Terminal Avenue (osm:way/5403221, gap 9.1 m); near Quebec Street (osm:way/36685492, gap 11.3 m); near McDonald's (osm:way/136571595, gap 21.1 m); two adjoining surface lots there: 2404 m2 (target, Lot 16 - 1500 Quebec Street) and 2155 m2 (osm:way/159261885); start 350 m
#   010 medium osm:way/182471123 (pitch, baseball): area 3782 m2; inside Memorial Park West (osm:way/29161221, gap 0.0 m); near West 33rd Avenue (osm:way/26401669, gap 20.0 m); close to an acre = 4047 m2 vs 3782 m2; start 200 m
#   011 medium osm:way/311477137 (building, apartments): area 486 m2; name Avedon; levels 12; near West 14th Avenue (osm:way/30634870, gap 14.3 m); start 400 m
#   012 medium osm:way/73147224 (landuse, allotments): area 1410 m2; name Cypress Community Garden; near West 6th Avenue (osm:way/336755741, gap 5.7 m); near CP Rail - Arbutus Corridor (osm:way/336803184, gap 4.2 m); two plots named Cypress Community Garden: 1410 m2 (target) and 1522 m2 (osm:way/118373422); start 450 m
#   013 hard   osm:way/37419910 (water, fountain): area 457 m2; inside Queen Elizabeth Park (osm:way/23393985, gap 0.0 m); near Bloedel Conservatory (osm:way/37393606, gap 34.2 m); 450 m2 vs 457 m2; start 300 m
#   014 hard   osm:relation/3579448 (park, park): area 3001 m2; name Discovery Square; near Burrard Street (osm:way/74245835, gap 14.2 m); near Melville Street (osm:way/155893489, gap 7.4 m); between Melville Street (osm:way/155893489, gap 7.4 m); between Dunsmuir Street (osm:way/37005661, gap 11.5 m); catty-corner: the segment between the park and Christ Church Cathedral (osm:way/143683932, gap 69 m) crosses both Burrard Street and Melville Street; start 300 m
#   015 hard   osm:way/309857587 (building, apartments): area 991 m2; name The Fairview; levels 11; near Pine Street (osm:way/336754710, gap 12.5 m); near Pine Street Community Garden (osm:way/118373426, gap 28.9 m); near Grace Vancouver Church (osm:way/309860997, gap 34.7 m); start 250 m
#   016 hard   osm:way/37055939 (park, park): area 1736 m2; name Yaletown Park; near Mainland Street (osm:way/74268717, gap 6.3 m); near Nelson Street (osm:way/296215312, gap 8.0 m); Tea Swamp Park (osm:way/37058243) is 2929 m2, ratio 0.59 ('a bit over half'); start 350 m
#   017 hard   osm:way/37058235 (park, park): area 530 m2; name Major Matthews Park; near Manitoba Street (osm:way/324189240, gap 4.6 m); 20 x 26 m = 520 m2 vs 530 m2; start 200 m
#   018 hard   osm:way/156135688 (place_of_worship, christian): area 987 m2; name St. Mary's Ukrainian Catholic Church; near West 14th Avenue (osm:way/327345284, gap 22.7 m); near Ash Street (osm:way/56700248, gap 29.0 m); start 400 m
#   019 hard   osm:node/969761447 (tree, None): inside Seaforth Peace Park (osm:way/37054848, gap 0.0 m); three trees inside Seaforth Peace Park; gaps to Burrard Street (osm:way/336753824) 25.9 (target), 30.1, 40.8 m; their y are 1531, 1553 (target), 1570: the middle one; start 450 m
# Map data (c) OpenStreetMap contributors, ODbL.
name: vancouver-unseen-v10
episodes:
  - episodes/vancouver-unseen-v10.json
arms: [control]
budgets: [200]
workers: 1
executor: local
mission:
  flow: {seed: 0}
  agents: {backend: heuristic}
  contract: {action_budget: 200}
  perception: {scene_extent: reach}
