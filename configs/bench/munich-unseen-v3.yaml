# The third unseen check set on munich_altstadt: 15 hand-written missions (5 easy / 5 medium /
# 5 hard), written blind to the reading/grounding rules and measured once by the lead. Annotator
# habits: terse (000, 001, 005, 007, 008, 012, 014); chatty (002, 006); directions from a street or
# square (009, 013); sizes in m2 and against a real area (004, 006: a quarter of Sebastiansplatz);
# counting (003: four ponds, 011: two car parks); storey counts (013: 12, 014: 8). Map-only cues:
# names; relations - inside, next to, north of, south of, east of, near -; tags (sport=boules,
# religion, denomination, species, parking=surface class); superlatives (closest to, biggest,
# bigger of two, tallest); no colours. Thirteen targets are not buildings (fountains, a pitch,
# a synagogue, a church, a pond, a park, a lawn, a beer garden, a square, a tree, a playground,
# a car park). Each line: what `worlds bench check-missions` verifies, the class pool within
# 2.5 km, the gaps to the anchors, and how many objects pass every fact:
#   000 (easy) Gärtnerplatzbrunnen: water/fountain: 28 in 2.5 km; inside Gärtnerplatz (gap 0 m); 1 object(s) pass all facts; start 300 m
#   001 (easy) boules pitch in the Hofgarten: pitch: 4 in 2.5 km; sport=boules; inside Hofgarten (gap 0 m); 1 object(s) pass all facts; start 330 m
#   002 (medium) Ohel Jakob synagogue: place_of_worship: 20 in 2.5 km; area 723 m2; religion=jewish; next_to Sankt-Jakobs-Platz (gap 0 m); 1 object(s) pass all facts; start 280 m
#   003 (hard) pond in the Hofgarten nearest Tambosi: water: 40 in 2.5 km; area 48 m2; inside Hofgarten (gap 0 m); min distance to Tambosi Hofgarten of 4 passing the other facts; start 350 m
#   004 (medium) park next to the Residenz, south of the Hofgarten: park: 55 in 2.5 km; area 5082 m2; next_to Residenz (gap 0 m); south_of Hofgarten (gap 12 m); 1 object(s) pass all facts; start 400 m
#   005 (hard) largest lawn north of Karlsplatz: grass: 46 in 2.5 km; area 1463 m2; north_of Karlsplatz (gap 168 m); max area of 9 passing the other facts; start 300 m
#   006 (medium) Pfälzer Residenz Weinstube beer garden: amenity/biergarten: 6 in 2.5 km; area 485 m2; next_to Residenz (gap 0 m); 1 object(s) pass all facts; start 260 m
#   007 (easy) Sebastiansplatz: plaza: 82 in 2.5 km; area 2120 m2; east_of Sankt-Jakobs-Platz (gap 0 m); 1 object(s) pass all facts; start 220 m
#   008 (hard) Salvatorkirche: place_of_worship: 20 in 2.5 km; area 450 m2; denomination=greek_orthodox; north_of Liebfrauendom (gap 310 m); 1 object(s) pass all facts; start 380 m
#   009 (medium) Gleditsia tree near Karlsplatz: tree: 526 in 2.5 km; species=Gleditsia triacanthos; next_to Alter Botanischer Garten (gap 0 m); north_of Karlsplatz (gap 44 m); 1 object(s) pass all facts; start 250 m
#   010 (medium) playground north of Sendlinger-Tor-Platz: park/playground: 4 in 2.5 km; area 317 m2; north_of Sendlinger-Tor-Platz (gap 6 m); near Sendlinger-Tor-Platz (gap 6 m); 1 object(s) pass all facts; start 300 m
#   011 (hard) bigger of two 400-700 m2 surface car parks: parking/surface: 28 in 2.5 km; area 502 m2; max area of 2 passing the other facts; start 420 m
#   012 (easy) Liesl-Karlstadt-Brunnen: water/fountain: 28 in 2.5 km; inside Viktualienmarkt (gap 0 m); 1 object(s) pass all facts; start 310 m
#   013 (hard) Städtisches Hochhaus (12 storeys): building: 2060 in 2.5 km; area 534 m2; next_to Unterer Anger (gap 6 m); north_of Blumenstraße (gap 12 m); max levels of 5 passing the other facts; start 350 m
#   014 (easy) Justizgebäude Pacellistraße: building: 2060 in 2.5 km; area 2139 m2; 8 levels; 1 object(s) pass all facts; start 290 m
name: munich-unseen-v3
episodes:
  - episodes/munich_altstadt-unseen-v3.json
arms: [control]
budgets: [200]
workers: 1
executor: local
mission:
  flow: {seed: 0}
  agents: {backend: heuristic}
  contract: {action_budget: 200}
  perception: {scene_extent: reach}
