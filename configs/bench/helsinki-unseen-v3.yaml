# The third unseen check set on helsinki_centre: 15 hand-written missions (5 easy / 5 medium /
# 5 hard), written blind to the reading/grounding rules and measured once by the lead. Habits:
# terse (000, 005, 008, 009, 011); chatty (001, 004, 006); plain descriptive (002, 003, 007, 010,
# 012, 013); directions from a street (014); sizes
# against real areas (001, 002, 004, 008, 009, 010, 013, 014) and against another named object
# (013: a tenth of Vanha kirkkopuisto); counting (014: two graves); storey counts (004's anchor,
# 011, 012); tags (005 denomination, 008/010 parking=surface, 009 access=private, 012 museum).
# 13 targets are not buildings (parks, playground, pitch, plazas, chapel, tree, school, parking).
# Every fact is in meta.facts and passes `worlds bench check-missions` (uniqueness: no other object
# of the class within 2.5 km meets them all). Verification, per mission:
# - 000 easy osm:way/123911186 (Kolmikulma park): area 1856 m2; park pool 17 within 2.5 km, 1 meets
#   every fact; 17 of the class(+subtype); start 260 m
# - 001 medium osm:way/34719651 (playground in Kaisaniemen puisto): area 430 m2; park pool 17 within
#   2.5 km, 1 meets every fact; inside Kaisaniemen puisto (osm:relation/6627217): PASS, gap 0 m;
#   west_of Kaisaniemen kasvitieteellinen puutarha (osm:way/122869882): PASS, gap 23 m; 4 of the
#   class(+subtype); start 300 m
# - 002 hard osm:way/644615096 (small pitch west of Kaisaniemen ala-aste): area 501 m2; pitch pool 10
#   within 2.5 km, 1 meets every fact; inside Kaisaniemen puisto (osm:relation/6627217): PASS, gap 0
#   m; west_of Kaisaniemen ala-aste (osm:way/596507272): PASS, gap 20 m; 10 of the class(+subtype);
#   start 330 m
# - 003 easy osm:relation/2919214 (Mannerheimin aukio): area 3765 m2; plaza pool 42 within 2.5 km, 1
#   meets every fact; next_to Marsalkka Mannerheimin ratsastajapatsas (osm:way/59148128): PASS, gap 0
#   m; 42 of the class(+subtype); start 280 m
# - 004 hard osm:way/513326109 (Tornin piha): area 200 m2; plaza pool 42 within 2.5 km, 1 meets every
#   fact; west_of Hotelli Torni (osm:way/123525580): PASS, gap 6 m; near Hotelli Torni
#   (osm:way/123525580): PASS, gap 6 m; 42 of the class(+subtype); start 260 m
# - 005 easy osm:way/185401488 (Kampin kappeli): area 206 m2; place_of_worship pool 8 within 2.5 km,
#   1 meets every fact; 8 of the class(+subtype); start 310 m
# - 006 medium osm:node/1571992169 (Lasipalatsin salava): tree pool 649 within 2.5 km, 1 meets every
#   fact; near Lasipalatsi (osm:way/8035238): PASS, gap 11 m; 649 of the class(+subtype); start 230
#   m; named trees 1
# - 007 easy osm:way/596507272 (Kaisaniemen ala-aste): area 2249 m2; school pool 9 within 2.5 km, 1
#   meets every fact; next_to Kaisaniemen puisto (osm:relation/6627217): PASS, gap 0 m; 9 of the
#   class(+subtype); start 270 m
# - 008 hard osm:way/28634256 (surface parking south of Vanha Kauppahalli): area 644 m2; parking pool
#   36 within 2.5 km, 1 meets every fact; south_of Vanha Kauppahalli (osm:way/123814071): PASS, gap 8
#   m; 36 of the class(+subtype); start 380 m
# - 009 medium osm:way/517188147 (private parking at Ressun lukio): area 500 m2; parking pool 36
#   within 2.5 km, 1 meets every fact; next_to Ressun lukio (osm:way/37264738): PASS, gap 0 m; 36 of
#   the class(+subtype); start 290 m
# - 010 hard osm:way/122872075 (surface parking inside Kaisaniemen puisto): area 249 m2; parking pool
#   36 within 2.5 km, 1 meets every fact; inside Kaisaniemen puisto (osm:relation/6627217): PASS, gap
#   0 m; next_to osm:way/122872078 (osm:way/122872078): PASS, gap 1 m; 36 of the class(+subtype);
#   start 210 m
# - 011 medium osm:way/123525580 (Hotelli Torni): building:levels 13; area 888 m2; building pool 450
#   within 2.5 km, 1 meets every fact; 2 of the class(+subtype); start 400 m
# - 012 easy osm:way/8042215 (Kiasma): building:levels 4; area 2909 m2; building pool 450 within 2.5
#   km, 1 meets every fact; north_of Mannerheimin aukio (osm:relation/2919214): PASS, gap 0 m;
#   next_to Mannerheimin aukio (osm:relation/2919214): PASS, gap 0 m; 450 of the class(+subtype);
#   start 300 m
# - 013 medium osm:way/27326449 (Lönnrotinpuistikko): area 1684 m2; park pool 17 within 2.5 km, 1
#   meets every fact; north_of Vanha kirkkopuisto (osm:way/28238099): PASS, gap 13 m; near Vanha
#   kirkkopuisto (osm:way/28238099): PASS, gap 13 m; 17 of the class(+subtype); start 260 m
# - 014 hard osm:way/28238099 (Vanha kirkkopuisto): area 16881 m2; park pool 17 within 2.5 km, 1
#   meets every fact; contains Vanha kirkko (osm:way/123525345): PASS, gap 0 m; contains Saksalaisten
#   sotilaiden hauta (osm:node/319920233): PASS, gap 0 m; contains Suomalaisten sotilaiden hauta
#   (osm:node/464729814): PASS, gap 0 m; along Lönnrotinkatu (osm:way/62212737): PASS, gap 7 m; 17 of
#   the class(+subtype); start 420 m
name: helsinki-unseen-v3
episodes:
  - episodes/helsinki_centre-unseen-v3.json
arms: [control]
budgets: [200]
workers: 1
executor: local
mission:
  flow: {seed: 0}
  agents: {backend: heuristic}
  contract: {action_budget: 200}
  perception: {scene_extent: reach}
