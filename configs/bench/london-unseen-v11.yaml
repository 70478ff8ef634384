# london_city-unseen-v11: 20 hand-written missions on london_city (a blind end-of-round set:
# written without reading the reading/grounding rules; 7 easy, 7 medium, 6 hard; every target
# is a non-building: churches, gardens, lawn, parking, plazas, fountain, pier, libraries, estate).
# Each line: mission, target, what was verified on the map (worlds_flow.eval.mission_check over
# the SWS; map data (c) OpenStreetMap contributors, ODbL).
#   000 easy   osm:way/99275231 St Dunstan-in-the-West:
#       area 697 m2; next_to Fleet Street holds (gap 8 m); only 1 of 31 place_of_worship objects within 2.5 km meets every fact; start 260 m
#   001 easy   osm:way/170205759 St. Anne and St. Agnes:
#       area 463 m2; denomination=anglican; north_of Gresham Street holds (gap 16 m); only 1 of 31 place_of_worship objects within 2.5 km meets every fact; start 300 m
#   002 easy   osm:way/422323613 London Central Markets:
#       area 24775 m2; only 1 of 729 amenity objects within 2.5 km meets every fact; start 380 m
#   003 easy   osm:node/2018778545 Barbican Library:
#       a point; only 1 of 729 amenity objects within 2.5 km meets every fact; start 300 m
#   004 easy   osm:way/204064493 Blackfriars Millennium Pier:
#       area 562 m2; only 1 of 134 landuse objects within 2.5 km meets every fact; start 320 m
#   005 easy   osm:way/201851998 Golden Lane Estate:
#       area 21716 m2; only 1 of 134 landuse objects within 2.5 km meets every fact; start 420 m
#   006 easy   osm:way/246281846 Victoria Embankment Gardens:
#       area 802 m2; next_to Victoria Embankment holds (gap 10 m); only 1 of 55 plaza objects within 2.5 km meets every fact; start 350 m
#   007 medium osm:way/107643576 St Martin Within Ludgate:
#       area 447 m2; east_of Ludgate Circus holds (gap 137 m); only 1 of 31 place_of_worship objects within 2.5 km meets every fact; start 280 m
#   008 medium osm:way/174797256 Lincoln's Inn Chapel:
#       area 587 m2; next_to Lincoln's Inn holds (gap 1 m); only 1 of 31 place_of_worship objects within 2.5 km meets every fact; start 330 m
#   009 medium osm:way/554706815 Waterfall:
#       area 4 m2; amenity=fountain; near Paul's Cross holds (gap 58 m); only 1 of 19 water objects within 2.5 km meets every fact; start 260 m
#   010 medium osm:node/441950767 Salvation Army International HQ:
#       a point; denomination=salvation_army; east_of The Guild Church of Saint Benet holds (gap 61 m); only 1 of 31 place_of_worship objects within 2.5 km meets every fact; start 300 m
#   011 medium osm:way/447297614 Back Hill Substation:
#       area 2749 m2; next_to Back Hill holds (gap 5 m); only 1 of 134 landuse objects within 2.5 km meets every fact; start 300 m
#   012 medium osm:node/3998968424 Virgin Active Health Club:
#       a point; leisure=sports_centre; north_of PureGym London St Paul's holds (gap 96 m); only 1 of 9 pitch objects within 2.5 km meets every fact; start 250 m
#   013 medium osm:node/350370447 Shoe Lane Library:
#       a point; north_of St Bride Library holds (gap 242 m); only 1 of 729 amenity objects within 2.5 km meets every fact; start 280 m
#   014 hard   osm:way/54510419 Holborn Muslim Community & Welfare Association:
#       area 174 m2; religion=muslim; only 1 of 31 place_of_worship objects within 2.5 km meets every fact; start 300 m
#   015 hard   osm:way/320247370 riverside garden east of the pier:
#       area 631 m2; near River Thames holds (gap 5 m); east_of Blackfriars Millennium Pier holds (gap 102 m); only 1 of 74 park objects within 2.5 km meets every fact; start 300 m
#   016 hard   osm:way/627196004 larger asphalt car park:
#       area 199 m2; surface=asphalt; access=private; largest of 2 meeting the other facts (199, 86 m2); only 1 of 24 parking objects within 2.5 km meets every fact; start 300 m
#   017 hard   osm:way/172652487 bigger lawn by Carter Lane Gardens:
#       area 333 m2; near Carter Lane Gardens holds (gap 45 m); largest of 1 meeting the other facts (333 m2); only 1 of 14 grass objects within 2.5 km meets every fact; start 280 m
#   018 hard   osm:way/154381336 The Guild Church of Saint Benet:
#       area 324 m2; nearest of 31 to River Thames (91 m; next 108 m); only 1 of 31 place_of_worship objects within 2.5 km meets every fact; start 260 m
#   019 hard   osm:way/376553754 garden next to St Andrew by the Wardrobe:
#       area 260 m2; next_to St Andrew by the Wardrobe holds (gap 0 m); only 1 of 74 park objects within 2.5 km meets every fact; start 330 m
name: london-unseen-v11
episodes:
  - episodes/london_city-unseen-v11.json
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
