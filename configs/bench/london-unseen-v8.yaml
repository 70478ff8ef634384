# The eighth unseen check set on london_city: 20 hand-written missions (7 easy / 7 medium / 6 hard),
# the end-of-round generality check, measured once by the lead; nothing is fixed against it. Written
# blind to the reading/grounding rules. Annotator habits: terse (000, 003, 005); chatty (001, 004,
# 011); a landmark one-liner (002); directions from a street (006, 009, 012, 019); sizes against
# real areas (007, 010, 013, 018); storey counts (008, 009); a superlative (014); counting (015,
# 016, 017). Map-only cues: names; relations next to, near, inside, along, east of, west of; sizes
# in m2; building:levels; tags amenity=fountain/school/kindergarten, parking=underground;
# superlatives by area and by distance. No colours or other appearance. 20 of 20 targets are not
# plain buildings (7 parks/gardens, 2 grass, 2 plazas, 2 fountains, 1 tree, 1 car park, 2 school
# grounds, 3 churches). No target of any earlier set; starts 150-500 m away at 50 m AGL.
# `worlds bench check-missions configs/bench/episodes/london_city-unseen-v8.json`: 20/20.
# Verification per mission (geometry over the SWS; "unique": the checker's satisfying set is the
# target alone):
#   000 (easy, terse): park/garden area 6342 m2; 74 park within 2.5 km; 73 fail exactly one
#       fact; unique; start 320 m at bearing 250
#   001 (easy, chatty): park/park area 2710 m2; 74 park within 2.5 km; 5 fail exactly one fact;
#       unique; start 380 m at bearing 60
#   002 (easy, landmark): park/garden area 5862 m2; next_to St Paul's Cathedral: gap 0 m; 74
#       park within 2.5 km; 2 fail exactly one fact; unique; start 330 m at bearing 280
#   003 (easy, terse): park/garden area 1276 m2; 74 park within 2.5 km; 73 fail exactly one
#       fact; unique; start 260 m at bearing 120
#   004 (easy, chatty): plaza/pedestrian area 1845 m2; near Farringdon Street: gap 50 m; 55
#       plaza within 2.5 km; 2 fail exactly one fact; unique; start 300 m at bearing 20
#   005 (easy, terse): parking/underground area 0 m2; parking=underground; 24 parking within 2.5
#       km; 0 fail exactly one fact; unique; start 340 m at bearing 150
#   006 (easy, street): place_of_worship/christian area 1011 m2; along Brooke Street: gap 6 m;
#       31 place_of_worship within 2.5 km; 0 fail exactly one fact; unique; start 300 m at
#       bearing 100
#   007 (medium, size): water/water area 70 m2; amenity=fountain; next_to Festival Gardens: gap
#       0 m; east_of St Paul's Cathedral: gap 51 m; 19 water within 2.5 km; 0 fail exactly one
#       fact; unique; start 260 m at bearing 200
#   008 (medium, storeys): place_of_worship/christian area 941 m2; building:levels 2; next_to
#       Saint Giles' Terrace: gap 0 m; 31 place_of_worship within 2.5 km; 0 fail exactly one
#       fact; unique; start 420 m at bearing 250
#   009 (medium, street): place_of_worship/christian area 612 m2; building:levels 3; along
#       Aldersgate Street: gap 11 m; west_of Aldersgate Street: gap 11 m; 31 place_of_worship
#       within 2.5 km; 0 fail exactly one fact; unique; start 350 m at bearing 170
#   010 (medium, size): park/garden area 752 m2; along Newgate Street: gap 9 m; 74 park within
#       2.5 km; 0 fail exactly one fact; unique; start 280 m at bearing 300
#   011 (medium, chatty): school/school area 3110 m2; amenity=school; east_of Golden Lane
#       Estate: gap 37 m; along Golden Lane: gap 7 m; 16 school within 2.5 km; 0 fail exactly
#       one fact; unique; start 300 m at bearing 230
#   012 (medium, street): water/water area 3 m2; near Dorset Rise: gap 21 m; 19 water within 2.5
#       km; 0 fail exactly one fact; unique; start 330 m at bearing 40
#   013 (medium, size): park/park area 1782 m2; inside Golden Lane Estate: gap 0 m; 74 park
#       within 2.5 km; 4 fail exactly one fact; unique; start 400 m at bearing 210
#   014 (hard, superlative): grass/grass area 698 m2; 14 grass pass the other facts; area max:
#       698, 429, 428, 410; 14 grass within 2.5 km; 0 fail exactly one fact; unique; start 330 m
#       at bearing 200
#   015 (hard, counting): plaza/pedestrian area 6442 m2; near Beech Gardens: gap 0 m; 3 plaza
#       pass the other facts; area max: 6442, 2630, 1825; 55 plaza within 2.5 km; 52 fail
#       exactly one fact; unique; start 420 m at bearing 200
#   016 (hard, counting): grass/grass area 296 m2; near St Botolph's-without-Aldersgate Church:
#       gap 8 m; sup-distance St Botolph's-without-Aldersgate Church: gap 8 m; 4 grass pass the
#       other facts; distance min: 8, 11, 29, 42; 14 grass within 2.5 km; 10 fail exactly one
#       fact; unique; start 300 m at bearing 250
#   017 (hard, counting): tree area 0 m2; near osm:way/629775935: gap 1 m; sup-distance
#       osm:way/629775935: gap 1 m; 19 tree pass the other facts; distance min: 1, 9, 17, 17;
#       924 tree within 2.5 km; 905 fail exactly one fact; unique; start 240 m at bearing 160
#   018 (hard, size): school/kindergarten area 120 m2; amenity=kindergarten; near London Central
#       Markets: gap 43 m; 16 school within 2.5 km; 0 fail exactly one fact; unique; start 260 m
#       at bearing 300
#   019 (hard, street): park/garden area 847 m2; along Victoria Embankment: gap 3 m; west_of
#       Blackfriars Bridge: gap 0 m; 74 park within 2.5 km; 3 fail exactly one fact; unique;
#       start 330 m at bearing 20
name: london-unseen-v8
episodes:
  - episodes/london_city-unseen-v8.json
arms: [control]
budgets: [200]
workers: 1
executor: local
mission:
  flow: {seed: 0}
  agents: {backend: heuristic}
  contract: {action_budget: 200}
  perception: {scene_extent: reach}
