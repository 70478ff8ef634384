# The eighth unseen check set on monaco: 15 hand-written missions (5 easy / 5 medium / 5 hard), a
# generality check of issue 11, measured once by the lead after it was written. Written BLIND to the
# grounding and reading rules (the writer opened nothing under worlds_flow/agents, tests/agents or
# prompts, read no git log of reading or grounding fixes, and ran no mission, bench run, interpret
# or ground call). Openings differ from every earlier set on every map (no first three words
# shared); no target of any earlier set is reused. Annotators' habits: French map names with
# English glosses beside them (002 'le jardin animalier (the animal garden)', 003 'Jardin des
# Oliviers, the olive garden', 014 'Carrières romaines, the Roman quarries monument'); terse
# lower-case labels (002, 004 'square étienne gostaldi on avenue du 3 septembre', 010 'pocket park,
# ~380 m2, Place de la Source'); a question (009 'Is La Turbie's cemetery the one of roughly 2,800
# m2 ...?'); a hedge (014 'I think it's called'); two sentences (001, 013); a correction in a
# second sentence (013 'the 70 m2 one. No wait, it's the tiny one right on the
# promenade ..., about 40 m2'); 'just up from X' read as nearness only (009); the target named last after a
# place (003 'In Cap d'Ail, near the Stade Municipal: Jardin des Oliviers', 005 '...: the pond');
# a pick by distance (006 'the one nearest the Parking des Boulingrins'); 'alongside X' (008);
# a relative size (008 'about a third of its size', 007 'next to a much bigger one'); two
# anchors at once (011 'Close to both the Musée Océanographique and the Lycée Albert 1er'); sizes in m2 (005, 007, 009, 010, 011, 012, 013); anchors known by class only (007
# the bigger football pitch, 008 the big tennis court); targets known by class only (000, 001,
# 005-013). No storey counts and no metre-with-direction cues (not verified in time). Map-only
# cues; no colours or appearance. No target is of class building: plazas (000, 001, 011), a zoo
# (002), named place nodes (003, 004), ponds (005, 006), pitches (007, 008), a cemetery (009), a
# park (010), a chapel (012, place_of_worship), a playground (013) and a monument (014).
# target_xy is worlds_flow.geo.commitment_point(footprint) (WorldObject.scoring_point); starts are
# 323-336 m from the target, each on the centroid of a building with a non-building mapped object
# within 30 m, at 50 m AGL. Every stated fact is checked on the map with a uniqueness check:
#   worlds bench check-missions configs/bench/episodes/monaco-unseen-v8.json   (15/15)
# and each relation / size / pick by hand over the SWS (footprint-to-footprint gaps; each line is
# also the mission's meta.verified):
#   000 easy   osm:way/334846658: the square touches the Église des Carmes and Boulevard d'Italie; area 255 m2; next_to Église des Carmes (osm:way/334846659, gap 0.0 m); near Boulevard d'Italie (osm:way/176334442, gap 0.0 m); start 330 m
#   001 easy   osm:way/78149828: the plaza (layer 2) is 3.2 m from the Centre de Rencontre International and 6.0 m from Boulevard du Larvotto; area 508 m2; near Centre de Rencontre International (osm:way/176722820, gap 3.2 m); near Boulevard du Larvotto (osm:way/92627403, gap 6.0 m); start 323 m
#   002 easy   osm:node/1661259269: poi zoo, the only object of that name; name Le Jardin Animalier; start 331 m
#   003 easy   osm:node/2626887618: In Cap d'Ail read as nearness: the Port de Cap d'Ail marina (osm:way/4225027) is 86.9 m off; the only object of that name; name Jardin des Oliviers; near Stade Municipal (osm:way/120635103, gap 36.3 m); start 330 m
#   004 easy   osm:node/2626887629: name Square Étienne Gostaldi; near Avenue du 3 Septembre (osm:way/91917704, gap 10.5 m); start 329 m
#   005 medium osm:way/156248749: the other ponds by the Jardins de la Petite Afrique: osm:way/177232629 (30 m2, 46 m off), osm:way/156248740 (109 m2), osm:way/156248743 (131 m2), osm:way/156248747 (105 m2): only the target is 150-240 m2 and 12 m from the Poste des Spélugues; area 191 m2; near Jardins de la Petite Afrique (osm:way/157719659, gap 0.0 m); near Poste des Spélugues (osm:node/1876665266, gap 12.2 m); start 330 m
#   006 medium osm:way/156248740: ponds near Allées des Boulingrins: the target (109 m2) is 29.0 m from the Parking des Boulingrins node, osm:way/156248743 (131 m2) 39.9 m, osm:way/156248747 (105 m2) 43.2 m: the nearest; area 109 m2; near Allées des Boulingrins (osm:way/157719698, gap 11.8 m); superlative distance min Parking des Boulingrins (osm:node/1876870084, gap 29.0 m); start 330 m
#   007 medium osm:way/292434836: the bigger football pitch osm:way/292434868 is 7301 m2 (five times the target's 1455 m2); 1,500 m2 vs 1455 m2; area 1455 m2; near pitch soccer (osm:way/292434868, gap 38.9 m); start 330 m
#   008 medium osm:way/200959706: the tennis court osm:way/200959697 is 3195 m2, the target 1170 m2 = 0.37 of it ('about a third'); leisure=pitch with no sport; area 1170 m2; next_to pitch tennis (osm:way/200959697, gap 0.0 m); start 327 m
#   009 medium osm:way/125643672: 2,800 m2 vs 2814 m2; the cemetery lies 32.7 m from the Trophée d'Auguste ('just up from' read as nearness only); area 2814 m2; near Trophée d'Auguste (osm:way/244965539, gap 32.7 m); start 330 m
#   010 hard   osm:way/93732622: ~380 m2 vs 378 m2; area 378 m2; near Place de la Source (osm:way/294081873, gap 19.5 m); start 330 m
#   011 hard   osm:way/158007922: 800 m2 vs 806 m2; near both: 23.0 m from the museum, 29.9 m from the Lycée (not between them: 95 m off the line of their centroids, so no 'between' is said); the neighbouring plaza osm:way/158007906 is 1805 m2; area 806 m2; near Musée Océanographique (osm:way/23715051, gap 23.0 m); near Lycée Albert 1er (osm:relation/1484190, gap 29.9 m); start 336 m
#   012 hard   osm:way/143230360: about 100 m2 vs 106 m2; 8.3 m from the La Turbie village node; area 106 m2; near Rue Incalat (osm:way/152956846, gap 10.2 m); start 332 m
#   013 hard   osm:way/331652821: the other playground within 400 m, osm:way/398400833 (72 m2), is 111.5 m from Promenade Honoré II ('the 70 m2 one' corrected away); the target 39 m2 lies on the promenade; area 39 m2; near Promenade Honoré II (osm:way/331652511, gap 0.0 m); near Boulevard Charles III (osm:way/200998964, gap 1.0 m); start 330 m
#   014 hard   osm:node/3066525779: historic=monument, the only object of that name; name Carrières romaines; start 331 m
# Map data (c) OpenStreetMap contributors, ODbL.
name: monaco-unseen-v8
episodes:
  - episodes/monaco-unseen-v8.json
arms: [control]
budgets: [200]
workers: 1
executor: local
mission:
  flow: {seed: 0}
  agents: {backend: heuristic}
  contract: {action_budget: 200}
  perception: {scene_extent: reach}
