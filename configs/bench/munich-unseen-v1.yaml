# An unseen check set on munich_altstadt (a real German old town): 15 hand-written missions
# (5 easy, 5 medium, 5 hard), written like CityRefer descriptions by an English-speaking annotator
# who names places as the map shows them (German OSM names with umlauts, ß and compounds:
# Sankt-Jakobs-Platz, Neuhauser Straße, Hochbrückenstraße, Spielplatz Hochbrückenstraße,
# Erzbischöfliche Finanzkammer, Jungfernturmstraße, Herz-Jesu-Kloster ...), with map-only cues:
# names, relations - next to, beside, inside, on (along), between, at the corner of, west of /
# at the west end of, south of, near -, sizes against real areas (> 5000, about 1000, about 700,
# roughly 3000, about 1700, < 350, about 1500, > 1.5 ha, about 50 m2), storey counts (5, 7), tags
# (fenced playground, Old Catholic church, asphalt multi-sport court, flat roof, primary school
# grounds), superlatives (largest park west of the Hofgarten, larger of two woods, closest tree,
# tallest building on a square); no colours.
# Targets: 11 that are not buildings (square, garden, fountain basin x2, playground, school
# grounds, green, park, wood, sports court, tree) and 4 buildings (two churches, a school
# building, an office block), none of them a target of the munich missions in real-maps-v1 or
# munich_altstadt-v1 (ids checked). target_xy is worlds_flow.geo.commitment_point(footprint).
# Written by a helper (blind13) blind to the grounding and reading rules (issue 11); keep it out
# of rule development. Every stated fact is in meta.facts and verified on the map with a
# uniqueness check against look-alikes:
#   worlds bench check-missions configs/bench/episodes/munich_altstadt-unseen-v1.json
# and each directional / between / superlative / size fact was also measured by hand over the
# SWS (distances in metres, local ENU; the same lines are in each mission's meta.verified):
#   000 area 6693 m2 (> 5000); synagogue 0.0 m, Jüdisches Museum 0.0 m from the square; plazas named Sankt-Jakobs-Platz: 1
#   001 area 1020 m2 (800-1300); Allerheiligen Hofkirche 0.0 m; footprint share inside the Residenz 100%
#   002 area 700 m2 (500-900); 0.0 m from Karlsplatz; water objects named Stachus-Brunnen: 1
#   003 area 2922 m2 (2500-3500); 0.0 m from the nearest Neuhauser Straße segment
#   004 barrier=fence; 9.4 m from Hochbrückenstraße, 3.4 m from Marienstraße
#   005 area 1726 m2; 11.3 m from Klenzestraße, 0.0 m from the Herz-Jesu-Kloster; amenity=school areas of 1400-2000 m2 within 2.5 km (m2, m from the Kloster): [(1431, 688.7), (1546, 242.7), (1726, 0.0)]
#   006 area 293 m2 (< 350); 8.0 m from Blumenstraße; 0.2 m from the park (way/37681988, 3476 m2); old_catholic objects in the map: ['osm:way/400412297']
#   007 pool vs the park: dx -154 dy -77 m (bearing 243), 0.0 m apart; the park's bounds x -500, -181 (pool x -489: west end); 14.1 m from Lenbachplatz; area 337 m2; water areas inside the park (m2): [337]
#   008 area 1549 m2; 3.4 m from Karmeliterstraße; between: 0.0 m from the Archiv, 2.4 m from the Finanzkammer; angle Archiv-green-Finanzkammer 140 deg; Archiv centroid y 322, green 293, Finanzkammer 274; grass areas within 2.5 km: 46, within 50 m of both buildings: ['osm:way/351239744']
#   009 building:levels 5.0; 14.6 m from Wallstraße, 13.2 m from An der Hauptfeuerwache; school vs Sendlinger-Tor-Platz: dx +56 dy -85 m (bearing 147), 24.8 m apart (south); 5-level school objects in the map: [('osm:way/12254119', 'Gebäude F'), ('osm:way/30963227', 'Blumenschule'), ('osm:way/346311421', 'Hochschule München Campus Karlstraße')]
#   010 park vs the Hofgarten: dx -648 dy -82 m (bearing 263), 362.4 m apart (west); area 16799 m2 (> 1.5 ha); Wittelsbacherbrunnen 0.0 m; parks with centroid west of the Hofgarten's, largest first (m2): [16799, 5082, 4210, 3998]
#   011 near-check of the Hofgarten: target True, other wood False; woods in the map (m2, id, m from the Hofgarten, m from the Staatskanzlei): [(1548, 'osm:way/124911346', 7.3, 4.9), (459, 'osm:way/191553139', 126.9, 12.1)]; the larger is the target
#   012 area 52 m2; 13.5 m from Corneliusstraße, 8.5 m from Bellevue di Monaco; pitch objects in the map (id, sport, m2): [('osm:way/282675063', 'multi', 52), ('osm:node/292910956', 'boules', 0), ('osm:node/309255600', None, 0), ('osm:node/3661907644', 'yoga', 0)]
#   013 trees nearest the Dreifaltigkeitskirche (m): [27.7, 57.0, 62.7, 72.5]; the first is the target; church 8.5 m from Pacellistraße, 2.0 m from Rochusstraße; at_corner_of check True
#   014 buildings within 15 m of any Maximiliansplatz segment (levels, m): [(7.0, 2.6), (5.0, 6.7), (5.0, 3.4), (5.0, 3.3), (5.0, 3.2), (5.0, 2.6)]; the 7-level one is the target; roof:shape flat; 5.4 m from Jungfernturmstraße, 11.5 m from Maximiliansplatz (way/144928573)
# Run it rarely (a measurement, not a tuning target):
#   worlds bench run configs/bench/munich-unseen-v1.yaml
name: munich-unseen-v1
episodes:
  - episodes/munich_altstadt-unseen-v1.json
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
