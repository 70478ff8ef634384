# porto-unseen-v5: 15 hand-written missions on porto_centre (5 easy / 5 medium / 5 hard), measured
# mid-round by the lead, then fixed. Written BLIND to the reading/grounding rules (issue 11: the
# writer opened nothing under worlds_flow/agents, its tests, or the git log of reading fixes).
# Several annotators' habits: terse (000, 002, 004); chatty (001, 008); directions from a street
# (007 from Avenida Ramos Pinto, 008 down Rua da Arménia); a size against a named object (001,
# twice the Jardim de São Lázaro); sizes in m2 (005, 007, 008, 009, 012); counting (010 three
# playgrounds, 011 two pitches, 013 exactly one tree, 014 a few seven-storey buildings); a storey
# count (014); "between" (009); "next door to" (004); superlatives (biggest of three, smaller of
# two, biggest of the seven-storey ones). Map-only cues: names, relations (inside, next to, near,
# along, contains, between), tags (sport=soccer, multi-storey parking), sizes, storey counts; no
# colours or appearance. 12 of 15 targets are not buildings (a fountain, four parks, two squares,
# two playgrounds, two football pitches, a multi-storey car park, a tree; 002 and 012 are a
# cathedral and a chapel, places of worship mapped as buildings; 014 is a building), and none is a
# target of any earlier set on any map. target_xy is worlds_flow.geo.commitment_point(footprint)
# (WorldObject.scoring_point); starts are 180-455 m from the target, over the map, at 50 m AGL.
# Every stated fact is in meta.facts and passes, unique against look-alikes within 2.5 km:
#   worlds bench check-missions configs/bench/episodes/porto_centre-unseen-v5.json   (15/15)
# Hand-checked figures (gaps footprint-to-footprint metres; a street's gap is to its nearest
# segment of that name; each line is also the mission's meta.verified):
#   000 easy   osm:way/286005856 (water, fountain): area 73 m2; name Fonte do Laranjal; inside Praça da Trindade (gap 0.0 m); start 354 m
#   001 easy   osm:relation/3251867 (park, park): area 11404 m2; name Parque Municipal das Virtudes; Jardim de São Lázaro (osm:way/466224857) 5906 m2, ratio 1.93; start 188 m
#   002 easy   osm:way/210461448 (place_of_worship, cathedral): area 1537 m2; name Sé do Porto; next_to Terreiro da Sé (gap 0.0 m); start 444 m
#   003 easy   osm:way/701915106 (plaza, square): area 1419 m2; name Largo de Primeiro de Dezembro; next_to Mosteiro de Santa Clara (gap 1.0 m); start 432 m
#   004 easy   osm:way/201835964 (park, park): area 22286 m2; name Quinta da Boeira; next_to Boeira Garden Hotel Porto Gaia, Curio Collection by Hilton (gap 0.0 m); start 311 m
#   005 medium osm:way/518428092 (park, playground): area 129 m2; inside Jardim do Morro (gap 0.0 m); start 332 m
#   006 medium osm:way/241292917 (pitch, football pitch): area 446 m2; sport=soccer; inside Escola Preparatória de Miragaia (gap 0.0 m); next_to the track osm:way/241292933 (gap 0.0 m); start 184 m
#   007 medium osm:way/332760375 (parking, car park): area 3436 m2; next_to Cais de Gaia (Teleférico de Gaia) (gap 0.0 m); near Avenida Ramos Pinto (gap 5.0 m); start 258 m
#   008 medium osm:way/709624785 (plaza, square): area 962 m2; along Rua da Arménia (gap 0.0 m); contains Fonte dos Hulsenbos (gap 0.0 m); start 394 m
#   009 medium osm:way/290578113 (park, park): area 2971 m2; between Capela de Fradelos (gap 2.5 m); between Tranquilidade Seguros (gap 0.0 m); start 403 m
#   010 hard   osm:way/482563081 (park, playground): area 155 m2; inside Jardim Paulo Vallada (gap 0.0 m); 3 pass before the area max: 155.1m2 (target), 104.5m2, 73.6m2; start 353 m
#   011 hard   osm:way/220905175 (pitch, football pitch): area 300 m2; sport=soccer; near Praça da Alegria (gap 4.1 m); 2 pass before the area min: 299.8m2 (target), 484.5m2; start 180 m
#   012 hard   osm:way/449724289 (place_of_worship, chapel): area 323 m2; next_to Cemitério do Prado do Repouso (gap 0.0 m); next_to Largo do Padre Baltazar Guedes (gap 0.0 m); Capela de São Vítor (osm:way/448836579) 446 m2, 25.2 m from the square; five chapels on the cemetery edge (30, 69, 141, 323, 446 m2); start 455 m
#   013 hard   osm:node/2307194293 (tree, tree): inside Passeio de São Lázaro (gap 0.0 m); the only tree inside the walk; Jardim de São Lázaro (osm:way/466224857) beside it, gap 0.0 m; start 261 m
#   014 hard   osm:way/481473701 (building, building): area 171 m2; levels 7; next_to Praça da Ribeira (gap 0.0 m); 3 pass before the area max: 171.1m2 (target), 81.1m2, 71.6m2; start 331 m
# Map data (c) OpenStreetMap contributors, ODbL.
name: porto-unseen-v5
episodes:
  - episodes/porto_centre-unseen-v5.json
arms: [control]
budgets: [200]
workers: 1
executor: local
mission:
  flow: {seed: 0}
  agents: {backend: heuristic}
  contract: {action_budget: 200}
  perception: {scene_extent: reach}
