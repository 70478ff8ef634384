# The ninth unseen check set on munich_altstadt: 15 hand-written missions (5 easy / 5 medium / 5 hard),
# the round's START-OF-ROUND generality check (issue 11), measured once by the lead at the round's
# starting code. Written BLIND to the grounding and reading rules (the writer opened nothing under
# worlds_flow/agents, tests/agents or prompts, nor the git log of reading or grounding fixes, and
# ran no mission, bench run, interpret() or ground()). Openings differ from every earlier set on
# every map (no first three words shared); no target of any earlier set is reused. Annotators'
# habits, mostly ones earlier sets have few of: German names written three ways -- as on the map
# with umlaut / ß (010 'Grundschule am Gärtnerplatz'), ASCII transliterations 'ue' / 'ae' / 'oe' /
# 'ss' (005 'Alte Muenze', 006 'Die Weisse Rose', 007 'Ettstrasse', 009 'Brienner Strasse', 010
# 'Gaertnerplatz', 013 'Aufhaeuser', 'Loewengrube', 'Schaefflerstrasse', 014 'Orlandostrasse'), the
# map's name:de with the umlaut dropped (014 'Hofbrauhaus') and English glosses where the map has
# name:en (004 'Toy Museum', 014 'Hofbräuhaus am Platzl') or by a translation of the name (009 'The
# Bengali prayer room' for Bangalischer Gebetsraum); German generics left in (002 'The Brunnen on
# Maximiliansplatz', 008 'the Hof right by the Grottenhof', 012 'the Hof behind the
# Franziskanerkloster'); compound names hyphenated (001 'Karls-Platz', 003 'Allerheiligen-
# Hofkirche'); 'diagonally opposite X' (005, as plain nearness); 'in the shadow of X' (007, as plain
# adjacency); an instruction that names the street the target is on and the one it backs onto
# (013 'on Loewengrube and backing onto Schaefflerstrasse'; 014 likewise Platzl / Orlandostrasse);
# storeys in words (013 'five floors', 014 'four floors'); a long chatty instruction with a
# digression (012, the niece); terse lower case (000, 011); a question (002); a hedge (014 'I
# think', 007 'maybe'); a parenthesis (004); a count (010 'twelve Robinia trees'); superlatives
# (010 the one closest to the Grundschule, 011 the biggest of the car parks off Unterer Anger);
# an anchor known by its class only (011 'car parks', 012 'a tiny playground'); a target by its
# class only (007, 010, 011, 012); sizes in hectares (001 a quarter hectare), in m2 (003, 008,
# 012, 014 'square metres') and as 'N by M metres' (007 20 by 20, 011 15 by 10); a street number
# (009 'Brienner Strasse 10'); a tag (010 species=Robinia pseudoacacia). Not used this time: 'the
# Nth building from the corner of X and Y' and 'about half the size of X'. No direction from the
# start. Map-only cues: names; relations (inside, near, next to, along); tags (addr:street,
# addr:housenumber, species); storey counts (building:levels); sizes; no colours or appearance.
# Thirteen targets are not of class building: two fountains (000, 002), a square (001), two places
# of worship (003 church, mapped building:part; 009 Muslim prayer room), a museum (004), two
# memorials (005, 006), a park (007), a Residenz courtyard (008), a tree (010), a car park (011)
# and a playground (012); two are buildings (013, 014). target_xy is
# worlds_flow.geo.commitment_point(footprint) (WorldObject.scoring_point), where CityNav measures
# success; starts are 223-437 m from the target, over land (a building within 120 m and a mapped
# object within 30 m), at 50 m AGL. Every stated fact is checked on the map with a uniqueness
# check against look-alikes:
#   worlds bench check-missions configs/bench/episodes/munich_altstadt-unseen-v9.json   (15/15)
# and each relation / size / count / superlative by hand over the SWS (gaps are footprint-to-
# footprint metres; a street's gap is to its nearest segment of that name; each line is also the
# mission's meta.verified):
#   000 easy   osm:node/603690547 (water, fountain): name Honigbrunnen; inside Viktualienmarkt (osm:relation/7431621, gap 0.0 m); start 407 m
#   001 easy   osm:relation/147144 (plaza, pedestrian): area 2586 m2; name Karlsplatz; a quarter hectare = 2500 m2 vs 2586 m2; "Karls-Platz" for Karlsplatz; start 411 m
#   002 easy   osm:node/699694753 (water, fountain): name Nornenbrunnen; near Maximiliansplatz (osm:way/241324115, gap 13.8 m); start 336 m
#   003 easy   osm:way/388187792 (place_of_worship, christian): area 931 m2; name Allerheiligen Hofkirche; inside Residenz (osm:relation/7456359, gap 0.0 m); "Allerheiligen-Hofkirche" for Allerheiligen Hofkirche; start 339 m
#   004 easy   osm:node/60013074 (poi, museum): name Toy Museum; near Marienplatz (osm:relation/7366154, gap 3.4 m); name:en=Toy Museum; start 321 m
#   005 medium osm:node/599314023 (poi, memorial): name Kaiser Ludwig der Bayer; near Alter Hof (osm:way/148121797, gap 5.9 m); near Alte Münze (osm:relation/1192791, gap 19.2 m); "Alte Muenze" for Alte Münze; diagonally opposite = near (no corner relation is claimed); start 336 m
#   006 medium osm:node/801551578 (poi, memorial): name Die Weiße Rose; near Hofgarten (osm:way/150797532, gap 9.2 m); near Leibregimentsweg (osm:way/3790907, gap 1.3 m); "Weisse" for Weiße; start 223 m
#   007 medium osm:way/378886063 (park, park): area 416 m2; next_to Sankt Michael (osm:way/36943165, gap 1.9 m); near Ettstraße (osm:way/143301067, gap 20.6 m); "Ettstrasse" for Ettstraße; 20 x 20 m = 400 m2 vs 416 m2; "in the shadow of" = next to; start 425 m
#   008 medium osm:way/25567597 (poi, attraction): area 691 m2; name Kapellenhof; inside Residenz (osm:relation/7456359, gap 0.0 m); near Grottenhof (osm:way/46648698, gap 3.8 m); 700 m2 vs 691 m2; start 345 m
#   009 medium osm:node/5967740485 (place_of_worship, muslim): addr:street=Brienner Straße; addr:housenumber=10; near Wittelsbacherplatz (osm:way/3812120, gap 34.6 m); name Bangalischer Gebetsraum (not said: "Bengali prayer room" glosses it); religion=muslim; "Brienner Strasse" for Brienner Straße; start 263 m
#   010 hard   osm:node/1245410785 (tree, Robinia pseudoacacia): species=Robinia pseudoacacia; inside Gärtnerplatz (osm:way/587936416, gap 0.0 m); 12 Robinia pseudoacacia trees inside Gärtnerplatz (osm:way/587936416); gaps to the Grundschule (osm:way/108338026): 35.6, 39.7, 39.8, 46.3, 49.2, 59.9, 63.4, 75.2, 94.8, 100.4, 103.8, 105.5 m (first = target); "Gaertnerplatz" for Gärtnerplatz; start 279 m
#   011 hard   osm:way/259558000 (parking, surface): area 152 m2; near Unterer Anger (osm:way/116532568, gap 29.3 m); surface car parks near Unterer Anger: osm:way/668044781 60 m2, osm:way/259557999 121 m2, osm:way/259557998 143 m2, osm:way/259558000 152 m2; 15 x 10 m = 150 m2 vs 152 m2; start 308 m
#   012 hard   osm:way/26644286 (park, playground): area 43 m2; near Franziskanerkloster München (osm:way/27910914, gap 7.3 m); inside Lehel (osm:way/5219104, gap 0.0 m); 40 m2 vs 43 m2; "behind" = next to (no side is claimed); start 257 m
#   013 hard   osm:way/38484490 (building, yes): area 1691 m2; name Hauck & Aufhäuser Privatbankiers; levels 5; along Löwengrube (osm:way/91268749, gap 3.7 m); next_to Schäfflerstraße (osm:way/4016221, gap 5.2 m); "Aufhaeuser", "Loewengrube", "Schaefflerstrasse" for Aufhäuser, Löwengrube, Schäfflerstraße; addr:street=Löwengrube; amenity=bank; start 437 m
#   014 hard   osm:way/23632546 (building, retail): area 2315 m2; name Hofbräuhaus am Platzl; levels 4; addr:street=Platzl; next_to Orlandostraße (osm:way/511751306, gap 5.6 m); name:en=Hofbräuhaus am Platzl, name:de=Hofbrauhaus; 2300 m2 vs 2315 m2; addr:street=Platzl; start 344 m
# Map data (c) OpenStreetMap contributors, ODbL.
name: munich-unseen-v9
episodes:
  - episodes/munich_altstadt-unseen-v9.json
arms: [control]
budgets: [200]
workers: 1
executor: local
mission:
  flow: {seed: 0}
  agents: {backend: heuristic}
  contract: {action_budget: 200}
  perception: {scene_extent: reach}
