# The seventh unseen check set on monaco: 15 hand-written missions (5 easy / 5 medium / 5 hard),
# the round's START-OF-ROUND generality check (issue 11), measured once by the lead at the round's
# starting code. Written BLIND to the grounding and reading rules (the writer opened nothing under
# worlds_flow/agents, tests/agents or prompts, read no git log of reading or grounding fixes, and
# ran no mission, bench run, interpret or ground call). Openings differ from every earlier set on
# every map (no first three words shared); no target of any earlier set is reused. Annotators'
# habits, mostly ones earlier sets have few of: French names and generics as the map holds them
# (001 'Place des Bougainvilliers', 002 'Chapelle des Pénitents', 003 'jardin des enfants' in lower
# case, 011 'Fontaine Japonaise', 012 'Table d'orientation', 013 'Chapelle Sainte-Dévote'); terse
# lower-case labels (000 'plage larvotto, the beach by ...', 003 'playground, jardin des enfants,
# off ...', 006, 009); a question (001 'Where's Place des Bougainvilliers?'); two sentences (001);
# distances in yards and feet (002 'about 50 yards from the Mairie de Monaco', 012 'about 200 feet
# off Avenue des Anciens Combattants ...'); 'a couple of' as a count (006 'a couple of tennis
# courts right alongside it'); 'tucked behind X' (005 Le Simona), the target named last (005 '...:
# the mini golf'); a negation (010 'Not the tennis courts but the beach volleyball pitch beside
# them'); an either-or hedge (007 'the park or garden just by the Musée Océanographique'); 'the
# smaller of the two' (004 Château Périgord blocks, 009 ponds by the Jardin Japonais); 'a stone's
# throw from' (014); 'at the corner of A and B' (013); a containment named from inside (011 'with
# the Fontaine Japonaise in it'); a name with a number (004 'Château Périgord 2'); sizes in m2
# (006 'roughly 7,800 m2', 011 'roughly 2,300 m2') and hectares (007 'about half a hectare', 008
# 'about a hectare'); anchors known by class only (006 tennis courts, 010 the tennis courts, 014
# the mini golf); targets known by class only (005-011, 013, 014). No storey counts: no building
# within 1.5 km of the centre carries building:levels. No direction from the start. Map-only cues: names;
# relations (inside, near, next to, along, at the corner of, contains); sizes; no colours or
# appearance. Fourteen targets are not of class building: a beach (000), two plazas (001, 013), a
# chapel node (002, place_of_worship), two playgrounds (003, 014), a mini golf (005), a football
# pitch (006), a garden (007), a cemetery (008), a pond (009), a beach volleyball pitch (010), a
# park (011) and a viewpoint (012); one is a building (004). target_xy is
# worlds_flow.geo.commitment_point(footprint) (WorldObject.scoring_point), where CityNav measures
# success; starts are 279-451 m from the target, each on the centroid of a building (over land, a
# building within 120 m and a mapped object within 30 m), at 50 m AGL. Every stated fact is
# checked on the map with a uniqueness check against look-alikes:
#   worlds bench check-missions configs/bench/episodes/monaco-unseen-v7.json   (15/15)
# and each relation / size / count / superlative by hand over the SWS (gaps are footprint-to-
# footprint metres; a street's gap is to its nearest segment of that name; each line is also the
# mission's meta.verified):
#   000 easy   osm:relation/2254506 (landuse, beach): area 10863 m2; name Plage Larvotto; the Larvotto quarter (osm:node/4011359439, place=suburb) is 33 m from the beach; start 398 m
#   001 easy   osm:way/335740502 (plaza, pedestrian): area 2442 m2; name Place des Bougainvilliers; near Rue des Agaves (osm:way/121378297, gap 0.0 m); start 281 m
#   002 easy   osm:node/918118132 (place_of_worship, christian): name Chapelle des Pénitents; near Rue Basse (osm:way/167625736, gap 6.3 m); near Mairie de Monaco (osm:node/280487439, gap 47.5 m); 50 yards = 46 m vs 47.5 m to the Mairie; start 313 m
#   003 easy   osm:node/1864130268 (park, playground): name Jardin Des Enfants; near Avenue de l'Annonciade (osm:way/4230113, gap 14.8 m); start 451 m
#   004 easy   osm:way/94452868 (building, yes): area 1289 m2; name Château Périgord 2; along Lacets Saint-Léon (osm:way/176333304, gap 3.9 m); the two buildings named Château Périgord: 1 (osm:way/93732626) 2288 m2, 2 1288 m2 (the smaller); 27 m apart; start 443 m
#   005 medium osm:way/177231419 (landuse, miniature_golf): area 1804 m2; inside Parc Princesse Antoinette (osm:way/221351810, gap 0.0 m); near Le Simona (osm:way/374756333, gap 4.9 m); the mini golf touches Le Simona's footprint side (4.9 m) across the park from the boulevard ('tucked behind'); start 339 m
#   006 medium osm:way/165517355 (pitch, soccer): area 7811 m2; near pitch tennis (osm:way/165517362, gap 11.0 m); 8 tennis pitches within 80 m, two of them within 12 m (11.0, 11.7 m; the next 32.4 m): 'a couple right alongside'; 7,800 m2 vs 7811 m2; start 343 m
#   007 medium osm:way/88875707 (park, garden): area 5315 m2; near Musée Océanographique (osm:way/23715051, gap 9.3 m); half a hectare = 5000 m2 vs 5314 m2; the 'park or garden' hedge: it is leisure=garden; start 279 m
#   008 medium osm:way/158338115 (landuse, cemetery): area 10270 m2; along Avenue des Anciens Combattants de l'Afrique du Nord (osm:way/119508734, gap 6.5 m); about a hectare = 10000 m2 vs 10269 m2; start 411 m
#   009 medium osm:way/156242256 (water, water): area 409 m2; near Jardin Japonais (osm:way/157719658, gap 4.4 m); two natural=water ponds near the Jardin Japonais: osm:way/156242244 (719 m2, inside it) and the target (408 m2, 4.4 m off): the smaller; start 279 m
#   010 hard   osm:way/176708498 (pitch, beachvolleyball): area 378 m2; near pitch tennis (osm:way/176706623, gap 33.6 m); near Tennis Club Cap d'Ail Marquet (osm:node/1871830081, gap 40.2 m); the two tennis pitches nearest (osm:way/176706622, osm:way/176706623) are 32.5 / 33.6 m off; the target is the only beach volleyball pitch within 2.5 km; start 350 m
#   011 hard   osm:way/156251977 (park, park): area 2315 m2; contains Fontaine Japonaise (osm:way/161733904, gap 0.0 m); near Rond-Point du Portier (osm:way/353889275, gap 3.7 m); roughly 2,300 m2 vs 2315 m2; the Fontaine Japonaise lies within the park; start 384 m
#   012 hard   osm:node/3022809799 (poi, viewpoint): name Table d'orientation; near Avenue des Anciens Combattants de l'Afrique du Nord (osm:way/119508734, gap 61.6 m); 200 feet = 61 m vs 61.6 m; inside Beausoleil (osm:relation/2500831 contains it); start 363 m
#   013 hard   osm:way/25082701 (plaza, pedestrian): area 998 m2; next_to Chapelle Sainte-Dévote (osm:way/94399398, gap 1.9 m); at_corner_of Boulevard du Larvotto (osm:way/166643409, gap 0.0 m); at_corner_of Avenue d'Ostende (osm:way/4227272, gap 5.8 m); the square touches Boulevard du Larvotto (0.0 m) and lies 5.8 m from Avenue d'Ostende at their corner; 1.9 m from the chapel; start 325 m
#   014 hard   osm:node/1696644183 (park, playground): inside Parc Princesse Antoinette (osm:way/221351810, gap 0.0 m); near landuse miniature_golf (osm:way/177231419, gap 16.4 m); near Boulevard de Belgique (osm:way/166399487, gap 21.7 m); 16.4 m from the mini golf ('a stone's throw'), 21.7 m from Boulevard de Belgique; start 293 m
# Map data (c) OpenStreetMap contributors, ODbL.
name: monaco-unseen-v7
episodes:
  - episodes/monaco-unseen-v7.json
arms: [control]
budgets: [200]
workers: 1
executor: local
mission:
  flow: {seed: 0}
  agents: {backend: heuristic}
  contract: {action_budget: 200}
  perception: {scene_extent: reach}
