# The tenth unseen check set on munich_altstadt: 15 hand-written missions (5 easy / 5 medium / 5 hard),
# the round's END-OF-ROUND generality check (issue 11), kept unmeasured on its branch until the
# round's fixes have landed, then measured once by the lead. Written BLIND to the grounding and
# reading rules (the writer opened nothing under worlds_flow/agents, tests/agents or prompts, nor
# the git log of reading or grounding fixes, and ran no mission, bench run, interpret() or
# ground()). Openings differ from every earlier set on every map (no first three words shared);
# no target of any earlier set is reused. Annotators' habits, mostly ones earlier sets have few
# of: German names with their article ('der Rindermarkt' 000, 'der Spaziergänger' 007) and a
# German preposition left in (001 'am Viktualienmarkt'); English descriptions of German compounds where the map has no name:en (003 'the
# town hall tower' for Turm des Rathauses, 005 'the hunting and fishing museum' for the Deutsches
# Jagd- und Fischereimuseum, 014 "the devil's footprint" for Teufelstritt, 'the cathedral' for
# the Liebfrauendom, building=cathedral) and one where it has (005 'a boar figure', name:en Boar
# for Eber); a list of anchors (001 the market and two named stalls); terse lower case (002, 010);
# a question with a hedge (014 'Where's ...? It's meant to be ...'); a hedge at the end (013 'if
# I remember right'); a chatty two-sentence one (011); a parenthesis (005); street + house number
# as the anchor (008 'Rindermarkt 1', addr:street / addr:housenumber mapped); storeys in words
# (008 'four storeys', 012 'five-storey', 013 'single-storey'); 'not the X, the other' with a
# named look-alike (006 the Kurt-Eisner-Denkmal vs the memorial named Kurt Eisner); 'not the
# small one, the big one' (010); 'between A and B, closer to A' (007); 'the first X you reach
# walking from A towards B' (009, a superlative of distance to Reichenbachplatz, the first of
# four); 'in the corner where A meets B' (012, at_corner_of); 'about half the size of X' (011,
# plus the nearest of two look-alikes to the lawn); sizes in m2 (000, 010 as '15 by 9 metres',
# 011), in hectares (013 '0.28 hectares'); 'across from' (008, as plain nearness); an anchor by
# its class only (011 'the lawn', 014 'the cathedral'); targets known by class only (009, 010,
# 011, 013). No direction from the start. Map-only cues: names (name, name:en), relations
# (inside, contains, near, between, at_corner_of), tags (addr:street, addr:housenumber), storey
# counts (building:levels), sizes; no colours or appearance. Twelve targets are not of class
# building: a square (000), a fountain (001), a church (002, place_of_worship), a viewpoint (003),
# a memorial (004), two attractions (005, 014), a memorial (006), an artwork (007), a park quarter
# (009), a car park (010) and a park (011); three are buildings (008, 012, 013). target_xy is
# worlds_flow.geo.commitment_point(footprint) (WorldObject.scoring_point), where CityNav measures
# success; starts are 214-423 m from the target, at a building's centroid (over land, a building
# within 120 m and a mapped object within 30 m), at 50 m AGL. Every stated fact is checked on the
# map with a uniqueness check against look-alikes:
#   worlds bench check-missions configs/bench/episodes/munich_altstadt-unseen-v10.json   (15/15)
# and each relation / size / count / superlative by hand over the SWS (gaps are footprint-to-
# footprint metres; a street's gap is to its nearest segment of that name; each line is also the
# mission's meta.verified):
#   000 easy   osm:way/4239283 (plaza, pedestrian): name Rindermarkt; area 2344 m2 (fact 2100-2500); contains Rindermarktbrunnen (osm:way/253534587, gap 0.0 m); "der Rindermarkt" = Rindermarkt with its article; 2300 m2 vs 2344 m2; start 423 m
#   001 easy   osm:node/358493164 (water, fountain): name Roider Jackl; inside Viktualienmarkt (osm:relation/7431621, gap 0.0 m); near Kleiner Ochsenbrater (osm:node/648549107, gap 9.7 m); near Münchens kleinste Gaststätte (osm:node/648549109, gap 17.9 m); a list of anchors: a marketplace and two fast_food stalls; start 355 m
#   002 easy   osm:way/463526806 (place_of_worship, christian): name Asamkirche; near Sendlinger Straße (osm:way/463526810, gap 16.8 m); "sendlinger strasse" for Sendlinger Straße; start 403 m
#   003 easy   osm:node/596134014 (poi, viewpoint): name Turm des Rathauses; inside Neues Rathaus (osm:relation/147095, gap 0.0 m); near Marienplatz (osm:relation/7366154, gap 5.6 m); name Turm des Rathauses not said: "the town hall tower" glosses it (no name:en); start 312 m
#   004 easy   osm:way/104394145 (poi, memorial): name Orlando-di-Lasso-Denkmal; inside park park (osm:way/158913021, gap 0.0 m); near Promenadeplatz (osm:way/107904257, gap 12.5 m); the park osm:way/158913021 is 2265 m2 ('small'); start 296 m
#   005 medium osm:node/3961270258 (poi, attraction): name Boar; near Deutsches Jagd- und Fischereimuseum (osm:node/307738674, gap 9.1 m); inside Neuhauser Straße (osm:relation/4775934, gap 0.0 m); name:en=Boar (name Eber); "hunting and fishing museum" glosses Deutsches Jagd- und Fischereimuseum; "on Neuhauser Strasse" = inside the pedestrian area Neuhauser Straße; start 253 m
#   006 medium osm:node/422881164 (poi, memorial): name Kurt Eisner; near Kardinal-Faulhaber-Straße (osm:way/226616362, gap 4.0 m); the look-alike Kurt-Eisner-Denkmal osm:node/2505345199 is 7.8 m from Schmidstraße and 10.9 m from Oberanger (footway), 685 m from the target; its name differs; start 420 m
#   007 medium osm:node/312391020 (poi, artwork): name Sigi Sommer (Der Spaziergänger); between Rosenstraße (osm:way/35829386, gap 4.2 m) and Sendlinger Straße (osm:way/500113475, gap 17.1 m); near Rosenstraße (osm:way/35829386, gap 4.2 m); gap to Rosenstraße 4.2 m vs to the Sendlinger Straße pedestrian area (osm:way/500113475) 17.1 m ('closer to Rosenstraße'); start 297 m
#   008 medium osm:way/80965583 (building, office): addr:street=Rindermarkt; addr:housenumber=1; levels 4; near St. Peter (osm:way/228534603, gap 7.7 m); storeys in words ("four storeys" = building:levels 4); "across from" = near (no street between is claimed); start 381 m
#   009 medium osm:way/370092542 (park, park): inside Gärtnerplatz (osm:way/587936416, gap 0.0 m); area 136 m2 (fact 100-150); superlative distance min to osm:node/2746208; the four quarters inside Gärtnerplatz (osm:way/587936416) of 100-150 m2, by gap to Reichenbachplatz (osm:node/2746208): osm:way/370092542 143.8 m (target), osm:way/370092543 153.4, osm:way/370092541 155.6, osm:way/370092540 178.6 m; the smaller beds inside (18-29 m2) are not quarters; start 377 m
#   010 hard   osm:way/242652783 (parking, surface): near Sattlerstraße (osm:way/4239280, gap 2.6 m); area 137 m2 (fact 115-160); near parking surface (osm:way/242652786, gap 8.1 m); the small one is osm:way/242652786 (80 m2, 8.1 m from the target); 15 x 9 m = 135 m2 vs the target's 137 m2; start 254 m
#   011 hard   osm:way/124911349 (park, park): near Otto von Wittelsbach (Herzog von Bayern) (osm:node/2868429558, gap 7.4 m); area 250 m2 (fact 220-280); near grass grass (osm:way/150797533, gap 5.4 m); superlative distance min to osm:way/150797533; the two parks of 220-280 m2 by the statue: the target (249 m2, 7.4 m from it, 5.4 m from the lawn) and osm:way/124911340 (267 m2, 7.7 m, 28.3 m from the lawn); the lawn osm:way/150797533 is 534 m2 (target/lawn = 0.47, 'roughly half'); start 367 m
#   012 hard   osm:way/242652749 (building, office): name Joseph-Pschorr-Haus; levels 5; at_corner_of Neuhauser Straße (osm:way/269211581, gap 14.8 m) and Eisenmannstraße (osm:way/30737198, gap 3.7 m); "five-storey" = building:levels 5; "Strasse" for Straße; start 300 m
#   013 hard   osm:way/17952124 (building, commercial): levels 1; area 2848 m2 (fact 2600-3100); near Blumenstraße (osm:way/144061668, gap 7.2 m); contains Eataly (osm:node/3869464080, gap 0.0 m); 0.28 ha = 2800 m2 vs the target's area; the target's name Schrannenhalle is not said; start 405 m
#   014 hard   osm:node/703226376 (poi, attraction): name Teufelstritt; inside Liebfrauendom (osm:way/225698612, gap 0.0 m); name Teufelstritt not said: "the devil's footprint" glosses it (no name:en); a question and a hedge ("meant to be"); start 214 m
# Map data (c) OpenStreetMap contributors, ODbL.
name: munich-unseen-v10
episodes:
  - episodes/munich_altstadt-unseen-v10.json
arms: [control]
budgets: [200]
workers: 1
executor: local
mission:
  flow: {seed: 0}
  agents: {backend: heuristic}
  contract: {action_budget: 200}
  perception: {scene_extent: reach}
