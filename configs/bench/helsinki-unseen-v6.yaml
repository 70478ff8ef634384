# The sixth unseen check set on helsinki_centre: 15 hand-written missions (5 easy / 5 medium /
# 5 hard), issue 11's generality check, measured once mid-round by the lead. Written BLIND to the
# grounding and reading rules (the writer opened nothing under worlds_flow/agents, its tests, or
# the git log of reading fixes). Habits varied away from v3-v5: terse, lower case, no verb (000,
# 001, 004, 014); a hedge (003 'I think', 008 'maybe'); two sentences (002, 003, 005, 007, 008,
# 009, 010, 011, 012); a route as turns from a named street (011: along Aleksanterinkatu, left onto
# Unioninkatu); typos in names (002 'Nyrkeilijät' for Nyrkkeilijät, 011 'Unionikatu' for
# Unioninkatu); local aliases (010 'Ruttopuisto', the park's loc_name; 014 'Espa park', the
# short_name of Esplanadinpuisto); English names where the map has name:en (000 Alexander II, 012
# Kaisaniemi park); sizes in m2 (006, 007, 008, 011) and against
# a named object (007, half of Senaatintori); counts (009 two piers, 010 three memorials, 012 lots
# of lawns); storey counts (013 ten, 014 two); "between" (004); "across X from Y" (011); "facing"
# (014); "at the end of" (005, 014); "next door to" (006); superlatives (009 bigger of two, 010
# closest of three, 012 biggest of seven). Map-only cues: names; relations (inside, contains, next
# to, near, along, between, across from, at the corner of, at the end of, west of); tags (amenity
# theatre, building office); sizes; storey counts; no colours or appearance. No ordinal ("the
# second ...") was written: the fact schema has no ordinal to check it with.
# Thirteen targets are not buildings (000-012: two memorials, a museum point, an artwork, a car
# park point, a surface car park, two lawns, a fountain basin, a park, a pedestrian square, a pond,
# a pier) and two are buildings (013, 014); none is a target of any earlier set on any map.
# target_xy is worlds_flow.geo.commitment_point(footprint) (WorldObject.scoring_point), where
# CityNav measures success; starts are 230-380 m from the target, over the map, at 50 m AGL.
# Every stated fact is checked on the map with a uniqueness check against look-alikes:
#   worlds bench check-missions configs/bench/episodes/helsinki_centre-unseen-v6.json   (15/15)
# and each relation / size / count / superlative by hand over the SWS (gaps are footprint-to-
# footprint metres; a street's gap is to its nearest segment of that name; each line is also the
# mission's meta.verified):
#   000 easy   osm:node/1375995138 (poi, memorial): point; name Aleksanteri II; inside Senaatintori (gap 7.6 m); start 300 m
#   001 easy   osm:node/5887336141 (poi, museum): point; name Amos Rex; start 260 m
#   002 easy   osm:node/1380991235 (amenity, artwork): point; name Nyrkkeilijät; inside Paasivuoren puistikko (gap 0.0 m); start 340 m
#   003 easy   osm:node/277398828 (parking, car park): point; name Q-Park Erottaja; start 280 m
#   004 easy   osm:way/30287443 (grass, lawn): area 435 m2; between Kompassitaso (gap 44.2 m); between Rautatieaseman kellotorni (gap 15.0 m); near Rautatieaseman kellotorni (gap 15.0 m); start 230 m
#   005 medium osm:way/546843678 (water, fountain basin): area 85 m2; contains Havis Amanda (gap 0.0 m); at_end_of Esplanadinpuisto (gap 23.7 m); start 320 m
#   006 medium osm:way/33186020 (park, park): area 449 m2; along Kirkkokatu (gap 7.4 m); next_to Kansalliskirjasto (gap 0.0 m); start 260 m
#   007 medium osm:way/419503378 (plaza, pedestrian square): area 3052 m2; next_to Helsingin tuomiokirkko (gap 0.0 m); west_of Helsingin tuomiokirkko (gap 0.0 m); Senaatintori (osm:relation/2919121) 6709 m2, ratio 0.45; start 380 m
#   008 medium osm:way/58023636 (water, pond): area 357 m2; next_to Kiasma (gap 0.0 m); next_to Tekla Hultinin aukio (gap 0.0 m); start 300 m
#   009 medium osm:way/30669870 (landuse, pier): area 58 m2; near Kaisaniemen venevaja (gap 10.3 m); 2 pass before the superlative; by the area max: 57.9m2 (target), 37.4m2; start 250 m
#   010 hard   osm:node/316411354 (poi, memorial): point; inside Vanha kirkkopuisto (gap 0.0 m); 3 pass before the superlative; by the distance min: 60.9m (target), 77.0m, 77.1m; start 310 m
#   011 hard   osm:way/33185676 (parking, car park): area 199 m2; along Unioninkatu (gap 0.0 m); across_from Senaatintori (gap 10.5 m); at_corner_of Hallituskatu (gap 0.0 m); start 330 m
#   012 hard   osm:way/581884065 (grass, lawn): area 2166 m2; inside Kaisaniemen puisto (gap 0.0 m); 7 pass before the superlative; by the area max: 2165.9m2 (target), 1170.0m2, 1086.7m2, 1051.8m2, 921.5m2, 463.6m2; start 300 m
#   013 hard   osm:way/22480613 (building, office building): area 1275 m2; levels 10; along Eteläranta (gap 4.1 m); at_corner_of Eteläinen Makasiinikatu (gap 6.3 m); next_to Päin merta myrskyävää (gap 0.8 m); the other ten-storey building 13.9 m away (osm:way/22462913) is building=yes, not an office; start 280 m
#   014 hard   osm:way/122965398 (building, theatre building): area 3112 m2; levels 2; at_end_of Esplanadinpuisto (gap 0.4 m); west_of Esplanadinpuisto (gap 0.4 m); near Mannerheimintie (gap 12.5 m); amenity=theatre; start 330 m
# Map data (c) OpenStreetMap contributors, ODbL.
name: helsinki-unseen-v6
episodes:
  - episodes/helsinki_centre-unseen-v6.json
arms: [control]
budgets: [200]
workers: 1
executor: local
mission:
  flow: {seed: 0}
  agents: {backend: heuristic}
  contract: {action_budget: 200}
  perception: {scene_extent: reach}
