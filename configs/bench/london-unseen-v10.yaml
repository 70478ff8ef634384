# london_city-unseen-v10: 20 hand-written missions on london_city (a blind end-of-round set:
# written without reading the reading/grounding rules). Each line: mission, target, what was
# verified on the map (worlds_flow.eval.mission_check over the SWS; map data (c) OpenStreetMap
# contributors, ODbL).
#   000 easy   osm:way/147605754 Saint John's Churchyard:
#       area 202 m2; only 1 of 74 park objects within 2.5 km meets every fact; start 260 m
#   001 easy   osm:way/517066121 St Peter Cheap garden:
#       area 100 m2; only 1 of 74 park objects within 2.5 km meets every fact; start 330 m
#   002 medium osm:way/40498332 Churchyard of St. Ann Blackfriars:
#       area 202 m2; northwest_of St Andrew by the Wardrobe holds (gap 94 m); only 1 of 74 park objects within 2.5 km meets every fact; start 300 m
#   003 medium osm:relation/5171874 Saint Giles' Terrace:
#       area 4787 m2; near Barbican Centre holds (gap 53 m); only 1 of 55 plaza objects within 2.5 km meets every fact; start 420 m
#   004 easy   osm:way/468562256 Priory Court:
#       area 136 m2; only 1 of 55 plaza objects within 2.5 km meets every fact; start 230 m
#   005 medium osm:way/470093581 Carter Court:
#       area 40 m2; southwest_of Priory Court holds (gap 41 m); only 1 of 55 plaza objects within 2.5 km meets every fact; start 380 m
#   006 easy   osm:node/761831040 Bouverie Street Car Park:
#       a point; only 1 of 24 parking objects within 2.5 km meets every fact; start 210 m
#   007 medium osm:node/368044118 Baynard House Car Park:
#       a point; near The Guild Church of Saint Benet holds (gap 53 m); only 1 of 24 parking objects within 2.5 km meets every fact; start 350 m
#   008 hard   osm:node/1723388900 Barbican Centre car park:
#       a point; north_of Barbican Centre holds (gap 65 m); nearest such to Barbican Centre (65 m); only 1 of 24 parking objects within 2.5 km meets every fact; start 400 m
#   009 medium osm:way/318390944 Virgin Active sports centre:
#       area 2784 m2; only 1 of 9 pitch objects within 2.5 km meets every fact; start 280 m
#   010 easy   osm:way/143417434 St. James Garlickhythe:
#       area 530 m2; only 1 of 31 place_of_worship objects within 2.5 km meets every fact; start 300 m
#   011 medium osm:way/155419713 St Mary Aldermary:
#       area 503 m2; southeast_of One New Change holds (gap 114 m); only 1 of 31 place_of_worship objects within 2.5 km meets every fact; start 320 m
#   012 hard   osm:way/31755869 St. Sepulchre's Church:
#       area 1143 m2; near Marine Stewardship Council holds (gap 3 m); only 1 of 31 place_of_worship objects within 2.5 km meets every fact; start 450 m
#   013 hard   osm:way/30610289 fountain by Saint Andrew:
#       area 2 m2; north_of Saint Andrew holds (gap 43 m); near Saint Andrew holds (gap 43 m); only 1 of 19 water objects within 2.5 km meets every fact; start 330 m
#   014 hard   osm:node/3799641431 Church of Scientology:
#       a point; near St Andrew by the Wardrobe holds (gap 23 m); within 100 m of St Andrew by the Wardrobe there are exactly 2 places of worship (it and this node); only 1 of 31 place_of_worship objects within 2.5 km meets every fact; start 260 m
#   015 hard   osm:way/30613616 garden west of St Alban's school:
#       area 1191 m2; west_of St Alban's Church of England Primary School holds (gap 82 m); southwest_of Verulam Gardens holds (gap 64 m); only 1 of 74 park objects within 2.5 km meets every fact; start 300 m
#   016 easy   osm:way/41182873 St Alban's Church of England Primary School:
#       area 2981 m2; only 1 of 16 school objects within 2.5 km meets every fact; start 360 m
#   017 hard   osm:way/102258971 Dutch House:
#       area 148 m2; 9 levels; west_of Midtown 322 holds (gap 81 m); only 1 of 1819 building objects within 2.5 km meets every fact; start 280 m
#   018 easy   osm:way/29390379 Crowne Plaza : The City:
#       area 1481 m2; 8 levels; only 1 of 1819 building objects within 2.5 km meets every fact; start 240 m
#   019 hard   osm:way/60186067 Ye Olde Cheshire Cheese:
#       area 89 m2; 4 levels; southeast_of Dr Johnson's House holds (gap 83 m); nearest such to Dr Johnson's House (83 m); only 1 of 1819 building objects within 2.5 km meets every fact; start 310 m
name: london-unseen-v10
episodes:
  - episodes/london_city-unseen-v10.json
arms: [control]
budgets: [200]
workers: 1
executor: local
mission:
  flow: {seed: 0}
  agents: {backend: heuristic}
  # Scored under the CityNav protocol budget of the suite (configs/bench/real-maps.yaml), and
  # planned under the same budget.
  contract: {action_budget: 200}
  # Furnish the scene only as far as the budget reaches around each start; every mission uses
  # scene seed 1.
  perception: {scene_extent: reach}
