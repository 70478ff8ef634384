# The fifth unseen check set on munich_altstadt: 15 hand-written missions (5 easy / 5 medium / 5 hard),
# written blind to the reading/grounding rules and measured once by the lead. Annotators' habits:
# terse (000, 003, 006, 008, 009, 011); chatty (001, 004, 007); directions from a street (002, 005,
# 012); sizes in m2 (002, 006, 007, 009, 011, 012, 013, 014); storey counts (004, 013, 014);
# counting (014: the one single-storey building of four inside Schäfflerhof); superlative (010:
# biggest park). Map-only cues: names; relations - near, next to, between (007, 009),
# north of, east of, inside -; tags (amenity=fountain, parking type); no colours.
# Twelve targets are not buildings (3 fountains, 2 car parks, 3 parks, 1 lawn, and 3 churches
# mapped as place_of_worship); three are buildings (004, 013, 014). Every stated relation passes
# agents.geometry.check_relation and every set of facts singles out its target
# (`worlds bench check-missions`); the numbers per mission (gaps, areas, how many objects still
# meet the facts when one fact is dropped, start distance):
#   000 (easy, osm:node/599314051): target water (fountain) "Wolfsbrunnen"; area 0 m2; near
#     Platzl: gap 17 m; 40 water objects within 2.5 km; only the target meets every fact; without
#     tag: 1; without name: 1; without relation/near: 1; start 180 m away
#   001 (easy, osm:node/599314016): target water (fountain) "Merkurbrunnen"; area 0 m2; near Tal:
#     gap 12 m; 40 water objects within 2.5 km; only the target meets every fact; without tag: 1;
#     without name: 2; without relation/near: 1; start 227 m away
#   002 (easy, osm:way/91268639): target place_of_worship (christian) "Dreifaltigkeitskirche";
#     area 413 m2; near Pacellistraße: gap 8 m; 20 place_of_worship objects within 2.5 km; only
#     the target meets every fact; without name: 1; without relation/near: 1; without area: 1;
#     start 274 m away
#   003 (easy, osm:node/2621895235): target parking (multi-storey) "Salvatorgarage"; area 0 m2;
#     near Salvatorplatz: gap 29 m; 43 parking objects within 2.5 km; only the target meets every
#     fact; without name: 1; without tag: 1; without relation/near: 1; start 321 m away
#   004 (easy, osm:way/233918201): target building (yes) "Ruffinihaus"; area 534 m2; next_to
#     Rindermarkt: gap 0 m; 2060 building objects within 2.5 km; only the target meets every
#     fact; without name: 1; without levels: 1; without relation/next_to: 1; start 368 m away
#   005 (medium, osm:node/618560290): target water (fountain) "Brunnenbuberl"; area 0 m2; next_to
#     Karstadt Sports: gap 3 m; near Neuhauser Straße: gap 0 m; near Karlstor: gap 19 m; 40 water
#     objects within 2.5 km; only the target meets every fact; without tag: 1; without
#     relation/next_to: 2; without relation/near: 1; without relation/near: 1; start 415 m away
#   006 (medium, osm:way/17952713): target park (park); area 3517 m2; near Fortunabrunnen: gap 8
#     m; near Isartor: gap 51 m; 55 park objects within 2.5 km; only the target meets every fact;
#     without area: 1; without relation/near: 1; without relation/near: 1; start 462 m away
#   007 (medium, osm:way/37681988): target park (park); area 3476 m2; next_to Münchner
#     Marionettentheater: gap 0 m; next_to St. Willibrord: gap 0 m; between Münchner
#     Marionettentheater: gap 0 m; between St. Willibrord: gap 0 m; 55 park objects within 2.5
#     km; only the target meets every fact; without area: 1; without relation/next_to: 1; without
#     relation/next_to: 1; without relation/between: 1; start 219 m away
#   008 (medium, osm:way/244578318): target parking (surface); area 333 m2; next_to Deutsches
#     Patent- und Markenamt: gap 3 m; near Erhardtstraße: gap 7 m; 43 parking objects within 2.5
#     km; only the target meets every fact; without tag: 1; without relation/next_to: 2; without
#     relation/near: 1; start 266 m away
#   009 (medium, osm:way/131564582): target grass (grass); area 1180 m2; near Justizgebäude
#     Maxburgstraße, Nachlassgericht: gap 6 m; near Justizgebäude Pacellistraße: gap 6 m; between
#     Justizgebäude Maxburgstraße, Nachlassgericht: gap 6 m; between Justizgebäude Pacellistraße:
#     gap 6 m; 46 grass objects within 2.5 km; only the target meets every fact; without area: 1;
#     without relation/near: 1; without relation/near: 1; without relation/between: 1; start 313
#     m away
#   010 (hard, osm:way/144309429): target park (park); area 3410 m2; near Hochschule für
#     angewandte Wissenschaften München, Campus Karlstraße: gap 13 m; near Ottostraße: gap 2 m;
#     55 park objects within 2.5 km; only the target meets every fact; without relation/near: 1;
#     without relation/near: 1; without superlative: 1; start 360 m away
#   011 (hard, osm:way/53157733): target place_of_worship (christian) "Herzogspitalkirche"; area
#     297 m2; north_of Kinderkrippe: gap 20 m; near Kinderkrippe: gap 20 m; near
#     Herzogspitalstraße: gap 26 m; 20 place_of_worship objects within 2.5 km; only the target
#     meets every fact; without area: 1; without relation/north_of: 1; without relation/near: 1;
#     without relation/near: 1; start 407 m away
#   012 (hard, osm:way/108338025): target place_of_worship (christian) "Klosterkirche Herz Jesu";
#     area 303 m2; east_of Grundschule am Gärtnerplatz: gap 32 m; near Grundschule am
#     Gärtnerplatz: gap 32 m; near Buttermelcherstraße: gap 12 m; 20 place_of_worship objects
#     within 2.5 km; only the target meets every fact; without area: 1; without relation/east_of:
#     1; without relation/near: 1; without relation/near: 1; start 454 m away
#   013 (hard, osm:way/85765730): target building (retail); area 1948 m2; next_to
#     Kaufingerstraße: gap 0 m; next_to Kaufingertor: gap 0 m; 2060 building objects within 2.5
#     km; only the target meets every fact; without levels: 1; without area: 1; without
#     relation/next_to: 1; without relation/next_to: 2; start 211 m away
#   014 (hard, osm:way/242367325): target building (yes); area 322 m2; inside Schäfflerhof: gap 0
#     m; 2060 building objects within 2.5 km; only the target meets every fact; without levels:
#     4; without area: 1; without relation/inside: 4; start 258 m away
name: munich-unseen-v5
episodes:
  - episodes/munich_altstadt-unseen-v5.json
arms: [control]
budgets: [200]
workers: 1
executor: local
mission:
  flow: {seed: 0}
  agents: {backend: heuristic}
  contract: {action_budget: 200}
  perception: {scene_extent: reach}
