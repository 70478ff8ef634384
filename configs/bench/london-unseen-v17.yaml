# The seventeenth unseen check set on london_city: 15 hand-written missions (5 easy / 5 medium /
# 5 hard), a generality check of issue 11, kept unmeasured on its branch and measured once by the
# lead after it is written. Written BLIND to the grounding and reading rules (the writer opened
# nothing under worlds_flow/agents, tests/agents, prompts, or the git log of reading/grounding
# fixes, and ran no mission, `worlds bench run`, `worlds agents interpret`, interpret() or
# ground()). Openings differ from every earlier set on every map (no first three words shared),
# and no target of any earlier set on any map is reused. Annotators' habits, mostly British
# register that earlier sets have few of: terse, lower case (000 'john wilkes statue, fetter
# lane', 008 'temple stairs arch, on the embankment ...', 013); 'just off X'
# (001 'just off Fleet Street in Salisbury Court'); a name by its surname or owner (001 "Pepys's",
# 002 "Nelson's", 014 "Lady Henry Somerset's memorial"); 'St.' and 'St' mixed (002 'St. Paul's',
# 003 'St Ann' where the map has 'St. Ann', 006 'St Bartholomew's', 010 'Fleet St', 004 'Queen
# Victoria St'); 'in the churchyard of X' (003); 'just the one' as a count (003); 'the pub on the
# corner of A and B' (004, checked as near both); storeys as 'floors' and in words (004 'four
# floors', 007 'two-storey'); 'tucked down X' (005 Magpie Alley); sizes in square feet (005 'about
# 360 sq ft', 010 'roughly 2,200 square feet') and m2 (013 'about 30 m2'); a hedge (005 'if I
# remember rightly', 009 '(it's down in the basement of Clerks Court, I think)', 014 'unless
# they've moved it'); 'in the grounds of X' (006, checked as near, gap 0.0 m); 'facing onto X'
# (006, not a fact; the street is checked as near); a question (007 'Is it The Seven Stars you're
# after?'); 'a stone's throw from X' (007); an anchor known by class only (008 'the water's edge',
# the River Thames; 014 'the tube station at Temple'); 'the yard at the top of X' (010 Bolt Court,
# checked as near); '&' in a name (011 'Crown & Sugar Loaf'); 'two doors along from X' (011, checked
# as near, 3.8 m); a chatty aside sentence (012 "There's more than one Queen Victoria about");
# a superlative pick over a counted group with a parenthesis (013 'the smallest of the little
# pools ... (each only about 30 m2)'); 'opposite the tube station' (014, checked as near). No
# direction from the start; no 'facing', 'behind' or 'in front of' as a fact. Map-only cues:
# names; relations (near, inside); tags (memorial=blue_plaque); storey counts (building:levels);
# sizes; no colours or appearance. Thirteen targets are not buildings (a statue 000, a plaque 001,
# two memorials 006/014, a tomb 002, a tree 003, a crypt 005, a monument 008, a well 009, a
# paved court 010, a pub mapped as a point 011, a statue on a bridge 012, a pool 013) and two are
# buildings (004 The Blackfriar, 007 The Seven Stars).
# target_xy is worlds_flow.geo.commitment_point(footprint) (WorldObject.scoring_point), where
# CityNav measures success; starts are 234-458 m from the target, over land (more than
# 20 m from the Thames, a building within 120 m and a mapped object within 30 m), at 50 m AGL.
# Every stated fact is checked on the map with a uniqueness check against look-alikes:
#   worlds bench check-missions configs/bench/episodes/london_city-unseen-v17.json   (15/15)
# and each relation / size / count / superlative by hand over the SWS (gaps are footprint-to-
# footprint metres; a street's gap is to its nearest segment of that name; each line is also the
# mission's meta.verified):
#   000 easy   osm:node/1816038202 (poi, statue): name John Wilkes; near Fetter Lane (osm:way/4371832, gap 11.5 m); start 413 m
#   001 easy   osm:node/1736624650 (poi, blue plaque): name Samuel Pepys; memorial=blue_plaque; near Salisbury Court (osm:way/148677460, gap 7.1 m); 'Pepys's' for Samuel Pepys (a name by its surname); start 419 m
#   002 easy   osm:node/3574336415 (poi, tomb): name Horatio Nelson; near St Paul's Cathedral (osm:way/369161987, gap 0.0 m); 'Nelson's' for Horatio Nelson; 'inside' is checked as near (gap 0.0 m: the node lies within the cathedral's footprint); the only object named Horatio Nelson on the map; start 336 m
#   003 easy   osm:node/3079325998 (tree, tree): inside Churchyard of St. Ann Blackfriars (osm:way/40498332, gap 0.0 m); near Church Entry (osm:way/4256447, gap 8.2 m); 1 tree lies inside Churchyard of St. Ann Blackfriars (202 m2), the next three trees are 16.7, 21.2 and 27.2 m outside it ('just the one', checked by the inside fact alone being unique); 'St Ann' without the dot, the map has 'St. Ann'; start 329 m
#   004 easy   osm:way/166320158 (building, pub): name The Blackfriar; building:levels 4; near Queen Victoria Street (osm:way/155186681, gap 6.5 m); near New Bridge Street (osm:way/217215360, gap 25.4 m); 'on the corner of A and B' is checked as near both; start 306 m
#   005 medium osm:way/691025684 (poi, crypt): name Whitefriars Crypt; near Magpie Alley (osm:way/604675532, gap 1.3 m); area 34 m2 (stated range 25-45); 360 sq ft = 33.4 m2; start 325 m
#   006 medium osm:node/4499048044 (poi, memorial): name William Wallace; near St Bartholomew's Hospital (osm:way/170732745, gap 0.0 m); near West Smithfield (osm:way/99951410, gap 19.2 m); 'in the grounds of' is checked as near (gap 0.0 m: on the hospital's outline); 'facing onto' is not a fact; start 284 m
#   007 medium osm:way/185312889 (building, pub): name The Seven Stars; building:levels 2; near Carey Street (osm:way/49797451, gap 5.8 m); near Royal Courts of Justice (osm:relation/2335557, gap 14.7 m); start 437 m
#   008 medium osm:node/1968744221 (poi, monument): name Temple Stairs Arch; near Victoria Embankment (osm:way/605415149, gap 5.6 m); near River Thames (osm:relation/28934, gap 5.8 m); 'the water's edge' is the River Thames (an anchor by class only); start 458 m
#   009 medium osm:way/155343100 (poi, well): name Clerk's Well; near Farringdon Lane (osm:way/3754854, gap 3.7 m); near Clerks Court (osm:way/155343101, gap 0.0 m); the hedge in brackets: Clerks Court's footprint overlaps the well (gap 0.0 m); start 234 m
#   010 hard   osm:way/43706246 (plaza, paved court): near Bolt Court (osm:way/24810476, gap 0.0 m); area 203 m2 (stated range 150-260); 2,200 sq ft = 204 m2; start 381 m
#   011 hard   osm:node/3815898017 (amenity, pub): name Crown & Sugar Loaf; near The Punch Tavern (osm:way/220287079, gap 3.8 m); near Bride Lane (osm:way/158615405, gap 5.7 m); 'two doors along from' is checked as near (3.8 m); start 290 m
#   012 hard   osm:node/6137881931 (poi, statue): name Queen Victoria; near Blackfriars Bridge (osm:way/123464163, gap 0.0 m); 'more than one Queen Victoria about' is an aside, not a fact (Queen Victoria Street, 'Monument Queen Victoria visits The City'); the only object named Queen Victoria on the map; 'on Blackfriars Bridge' is checked as near (gap 0.0 m, the node is on the bridge's area); start 282 m
#   013 hard   osm:way/156402707 (water, pool): near Lakeside Terrace (osm:way/34040002, gap 0.0 m); area 30 m2 (stated range 20-45); 7 water areas are near Lakeside Terrace: 2756.5 and 3138.6 m2 (the lakes, outside the stated range) and five pools 30.1 (target), 31.9, 32.8, 33.9, 35.0 m2; 5 pass before the superlative; by area min: 30.1 (target); start 452 m
#   014 hard   osm:node/4743239056 (poi, memorial): name Lady Henry Somerset Memorial; near Victoria Embankment Gardens (osm:way/161024051, gap 0.0 m); near Temple Station (osm:way/680207734, gap 55.9 m); 'opposite the tube station' is checked as near Temple Station; 'unless they've moved it' is a hedge; start 335 m
# Map data (c) OpenStreetMap contributors, ODbL.
name: london-unseen-v17
episodes:
  - episodes/london_city-unseen-v17.json
arms: [control]
budgets: [200]
workers: 1
executor: local
mission:
  flow: {seed: 0}
  agents: {backend: heuristic}
  contract: {action_budget: 200}
  perception: {scene_extent: reach}
