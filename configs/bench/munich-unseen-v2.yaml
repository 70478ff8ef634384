# A second unseen check set on munich_altstadt (a real German old town): 15 hand-written missions
# (5 easy, 5 medium, 5 hard), written like CityRefer descriptions by five imagined annotators, one
# per difficulty band each: a terse one (000, 005, 010), a chatty one (001, 006, 011), one who gives
# directions from a street (002, 007, 012), one who compares sizes against real areas (003, 008,
# 013) and one who counts (004: 2 towers, 009: 4 apartment blocks of 5 storeys, 014: 9 buildings).
# Map-only cues, no colours: German OSM names as the map spells them (Gärtnerplatz, Rindermarkt,
# Elisenstraße, Prälat-Miller-Weg, Sankt-Jakobs-Platz, Frauenstraße, Rumfordstraße, Arcostraße ...),
# relations - contains, inside, along, next to, near, between -, sizes (> 3 ha, about 4200 m2 =
# a fifth of the Viktualienmarkt, about 200 / 2400 / 850 / 320 / 2300 / 3800 m2, < 300 m2),
# storey counts (4, 5, 7), tags (fountain basin, courtyard, playground, surface car park, garden),
# a shape (a round square) and superlatives (biggest lawn along a street, biggest garden, the tree
# closest to a church, the closest park of a size to a square, the tallest building on a street).
# Targets: 12 that are not buildings (square, park x3, garden, courtyard, fountain basin x2,
# playground, car park, lawn, tree) and 3 buildings (two churches, an office/commercial block),
# none of them a target of any earlier munich set (configs/bench/episodes/*.json, ids checked).
# target_xy is worlds_flow.geo.commitment_point(footprint) (= WorldObject.scoring_point).
# Starts 200-375 m from the target at 50 m AGL, yaw facing the target.
# Written by a helper (blind19m) blind to the grounding and reading rules (issue 11); keep it out
# of rule development. Every stated fact is in meta.facts and verified on the map with a
# uniqueness check against look-alikes:
#   worlds bench check-missions configs/bench/episodes/munich_altstadt-unseen-v2.json
# and each directional / between / superlative / size / count fact was also measured by hand over
# the SWS (distances in metres, local ENU; the same lines are in each mission's meta.verified):
#   000 area 5337 m2, compactness 4piA/P^2 0.95 (1 = circle); fountain Gärtnerplatzbrunnen 0.0 m from
#       the square, 4.2 m from its centroid; plazas named Gärtnerplatz: 1
#   001 area 31326 m2 (> 30000 = 3 ha); Dianatempel 0.0 m, its centroid (306.3, 614.7) vs the park's
#       (313.5, 595.7) (20.3 m apart); park bounds x 176..440, y 497..665; parks named Hofgarten: 1
#   002 area 185 m2; 0.0 m from the Rindermarkt plaza (inside check True); Rindermarkt plaza 0.0 m from
#       Sendlinger Straße; water objects named Rindermarktbrunnen: 1
#   003 area 4210 m2 (3500-5000); Viktualienmarkt marketplace 20350 m2, ratio 0.21; 6.5 m from
#       Elisenstraße
#   004 Nordturm 0.0 m, Südturm 0.0 m from the church; centroids church (53.7, 518.4), Nordturm (86.4,
#       532.0), Südturm (76.0, 490.9) (both towers at the east end, north and south of the axis);
#       landuse objects named *turm within 200 m: ['Theatinerkirche Nordturm', 'Theatinerkirche
#       Südturm']
#   005 area 219 m2 (150-300); 32.5 m from the nearest Sendlinger-Tor-Platz segment; fountain areas of
#       150-300 m2 in the map (m2, id, m from Sendlinger-Tor-Platz): [(185, 'osm:way/253534587', 491.4),
#       (219, 'osm:way/129707664', 32.5)]
#   006 area 2386 m2 (2000-2800); Wittelsbacherbrunnen (node/595733073) 0.0 m; Küchenhof 306 m2, 14.8 m
#       away; share of the courtyard inside the Residenz (poi relation/7456359): 100%; courtyards in the
#       map (m2): [5499, 2386, 586, 306, 63]
#   007 area 139 m2 (< 300); 0.0 m from Sankt-Jakobs-Platz (inside check True); 6.2 m from the Jüdisches
#       Museum; Sankt-Jakobs-Platz 18.9 m from Oberanger; playgrounds in the map (m2, id, m from the
#       square): [(43, 'osm:way/26644286', 1117.0), (139, 'osm:way/255064926', 0.0), (317,
#       'osm:way/607947389', 311.4), (654, 'osm:way/350826655', 621.5)]
#   008 building:levels 4.0; area 861 m2 (700-1000); 14.7 m from the nearest Neuhauser Straße road
#       segment; St. Michael 2922 m2, 7.4 m from Neuhauser Straße, centroid x -406.6 vs -568.4 (further
#       east along the street); places of worship with levels: [(4.0, 'Bürgersaalkirche')]
#   009 area 322 m2 (250-400); 20.9 m from Arcostraße; apartment buildings within 5 m (m, id, levels):
#       [(0.0, 'osm:way/85421454', 5.0), (0.0, 'osm:way/85421459', 5.0), (3.4, 'osm:way/85421431', 5.0),
#       (3.5, 'osm:way/85421471', 5.0)] -> 4 of 5 levels (the fifth touching building, way/269211552, is
#       a 1-level non-apartment)
#   010 grass areas passing along(Blumenstraße), largest first (m2, id, m from the street): [(2408,
#       'osm:way/193280330', 5.6), (287, 'osm:way/355099257', 2.8), (200, 'osm:way/355099258', 5.7),
#       (110, 'osm:way/355099259', 2.9)]
#   011 area 2330 m2; 23.9 m from Frauenstraße, 25.9 m from Rumfordstraße; centroid (379.3, -357.8),
#       Frauenstraße way/365018753 centroid (344.6, -314.5), Rumfordstraße way/30923154 centroid (351.5,
#       -396.5); parks passing between them: ['osm:way/17952713', 'osm:way/324838231']; largest gardens
#       in the map (m2): [(2330, 'osm:way/324838231'), (1020, 'osm:relation/7456358'), (179,
#       'osm:way/241773534'), (28, 'osm:way/370093170')]; buildings touching the garden: 8
#   012 trees nearest Heilig Geist (m, id): [(8.8, 'osm:node/2477813428'), (14.9,
#       'osm:node/2477813431'), (18.1, 'osm:node/2477813433'), (27.1, 'osm:node/2477813432')]; the first
#       is the target; it is 1.5 m from Prälat-Miller-Weg; Heilig Geist 8.6 m from Prälat-Miller-Weg
#   013 area 3829 m2 (3000-5000); parks by distance to Wittelsbacherplatz (m, m2, id): [(56.5, 308,
#       'osm:way/124735803'), (87.3, 3829, 'osm:way/3753860'), (144.5, 5082, 'osm:way/53760093'),
#       (149.3, 31326, 'osm:way/150797532'), (154.8, 16799, 'osm:way/144135886'), (218.6, 3998,
#       'osm:way/144309427')]; the nearest is the 308 m2 patch, the nearest of 3000-5000 m2 is the
#       target
#   014 buildings passing along(Arcostraße) (levels, id, m): [(7.0, 'osm:way/269211563', 7.7), (6.0,
#       'osm:relation/5202032', 15.8), (5.0, 'osm:way/85421454', 8.2), (5.0, 'osm:way/85421459', 7.9),
#       (5.0, 'osm:way/85421471', 8.2), (5.0, 'osm:way/85421473', 8.2), (4.0, 'osm:way/85421462', 7.3),
#       (None, 'osm:way/351216526', 8.1), (None, 'osm:way/351216531', 7.9)]; the 7-level one is the
#       target
# Same keys as munich-unseen-v1.yaml, which sets no perception.scene_extent (the default, map; the
# extract is only 1.5 x 1.3 km), so the two munich sets are measured under the same settings.
# Run it rarely (a measurement, not a tuning target):
#   worlds bench run configs/bench/munich-unseen-v2.yaml
name: munich-unseen-v2
episodes:
  - episodes/munich_altstadt-unseen-v2.json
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
