# porto-unseen-v4: 15 hand-written missions on porto_centre, written BLIND to the reading/grounding
# rules (the writer did not open worlds_flow/agents, prompts, tests/agents or any set's instructions).
# 5 easy / 5 medium / 5 hard; 13 of 15 targets not buildings (the church 002 is a place_of_worship
# mapped as a building, 013 is a building). Every fact is in meta.facts and passes
# `worlds bench check-missions` (true on the map, unique against look-alikes within 2.5 km).
# Map data (c) OpenStreetMap contributors, ODbL.
# Verification, one line per mission:
#   000 easy   osm:way/35731231 Jardim Paulo Vallada: 437 park within 2.5 km; only osm:way/35731231 meets every fact; start 320 m
#   001 easy   osm:way/571754424 Praça da República: area 23317 m2 (stated 20000-inf); 1215 plaza within 2.5 km; only osm:way/571754424 meets every fact; start 420 m
#   002 easy   osm:way/709624771 Igreja de São José das Taipas: 67 place_of_worship within 2.5 km; only osm:way/709624771 meets every fact; start 260 m
#   003 easy   osm:way/466737771 Parque Duque de Loulé: parking=multi-storey; along Rua Duque de Loulé (osm:way/30417987) PASS, gap 19.0 m; 305 parking within 2.5 km; only osm:way/466737771 meets every fact; start 230 m
#   004 easy   osm:way/211138633 Fonte da Porta do Olival: amenity=fountain; 55 water within 2.5 km; only osm:way/211138633 meets every fact; start 350 m
#   005 medium osm:way/693368496 dog park beside Minicampo do Bonfim: next_to Minicampo do Bonfim (osm:way/441685495) PASS, gap 2.7 m; 1 park/dog_park within 2.5 km; only osm:way/693368496 meets every fact; start 300 m
#   006 medium osm:way/449727107 garden north of Lar de Nossa Senhora do Livramento, ~1,100 m2: area 1111 m2 (stated 800-1500); north_of Lar de Nossa Senhora do Livramento (osm:way/482564815) PASS, gap 30.1 m; 415 park/garden within 2.5 km; only osm:way/449727107 meets every fact; start 280 m
#   007 hard   osm:way/233236895 tennis court in Jardins do Palácio dos Carrancas nearest Museu Nacional Soares dos Reis: sport=tennis; inside Jardins do Palácio dos Carrancas (osm:way/615973072) PASS, gap 0.0 m; nearest to Museu Nacional Soares dos Reis: 11.0 m vs next 23.4 m; 33 pitch within 2.5 km; only osm:way/233236895 meets every fact; start 380 m
#   008 medium osm:way/332760408 basketball court near Jardim do Morro: sport=basketball; near Jardim do Morro (osm:way/98836111) PASS, gap 53.4 m; 37 pitch within 2.5 km; only osm:way/332760408 meets every fact; start 240 m
#   009 medium osm:way/741999990 square west of Capela de São Vítor, ~3,600 m2: west_of Capela de São Vítor (osm:way/448836579) PASS, gap 25.2 m; near Capela de São Vítor (osm:way/448836579) PASS, gap 25.2 m; area 3615 m2 (stated 2500-5000); 17 plaza/square within 2.5 km; only osm:way/741999990 meets every fact; start 450 m
#   010 hard   osm:way/466462733 larger soccer pitch inside Escolas Primárias da Sé: sport=soccer; inside Escolas Primárias da Sé (osm:way/466470299) PASS, gap 0.0 m; 2 pass before the superlative, areas 608, 450 m2; 37 pitch within 2.5 km; only osm:way/466462733 meets every fact; start 310 m
#   011 hard   osm:node/2856847684 tree nearest Fonte das Oliveiras: nearest to Fonte das Oliveiras: 4.1 m vs next 13.2 m; 3940 tree within 2.5 km; only osm:node/2856847684 meets every fact; start 270 m
#   012 hard   osm:way/196692468 largest surface car park near Jardim do Centro Cívico de Gaia: parking=surface; near Jardim do Centro Cívico de Gaia (osm:way/468279634) PASS, gap 8.3 m; 2 pass before the superlative, areas 2605, 383 m2; 237 parking within 2.5 km; only osm:way/196692468 meets every fact; start 400 m
#   013 hard   osm:way/704953603 8-storey building east of Praça da Ribeira: building:levels 8; east_of Praça da Ribeira (osm:way/239012583) PASS, gap 13.7 m; near Praça da Ribeira (osm:way/239012583) PASS, gap 13.7 m; 10983 building within 2.5 km; only osm:way/704953603 meets every fact; start 330 m
#   014 medium osm:way/544598938 pool near The Yeatman: near The Yeatman (osm:node/3645311727) PASS, gap 58.9 m; 4 swimming_pool within 2.5 km; only osm:way/544598938 meets every fact; start 290 m
name: porto-unseen-v4
episodes:
  - episodes/porto_centre-unseen-v4.json
arms: [control]
budgets: [200]
workers: 1
executor: local
mission:
  flow: {seed: 0}
  agents: {backend: heuristic}
  contract: {action_budget: 200}
  perception: {scene_extent: reach}
