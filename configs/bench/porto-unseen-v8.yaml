# The eighth unseen check set on porto_centre: 20 hand-written missions (6 easy / 7 medium / 7 hard),
# the round's END-OF-ROUND generality check (issue 11), kept unmeasured on its branch until every
# fix of the session has landed, then measured once by the lead. Written BLIND to the grounding
# and reading rules (the writer opened nothing under worlds_flow/agents, its tests, prompts, or the
# git log of reading fixes, and ran no mission, no interpret() and no ground()). Openings differ
# from every earlier set on any map (no first three words shared); no target of any earlier set is
# reused. Annotators' habits, mostly Portuguese-speaking and tourist ones that earlier sets have few
# of: Portuguese names without their accents (000 'praca da liberdade', 004 'Fontainhas', 008
# 'dom joao ii', 009 'Loios', 011 'the Se' for the Sé); street-type abbreviations (001, 005, 010,
# 013 'R.' for Rua, 008 'av.' for Avenida, 018 'Pc.' for Praça); the generic part in English (002
# 'The Carmo church' for Igreja do Carmo and 'the Carmelitas church', 012 'Batalha Square' for
# Praça da Batalha, 019 'the João Chagas garden' for Jardim de João Chagas); terse, lower case
# (000, 008, 013); a question (005 "Where's the ...?"); 'right next to' (002, 012); 'tucked in
# behind X' (010 the Faculdade de Direito); 'halfway between A and B' (009 Praça da Liberdade and
# the Igreja dos Clérigos); 'at the corner of A and B' (005 R. da Alegria and R. Dom João IV);
# 'facing X across Y' (018 São Bento station across R. de Sá da Bandeira); 'not X itself, the Y
# beside it' (006 the Clérigos church / its garden; 019 the Rapto de Ganimedes / the memorial next
# to it); a trailing 'if I remember right' (007); a numbered note (017 '1) ... 2) ... 3) ...');
# storey counts in words (001 'a three-storey church', 015 'Ten floors' / 'ten-storey blocks'); a
# size in acres (008 'roughly two acres'), in hectares (011 'about 0.4 hectares') and in m2 (006,
# 014, 015, 016, 017, 018); a tag in words (007 'listed as a monument tree' = monument=yes, the
# ginkgo = species=ginkgo_biloba; 013 'maples' = genus=Acer; 004 'viewpoint' = tourism=viewpoint);
# an ordinal pick 'the third of the five X along Y' (013) with a nearest pick; 'the middle-sized
# one' of three (014) with a closest pick; 'the biggest' of a class (015); anchors known by their
# class only (000 'the Dom Pedro IV statue', 005 'a bust', 011 'the Se' / 'the cathedral', 012
# 'the NH Collection hotel', 018 'São Bento station', 014 'the Minicampo do Bonfim pitch'); a
# target by its class only (011, 014, 015, 016, 017, 018, 019). No direction from the start.
# Map-only cues: names; relations (contains, along, next to, near, inside, between, at the corner
# of, across from); tags (tourism, historic, species, genus, monument); storey counts
# (building:levels); sizes; no colours or appearance. Nineteen targets are not of class building:
# four squares (000, 009, 011 the cathedral terrace, 017 in Gaia), a viewpoint (004), three
# parks/gardens (005, 006, 008), a playground (014), two trees (007, 013), a swimming pool (016),
# two memorials (012, 019) and five places of worship (001 Adventist church, 002 church, 003
# mosque, 010 chapel, 018 church; mapped with building=*); one is a building, an apartment block
# (015). target_xy is worlds_flow.geo.commitment_point(footprint)
# (WorldObject.scoring_point), where CityNav measures success; starts are 190-472 m from the
# target, over land (a building within 120 m and a mapped object other than water within 30 m,
# more than 200 m from the Rio Douro), at 50 m AGL. Every stated fact is checked on the map with
# a uniqueness check against look-alikes:
#   worlds bench check-missions configs/bench/episodes/porto_centre-unseen-v8.json   (20/20)
# and each relation / size / count / superlative by hand over the SWS (gaps are footprint-to-
# footprint metres; a street's gap is to its nearest segment of that name; each line is also the
# mission's meta.verified):
#   000 easy   osm:way/215135702 (plaza, pedestrian): area 1294 m2; name Praça da Liberdade; contains Dom Pedro IV (osm:node/1528726033, gap 0.0 m); Dom Pedro IV (osm:node/1528726033, historic=memorial) lies inside the square; the only plaza named Praça da Liberdade; no accent in the text; start 413 m
#   001 easy   osm:way/355278402 (place_of_worship, christian): area 347 m2; name Templo Adventista do Sétimo Dia; along Rua de Ferreira Cardoso (osm:way/391839895, gap 8.5 m); levels 3; 'three-storey' = building:levels 3; 'R.' = Rua; start 207 m
#   002 easy   osm:way/229772731 (place_of_worship, christian): area 450 m2; name Igreja do Carmo; next_to Igreja dos Carmelitas (osm:way/229772732, gap 0.0 m); 'the Carmo church' = Igreja do Carmo; it shares a wall with Igreja dos Carmelitas (gap 0.0 m); start 336 m
#   003 easy   osm:way/501236114 (place_of_worship, muslim): area 23 m2; name Mesquita Hazrat Hamza; along Travessa do Loureiro (osm:way/407752145, gap 2.6 m); start 329 m
#   004 easy   osm:node/4562423390 (poi, viewpoint): tourism=viewpoint; name Miradouro das Fontaínhas; inside Alameda das Fontaínhas (osm:way/617739682, gap 0.0 m); no accents in the text (Fontainhas); the only viewpoint inside the Alameda; start 306 m
#   005 easy   osm:relation/7070347 (park, park): area 990 m2; name Jardim do Largo de José Moreira da Silva; contains Busto de José Moreira da Silva (osm:node/5268145667, gap 0.0 m); at_corner_of Rua da Alegria (osm:way/8367118, gap 3.1 m); at_corner_of Rua Dom João IV (osm:way/252527740, gap 3.7 m); the corner of Rua da Alegria (3.1 m) and Rua Dom João IV (3.7 m); the bust is Busto de José Moreira da Silva (osm:node/5268145667, inside the park); a question; start 325 m
#   006 medium osm:relation/8684950 (park, garden): area 4021 m2; name Praça dos Clérigos; near Igreja dos Clérigos (osm:way/223780953, gap 19.1 m); Igreja dos Clérigos is 19.1 m away; 4,000 m2 vs 4021 m2; the church is the anchor, the garden the target; start 284 m
#   007 medium osm:node/2269274605 (tree, ginkgo_biloba): species=ginkgo_biloba; monument=yes; inside Parque Municipal das Virtudes (osm:relation/3251867, gap 0.0 m); the only tree with species=ginkgo_biloba on the map, and monument=yes; trailing 'if I remember right'; start 437 m
#   008 medium osm:way/488671406 (park, park): area 7954 m2; name Parque Ponte Maria Pia; along Avenida Dom João II (osm:way/173072134, gap 8.3 m); two acres = 8094 m2 vs 7954 m2; 'av.' = Avenida; no accent (joao); start 282 m
#   009 medium osm:relation/5424583 (plaza, pedestrian): area 878 m2; name Largo dos Lóios; between Praça da Liberdade (osm:way/215135702, gap 68.6 m); between Igreja dos Clérigos (osm:way/223780953, gap 114.3 m); Largo dos Lóios lies between Praça da Liberdade (plaza) and Igreja dos Clérigos; its centroid is 124 m from the square's and 136 m from the church's ('halfway'); no accent (Loios); start 234 m
#   010 medium osm:way/442282138 (place_of_worship, christian): area 542 m2; name Capela de Nossa Senhora dos Anjos; next_to Faculdade de Direito da Universidade do Porto (osm:way/284790617, gap 0.0 m); along Rua dos Bragas (osm:way/8367070, gap 10.1 m); shares its footprint edge with the Faculdade de Direito (gap 0.0 m); 'R.' = Rua; start 381 m
#   011 medium osm:way/210470759 (plaza, pedestrian): area 4145 m2; next_to Sé do Porto (osm:way/210461448, gap 0.0 m); Terreiro da Sé (unnamed in the text); it touches the Sé do Porto (gap 0.0 m); 0.4 hectares = 4000 m2 vs 4145 m2; 'Se' = Sé, no accent; the only plaza next to the cathedral of 3500-4800 m2; start 290 m
#   012 medium osm:node/2208908769 (poi, memorial): name Estátua de Dom Pedro V; inside Praça da Batalha (osm:way/223622276, gap 0.0 m); near NH Collection Porto Batalha (osm:way/213574655, gap 11.4 m); 'Batalha Square' = Praça da Batalha; NH Collection Porto Batalha (tourism=hotel) is 11.4 m from the statue; start 282 m
#   013 hard   osm:node/3646336751 (tree, Acer): genus=Acer; along Rua do Bonjardim (osm:way/699787846, gap 4.4 m); the five genus=Acer trees on the map stand in one row along Rua do Bonjardim (y 832, 838, 843, 848, 856): the target is the third from either end; gaps to Caixa Geral de Depósitos 11.5, 7.8, 7.4 (target), 9.8, 16.8 m; start 452 m
#   014 hard   osm:way/482327696 (park, playground): area 105 m2; inside Jardim Paulo Vallada (osm:way/35731231, gap 0.0 m); three playgrounds inside Jardim Paulo Vallada: 155, 105 (target), 74 m2; gaps to Minicampo do Bonfim 42.9, 33.4 (target), 66.9 m; start 472 m
#   015 hard   osm:way/665046420 (building, apartments): area 887 m2; levels 10; near Rua António Correia Carvalho (osm:way/99016694, gap 30.8 m); six buildings with building:levels 10 on the map, all in one Gaia cluster (485, 551, 595, 736, 796, 887 m2): the target is the biggest; 900 m2 vs 887 m2; start 211 m
#   016 hard   osm:way/488490698 (swimming_pool, swimming_pool): area 45 m2; near Alameda da Serra do Pilar (osm:way/98754617, gap 15.6 m); Gaia side (south of the river); the map's other pools are 65, 141 and 198 m2 and none is near Alameda da Serra do Pilar; start 289 m
#   017 hard   osm:way/701396866 (plaza, square): area 1863 m2; next_to Convento de Corpus Christi (osm:way/701396870, gap 0.0 m); Largo Aljubarrota touches the Convento de Corpus Christi (gap 0.0 m); 1,900 m2 vs 1863 m2; a numbered note; start 324 m
#   018 hard   osm:way/395125611 (place_of_worship, christian): area 640 m2; across_from Porto - São Bento (osm:way/331655260, gap 26.7 m); near Praça de Almeida Garrett (osm:way/448850568, gap 2.4 m); near Rua de Sá da Bandeira (osm:way/715176796, gap 11.5 m); Igreja de Santo António dos Congregados (unnamed in the text); São Bento station (osm:way/331655260) 26.7 m away; the line between the church's and the station's centroids crosses Rua de Sá da Bandeira (osm:way/715176796) and Rua da Madeira; 600 m2 vs 640 m2; start 298 m
#   019 hard   osm:node/2247078357 (poi, memorial): historic=memorial; inside Jardim de João Chagas (osm:way/215304932, gap 0.0 m); near Rapto de Ganimedes (osm:node/2247078310, gap 35.3 m); four historic=memorial nodes inside Jardim de João Chagas: gaps to Rapto de Ganimedes: António Nobre 35.3 (target), A Flora 44.4, Treze a Rir uns dos Outros 107.9 m; start 190 m
# Map data (c) OpenStreetMap contributors, ODbL.
name: porto-unseen-v8
episodes:
  - episodes/porto_centre-unseen-v8.json
arms: [control]
budgets: [200]
workers: 1
executor: local
mission:
  flow: {seed: 0}
  agents: {backend: heuristic}
  contract: {action_budget: 200}
  perception: {scene_extent: reach}
