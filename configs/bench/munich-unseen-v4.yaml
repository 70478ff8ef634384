# munich-unseen-v4: 15 BLIND hand-written missions on munich_altstadt (5 easy, 5 medium, 5 hard),
# written without reading the reading/grounding rules; facts checked by
# `worlds bench check-missions configs/bench/episodes/munich_altstadt-unseen-v4.json` (15/15).
# Map data (c) OpenStreetMap contributors, ODbL. One verification line per mission:
#  000 easy   osm:node/201633475: water (fountain) "Richard-Strauss-Brunnen", area 0 m2; unique among water within 2.5 km; start 220 m
#  001 easy   osm:way/3812120: plaza (pedestrian) "Wittelsbacherplatz", area 2944 m2; unique among plaza within 2.5 km; start 300 m
#  002 easy   osm:way/55802676: place_of_worship (christian) "St. Jakob am Anger", area 1176 m2; unique among place_of_worship within 2.5 km; start 260 m
#  003 easy   osm:relation/1951581: plaza (pedestrian) "Sendlinger-Tor-Platz", area 5040 m2; unique among plaza within 2.5 km; start 350 m
#  004 easy   osm:node/1004568474: parking (multi-storey) "Parkhaus Oberanger", area 0 m2; unique among parking within 2.5 km; start 200 m
#  005 medium osm:way/55841484: park (park), area 3585 m2; near Sendlinger-Tor-Platz: gap 5 m; unique among park within 2.5 km; start 280 m; the only park of 3000-4000 m2 near Sendlinger-Tor-Platz
#  006 medium osm:node/18292180: parking (underground) "Operngarage", area 0 m2; near Max-Joseph-Platz: gap 14 m; unique among parking within 2.5 km; start 240 m; the only underground parking near Max-Joseph-Platz
#  007 medium osm:way/362387487: place_of_worship (christian) "Heilig Geist", area 1239 m2; north_of Viktualienmarkt: gap 15 m; near Viktualienmarkt: gap 15 m; east_of St. Peter: gap 36 m; unique among place_of_worship within 2.5 km; start 320 m; St. Peter is also north of and near the Viktualienmarkt; east_of St. Peter rules it out
#  008 medium osm:node/1368309481: water (fountain) "Fortunabrunnen", area 0 m2; within osm:way/17952713: gap 8 m; unique among water within 2.5 km; start 300 m; anchor park osm:way/17952713 area 3517 m2
#  009 medium osm:way/83892492: place_of_worship (christian) "Damenstiftskirche St. Anna", area 480 m2; south_of Neuhauser Straße: gap 100 m; unique among place_of_worship within 2.5 km; start 300 m; name unique; south of the Neuhauser Strasse pedestrian zone
#  010 hard   osm:way/144309427: park (park), area 3998 m2; near Nornenbrunnen: gap 0 m; area max over 1 candidates; unique among park within 2.5 km; start 400 m; the only park of 3500-4500 m2 near Nornenbrunnen; Max-Joseph-Platz is 3449 m2, the park 3998 m2
#  011 hard   osm:way/346311421: school (university) "Hochschule München Campus Karlstraße", area 1120 m2; unique among school within 2.5 km; start 300 m; levels 5; the only 5-storey building of that name (Gebaeude F, 5 storeys, has another name)
#  012 hard   osm:way/242652786: parking (surface), area 81 m2; closest to Liebfrauendom of 28 candidates: 147.8 m, runner-up 154.8 m; unique among parking within 2.5 km; start 260 m
#  013 hard   osm:node/603690548: water (fountain) "Weiss Ferdl", area 0 m2; between Honigbrunnen: gap 38 m; between Kartoffelbrunnen: gap 57 m; within Viktualienmarkt: gap 0 m; closest to Honigbrunnen of 2 candidates: 38.0 m, runner-up 50.7 m; unique among water within 2.5 km; start 330 m; 8 fountains lie inside the Viktualienmarkt relation/7431621 (Liesl-Karlstadt, Roider Jackl, Elise Aulinger, Karl Valentin, Ida-Schumacher, Kartoffel, Honig, Weiss Ferdl); Liesl-Karlstadt-Brunnen is also between them, 50.7 m from Honigbrunnen vs 38.0 m
#  014 hard   osm:node/2905021518: tree (broadleaved), area 0 m2; closest to Max-Joseph-Platz of 526 candidates: 71.5 m, runner-up 137.1 m; unique among tree within 2.5 km; start 200 m
name: munich-unseen-v4
episodes:
  - episodes/munich_altstadt-unseen-v4.json
arms: [control]
budgets: [200]
workers: 1
executor: local
mission:
  flow: {seed: 0}
  agents: {backend: heuristic}
  contract: {action_budget: 200}
  perception: {scene_extent: reach}
