# The fourth unseen check set on helsinki_centre: 15 hand-written missions (5 easy / 5 medium /
# 5 hard), written blind to the grounding and reading rules (issue 11) and measured once by the
# lead. Annotators' habits: terse (001, 004, 006, 012); chatty (003, 009, 014); directions from a
# street (003, along Yrjönkatu); sizes against real areas (002, 005, 007, 008, 009, 010, 011, 012)
# and against other objects (007, bigger than the park's other ponds); counting (008 two pieces,
# 011 two tiny parks, 013 two Kluuvi car parks); storey counts (014, 9 storeys). Map-only cues:
# names in Finnish, Swedish or English as the map has them (name, name:en, loc_name); relations -
# north of, south of, east of, inside, near, next to, containing -; tags (sport=swimming,
# parking=surface / underground); superlatives (larger of two pieces, bigger of two parks, closest
# to the cathedral); no colours. Fourteen targets are not buildings (a cathedral, a statue, a
# botanical garden, a swimming hall, three plazas, a clock tower, a pond, a college campus, a
# pitch, a park, two car parks) and none is a target of any earlier set on any map.
# target_xy is worlds_flow.geo.commitment_point(footprint), where CityNav measures success.
# Every stated fact is checked on the map with a uniqueness check against look-alikes:
#   worlds bench check-missions configs/bench/episodes/helsinki_centre-unseen-v4.json   (15/15)
# Each mission's verification line (gaps footprint-to-footprint metres, for a road the nearest
# segment of that name; dx, dy commitment-point offsets in the local frame, +y north; also in
# each mission's meta.verified):
#   000 (easy) osm:way/419479428 Helsinki Cathedral: place_of_worship/christian area 2225 m2; north_of Senaatintori (gap 39 m, dx -13 dy +97); 8 objects of class place_of_worship within 2.5 km, only the target meets every fact
#   001 (easy) osm:node/1376320186 Havis Amanda statue: poi/artwork area 0 m2; 571 objects of class poi within 2.5 km, only the target meets every fact
#   002 (easy) osm:way/122869882 Kaisaniemi Botanical Garden: park/garden area 49768 m2; east_of Kaisaniemen puisto (gap 0 m, dx +73 dy +50); 17 objects of class park within 2.5 km, only the target meets every fact
#   003 (easy) osm:node/1380976609 Yrjönkatu swimming hall: pitch/swimming area 0 m2; near Yrjönkatu (gap 39 m); 10 objects of class pitch within 2.5 km, only the target meets every fact
#   004 (easy) osm:way/18379563 Kompassitaso square: plaza/square area 998 m2; near Helsingin päärautatieasema (gap 20 m); 42 objects of class plaza within 2.5 km, only the target meets every fact
#   005 (medium) osm:way/86635967 Ylioppilasaukio (Perunatori): plaza/pedestrian area 1301 m2; next_to Vanha ylioppilastalo (gap 0 m); 42 objects of class plaza within 2.5 km, only the target meets every fact
#   006 (medium) osm:way/396373370 railway station clock tower: landuse/tower area 98 m2; near Helsingin päärautatieasema (gap 0 m); 141 objects of class landuse within 2.5 km, only the target meets every fact
#   007 (medium) osm:way/122872077 pond in Kaisaniemi Park: water/basin area 2615 m2; inside Kaisaniemen puisto (gap 0 m); 15 objects of class water within 2.5 km, only the target meets every fact; other water inside Kaisaniemen puisto: 127, 104, 61, 42 and 10 m2
#   008 (hard) osm:way/457665104 larger part of Tekla Hultinin aukio: plaza/pedestrian area 1273 m2; next_to Sanomatalo (gap 0 m); superlative area max over 1: osm:way/457665104 1273; 42 objects of class plaza within 2.5 km, only the target meets every fact; the other piece osm:way/364259172 is 444 m2
#   009 (medium) osm:way/446178811 Swedish School of Social Sciences campus: school/college area 9010 m2; east_of Kaisaniemen puisto (gap 97 m, dx +353 dy -211); 9 objects of class school within 2.5 km, only the target meets every fact
#   010 (hard) osm:way/644615098 unnamed pitch in Kaisaniemi Park: pitch/pitch area 1459 m2; inside Kaisaniemen puisto (gap 0 m); next_to osm:way/591152156 (gap 0 m); 10 objects of class pitch within 2.5 km, only the target meets every fact
#   011 (hard) osm:way/33186016 small park with the Alexander I memorial: park/park area 591 m2; next_to Helsingin yliopisto (gap 0 m); contains Aleksanteri I (gap 0 m); 17 objects of class park within 2.5 km, only the target meets every fact; parks next_to Helsingin yliopisto: 591 (target), 449, 1900 m2
#   012 (hard) osm:way/149119262 small surface car park nearest the cathedral: parking/surface area 212 m2; superlative distance min over 6: osm:way/149119262 62, osm:way/33185676 68, osm:way/33185672 94; 36 objects of class parking within 2.5 km, only the target meets every fact
#   013 (hard) osm:node/277401804 Kluuvi underground car park (south entrance): parking/underground area 0 m2; south_of Porthania (gap 181 m, dx +60 dy -203); 36 objects of class parking within 2.5 km, only the target meets every fact
#   014 (medium) osm:way/122595236 nine-storey building by Tekla Hultinin aukio: building/retail area 4202 m2, 9 levels; next_to Tekla Hultinin aukio (gap 0 m); 450 objects of class building within 2.5 km, only the target meets every fact
name: helsinki-unseen-v4
episodes:
  - episodes/helsinki_centre-unseen-v4.json
arms: [control]
budgets: [200]
workers: 1
executor: local
mission:
  flow: {seed: 0}
  agents: {backend: heuristic}
  contract: {action_budget: 200}
  perception: {scene_extent: reach}
