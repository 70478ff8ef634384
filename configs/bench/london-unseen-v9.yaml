# The ninth unseen check set on london_city: 20 hand-written missions (7 easy / 7 medium / 6 hard),
# the round's end-of-round generality check, measured once by the lead after the round's fixes.
# Annotators' habits: terse (000, 007); chatty (001, 009, 017); directions from a street (002,
# 005, 010, 012, 019); sizes against real areas / in m2 (006, 008, 018); counting (004, 014);
# storey counts (015, 016); a tag (013, denomination); a superlative (011); plain one-liner (003).
# Map-only cues: names; relations - next to, near, inside, contains, east of, west of, south of,
# across from, at the corner of two streets -; storey counts (5, 4); a tag (presbyterian); sizes
# in m2; superlatives (biggest church, smaller of two gardens); counts (one fountain, two
# gardens); no colours. Sixteen targets are not buildings (gardens, parks, a lawn, a plaza, a car
# park, two fountains, churches) and none is a target of any earlier set on any map.
# Written blind to the grounding and reading rules (issue 11). target_xy is
# worlds_flow.geo.commitment_point(footprint), where CityNav measures success.
# Every stated fact is checked on the map with a uniqueness check against look-alikes:
#   worlds bench check-missions configs/bench/episodes/london_city-unseen-v9.json   (20/20)
# and each directional / size / superlative / count fact by hand over the SWS (gaps are
# footprint-to-footprint metres, offsets commitment-point dx, dy of target minus anchor in the
# local frame, +y north; each mission's line is also in its meta.verified):
#   000 25 Cannon Street Gardens, garden 1020 m2 (name).
#   001 St John Zachary park 681 m2, next_to Gresham Street: gap 4.7 m, dx -21 dy +23.
#   002 Elm Court garden 318 m2; near Middle Temple Lane: gap 22.0 m; next_to Elm Court Fountain:
#       gap 0.0 m.
#   003 St Anne Blackfriars Ireland Yard garden 218 m2, next_to St Ann's Vestry Hall: gap 0.0 m.
#   004 Fountain Court (osm:relation/8033769) holds 1 amenity=fountain (the target, 4 m2, inside).
#   005 London's first drinking fountain (node): near St Sepulchre's Church gap 12.7 m; next_to
#       Holborn Viaduct gap 9.8 m.
#   006 lawn 429 m2 inside Festival Gardens (gap 0.0 m); east_of St Paul's Cathedral: gap 53.3 m,
#       dx +116 dy -67.
#   007 Bishop's Court plaza 870 m2, west_of Paternoster Square: gap 0.0 m, dx -69 dy -25.
#   008 car park 404 m2, the only one next_to both Roscoe Street (gap 0.0 m) and Peabody Estate
#       (gap 0.0 m).
#   009 unnamed park 853 m2 inside Golden Lane Estate; east_of Golden Lane Leisure Centre: gap
#       28.6 m, dx +62 dy +17.
#   010 park 1492 m2 near West Smithfield (gap 14.4 m); south_of Smithfield Car Park node: gap
#       8.7 m, dx +12 dy -28.
#   011 St Paul's Cathedral 7919 m2, largest place_of_worship on the map (next: St
#       Bartholomew-The Great 1441 m2).
#   012 Saint Nicholas Cole Abbey: across_from Financial Times gap 8.9 m, dx -43 dy -29; near
#       Queen Victoria Street gap 10.0 m.
#   013 Jewin Welsh Presbyterian Church (denomination=presbyterian) 477 m2, next_to Fann Street:
#       gap 4.7 m; no other presbyterian place of worship on Fann Street.
#   014 gardens near Monkwell Square: 2 (3267 m2 and the target 513 m2, the smaller); east_of
#       Barber-Surgeons' Hall: gap 13.3 m, dx +33 dy -4.
#   015 City of London School for Girls, 5 levels, 2026 m2, next_to Saint Giles' Terrace: gap 0.0 m.
#   016 Charterhouse Square School, 4 levels, 115 m2, amenity=school, next_to Charterhouse Square
#       road: gap 7.0 m, dx +23 dy -7.
#   017 Golden Lane Leisure Centre 990 m2; the Golden Lane Pool node lies inside its footprint.
#   018 Maughan Library (King's College London) 4349 m2, next_to Chancery Lane: gap 8.4 m.
#   019 St Brides 681 m2: next_to Bride Lane gap 3.5 m and St. Bride's Avenue gap 0.0 m.
name: london-unseen-v9
episodes:
  - episodes/london_city-unseen-v9.json
arms: [control]
budgets: [200]
workers: 1
executor: local
mission:
  flow: {seed: 0}
  agents: {backend: heuristic}
  contract: {action_budget: 200}
  perception: {scene_extent: reach}
