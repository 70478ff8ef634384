# A seventh unseen check set on london_city: 20 hand-written missions (6 easy, 7 medium, 7 hard),
# written like CityRefer descriptions with map-only cues (no colours): names (Cleary Gardens, St
# Bartholomew-the-Great, Stationers' Hall, Lakeside Terrace, St Johns Garden, Laystall Court, Church
# Yard of St Mary Aldermanbury, St Mary Staining, Cross Key Square; anchors Mansion House, Cloth
# Fair, St Martin Within Ludgate, Barbican Centre, Benjamin Street, Christopher Hatton Primary
# School, Gutter Lane, Gresham Street, Goldsmiths' Hall, Godliman Street, Peter's Hill, Love Lane,
# Wood Street Police Station, Salisbury Square, Oat Lane, Pewterers' Hall, Little Britain, Postman's
# Park, City of London School, Upper Thames Street, Museum of London, Nettleton Court, St
# Etheldreda's, Bartholomew Close, St Bartholomew's Hospital, Barts and The London School of
# Medicine and Dentistry, Rutland Place, St Bride's, Saint Giles' Terrace, St Paul's Churchyard),
# relations (near, next to, on the corner of, behind = north of, north of, inside, contains, on the
# other side; operator, access tags), sizes against real areas (eight / eleven tennis courts of 261
# m2, about 1,500 / 480 / 900 / 430 / 500 m2, a quarter of Goldsmiths' Hall, twice the bigger soccer
# pitch), storey counts (11, 4, 10), tags (brick, private, artificial surface, fountain,
# apartments), counts (eight trees, four beds and four trees) and superlatives (closest to, tallest,
# the only). Five imagined annotators (meta.annotator): A terse, B chatty, C gives directions from a
# street, D compares sizes, E counts. Targets: 14 that are not buildings (park/garden x8, plaza x3,
# pitch, fountain, tree, grass) and 6 buildings (a church - class place_of_worship -, Stationers'
# Hall by name, an 11-storey block of flats by name, a livery hall without its name, a brick
# building without its name, a 10-storey tower on a terrace). None of them is a target of
# london_city-v1 or london-unseen v1-v6 (target ids checked by printing only those ids). Written by
# a helper (blind20l) blind to the grounding and reading rules (issue 11); keep it out of rule
# development. Every stated fact is in meta.facts and verified on the map with a uniqueness check
# against look-alikes:
#   worlds bench check-missions configs/bench/episodes/london_city-unseen-v7.json   (20/20)
# target_xy is geo.commitment_point(footprint) (= WorldObject.scoring_point); starts 180-480 m away
# at 50 m AGL, yaw towards the target. Each directional / size / count / superlative fact was also
# measured by hand over the SWS (distances in metres between footprints; dx/dy: the target's scoring
# point minus the anchor's, local ENU; bearings from north; the same lines are in each mission's
# meta.verified). Size comparisons: tennis court 261 m2 (2026/261 = 7.8, 2912/261 = 11.2); College
# of Arms 482 m2 vs Goldsmiths' Hall 1947 m2 (0.25); top playground 1616 m2 vs the bigger of the two
# soccer pitches touching it (way/317684486 844 m2, way/317684487 353 m2) (1.9). Look-alikes: 006
# the other small building by Goldsmiths' Hall (way/517066127, 158 m2) is 21.7 m from Gresham Street
# (next_to FAIL); 013 the Museum of London's other garden (way/156190533, 3267 m2) lies east of the
# museum (bearing 74) against the target's 238; 016 it is the only park next_to the school grounds;
# 018 buildings touching Saint Giles' Terrace: 10 levels (target) and 4 (way/34038681); 019 the only
# grass inside St Paul's Churchyard (Festival Gardens, 429 m2, is outside it).
#   000 [easy/A] Cleary Gardens: near Mansion House (osm:node/18395696): 0.0 m; target dx -10 dy
#         -11 m from its point (bearing 223)
#   001 [easy/B] St Bartholomew-The Great: area 1441 m2 (fact 1200-inf); next_to Cloth Fair
#         (osm:way/131384986): 2.4 m; target dx +47 dy +15 m from its point (bearing 72); next_to
#         Churchyard Path (osm:way/153817627): 2.8 m; target dx +23 dy +19 m from its point
#         (bearing 51)
#   002 [easy/C] Stationers' Hall: next_to The Church Of St Martin Within Ludgate
#         (osm:way/107643576): 0.0 m; target dx +25 dy +30 m from its point (bearing 39); north_of
#         The Church Of St Martin Within Ludgate (osm:way/107643576): 0.0 m; target dx +25 dy +30
#         m from its point (bearing 39); next_to Stationers Hall Court (osm:way/100684516): 1.7 m;
#         target dx -21 dy +16 m from its point (bearing 308)
#   003 [easy/D] Lakeside Terrace: area 2026 m2 (fact 1800-2300); next_to Barbican Centre
#         (osm:way/34038687): 0.0 m; target dx +5 dy -34 m from its point (bearing 171)
#   004 [easy/E] St Johns Garden: area 1533 m2 (fact 1300-1700); next_to Benjamin Street
#         (osm:way/503247143): 1.2 m; target dx +6 dy +19 m from its point (bearing 17); contains
#         tree (osm:node/3079326911): 0.0 m; target dx +20 dy +17 m from its point (bearing 51);
#         contains tree (osm:node/3079326922): 0.0 m; target dx +13 dy +10 m from its point
#         (bearing 52); contains tree (osm:node/3079326926): 0.0 m; target dx +1 dy +7 m from its
#         point (bearing 10); contains tree (osm:node/3079326941): 0.0 m; target dx -17 dy +1 m
#         from its point (bearing 272); contains tree (osm:node/3079326947): 0.0 m; target dx -26
#         dy -3 m from its point (bearing 264); contains tree (osm:node/3079326951): 0.0 m; target
#         dx -1 dy -5 m from its point (bearing 188); contains tree (osm:node/3079326952): 0.0 m;
#         target dx +10 dy -5 m from its point (bearing 118); contains tree (osm:node/4944992717):
#         0.0 m; target dx -35 dy -5 m from its point (bearing 263)
#   005 [easy/A] Laystall Court: building:levels 11; near Christopher Hatton Primary School
#         (osm:way/203229413): 7.1 m; target dx -27 dy +38 m from its point (bearing 324)
#   006 [medium/C] Wax Chandler's Hall: area 219 m2 (fact 0-300); next_to Gutter Lane
#         (osm:way/8367173): 1.3 m; target dx +7 dy +10 m from its point (bearing 36); near
#         Goldsmiths' Hall (osm:way/116368181): 3.7 m; target dx +32 dy +8 m from its point
#         (bearing 76); next_to Gresham Street (osm:way/18131106): 5.2 m; target dx -4 dy -14 m
#         from its point (bearing 196)
#   007 [medium/D] College of Arms: building:levels 4; area 482 m2 (fact 400-560); next_to
#         Godliman Street (osm:way/633131007): 3.8 m; target dx +23 dy -39 m from its point
#         (bearing 150); near Peter's Hill (osm:way/423644064): 6.9 m; target dx -32 dy -38 m from
#         its point (bearing 220)
#   008 [medium/B] Church Yard of St Mary Aldermanbury: near Love Lane (osm:way/8431660): 8.0 m;
#         target dx +26 dy +12 m from its point (bearing 64); next_to Wood Street Police Station
#         (osm:relation/2093338): 0.0 m; target dx +20 dy -20 m from its point (bearing 135)
#   009 [medium/E] Salisbury Square: area 226 m2 (fact 150-300); next_to Salisbury Square
#         (osm:way/148677465): 2.0 m; target dx +12 dy +2 m from its point (bearing 83); contains
#         tree (osm:node/3079326035): 0.0 m; target dx +4 dy +5 m from its point (bearing 41);
#         contains tree (osm:node/3079326036): 0.0 m; target dx -6 dy +4 m from its point (bearing
#         306); contains tree (osm:node/3079326042): 0.0 m; target dx +5 dy -4 m from its point
#         (bearing 127); contains tree (osm:node/3079326043): 0.0 m; target dx -4 dy -5 m from its
#         point (bearing 217); contains park (osm:way/317679674): 0.0 m; target dx +5 dy -4 m from
#         its point (bearing 131); contains park (osm:way/317679677): 0.0 m; target dx -5 dy -4 m
#         from its point (bearing 228); contains park (osm:way/317679679): 0.0 m; target dx -5 dy
#         +4 m from its point (bearing 310); contains park (osm:way/317679681): 0.0 m; target dx
#         +4 dy +5 m from its point (bearing 44)
#   010 [medium/A] St Mary Staining: next_to Oat Lane (osm:way/164296396): 2.7 m; target dx +3 dy
#         +17 m from its point (bearing 9); next_to Pewterers' Hall (osm:way/164296397): 1.1 m;
#         target dx +19 dy -3 m from its point (bearing 99)
#   011 [medium/C] Cross Key Square: near Little Britain (osm:way/554756328): 13.6 m; target dx -8
#         dy +24 m from its point (bearing 342); north_of Postman's Park (osm:way/170205758): 17.5
#         m; target dx -7 dy +55 m from its point (bearing 353); near St
#         Botolph's-without-Aldersgate Church (osm:way/170205774): 18.7 m; target dx -42 dy +31 m
#         from its point (bearing 306)
#   012 [medium/D] City of London School Top Playground: area 1616 m2 (fact 1400-1800); next_to
#         City of London School (osm:way/154381335): 0.0 m; target dx -55 dy +10 m from its point
#         (bearing 281); next_to Upper Thames Street (osm:way/171872269): 0.0 m; target dx -73 dy
#         +7 m from its point (bearing 276)
#   013 [hard/B] park osm:way/201846172: area 512 m2 (fact 400-650); next_to Museum of London
#         (osm:relation/2711501): 0.0 m; target dx -54 dy -34 m from its point (bearing 238);
#         next_to Nettleton Court (osm:way/49776815): 1.5 m; target dx +2 dy +13 m from its point
#         (bearing 9)
#   014 [hard/E] water osm:way/470969517: next_to St Etheldreda's (osm:way/98820374): 2.3 m;
#         target dx -6 dy +13 m from its point (bearing 335); inside plaza (osm:way/471395467):
#         0.0 m; target dx -5 dy +0 m from its point (bearing 267)
#   015 [hard/C] plaza osm:way/669810404: area 916 m2 (fact 700-1100); next_to Little Britain
#         (osm:way/4255408): 0.0 m; target dx +16 dy +18 m from its point (bearing 42); next_to
#         Bartholomew Close (osm:way/4255372): 0.5 m; target dx -32 dy -59 m from its point
#         (bearing 208); next_to St Bartholomew's Hospital (osm:way/170732745): 1.7 m; target dx
#         +88 dy +62 m from its point (bearing 55)
#   016 [hard/D] park osm:way/311266203: area 2912 m2 (fact 2500-3300); next_to Barts and The
#         London School of Medicine and Dentistry (osm:way/62065605): 0.0 m; target dx -7 dy -22 m
#         from its point (bearing 198); near Rutland Place (osm:way/567991099): 5.8 m; target dx
#         -31 dy +39 m from its point (bearing 322)
#   017 [hard/E] tree osm:node/3079326059: near St Brides (osm:way/4076420): 0.0 m; target dx +14
#         dy -8 m from its point (bearing 120); superlative distance min over the 10 of its class
#         passing the other facts: 0.0 osm:node/3079326059, 5.8 osm:node/3079326053, 9.1
#         osm:node/3079326082, 10.0 osm:node/3079326083
#   018 [hard/A] building osm:way/34038673: next_to Saint Giles' Terrace (osm:relation/5171874):
#         0.0 m; target dx +57 dy +4 m from its point (bearing 86); building:levels 10;
#         superlative levels max over the 4 of its class passing the other facts (without the
#         levels fact): 10.0 osm:way/34038673, 5.0 osm:way/34038669, 4.0 osm:way/34038681, 2.0
#         osm:way/34038668
#   019 [hard/B] grass osm:way/172652485: area 428 m2 (fact 380-480); inside St Paul's Churchyard
#         (osm:relation/7530631): 0.0 m; target dx +30 dy -55 m from its point (bearing 151)
#   also: 001 the only church on the map of >= 1200 m2 besides St Paul's Cathedral (7919 m2), so
#       'the big priory church'; 002 St Martin Within Ludgate is 8.1 m from Ludgate Hill (the
#       street the directions start from); 014 the only water object within 1 m of the square
#       (way/471395467, 209 m2); 019 no other grass object lies inside the garden.
# Same keys as london-unseen-v6.yaml, which sets no perception.scene_extent (the default, map:
# the extract is about 1.5 x 1.4 km), so v6 and v7 are measured under the same settings; all
# episodes use the default scene seed 0.
# Run it rarely (a measurement, not a tuning target):
#   worlds bench run configs/bench/london-unseen-v7.yaml
name: london-unseen-v7
episodes:
  - episodes/london_city-unseen-v7.json
arms: [control]
budgets: [200]
workers: 1
executor: local
mission:
  flow: {seed: 0}
  agents: {backend: heuristic}
  # The CityNav protocol budget, the same as the suite (configs/bench/real-maps.yaml): the policy
  # plans its sensing under the budget it is scored at (worlds_flow/planning/budget.py).
  contract: {action_budget: 200}
