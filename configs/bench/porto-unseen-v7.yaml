# The seventh unseen check set on porto_centre: 15 hand-written missions (5 easy / 5 medium / 5 hard),
# issue 11's generality check, measured once mid-round by the lead, then fixed. Written BLIND to the
# grounding and reading rules (the writer opened nothing under worlds_flow/agents, its tests, or the
# git log of reading fixes, and ran no mission). Openings differ from porto-unseen v1-v6,
# monaco-unseen-v6 and munich-unseen-v7 (no first three words shared with any earlier unseen set).
# Annotators' habits, the ones earlier sets have few of: a target on a named street given by what
# is beside it on both sides (008 'On Praça Guilherme Gomes Fernandes, between the pharmacy and the
# Padaria Ribeiro bakery'); an opening with where it is NOT (005 'It isn't the garden on Largo de
# Soares dos Reis I want'); a target by a tram stop (006 Batalha-Guindais), a stair (007 'Halfway
# down the Escadas das Verdades'), a tunnel mouth (013 the Túnel da Ribeira); a vague short
# distance (001 'Just a stone's throw from', gap 19 m); 'the last X before Y along Z' (011 the last
# tree along Rua de Gomes Freire before the Largo do Padre Baltazar Guedes); a storey count as 'a
# six-floor block' (012); an area in hectares (014 'just over half a hectare'); local names with an
# English class word (000 'Jardim da Vandoma garden', 006 'Capela do Postigo do Sol chapel', 012
# 'Capela da Lada chapel', 014 'Jardim dos Paços do Concelho park'); two short sentences with the
# class only in the second (003 'Right in the middle of Praça dos Poveiros. It's the one fountain
# there', 007 '... It's a tiny chapel'); a count with a direction superlative (010 'One of the
# three Teixo yews ... -- the westernmost', checked as west_of each of the other two); 'at the
# corner of A and B' (004, lower case, terse). Also: sizes in m2 (002, 003, 007, 008); 'next door
# to' (009); a region (014 'the Gaia side', the park's addr:city); a superlative by distance (011,
# 012). No directions from the drone's start, no ordinal (the fact schema has no ordinal), no
# colours or appearance. Map-only cues: names; relations (near, next_to, inside, along, between,
# west_of); tags (sport=soccer, addr:city); sizes; a storey count.
# Fourteen targets are not buildings: three gardens/parks (000, 002, 014), a garden plot named as a
# square (008), a playground (005), a fountain (003, water=pond), a square (004), a car park (009),
# three churches/chapels mapped as place_of_worship (001, 006, 007), two trees (010, 011), a
# football pitch (013); one is a building (012). None is a target of any earlier set on any map.
# target_xy is worlds_flow.geo.commitment_point(footprint) (WorldObject.scoring_point), where
# CityNav measures success; starts are 239-434 m from the target, over the map (a building within
# 120 m), at 50 m AGL.
# Every stated fact is checked on the map with a uniqueness check against look-alikes:
#   worlds bench check-missions configs/bench/episodes/porto_centre-unseen-v7.json   (15/15)
# and each relation / size / count / superlative by hand over the SWS (gaps are footprint-to-
# footprint metres; a street's gap is to its nearest segment of that name; each line is also the
# mission's meta.verified):
#   000 easy   osm:way/501881089 (park, garden): area 1870 m2; name Jardim da Vandoma; near São Bento (osm:node/6632372470, gap 16.2 m); the only object named Jardim da Vandoma; São Bento is the railway=station node (light rail); start 400 m
#   001 easy   osm:way/238893532 (place_of_worship, christian): area 539 m2; name Igreja de Santa Clara; near Largo de Primeiro de Dezembro (osm:way/701915106, gap 19.1 m); the only object named Igreja de Santa Clara; a gap of 19 m is a stone's throw; start 405 m
#   002 easy   osm:way/546351219 (park, garden): area 4416 m2; name Jardins da Faculdade de Belas Artes; next_to Faculdade de Belas Artes da Universidade do Porto (osm:way/363960200, gap 0.0 m); 4416 m2 stated as about 4,400 m2 (fact 3800-5000); start 331 m
#   003 easy   osm:way/615960603 (water, pond): area 69 m2; inside Praça dos Poveiros (osm:way/221687621, gap 0.0 m); water objects inside Praça dos Poveiros: 1 (Chafariz dos Poveiros, 69 m2); start 324 m
#   004 medium osm:way/708946359 (plaza, square): area 1295 m2; name Largo do Professor Abel Salazar; near Rua do Carmo (osm:way/258853580, gap 6.2 m); near Rua Professor Vicente José de Carvalho (osm:way/51230332, gap 3.1 m); near Hospital Geral de Santo António (osm:way/26120268, gap 13.4 m); Rua do Carmo and Rua Professor Vicente José de Carvalho meet (gap 0.0 m) at the square's corner; start 304 m
#   005 medium osm:way/463910588 (park, playground): area 116 m2; inside Jardim do Largo de Soares dos Reis (osm:way/442860820, gap 0.0 m); park objects inside the garden: 1 playground (116 m2); the garden itself is 775 m2; start 320 m
#   006 medium osm:way/459846777 (place_of_worship, christian): area 172 m2; name Capela do Postigo do Sol; near Batalha-Guindais (osm:node/4077167760, gap 20.8 m); Batalha-Guindais is a railway=tram_stop node; the Batalha tram stop (osm:node/2466995616) is 19.2 m away too; start 284 m
#   007 medium osm:way/210540439 (place_of_worship, christian): area 54 m2; along Escadas das Verdades (osm:way/39701851, gap 1.8 m); places of worship within 30 m of the Escadas das Verdades: 1; start 421 m
#   008 hard   osm:way/229291731 (park, garden): area 372 m2; between Farmácia Guilherme Fernandes (osm:way/229278906, gap 10.7 m); between Padaria Ribeiro (osm:way/229288704, gap 6.9 m); along Praça Guilherme Gomes Fernandes (osm:way/26119844, gap 6.6 m); gardens within 5 m of the pharmacy-bakery hull: 1; unnamed pharmacy/bakery stated by class and name; start 330 m
#   009 medium osm:way/467564424 (parking, garage): area 985 m2; name Garagem Batalha; next_to Junta de Freguesia da Sé (osm:way/467562736, gap 0.0 m); along Rua de Alexandre Herculano (osm:way/14327351, gap 9.2 m); the only object named Garagem Batalha; start 239 m
#   010 hard   osm:node/2884776145 (tree, broadleaved): name Teixo; near Rua de Cedofeita (osm:way/59525259, gap 34.4 m); west_of Teixo (osm:node/2884776147, gap 137.8 m); west_of Teixo (osm:node/4722294404, gap 138.8 m); three trees named Teixo on the map: x -870 (target), -733, -733 (137.8 and 138.8 m east); start 371 m
#   011 hard   osm:node/2299622352 (tree, None): along Rua de Gomes Freire (osm:way/474655385, gap 8.1 m); trees along Rua de Gomes Freire by gap to the Largo: 27.9 m (target), 37.4, 51.5, 108.8 m; start 289 m
#   012 hard   osm:way/210732414 (building, yes): area 92 m2; levels 6; near Capela da Lada (osm:way/210547042, gap 6.0 m); six-level buildings by gap to the Capela da Lada: 6.0 m (target), 10.6, 25.0 m; start 281 m
#   013 hard   osm:way/239135442 (pitch, soccer): area 382 m2; sport=soccer; inside Seminário Maior de Nossa Senhora da Conceição do Porto (osm:relation/2880759, gap 0.0 m); near Túnel da Ribeira (osm:way/12544650, gap 2.7 m); the tunnel road's nearer end (its mouth) is 18.3 m from the pitch; start 434 m
#   014 easy   osm:way/468282578 (park, park): area 5807 m2; name Jardim dos Paços do Concelho; addr:city=Vila Nova de Gaia; along Rua 20 de Junho (osm:way/154507729, gap 4.6 m); 5807 m2 is 0.58 ha (just over half a hectare); start 329 m
# Map data (c) OpenStreetMap contributors, ODbL.
name: porto-unseen-v7
episodes:
  - episodes/porto_centre-unseen-v7.json
arms: [control]
budgets: [200]
workers: 1
executor: local
mission:
  flow: {seed: 0}
  agents: {backend: heuristic}
  contract: {action_budget: 200}
  perception: {scene_extent: reach}
