# A fifth unseen check set on london_city: 15 hand-written missions (5 easy, 5 medium, 5 hard),
# written like CityRefer descriptions with map-only cues: names (Gray's Inn Fields, New Street
# Square, Golden Lane Pool, St Mary-le-Bow, Middle Temple Garden), relations - west of, south of,
# south-west of, north of, on the south side of, at the end of, along, next to, inside, between -,
# sizes against real areas (> 1 ha, < 1000 m2, about 700 / 1400 m2, > 1000 m2), storey counts (6, 9),
# tags (residential flats, surface car park, football pitches, industrial plot), superlatives
# (larger, smaller, closest to, tallest); no colours. Targets: 12 that are not buildings (park x2,
# garden, playground, plaza x2, swimming pool, car park, substation plot, lake, football pitch,
# tree) and 3 buildings (a church, a block of flats, a nine-storey building), none of them a target of
# london_city-v1 or london-unseen v1-v4. Written by a helper (blind11) blind to the grounding and
# reading rules (issue 11); keep it out of rule development. Every stated fact is in meta.facts
# and verified on the map with a uniqueness check against look-alikes:
#   worlds bench check-missions configs/bench/episodes/london_city-unseen-v5.json
# and each directional / between / superlative / size fact was also measured by hand over the
# SWS (distances in metres, local ENU; the same lines are in each mission's meta.verified):
#   000 Gray's Inn Fields west of Gray's Inn (way/314262879): centroid offset dx -92 dy +47 m (bearing 297); area 12708 m2 (> 1 ha)
#   001 New Fetter Lane's south end (-369, -120) is 8.8 m from New Street Square
#   002 Golden Lane Pool node inside the Golden Lane Estate polygon; the map's only swimming pool
#   003 St Mary-le-Bow 9.5 m from Cheapside; centroid y -363 vs the street's -332 at its x (south side)
#   004 Middle Temple Garden south of Middle Temple Hall: dx +6 dy -84 m (bearing 176); 9.6 m from Victoria Embankment
#   005 playground touches the football ground (0 m), inside the Bourne Estate; the map's other playground is 103 m outside the estate
#   006 car park north of Middle Temple Hall: dx -18 dy +60 m (bearing 343), 31 m away, 824 m2; other car parks within 200 m: 130 m (3047 m2), 173 m, 181 m
#   007 flats touch Mount Pleasant (0 m), 6 levels, 1392 m2; no other 6-level building within 30 m of the street
#   008 substation x 698..729 at Beech Street's east end (street x 438..729), 1.8 m from it, 686 m2; no other industrial plot within 100 m
#   009 gardens south-west of Two Temple Place: dx -41 dy -45 m (bearing 223); 9 m from Victoria Embankment
#   010 the two lakes > 500 m2 within 500 m: relation/2094128 3139 m2 (0 m from Lakeside Terrace) and way/34040012 2757 m2 (49 m)
#   011 pitches at the school: two sport=soccer (844 m2, 353 m2) and one untagged playground pitch (1616 m2); target 41 m from the Thames
#   012 Peter's Hill projects at 0.42 of the cathedral->bridge segment, 11 m off it; 1578 m2; the other plazas near the segment are 182 and 430 m2
#   013 8 trees in St Johns Garden; nearest the Goldsmiths' Centre 20 m, next 29 m, 38 m
#   014 buildings within 15 m of Fleet Street with levels: 41; top 9 (target, 8.6 m from the street), then 8, 7, 6
# Run it rarely (a measurement, not a tuning target):
#   worlds bench run configs/bench/london-unseen-v5.yaml
name: london-unseen-v5
episodes:
  - episodes/london_city-unseen-v5.json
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
