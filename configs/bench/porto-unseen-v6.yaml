# The sixth unseen check set on porto_centre: 20 hand-written missions (6 easy / 7 medium / 7 hard),
# the round's END-OF-ROUND generality check (issue 11), kept unmeasured on its branch until every
# fix of the session has landed, then measured once by the lead. Written BLIND to the grounding
# and reading rules (the writer opened nothing under worlds_flow/agents, its tests, or the git log
# of reading fixes). Openings differ from porto-unseen v3-v5. Annotators' habits: terse (000
# lower-case, 002, 011, 012, 017); chatty (008, 019); a question (003 "Can you find ...?",
# 016 "Which is the biggest ...?"); hedges (008 "I think", 018 "maybe"); a route as turns from a
# named street (010, up Rua da Vitória into Rua das Taipas); a wrong place corrected (006 "Not the
# Fonte das Taipas - the Fonte das Virtudes"); local/short names only (000 the map's loc_name
# "Jardim do Carregal", 002 "Grilos church", 004 and 014 "Jardim do Infante", 005 "Teatro Rivoli",
# 011 "Intercontinental hotel"); typos in names (003 "Funicular dos Guindais" for "de Guindais",
# 010 "Multimedia" without its accent, 012 "Carrilho Vieira" for "Carrilho Videira"); two
# sentences (003, 009, 012, 013, 016, 018, 019); two anchors in one sentence (003, 004, 005, 009,
# 010, 011, 017, 019); storey counts (001 five, 009 five, 011 four, 016 six); sizes in m2 (002,
# 012, 015, 017, 018) and against a named object (012, a tenth of the garden); counts (007 three
# trees, 013 four ponds and three plots, 014 nine trees, 015 three pitches, 017 four trees, 018
# four car parks, 019 four ponds); "between" (005, 011); "across X from Y" (019); "facing" (005);
# "at the end of" (001; 003 "where the funicular comes out"); "next door to" (017); "across from"
# (017); superlatives (biggest of three, closest of nine, biggest six-storey, biggest of four).
# Map-only cues: names, relations, tags (access=private), sizes, storey counts, counts; no colours
# or appearance. No ordinal ("the second ...") was written: the fact schema has no ordinal to
# check it with.
# Fourteen targets are not buildings: two parks (000, 004), a garden (007), a park plot (013), a
# playground (017), four squares (003, 005, 010, 019), a fountain (006), a lake (012), a tree
# (014), a football pitch (015), a car park (018); two are churches (002, 008) and four are
# buildings (001, 009, 011, 016);
# none is a target of any earlier set on any map. target_xy is
# worlds_flow.geo.commitment_point(footprint) (WorldObject.scoring_point), where CityNav measures
# success; starts are 192-449 m from the target, over the map, at 50 m AGL.
# Every stated fact is checked on the map with a uniqueness check against look-alikes:
#   worlds bench check-missions configs/bench/episodes/porto_centre-unseen-v6.json   (20/20)
# and each relation / size / count / superlative by hand over the SWS (gaps are footprint-to-
# footprint metres; a street's gap is to its nearest segment of that name; each line is also the
# mission's meta.verified):
#   000 easy   osm:way/107430879 (park, park): name Jardim do Carregal; near Rua de Clemente Meneres (gap 5.4 m); start 260 m
#   001 easy   osm:relation/3012085 (building, city hall): name Câmara Municipal do Porto; levels 5; at_end_of Praça do General Humberto Delgado (gap 9.3 m); start 402 m
#   002 easy   osm:way/210507308 (place_of_worship, church): name Igreja de São Lourenço (Grilos); area 978 m2; near Largo do Colégio (gap 3.7 m); start 194 m
#   003 easy   osm:way/203576347 (plaza, square): name Largo das Portas do Sol; at_end_of Funicular de Guindais (gap 0.0 m); near Rua de Augusto Rosa (gap 3.2 m); start 349 m
#   004 easy   osm:relation/8521993 (park, garden): name Jardim da Praça do Infante Dom Henrique; contains Dom Henrique o Navegador (gap 0.0 m); near Rua da Bolsa (gap 3.4 m); start 389 m
#   005 easy   osm:way/224852371 (plaza, square): name Praça Dom João I; between Rua de Sá da Bandeira (gap 6.9 m); between Rua do Bonjardim (gap 2.2 m); across_from Teatro Municipal Rivoli (gap 11.4 m); start 192 m
#   006 medium osm:way/241300113 (water, fountain): name Fonte das Virtudes; near Jardim da Quinta das Virtudes (gap 6.3 m); start 449 m
#   007 medium osm:way/216253988 (park, garden): name Largo de São Pantaleão; area 214 m2; at_corner_of Rua da Arménia (gap 1.7 m); at_corner_of Rua de Miragaia (gap 1.5 m); 3 trees inside it; start 431 m
#   008 medium osm:way/210565199 (place_of_worship, church): name Igreja de São Nicolau; next_to Riverside Apartments (gap 0.0 m); near Rua São Nicolau (gap 2.7 m); start 414 m
#   009 medium osm:way/210676152 (building, hospital building): name Hospital Ordem São Francisco; levels 5; near Rua de São João Novo (gap 2.1 m); north_of Igreja de São Francisco (gap 81.6 m); start 344 m
#   010 medium osm:way/211317184 (plaza, square): name Largo das Taipas; near Rua da Vitória (gap 2.0 m); near Rua das Taipas (gap 1.0 m); near Instituto Multimédia (gap 3.4 m); start 285 m
#   011 medium osm:way/210856984 (building, hotel): name Hotel Intercontinental Palácio das Cardosas; levels 4; between Praça da Liberdade (gap 19.3 m); between Praça das Cardosas (gap 0.0 m); start 216 m
#   012 medium osm:way/233026836 (water, lake): area 607 m2; inside Jardim de Carrilho Videira (gap 0.0 m); 607 m2 = 0.10 x Jardim de Carrilho Videira 5917 m2; start 387 m
#   013 hard   osm:way/201971620 (park, park): inside Praceta 25 de Abril (gap 0.0 m); 3 pass before the superlative; by the area max: 382.7m2 (target), 271.1m2, 136.2m2; 4 water polygons inside the square (29, 25, 10, 10 m2); start 268 m
#   014 hard   osm:node/2270820841 (tree, tree): inside Jardim da Praça do Infante Dom Henrique (gap 0.0 m); 9 pass before the superlative; by the distance min: 14.2m (target), 20.7m, 27.4m, 27.6m, 29.1m, 30.0m; start 382 m
#   015 hard   osm:way/487977807 (pitch, football pitch): area 2206 m2; inside Colégio de Gaia (gap 0.0 m); 3 pitches inside the school: soccer 2206 m2 (target), untagged 2165 m2 and 702 m2; start 295 m
#   016 hard   osm:way/395108662 (building, building): levels 6; near Igreja de Santo António dos Congregados (gap 7.5 m); 2 pass before the superlative; by the area max: 641.7m2 (target), 59.0m2; start 405 m
#   017 hard   osm:way/210544152 (park, playground): area 862 m2; next_to Igreja de Nossa Senhora do Patrocínio (gap 0.0 m); across_from Ateliers da Lada (gap 6.7 m); 4 trees inside it; start 447 m
#   018 hard   osm:way/215332237 (parking, car park): access=private; next_to Tribunal da Relação do Porto (gap 0.0 m); 4 pass before the superlative; by the area max: 603.3m2 (target), 469.3m2, 424.7m2, 208.3m2; start 335 m
#   019 hard   osm:way/201971622 (plaza, square): across Avenida da República (gap 5.9 m) from Câmara Municipal de Vila Nova de Gaia (gap 29.0 m); 4 water polygons inside it (29, 25, 10, 10 m2); start 380 m
# Map data (c) OpenStreetMap contributors, ODbL.
name: porto-unseen-v6
episodes:
  - episodes/porto_centre-unseen-v6.json
arms: [control]
budgets: [200]
workers: 1
executor: local
mission:
  flow: {seed: 0}
  agents: {backend: heuristic}
  contract: {action_budget: 200}
  perception: {scene_extent: reach}
