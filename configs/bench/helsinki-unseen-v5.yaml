# helsinki-unseen-v5: 15 hand-written missions on helsinki_centre, written blind to the
# reading/grounding rules (5 easy, 5 medium, 5 hard; all 15 targets not buildings).
# Every stated fact is checked on the map by `worlds bench check-missions`; each mission's
# verification (target; measured area / distances to anchors; uniqueness):
#   000 easy   osm:relation/6627217 (Kaisaniemen puisto): area 141378 m2; only osm:relation/6627217 meets every fact; start 200 m
#   001 easy   osm:node/1405866821 (Q-Park Iso-Erottaja): point; only osm:node/1405866821 meets every fact; start 237 m
#   002 easy   osm:node/5299930492 (Andreaskyrkan): point; only place of worship of that name; only osm:node/5299930492 meets every fact; start 274 m
#   003 easy   osm:node/5439963404 (UniSport, Kluuvi): point; only osm:node/5439963404 meets every fact; start 311 m
#   004 easy   osm:way/364259172 (Tekla Hultinin aukio): area 444 m2; only osm:way/364259172 meets every fact; start 348 m
#   005 medium osm:node/1675648635 (Autoparkki WTC): point; only osm:node/1675648635 meets every fact; start 385 m
#   006 medium osm:node/1369465646 (Pelastusarmeija): point; near Kaisaniemen puisto: 54 m; only osm:node/1369465646 meets every fact; start 422 m
#   007 medium osm:node/5770348768 (P-Kluuvi): point; near UniSport, Kluuvi: 59 m; only osm:node/5770348768 meets every fact; start 209 m
#   008 medium osm:node/277398925 (Kluuvi): point; distance House Seurakunta: 34 m; the other underground Kluuvi (osm:node/277401804) is ~500 m off; only osm:node/277398925 meets every fact; start 246 m
#   009 medium osm:node/1380910122 (Johan Ludvig Runeberg): point; only osm:node/1380910122 meets every fact; start 283 m
#   010 hard   osm:way/591152156 (playground): area 453 m2; inside Kaisaniemen puisto: 0 m; other playgrounds in the park: Leikkipaikka Kaisaniemi 430 m2, osm:way/122872069 1010 m2; only osm:way/591152156 meets every fact; start 320 m
#   011 hard   osm:node/6338725831 (tree): point; distance Eino Leino: 9 m; nearest tree of all; only osm:node/6338725831 meets every fact; start 357 m
#   012 hard   osm:way/34918438 (surface): area 676 m2; largest of the private parkings within 2.5 km; only osm:way/34918438 meets every fact; start 394 m
#   013 hard   osm:relation/2919182 (pedestrian): area 7321 m2; Senaatintori 6709 m2 is the next plaza by size; only osm:relation/2919182 meets every fact; start 431 m
#   014 hard   osm:node/1371700026 (Fredrik Pacius): point; inside Kaisaniemen puisto: 0 m; distance Leikkipaikka Kaisaniemi: 16 m; only osm:node/1371700026 meets every fact; start 218 m
name: helsinki-unseen-v5
episodes:
  - episodes/helsinki_centre-unseen-v5.json
arms: [control]
budgets: [200]
workers: 1
executor: local
mission:
  flow: {seed: 0}
  agents: {backend: heuristic}
  contract: {action_budget: 200}
  perception: {scene_extent: reach}
