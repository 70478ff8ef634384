# The sixth unseen check set on monaco: 20 hand-written missions (6 easy / 7 medium / 7 hard), the
# round's END-OF-ROUND generality check (issue 11), kept unmeasured on its branch until every fix
# of the session has landed, then measured once by the lead. Written BLIND to the grounding and
# reading rules (the writer opened nothing under worlds_flow/agents, its tests, or the git log of
# reading fixes). Openings differ from monaco-unseen v3-v5 (and helsinki-unseen-v7,
# vancouver-unseen-v8), and more than half the targets lie outside the principality's centre, in
# the hills and villages of the extract. Annotators' habits: terse, lower case (000); a street
# number (001 'Number 20 Avenue Crovetto-Freres'); names without accents or in English (001
# 'Crovetto-Freres', 004 'Cimetiere', 005/014 'Revere', 009 'Andre Malraux', 'Genets', 'Marechal',
# 010 'Hotel de Ville', 011 'St Joseph church', 003 'Annonciade chapel', 015 'Place de l'Eglise',
# 018 'the archangel Michael', 'Theodore'); a size as 'about as big as a football pitch' (002);
# sizes in m2 (005, 007) and against a named object (012, not a third of the other beach); a
# relation to a harbour edge (006, by the Fontvieille harbour) and the sea front (012, below the
# Basse Corniche); a target named by its kind only (013 'the little playground on Place Neuve, by
# the football pitch', 010 'the car park in front of the Hotel de Ville'); a self-correction (016
# 'The Jardin Exotique in Monaco -- no, sorry, the one in Eze'); a route as turns from a named
# street, the target's street named only in the route (017 up Rue Principale, turn onto Rue de la
# Paix); hedges (007 'maybe', 018 'maybe 10 m'); a typo (019 'Churchil'); two sentences (001, 006,
# 012); "between" (009); "opposite" for across (009); "next door to" (011); "facing" (019); "a
# stone's throw from" (015); counts (012 two beaches, 014 two viewpoints of one name); a
# superlative (012 the smaller of two). No storey counts (building:levels is set on one building
# of this extract) and no ordinal (the fact schema has no ordinal to check it with). Map-only
# cues: names; relations (inside, along, near, next to, between, across from); tags (addr:street /
# addr:housenumber); sizes; no colours or appearance. No target is of class building: fourteen are
# gardens, parks, playgrounds, a lawn, car parks, a plaza, a cemetery, a beach, two statues and a
# viewpoint (000, 002, 004-010, 012-014, 016, 018), and six are churches mapped as
# place_of_worship (001, 003, 011, 015, 017, 019); none is a target of any earlier set on any map.
# target_xy is worlds_flow.geo.commitment_point(footprint) (WorldObject.scoring_point), where
# CityNav measures success; starts are 184-456 m from the target, over land (a building within 120
# m), at 50 m AGL. Every stated fact is checked on the map with a uniqueness check against
# look-alikes:
#   worlds bench check-missions configs/bench/episodes/monaco-unseen-v6.json   (20/20)
# and each relation / size / count / superlative by hand over the SWS (gaps are footprint-to-
# footprint metres; a street's gap is to its nearest segment of that name; each line is also the
# mission's meta.verified):
#   000 easy   osm:node/1784106772 (poi, artwork): name Malizia Statue; inside Place du Palais (osm:way/4227155, gap 0.0 m); start 184 m
#   001 easy   osm:way/94399646 (place_of_worship, christian): area 307 m2; addr:housenumber=20; addr:street=Avenue Crovetto-Frères; name St-Martin; start 311 m
#   002 easy   osm:way/157719660 (park, park): area 7514 m2; name Jardins du Cafe de Paris; near Casino de Monte Carlo (osm:way/161769674, gap 3.2 m); a football pitch (105 x 68 m) is 7140 m2, ratio 1.05; start 359 m
#   003 easy   osm:way/334875251 (place_of_worship, christian): area 82 m2; name Chapelle de l'Annonciade; along Avenue de l'Annonciade (osm:way/4230113, gap 5.1 m); start 208 m
#   004 easy   osm:way/157456963 (landuse, cemetery): area 17708 m2; name Cimetière de Monaco; along Avenue Pasteur (osm:way/201009264, gap 3.0 m); start 186 m
#   005 easy   osm:way/320316425 (grass, grass): area 912 m2; near Fort de la Revère (osm:way/320316215, gap 7.3 m); start 329 m
#   006 medium osm:way/398400833 (park, playground): area 72 m2; along Avenue Albert II (osm:way/93091312, gap 2.7 m); near Port de Fontvieille (osm:relation/2220208, gap 24.8 m); start 235 m
#   007 medium osm:way/234238929 (park, park): area 314 m2; name Le Jardin des Oliviers; along Rue Grimaldi (osm:way/164222110, gap 2.0 m); start 402 m
#   008 medium osm:way/124149744 (parking, surface): area 1066 m2; name Square Beaverbrook; near Office de Tourisme (osm:node/3559713719, gap 8.0 m); along Allée des Orangers (osm:way/124149675, gap 5.0 m); start 456 m
#   009 medium osm:way/195279526 (plaza, pedestrian): area 832 m2; name Square André Malraux; between Rue Rataou (osm:way/357146119, gap 1.6 m); between Avenue des Genêts (osm:way/24669022, gap 3.8 m); across_from Place Maréchal Jean de Lattre de Tassigny (osm:way/93220576, gap 11.6 m); Place Maréchal Jean de Lattre de Tassigny is a surface car park; start 242 m
#   010 medium osm:way/125740859 (parking, surface): area 380 m2; next_to Hôtel de Ville (osm:way/62662236, gap 2.7 m); near Èze (osm:node/1675201568, gap 53.9 m); 15 car parks within 2.5 km without the town-hall fact; start 211 m
#   011 medium osm:way/370006576 (place_of_worship, christian): area 199 m2; name Eglise Saint-Joseph; next_to Cimetière (osm:way/370006575, gap 2.3 m); start 418 m
#   012 medium osm:way/355715445 (landuse, beach): area 1480 m2; near Basse Corniche (osm:way/4242987, gap 31.3 m); 2 pass before the superlative; by the area min: 1480.4m2 (target), 4781.7m2; the two beaches near the Basse Corniche: Plage des Pissarelles 1480 m2 (target), Plage de la Mala 4782 m2, ratio 0.31; start 356 m
#   013 hard   osm:way/143229347 (park, playground): area 262 m2; near pitch soccer (osm:way/110143604, gap 45.3 m); near Place Neuve (osm:way/199253883, gap 12.3 m); start 248 m
#   014 hard   osm:node/3066522789 (poi, viewpoint): name Table d'orientation; near Fort de la Revère (osm:way/195149672, gap 39.9 m); the other viewpoint named Table d'orientation, osm:node/3022809799, is at the Oppidum du Mont des Mules, 4.6 km away; start 300 m
#   015 hard   osm:way/143228284 (place_of_worship, christian): area 551 m2; along Place de l'Église (osm:way/152956843, gap 0.0 m); near Trophée d'Auguste (osm:way/244965539, gap 35.1 m); start 412 m
#   016 hard   osm:way/343421570 (park, park): area 1122 m2; name Jardin Exotique; near Château d'Eze (osm:way/125628957, gap 0.0 m); near Èze (osm:node/1675201568, gap 96.1 m); the other park named Jardin Exotique, osm:way/157455610 (Monaco's, 11005 m2), is not near the Chateau d'Eze nor the Èze village node; start 190 m
#   017 hard   osm:way/62657027 (place_of_worship, christian): area 329 m2; along Rue de la Paix (osm:way/391220021, gap 1.3 m); near Rue Principale (osm:way/125626104, gap 23.7 m); start 404 m
#   018 hard   osm:node/3781294551 (poi, artwork): along Avenue Prince Albert Ier de Monaco (osm:way/155830615, gap 4.4 m); near Place Théodore de Banville (osm:way/194837512, gap 11.4 m); start 261 m
#   019 hard   osm:way/63017464 (place_of_worship, christian): area 308 m2; along Avenue Winston Churchill (osm:way/179384737, gap 3.7 m); near Avenue du 3 Septembre (osm:way/91917704, gap 14.1 m); start 364 m
# Map data (c) OpenStreetMap contributors, ODbL.
name: monaco-unseen-v6
episodes:
  - episodes/monaco-unseen-v6.json
arms: [control]
budgets: [200]
workers: 1
executor: local
mission:
  flow: {seed: 0}
  agents: {backend: heuristic}
  contract: {action_budget: 200}
  perception: {scene_extent: reach}
