# The sixteenth unseen check set on london_city: 20 hand-written missions (6 easy / 7 medium /
# 7 hard), the round's END-OF-ROUND generality check (issue 11), kept unmeasured on its branch until
# every fix of the session has landed, then measured once by the lead. Written BLIND to the
# grounding and reading rules (the writer opened nothing under worlds_flow/agents, tests/agents,
# prompts, or the git log of reading/grounding fixes, and ran no mission, interpret() or ground()).
# Openings differ from every earlier set on every map (no first three words shared), and no target
# of any earlier set on any map is reused. Annotators' habits, mostly ones earlier sets have few
# of (Londoners' shorthand): terse, lower case (000 'john wesley statue, st pauls churchyard', 010);
# 'St' without a dot (000, 001, 002, 011); '&' for and (004 'Shepherd & Sheep', 011 'Gresham St &
# Staining Lane'); yards (001 'a hundred yards or so from St Paul's station', descriptive, 96 m);
# 'No. 167 Fleet St' and 'No. 30' for addr:housenumber / addr:street (002, 014); storeys in words
# (002 'the eight-storey one') and as 'ground floor plus five' (014, building:levels 6); 'between X
# and the river' (003, River Thames); a name without its generic or by its owner (003 'W T Stead's
# memorial' for William Thomas Stead, 005 'Betjeman's plaque' for Sir John Betjeman, 018
# 'Apothecaries' Hall' for the Worshipful Society of Apothecaries of London); 'if memory serves'
# (005); a question (006 'which one is closest to St Giles-without-Cripplegate?'); 'a Wren church'
# (007, an aside, not a map fact); 'round the back of X' (008 St James Garlickhythe, 016 Dr
# Johnson's House; checked as near); 'the little garden off X' (010 Serjeants Inn); 'the former
# churchyard of St X' (011 St John Zachary, demolished:building=church); 'at the corner of A & B'
# (011); 'by the exit of X station' (014, the Mansion House subway entrance); 'the pocket park'
# (017, 25 Cannon Street Gardens); a two-line note with a dash list (018); 'the grassy bit nearest
# X' (019; 'green' is left out, the set's colour rule reads it as a colour); a tag in words (009
# 'room for six cars', capacity=6; 009, 018 'private', access=private); sizes in m2 (008, 012,
# 015, 018, 019), 'square metres' (012), 'about 5 by 5 metres' (010) and '12 by 11 metres' (016),
# 'a few metres across' (009); counts with a pick (013 'four small garden beds ... the smallest of
# the four'; 017 'the tree in it nearest Watling Street'); superlatives (closest, smallest,
# nearest); a parenthesis (007, 019); chatty two sentences (009, 013); a hedge (019 '(there are a
# few grass patches round there)'); anchors known by class only (019 'the Holborn Circus road',
# 003 'the river'). No direction from the start; no 'facing', 'behind' or 'in front of' as a fact.
# Map-only cues: names; relations (near, next to, inside, between); tags (addr:housenumber /
# addr:street, access, capacity); storey counts (building:levels); sizes; no colours or
# appearance. Eighteen targets are not buildings (two statues 000/001, a sculpture 004, four
# memorials/plaques 003/005/007/011, two trees 006/017, five paved plazas 008/012/015/016/018, a
# private car park 009, two gardens 010/013, a grass patch 019) and two are buildings (002, 014).
# target_xy is worlds_flow.geo.commitment_point(footprint) (WorldObject.scoring_point), where
# CityNav measures success; starts are 203-408 m from the target, over land (more than
# 20 m from the Thames, a building within 120 m and a mapped object within 30 m), at 50 m AGL.
# Every stated fact is checked on the map with a uniqueness check against look-alikes:
#   worlds bench check-missions configs/bench/episodes/london_city-unseen-v16.json   (20/20)
# and each relation / size / count / superlative by hand over the SWS (gaps are footprint-to-
# footprint metres; a street's gap is to its nearest segment of that name; each line is also the
# mission's meta.verified):
#   000 easy   osm:node/4686831452 (poi, statue): name John Wesley; near St Paul's Churchyard (osm:relation/7530631, gap 0.0 m); start 290 m
#   001 easy   osm:node/1816959439 (poi, statue): name Rowland Hill; near King Edward Street (osm:way/79318521, gap 11.9 m); St. Paul's station (osm:node/5475675298) is 96 m (105 yards) from it ('a hundred yards or so', not a fact); start 257 m
#   002 easy   osm:way/60186071 (building, building): addr:housenumber=167; addr:street=Fleet Street; building:levels 8; the only building with addr:housenumber 167 on Fleet Street; start 378 m
#   003 easy   osm:node/4742685742 (poi, plaque): name William Thomas Stead; between Victoria Embankment (osm:way/605415149, gap 2.7 m) and River Thames (osm:relation/28934, gap 5.6 m); start 203 m
#   004 easy   osm:node/1163955043 (poi, sculpture): name Shepherd and Sheep; near Paternoster Square (osm:way/50170668, gap 0.0 m); start 367 m
#   005 easy   osm:node/4297242956 (poi, plaque): name Sir John Betjeman; near Cloth Court (osm:way/31755874, gap 1.0 m); start 278 m
#   006 medium osm:node/3079326503 (tree, tree): near Saint Giles' Terrace (osm:relation/5171874, gap 0.0 m); 13 pass before the superlative; by distance min: 2.9 (target), 8.1, 11.9, 22.1, 31.6, 56.4; 'which one is closest' over the 13 trees near Saint Giles' Terrace; start 402 m
#   007 medium osm:node/1046334295 (poi, memorial): name John Smith Memorial; near Bow Churchyard (osm:way/652601960, gap 0.0 m); near St. Mary-Le-Bow (osm:way/90244113, gap 11.4 m); St Mary-le-Bow is a Wren church (not a map fact; the name fixes it); start 316 m
#   008 medium osm:way/524448290 (plaza, paved patch): area 95 m2 (stated range 70-130); near St. James Garlickhythe (osm:way/143417434, gap 0.4 m); near Little Trinity Lane (osm:way/4223946, gap 1.8 m); 'round the back of' is checked as near; start 290 m
#   009 medium osm:way/230188925 (parking, car park): access=private; capacity=6; near Queen Victoria Street (osm:way/39123708, gap 3.0 m); start 287 m
#   010 medium osm:way/778797460 (park, garden): area 27 m2 (stated range 18-40); near Serjeants Inn (osm:way/60856553, gap 2.0 m); start 243 m
#   011 medium osm:node/4494071041 (poi, memorial): name Three Printers; near St John Zachary (osm:way/116405293, gap 0.0 m); near Gresham Street (osm:way/18131106, gap 7.8 m); near Staining Lane (osm:way/733656513, gap 7.2 m); St John Zachary (leisure=park) carries demolished:building=church: the former churchyard; start 408 m
#   012 medium osm:way/471395467 (plaza, paved patch): area 209 m2 (stated range 150-270); next_to St Etheldreda's (osm:way/98820374, gap 0.0 m); start 293 m
#   013 hard   osm:way/317679679 (park, garden): inside Salisbury Square (osm:way/74156797, gap 0.0 m); 4 pass before the superlative; by area min: 29.8 (target), 30.9, 34.8, 38.2; four gardens inside Salisbury Square: 29.8, 30.9, 34.8, 38.2 m2 ('each 30-odd m2', 'four'); start 276 m
#   014 hard   osm:way/61379972 (building, office block): addr:housenumber=30; addr:street=Cannon Street; building:levels 6; near Mansion House (osm:node/1590789253, gap 5.7 m); 30 Cannon Street is the only building with addr:housenumber 30 on Cannon Street; 6 levels = ground floor plus five; start 241 m
#   015 hard   osm:way/39276031 (plaza, square): area 359 m2 (stated range 280-450); near West Harding Street (osm:way/4255092, gap 0.0 m); near Pemberton Row (osm:way/4255113, gap 0.0 m); start 311 m
#   016 hard   osm:way/60651129 (plaza, paved court): area 136 m2 (stated range 100-180); near Johnson's Court (osm:way/60657256, gap 0.0 m); near Dr Johnson's House (osm:way/43706245, gap 16.5 m); 'round the back of' is checked as near; start 399 m
#   017 hard   osm:node/3079326000 (tree, tree): inside 25 Cannon Street Gardens (osm:way/29089423, gap 0.0 m); 5 pass before the superlative; by distance min: 12.8 (target), 26.7, 32.1, 39.4, 43.4; 25 Cannon Street Gardens is a 'pocket park' (a small leisure=park); start 220 m
#   018 hard   osm:way/319342174 (plaza, courtyard): area 199 m2 (stated range 150-260); access=private; near Worshipful Society of Apothecaries of London (osm:relation/4436318, gap 0.0 m); near Black Friars Lane (osm:way/537856042, gap 7.7 m); start 377 m
#   019 hard   osm:way/172307742 (grass, grass patch): area 27 m2 (stated range 15-40); near Holborn Circus (osm:way/544787770, gap 8.1 m); 2 pass before the superlative; by distance min: 8.1 (target), 16.4; of all five grass patches within 60 m, by gap to Holborn Circus (osm:way/544787770): 8.1 (target), 10.2, 16.4, 22.4, 28.8 m; it is the nearest of all, not only of the small ones; start 208 m
# Map data (c) OpenStreetMap contributors, ODbL.
name: london-unseen-v16
episodes:
  - episodes/london_city-unseen-v16.json
arms: [control]
budgets: [200]
workers: 1
executor: local
mission:
  flow: {seed: 0}
  agents: {backend: heuristic}
  contract: {action_budget: 200}
  perception: {scene_extent: reach}
