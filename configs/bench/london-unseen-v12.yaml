# london_city-unseen-v12: 20 hand-written missions on london_city (a blind end-of-round set:
# written without reading the reading/grounding rules; 6 easy, 8 medium, 6 hard; 18 of 20
# targets are non-buildings: libraries (amenity), churches, pier, park, monuments, memorials, garden,
# plaza, gym, drinking fountain; two are library buildings by storey count).
# Each line: mission, target, what was verified on the map (worlds_flow.eval.mission_check over
# the SWS; map data (c) OpenStreetMap contributors, ODbL).
#   000 easy   osm:node/3239271376 (St Bride Library): area 0 m2; unique: 4 of its class within 2.5 km, 1 meets every fact; start 320 m
#   001 easy   osm:way/189899147 (St Andrew by the Wardrobe): area 551 m2; unique: 31 of its class within 2.5 km, 1 meets every fact; start 280 m
#   002 medium osm:way/98532011 (St Peter's Italian Catholic Church): area 1010 m2; next_to Clerkenwell Road (7.7 m); unique: 31 of its class within 2.5 km, 1 meets every fact; start 400 m
#   003 medium osm:way/163032679 (Marx Memorial Library): area 209 m2; building:levels 2; near Clerkenwell Green (7.3 m); unique: 1819 of its class within 2.5 km, 1 meets every fact; start 350 m
#   004 hard   osm:way/170205762 (Barts Medical Library): area 542 m2; building:levels 3; inside St Bartholomew's Hospital (0.0 m); west_of osm:way/357203210 (41.4 m); unique: 1819 of its class within 2.5 km, 1 meets every fact; start 300 m
#   005 easy   osm:way/200828795 (Society of Genealogists): area 373 m2; unique: 4 of its class within 2.5 km, 1 meets every fact; start 260 m
#   006 medium osm:way/186177878 (pier (~170 m2)): area 171 m2; unique: 6 of its class within 2.5 km, 1 meets every fact; start 300 m
#   007 hard   osm:way/30313502 (park next to Saint Andrew): area 649 m2; near Saint Andrew (0.0 m); largest of 649, 233 m2; unique: 22 of its class within 2.5 km, 1 meets every fact; start 330 m
#   008 medium osm:way/629776387 (Queen Anne): area 44 m2; near St Paul's Cathedral (22.8 m); unique: 486 of its class within 2.5 km, 1 meets every fact; start 400 m
#   009 easy   osm:node/2005104301 (Temple Bar): area 0 m2; near Paternoster Square (4.6 m); unique: 486 of its class within 2.5 km, 1 meets every fact; start 300 m
#   010 hard   osm:node/1163955101 (Paternoster Square Column): area 0 m2; inside Paternoster Square (0.0 m); north_of Temple Bar (44.9 m); unique: 486 of its class within 2.5 km, 1 meets every fact; start 350 m
#   011 medium osm:node/5582480124 (John Stuart Mill): area 0 m2; inside Victoria Embankment Gardens (0.0 m); unique: 486 of its class within 2.5 km, 1 meets every fact; start 300 m
#   012 hard   osm:node/1417256205 (Knights Templar): area 0 m2; near Temple Church (16.1 m); between Temple Church (16.1 m); between Inner Temple Garden (59.8 m); unique: 486 of its class within 2.5 km, 1 meets every fact; start 350 m
#   013 medium osm:node/956139060 (Hodge the Cat): area 0 m2; near Gough Square (0.0 m); unique: 486 of its class within 2.5 km, 1 meets every fact; start 260 m
#   014 hard   osm:way/611252214 (garden in Lincoln's Inn): area 322 m2; near Lincoln's Inn (0.0 m); unique: 50 of its class within 2.5 km, 1 meets every fact; start 320 m
#   015 medium osm:way/564912884 (John Carpenter Street): area 747 m2; unique: 55 of its class within 2.5 km, 1 meets every fact; start 280 m
#   016 hard   osm:way/320412954 (WIT (larger)): area 526 m2; largest of 526, 215 m2; unique: 9 of its class within 2.5 km, 1 meets every fact; start 380 m
#   017 easy   osm:node/1504407633 (Carter Lane Gardens drinking water): area 0 m2; unique: 3 of its class within 2.5 km, 1 meets every fact; start 300 m
#   018 easy   osm:node/6448488082 (St Mary Somerset Tower): area 0 m2; unique: 31 of its class within 2.5 km, 1 meets every fact; start 250 m
#   019 medium osm:node/1832665986 (The Royal Fusiliers): area 0 m2; next_to Holborn (4.7 m); between Holborn Bars (22.8 m); between Staple Inn Hall (54.3 m); unique: 486 of its class within 2.5 km, 1 meets every fact; start 420 m
name: london-unseen-v12
episodes:
  - episodes/london_city-unseen-v12.json
arms: [control]
budgets: [200]
workers: 1
executor: local
mission:
  flow: {seed: 0}
  agents: {backend: heuristic}
  contract: {action_budget: 200}
  perception: {scene_extent: reach}
