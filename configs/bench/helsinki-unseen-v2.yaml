# An unseen check set on helsinki_centre (a Nordic city centre), second version: 15 hand-written
# missions (5 easy, 5 medium, 5 hard), written like CityRefer descriptions by five imagined annotators,
# each writing one easy, one medium and one hard mission:
#   A terse (000, 005, 010): a noun phrase and nothing else;
#   B chatty (001, 006, 011): first person, asides, the target named last;
#   C gives directions from a street (002, 007, 012): "walking north up Keskuskatu ... on your right";
#   D compares sizes (003, 008, 013): m2 against real areas, "the smaller of the two", "ten times";
#   E counts (004, 009, 014): "just 1 market hall", "1 street north", "four 10-storey buildings".
# Map-only cues (no colours): Finnish OSM names (Kasarmitori, Paasivuoren puistikko, Rautatalo,
# Lasipalatsinaukio, Vanha Kauppahalli, Vanha kirkkopuisto, Postitalo, Metsätalo, Senaatintori,
# Yliopistonkatu, Kiasma, Rautatientori, Sofiankatu, Kiseleffin talo, Heleniuksen talo, Hakaniemi)
# and a few English renderings that OSM carries as name:en (the National Theatre, the National
# Library, Kaisaniemi Park, the University main building, the statue of Aleksis Kivi),
# relations - next to, beside, inside, north of, across, between, south-west corner, in front of,
# right-hand side of a street walked in a stated direction -, sizes (about 4000 m2, roughly a thousand
# m2, under 2000 m2, roughly 400 m2 vs under 100 m2, under 1000 m2 and > 10x), storey counts (2, 7, 10),
# tags (cobbled = surface sett, fenced, paid = fee, open-air = surface parking, unpaved, library,
# market hall = amenity marketplace), superlatives (biggest pier, larger pool, closest tree, smaller
# pitch, the 10-storey building closest to the market hall).
# Targets: 10 that are not buildings (square x2, park x2, playground, car park, pier, pond, tree,
# pitch) and 5 buildings (the seven-storey Rautatalo, the market hall, a library, a two-storey house, a
# ten-storey block); none of them a target of any earlier helsinki set (ids checked against
# configs/bench/episodes/*.json). target_xy is geo.commitment_point of each footprint. Starts are
# 250-420 m from the target at 50 m AGL; one scene seed (1) for all. Written by a helper (blind19h)
# blind to the grounding and reading rules (issue 11); keep it out of rule development.
# Every stated fact is in meta.facts and verified on the map with a uniqueness check against
# look-alikes:
#   worlds bench check-missions configs/bench/episodes/helsinki_centre-unseen-v2.json
# and each directional / between / superlative / size fact was also measured by hand over the SWS
# (distances in metres, local ENU, x east, y north; the same lines are in each mission's
# meta.verified):
#   000 name Kasarmitori: plazas with that name 1; surface=sett (cobbled); 4076 m2
#   001 2346 m2; Nyrkkeilijät artwork 0.0 m (inside: True); vs Pitkäsilta dx -129 dy +213 m (bearing 329), 188.2 m apart (north)
#   002 levels 7.0; Rautatalo vs the Keskuskatu pedestrian area dx +32 dy +19 m (bearing 59), 0.0 m apart: east = right-hand side walking north; the area spans y -437..-320 and ends 6.2 m from Pohjoisesplanadi
#   003 4153 m2; 0.0 m from Lasipalatsi; plazas of 3500-4500 m2 in the map: [(3765, 'Mannerheimin aukio'), (4076, 'Kasarmitori'), (4153, 'Lasipalatsinaukio')]
#   004 amenity=marketplace objects in the map: ['Vanha Kauppahalli']
#   005 playgrounds in the map (m2, fenced, share inside Vanha kirkkopuisto): [(288, 'yes', 1.0), (430, None, 0.0), (453, None, 0.0), (1010, None, 0.0)]; only the 288 m2 one is inside
#   006 car parks within 200 m of Postitalo (m, kind, m2, fee): [(1.0, 'surface', 1035, 'yes'), (36.8, 'underground', 0, 'yes'), (38.5, 'underground', 0, 'yes'), (115.9, 'surface', 181, None), (168.1, 'surface', 156, None)]; Postitalo vs the station: dx -141 dy -13 m (bearing 265), 76.6 m apart
#   007 Varsapuistikko vs Metsätalo dx +40 dy +84 m (bearing 25), 15.7 m apart (north); parks within 250 m of Metsätalo (m, m2, name, bearing): [(15.7, 1866, 'Varsapuistikko', '25 deg'), (46.9, 141378, 'Kaisaniemen puisto', '318 deg'), (48.0, 1900, None, '169 deg'), (128.2, 1010, None, '344 deg'), (168.8, 49768, 'Kaisaniemen kasvitieteellinen puutarha', '335 deg'), (176.1, 449, None, '165 deg'), (177.0, 453, None, '326 deg'), (238.3, 591, None, '168 deg')]; Metsätalo 9.9 m from Unioninkatu
#   008 piers in the map (m2, m from the Kaisaniemenlahti label): [(37, 206), (58, 234), (72, 309), (385, 69)]; the target is the largest
#   009 library vs the main building dx +12 dy +98 m (bearing 7), 31.9 m apart (north); Yliopistonkatu crosses the line between their centroids; main building 21.7 m from Senaatintori; library buildings: ['Kansalliskirjasto', 'Helsingin keskustakirjasto Oodi']
#   010 water areas within 400 m of Kiasma (m2, m from Kiasma): [(357, 0.0), (420, 5.1), (2615, 378.6)]; of the two next to it the larger (420 m2) is the target
#   011 trees nearest the Aleksis Kivi statue (m): [5.3, 26.9, 27.4, 28.6, 29.0]; the target is the first; statue vs Kansallisteatteri dx +5 dy -87 m (bearing 177), 38.6 m apart (in front, south); statue and tree inside Rautatientori
#   012 x-extents: Kiseleffin talo 380..407, target 404..429, Heleniuksen talo 437..477 (between, along x); Sofiankatu runs N->S at x 432-437 from Senaatintori, target 4.3 m west of it (right-hand side walking south); target vs Senaatintori dx -59 dy -72 m (bearing 220), 28.6 m apart (south-west); levels 2
#   013 unpaved pitches in the map (m2): [(956, 'unpaved'), (13637, 'unpaved')]; ratio 14.3x; the large one is 100% inside Kaisaniemen puisto; target 6.3 m from the Hakaniemi platform
#   014 10-level buildings in the map (m from Vanha Kauppahalli): [22.2, 111.8, 847.1, 1168.4]; the target is the first (osm:way/22462913)
# Run it rarely (a measurement, not a tuning target):
#   worlds bench run configs/bench/helsinki-unseen-v2.yaml
name: helsinki-unseen-v2
episodes:
  - episodes/helsinki_centre-unseen-v2.json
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
  # Furnish only what the budget can reach and see around each start (worlds_flow/sim/window.py),
  # not the whole map per scene seed; no target is a scene item, so the window applies.
  perception: {scene_extent: reach}
