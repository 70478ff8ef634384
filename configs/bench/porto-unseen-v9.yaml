# The ninth unseen check set on porto_centre: 15 hand-written missions (5 easy / 5 medium / 5 hard),
# the round's END-OF-ROUND generality check (issue 11), kept unmeasured on its branch until every
# fix of the session has landed, then measured once by the lead. Written BLIND to the grounding
# and reading rules (the writer opened nothing under worlds_flow/agents, its tests, prompts, or the
# git log of reading fixes, and ran no mission, no interpret() and no ground()). Openings differ
# from every earlier set on any map (no first three words shared); no target of any earlier set is
# reused. Annotators' habits, mostly ones earlier sets have few of: Portuguese generics kept or
# half-translated (001 'The igreja de Sao Francisco', 005 'The jardim by Largo de Soares dos Reis',
# 007 "Santa Marinha's igreja paroquial", 000 'the chafariz'); accents dropped (000 'praca', 001
# 'Sao Francisco', 003 'Britanica', 004 'Sao Dionisio', 'Primaria', 009 'Industrias', 010
# 'Teleferico', 011 'Colegio ... Sao Jose', 012 'Sao Bento', 013 'Rua Cha', 014 'Sao Domingos');
# terse, lower case (000, 010); a semicolon list (012); questions (002 '-- do you see it?', 014
# "What's the ...?"); a hedge (007 'I believe'); 'round the back of X' as nearness only (010 the
# Teleférico de Gaia station) and 'right behind X' (012 São Bento station); 'a few steps from'
# (001); 'between A and B' with two buildings (004 the Antigo Asilo da Mendicidade and the Escola
# Primária da Alegria); 'at the corner of A and B' (013 Rua Chã / Rua do Loureiro); 'next door to'
# (014); a popular name beside the map's one (008 'which locals call the Menina Nua' = alt_name);
# a Portuguese name as the tree's kind (009 'Teixo' = yew); sizes in m2 (005, 010, 013 'under 200
# m2', 014), in hectares (012 'about 0.2 hectares'), as '22 by 22 metres' (006) and as a fraction
# of the other candidate (011 'about two thirds the size of the other'); storey counts in words
# (003 'four storeys', 014 'three-storey' / 'six-storey' for the anchor); picks: 'the smaller one'
# of two (011), 'the one nearest X' of two (009); anchors known by their class only (010
# 'the Teleferico de Gaia station', 012 'Sao Bento station', 014 'the six-storey
# Tipografia Progresso', 009 'the Faculdade de Letras garden'); a target by its class only (005,
# 006, 010, 011, 012, 014). No direction from the start. Map-only cues: names; relations
# (contains, near, next to, along, between, inside, at the corner of); tags (parking, sport,
# amenity=fountain, alt_name); storey counts (building:levels); sizes; no colours or appearance.
# Thirteen targets are not of class building: two squares (000, 004), two parks/gardens (002,
# 005), a playground (010), two football pitches (006, 011), two churches (001, 007; mapped with
# building=*), a fountain (008), a tree (009), a car park (012) and a lawn (013); two are
# buildings (003 the Feitoria Britânica, 014 the Palácio das Artes, unnamed in the text).
# target_xy is worlds_flow.geo.commitment_point(footprint) (WorldObject.scoring_point), where
# CityNav measures success; starts are 232-458 m from the target, over land (at a building's
# centroid, so a building within 120 m and a mapped object within 30 m, more than 200 m from the
# Rio Douro), at 50 m AGL. Every stated fact is checked on the map with a uniqueness check against
# look-alikes:
#   worlds bench check-missions configs/bench/episodes/porto_centre-unseen-v9.json   (15/15)
# and each relation / size / count / superlative by hand over the SWS (gaps are footprint-to-
# footprint metres; a street's gap is to its nearest segment of that name; each line is also the
# mission's meta.verified):
#   000 easy   osm:way/221687621 (plaza, pedestrian): area 1719 m2; name Praça dos Poveiros; contains Chafariz dos Poveiros (osm:way/615960603, gap 0.0 m); Chafariz dos Poveiros (osm:way/615960603, water=pond) lies in the square; the only plaza named Praça dos Poveiros; no accent in the text (praca); terse, lower case; start 338 m
#   001 easy   osm:way/210681249 (place_of_worship, christian): area 940 m2; name Igreja de São Francisco; near Igreja dos Terceiros Franciscanos (osm:way/210681233, gap 8.8 m); 'igreja de Sao Francisco' = Igreja de São Francisco, accents dropped; the Igreja dos Terceiros Franciscanos (osm:way/210681233) is 8.8 m off ('a few steps'); start 232 m
#   002 easy   osm:relation/3221551 (park, park): area 577 m2; name Largo do Actor Dias; near Jardim Arnaldo Gama (osm:way/211464813, gap 6.7 m); Jardim Arnaldo Gama (osm:way/211464813, garden) is 6.7 m off; the only park named Largo do Actor Dias; a trailing question; start 332 m
#   003 easy   osm:way/185005666 (building, yes): area 691 m2; name Feitoria Britânica; levels 4; along Rua do Infante Dom Henrique (osm:way/226908041, gap 6.3 m); 'four storeys' = building:levels 4; no accent in the text (Britanica); official_name Feitoria Inglesa; start 237 m
#   004 easy   osm:way/221016061 (plaza, square): area 473 m2; name Largo São Dionísio; between Antigo Asilo da Mendicidade (osm:way/244855982, gap 0.0 m); between Escola Primária da Alegria (osm:way/244856454, gap 7.6 m); between the Antigo Asilo da Mendicidade (osm:way/244855982, gap 0.0 m) and the Escola Primária da Alegria (osm:way/244856454, gap 7.6 m); no accents in the text; start 447 m
#   005 medium osm:way/442860820 (park, garden): area 775 m2; contains Parque Infantil de Soares dos Reis (osm:way/463910588, gap 0.0 m); near Largo de Soares dos Reis (osm:way/298568016, gap 5.4 m); 'the jardim by Largo de Soares dos Reis' = Jardim do Largo de Soares dos Reis (name not stated whole); 800 m2 vs 774 m2; the playground Parque Infantil de Soares dos Reis (osm:way/463910588) lies in it; start 274 m
#   006 medium osm:way/220892131 (pitch, soccer): area 485 m2; inside Escola Primária da Alegria (osm:way/244856454, gap 0.0 m); 22 x 22 m = 484 m2 vs 484 m2; sport=soccer; the only soccer pitch inside the Escola Primária da Alegria; no accent (Primaria); target by its class only; start 346 m
#   007 medium osm:way/241192408 (place_of_worship, christian): area 863 m2; name Igreja Paroquial de Santa Marinha; along Rua do Choupelo (osm:way/98836093, gap 9.8 m); "Santa Marinha's igreja paroquial" = Igreja Paroquial de Santa Marinha, half-translated; a hedge ('I believe'); Gaia side; start 298 m
#   008 medium osm:node/2245786925 (water, fountain): name A Juventude; inside plaza pedestrian (osm:way/215162240, gap 0.0 m); near Avenida dos Aliados (osm:way/743684114, gap 14.6 m); amenity=fountain node; alt_name 'Menina dos Aliados; Menina Nua'; inside the Aliados plaza (osm:way/215162240) 14.6 m from Avenida dos Aliados; start 397 m
#   009 medium osm:node/4722294404 (tree, broadleaved): name Teixo; inside park garden (osm:way/284770883, gap 0.0 m); two trees named Teixo (yew), both inside the garden (osm:way/284770883) by the Faculdade de Letras: pólo de Jornalismo; gaps to the Polo das Indústrias Criativas do UPTEC (osm:way/479063714): 2.5 (target) and 4.0 m; no accents in the text; start 380 m
#   010 hard   osm:way/332760401 (park, playground): area 374 m2; near Cais de Gaia (Teleférico de Gaia) (osm:relation/4675441, gap 0.0 m); 'round the back of' used only as nearness; the playground touches Cais de Gaia (Teleférico de Gaia) (osm:relation/4675441, gap 0.0 m); 370 m2 vs 374 m2; no accent (Teleferico); target by its class only; start 458 m
#   011 hard   osm:way/466452720 (pitch, soccer): area 423 m2; next_to Colégio Internato Oficinas de São José (osm:way/466455976, gap 0.0 m); two soccer pitches touch the Colégio Internato Oficinas de São José (gap 0.0 m each): 422 (target) and 607 m2; ratio 0.70 ('about two thirds'); the smaller; a third pitch (450 m2) is 27 m off and not next to it; target by its class only; start 344 m
#   012 hard   osm:way/266671559 (parking, surface): area 2059 m2; next_to Porto - São Bento (osm:way/331655260, gap 0.5 m); near Rua do Loureiro (osm:way/501277146, gap 4.2 m); a semicolon list; 0.2 hectares = 2000 m2 vs 2058 m2; parking=surface; the station Porto - São Bento (osm:way/331655260) is 0.5 m off; the only other car park within 100 m (osm:way/266671557, 1109 m2) is outside the size; no accent (Sao Bento); start 449 m
#   013 hard   osm:way/289143047 (grass, grass): area 193 m2; name Largo do Cativo; at_corner_of Rua Chã (osm:way/14333733, gap 5.5 m); at_corner_of Rua do Loureiro (osm:way/501277146, gap 4.9 m); at the corner of Rua Chã (osm:way/14333733, gap 5.5 m) and Rua do Loureiro (osm:way/501277146, gap 4.9 m); 'under 200 m2' vs 193 m2; landuse=grass; no accent (Cha); start 311 m
#   014 hard   osm:way/210674824 (building, yes): area 846 m2; levels 3; near Largo de São Domingos (osm:way/211119459, gap 4.7 m); near Tipografia Progresso (osm:way/210735438, gap 5.2 m); a question; 'three-storey' = building:levels 3; 850 m2 vs 845 m2; it is the Palácio das Artes (unnamed in the text); the Tipografia Progresso (osm:way/210735438) has building:levels 6 ('six-storey') and is 5.2 m off; target by its class only; start 270 m
# Map data (c) OpenStreetMap contributors, ODbL.
name: porto-unseen-v9
episodes:
  - episodes/porto_centre-unseen-v9.json
arms: [control]
budgets: [200]
workers: 1
executor: local
mission:
  flow: {seed: 0}
  agents: {backend: heuristic}
  contract: {action_budget: 200}
  perception: {scene_extent: reach}
