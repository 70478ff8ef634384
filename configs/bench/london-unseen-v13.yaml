# The thirteenth unseen check set on london_city: 20 hand-written missions (6 easy / 7 medium /
# 7 hard), the round's end-of-round generality check, kept unmeasured on its branch until every fix
# of the session has landed, then measured once by the lead. Several annotators' habits: terse
# (000, 006, 007, 014, 019); chatty (001, 009, 012); directions from a street (005, 010, 018);
# a size against a real area (004, a tenth of Carter Lane Gardens; sizes in m2 in 001, 002, 003,
# 008, 012, 015); counting (010 three car parks, 013 two plazas, 016 four lawns); storey counts
# (017, 018: eight; 019: four); relations between two named anchors (003, 011, 015); 002 and 008
# are plain one-liners. Map-only cues: names; relations - next to, between, near, inside, on /
# off / along a street -; storey counts; tags (private access, a football pitch as anchor); sizes;
# superlatives (larger of the two, closest to, middle-sized of three); no colours or appearance.
# Seventeen targets are not buildings (eleven gardens and lawns, two car parks, three plazas, a
# church) and none is a target of any earlier set on any map. Written blind to the grounding and
# reading rules (issue 11). target_xy is worlds_flow.geo.commitment_point(footprint), where CityNav
# measures success; starts are 170-451 m from the target, over the map, at 50 m AGL.
# Every stated fact is checked on the map with a uniqueness check against look-alikes:
#   worlds bench check-missions configs/bench/episodes/london_city-unseen-v13.json   (20/20)
# and each relation / size / count / superlative by hand over the SWS (gaps are footprint-to-
# footprint metres; a street's gap is to its nearest segment of that name; each line is also the
# mission's meta.verified):
#   000 osm:way/30610281 (place_of_worship): area 859 m2; the only place of worship named Saint Andrew within 2.5 km.
#   001 osm:way/779528963 (park): area 604 m2; next_to Staple Inn Hall (gap 0.0 m); access=private.
#   002 osm:way/314262876 (park): area 334 m2; next_to the surface car park osm:relation/4222888 (gap 0.0 m).
#   003 osm:way/366444255 (park): area 420 m2; between Fidelity International (gap 0.0 m); between The Old Change Bar & Kitchen (gap 1.3 m).
#   004 osm:way/327242732 (park): area 294 m2; next_to One New Change (gap 0.0 m); Carter Lane Gardens 2892 m2, ratio 0.10.
#   005 osm:way/424725976 (park): area 176 m2; next_to St Vedast (gap 0.0 m); near Foster Lane (gap 13.0 m).
#   006 osm:way/599284114 (park): area 256 m2; next_to City of London School for Girls (gap 0.0 m); access=private.
#   007 osm:way/524448289 (park): area 283 m2; next_to St. James Garlickhythe (gap 0.6 m).
#   008 osm:way/161358094 (park): area 140 m2; near Cleary Gardens (gap 32.7 m); near Queen Victoria Street (gap 2.3 m).
#   009 osm:way/518855398 (park): area 196 m2; between Ironmongers Hall (gap 1.7 m); between the soccer pitch osm:way/257772531 (gap 13.6 m).
#   010 osm:way/623417652 (parking): area 204 m2; near Back Hill Substation (gap 11.0 m); car parks near the substation: 204 m2 (target), 925 m2, 91 m2 (three).
#   011 osm:way/172306219 (parking): area 148 m2; between Saint Andrew (gap 1.0 m); between St Andrew's Courthouse (gap 1.7 m); access=private.
#   012 osm:way/34040005 (plaza): area 2630 m2; next_to Barbican Centre (gap 0.0 m); the other plaza next to the Barbican Centre: osm:relation/5475085 6442 m2; Lakeside Terrace 2026 m2.
#   013 osm:way/192818345 (plaza): area 2470 m2; near Golden Lane Estate (gap 0.0 m); near Fann Street (gap 4.7 m); plazas near the estate: 2470 m2 (target), 1610 m2 (two).
#   014 osm:way/128459714 (plaza): area 1463 m2; next_to Temple Church (gap 0.0 m).
#   015 osm:way/172652488 (grass): area 174 m2; between Festival Gardens (gap 4.3 m); between St Paul's Churchyard (gap 3.7 m).
#   016 osm:way/170205803 (grass): area 222 m2; inside Postman's Park (gap 0.0 m); lawns inside Postman's Park: four (68, 222, 296, 410 m2); to The Exchange 31.7 m (target), 41.5, 42.7, 44.9 m.
#   017 osm:way/4364085 (building): area 4155 m2; levels 8; near Holborn Circus (gap 60.9 m).
#   018 osm:way/172122694 (building): area 2519 m2; levels 8; near St Vedast (gap 10.3 m); near Cheapside (gap 19.1 m).
#   019 osm:way/193100742 (building): area 2916 m2; levels 4; next_to The Shakespeare (gap 0.0 m).
name: london-unseen-v13
episodes:
  - episodes/london_city-unseen-v13.json
arms: [control]
budgets: [200]
workers: 1
executor: local
mission:
  flow: {seed: 0}
  agents: {backend: heuristic}
  contract: {action_budget: 200}
  perception: {scene_extent: reach}
