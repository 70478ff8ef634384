# The fifteenth unseen check set on london_city: 15 hand-written missions (5 easy / 5 medium /
# 5 hard), round 39's mid-round generality check (issue 11), kept unmeasured on its branch until
# the lead measures it once. Written BLIND to the grounding and reading rules (the writer opened
# nothing under worlds_flow/agents, its tests, or the git log of reading fixes). Openings differ
# from every earlier london_city set (v1-v14, london_city-v1) and from porto-unseen-v7 /
# helsinki-unseen-v8, and no target is a target of any earlier set on any map. Annotators'
# habits, mostly ones earlier sets have few of: a question (000 'Can you find ...?'); 'tucked
# behind' (001), 'just off' (003), 'set back from' (007); 'where A meets B' (002, 012); terse,
# lower case (002); a street number (004 'Number 50 Farringdon Street', addr:housenumber);
# 'opposite X' for across and 'on the far side of X from Y' (005, Giltspur Street between it and
# the hospital); a relative clause (006 'the paved square that Beauchamp Street runs into');
# a size against a named object (006 'about a quarter the size of Waterhouse Square'); chatty
# (005, 007); sizes as 'about 10 by 9 metres' (007) and '15 by 12 metres' (014), in m2 (008, 009,
# 012) and in hectares (013 'about 0.16 hectares'); an anchor known only by its class and one fact,
# with a storey count in words above ten (008 'the eighteen-storey block on New Street Square');
# 'overlooked by' (009); 'at the foot of' (010 Ely Place) and 'at the top of' (012 Peter's Hill);
# counts with an ordinal-like pick (010 'four grass patches ... the biggest of the four', 011 'the
# tree nearest Greyfriars Passage, out of the four'); a parenthesis (011 '(the one on Newgate
# Street)'); two anchors joined by 'and' (013 'near the Golden Lane Leisure Centre and the pool',
# the second known by its class only); "between" (014); "next door to" (012); a hedge at the end
# (014 '-- I think'); superlatives (biggest, nearest). No "facing", "behind" or "in front of" as a
# fact (the checker has no geometry for them: 001's 'tucked behind' is checked as near). No
# directions from where the drone starts. Map-only cues: names; relations (inside, near, next to,
# along, at the end of, between, across from); tags (access=private, addr:housenumber /
# addr:street, artwork_type); sizes; storey counts; no colours or appearance. Fourteen targets are
# not buildings (000-003, 005-014: two memorials, a sculpture, a statue, a wayside shrine, four
# paved plazas, a private car park, a lawn, a grass patch, a tree, a garden) and one is a building
# (004); none is a target of any earlier set on any map. target_xy is
# worlds_flow.geo.commitment_point(footprint) (WorldObject.scoring_point), where CityNav measures
# success; starts are 185-451 m from the target, over the map (a building within 120 m), at 50 m
# AGL. Every stated fact is checked on the map with a uniqueness check against look-alikes:
#   worlds bench check-missions configs/bench/episodes/london_city-unseen-v15.json   (15/15)
# and each relation / size / count / superlative by hand over the SWS (gaps are footprint-to-
# footprint metres; a street's gap is to its nearest segment of that name; each line is also the
# mission's meta.verified):
#   000 easy   osm:node/441958984 (poi, sculpture): name The Young Lovers; near Festival Gardens (osm:way/520493304, gap 0.0 m); the only object named The Young Lovers on the map; start 393 m
#   001 easy   osm:node/470628773 (poi, memorial): name Samuel Johnson; near St Clement Danes (osm:way/25904232, gap 7.8 m); near Strand (osm:way/252614807, gap 11.3 m); start 185 m
#   002 easy   osm:node/584430947 (poi, shrine): name Giuseppe Mazzini; near Laystall Street (osm:way/691547351, gap 3.2 m); near Clerkenwell Road (osm:way/222518282, gap 22.8 m); start 223 m
#   003 easy   osm:node/1141487715 (poi, memorial): name Aldersgate Flame; near London Wall (osm:way/488491645, gap 6.0 m); start 250 m
#   004 easy   osm:way/32893465 (building, office block): area 2799 m2; addr:housenumber=50; addr:street=Farringdon Street; levels 10; near Farringdon Street (osm:way/617724324, gap 4.9 m); the only building with addr:housenumber 50 on Farringdon Street; building:levels 10; start 261 m
#   005 medium osm:node/2624665870 (poi, statue): name Golden Boy of Pye Corner; near Cock Lane (osm:way/4255352, gap 4.1 m); near Giltspur Street (osm:way/31755870, gap 9.3 m); across_from St Bartholomew's Hospital (osm:way/170732745, gap 15.6 m); the line from it to the hospital's nearest point (15.6 m) crosses Giltspur Street (the far side of Giltspur Street from the hospital); artwork_type=statue; start 451 m
#   006 medium osm:way/30609413 (plaza, paved square): area 381 m2; at_end_of Beauchamp Street (osm:way/4256727, gap 0.0 m); near Leather Lane (osm:way/166233470, gap 0.0 m); Waterhouse Square (osm:way/30609404) 1542 m2, ratio 0.25 ('about a quarter': area 290-480 m2 = 0.19-0.31 of it); Brooke's Market (osm:way/41181263, 544 m2, ratio 0.35) is also at the end of Beauchamp Street and near Leather Lane and is ruled out by the size; start 411 m
#   007 medium osm:way/623417660 (parking, car park): area 91 m2; access=private; near Vine Hill (osm:way/3754017, gap 2.1 m); near Rosebery Square East (osm:way/45887820, gap 5.3 m); 10 x 9 m = 90 m2; start 314 m
#   008 medium osm:way/30610276 (plaza, paved patch): area 86 m2; next_to the 18-storey block (osm:way/31423987, gap 0.6 m); near New Street Square (osm:way/31426495, gap 16.6 m); osm:way/31423987 (addr:housename 1 New Street Square, 76 Shoe Lane) has building:levels 18, the only building of 15+ storeys within 150 m; start 345 m
#   009 medium osm:way/170205802 (grass, lawn): area 68 m2; inside Postman's Park (osm:way/170205758, gap 0.0 m); near Memorial to Heroic Self Sacrifice (osm:node/2034868974, gap 16.4 m); start 311 m
#   010 hard   osm:way/172293312 (grass, grass patch): area 84 m2; at_end_of Ely Place (osm:way/405576218, gap 18.2 m); along Charterhouse Street (osm:way/121992541, gap 13.1 m); 4 pass before the superlative; by the area max: 83.8m2 (target), 32.0m2, 27.5m2, 10.3m2; all four inside the little park at Holborn Circus (osm:way/30610284); the 157 m2 lawn by Saint Andrew (osm:way/172306208) is not at the end of Ely Place; start 322 m
#   011 hard   osm:node/3079326220 (tree, tree): inside Christchurch Greyfriars Churchyard (osm:way/240129730, gap 0.0 m); 4 pass before the superlative; by the distance min to Greyfriars Passage: 6.7m (target), 22.6m, 24.1m, 33.2m; start 237 m
#   012 hard   osm:way/172652477 (plaza, paved area): area 430 m2; near Peter's Hill (osm:way/39276106, gap 0.0 m); near Sermon Lane (osm:way/4256526, gap 0.0 m); near Carter Lane (osm:way/39276108, gap 0.0 m); next_to Carter Lane Gardens (osm:way/49780449, gap 0.0 m); Peter's Hill runs from y=-413 (north, by St Paul's) down to the river at y=-661; the plaza spans y=-454..-427, its top end; start 389 m
#   013 hard   osm:way/192818346 (plaza, open space): area 1610 m2; near Golden Lane Leisure Centre (osm:way/192818348, gap 0.9 m); near Golden Lane Pool (osm:node/2034453104, gap 7.4 m); 1610 m2 = 0.161 ha; Golden Lane Pool (swimming_pool) is the only pool within 150 m (a pond lies 161 m off), 'the pool'; start 224 m
#   014 hard   osm:way/518855408 (park, garden): area 188 m2; between Aldersgate Street (osm:way/257772662, gap 5.6 m); between John Wesley Highwalk (osm:way/6246403, gap 6.3 m); 15 x 12 m = 180 m2; start 266 m
# Map data (c) OpenStreetMap contributors, ODbL.
name: london-unseen-v15
episodes:
  - episodes/london_city-unseen-v15.json
arms: [control]
budgets: [200]
workers: 1
executor: local
mission:
  flow: {seed: 0}
  agents: {backend: heuristic}
  contract: {action_budget: 200}
  perception: {scene_extent: reach}
