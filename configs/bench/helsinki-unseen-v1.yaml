# An unseen check set on helsinki_centre (a real Finnish city centre): 15 hand-written missions
# (5 easy, 5 medium, 5 hard), written like CityRefer descriptions by an English-speaking annotator
# who names places as the map shows them (Finnish OSM names: Esplanadinpuisto, Senaatintori,
# Kaisaniemen puisto, Kampin kappeli, Ylioppilasaukio, Aleksanterinkatu ...), with map-only cues:
# names, relations - between, south of, north of, north-west of, next to, inside, near / right by /
# beside / just off, on the edge of -, sizes against real areas (> 1.5 ha, under a hectare, < 1500,
# about 1000, < 500, < 400 m2, > 1 ha), storey counts (2, 7, 8), tags (tennis, multi-sport, unpaved,
# university, surface parking with a one-hour limit, a wooden chapel), superlatives (largest pond,
# largest pitch, closest tree, tallest building, the larger of two car parks); no colours.
# Targets: 11 that are not buildings (park x3, square x2, tennis courts, pond, playground, sports
# pitch, tree, car park) and 4 buildings (two churches, a university building, an office tower),
# none of them a target of the helsinki missions in real-maps-v1 (ids checked). Written by a
# helper (blind12) blind to the grounding and reading rules (issue 11); keep it out of rule
# development. Every stated fact is in meta.facts and verified on the map with a uniqueness check
# against look-alikes:
#   worlds bench check-missions configs/bench/episodes/helsinki_centre-unseen-v1.json
# and each directional / between / superlative / size fact was also measured by hand over the
# SWS (distances in metres, local ENU; the same lines are in each mission's meta.verified):
#   000 area 17960 m2 (> 1.5 ha); bounding rectangle 368 x 54 m (long); Pohjoisesplanadi 8.0 m on the north (centroid y -437 vs park -463), Eteläesplanadi 6.0 m on the south (y -488)
#   001 Senaatintori vs the cathedral: dx +39 dy -97 m (bearing 158), 38.6 m apart (south); area 6709 m2
#   002 tennis courts 0.0 m from Kaisaniemen puisto (outside its polygon: 'next to', not 'inside'); sport=tennis pitches within 2.5 km: 1
#   003 church footprint 100% inside Vanha kirkkopuisto; building:levels 2
#   004 area 9172 m2; parks of 8000-10000 m2 within 2.5 km: [9172]
#   005 Simonpuistikko 10.7 m from the chapel, 1146 m2; parks within 150 m of the chapel (distance, m2): [(10.7, 1146)]
#   006 water areas inside the botanical garden (m2): [10, 42, 61, 104, 127]; the largest is the target (127 m2)
#   007 playground vs Kaisaniemen ala-aste: dx +27 dy +111 m (bearing 13), 83.2 m apart (north); playgrounds within 400 m (m2, m from the school): [(430, 195), (453, 98), (1010, 83)]
#   008 pitches inside Kaisaniemen puisto (m2, sport): [(501, None), (1459, None), (1632, None), (13637, 'multi')]; target 13637 m2 is the largest
#   009 target 4.8 m from the school; 7-level buildings within 300 m (m from the school, amenity): [(4.8, 'university'), (221.3, None), (263.7, None), (277.9, None)]
#   010 trees nearest Kampin kappeli (m): [7.3, 10.9, 14.6, 16.1]; the target is the first
#   011 Kaivopiha vs Ylioppilasaukio: dx +13 dy +47 m (bearing 15), 3.8 m apart (north); 431 m2; plazas <= 500 m2 within 300 m (m2, m away): [(41, 146), (200, 170), (431, 4), (452, 215), (473, 178)]
#   012 buildings within 15 m of the pedestrian Aleksanterinkatu (levels, m): [(8.0, 0.0), (7.0, 12.0), (4.0, 0.0), (2.0, 0.0), (2.0, 0.0), (1.0, 12.0)]; the 8-level one at 0 m is the target
#   013 maxstay=1h car parks in the map (m2, m from Kaisaniemen puisto): [(249, 0.0), (525, 0.0)]; the larger (525 m2) is the target
#   014 church vs the cathedral: dx -48 dy +87 m (bearing 331), 58.2 m apart (north-west); 315 m2; 17.0 m from Unioninkatu; church buildings in the map (m2, name): [(206, 'Kampin kappeli'), (315, 'Pyhän Kolminaisuuden kirkko'), (951, 'Vanha kirkko'), (2225, 'Helsingin tuomiokirkko')]
# Run it rarely (a measurement, not a tuning target):
#   worlds bench run configs/bench/helsinki-unseen-v1.yaml
name: helsinki-unseen-v1
episodes:
  - episodes/helsinki_centre-unseen-v1.json
arms: [control]
budgets: [200]
workers: 1
executor: local
mission:
  flow: {seed: 0}
  agents: {backend: heuristic}
  # The CityNav protocol budget, the same as the suite (configs/bench/real-maps.yaml): the policy
  # plans its sensing under the budget it is scored at (worlds_flow/planning/budget.py).
  contract: {action_budget: 200}
