# The third unseen check set on porto_centre: 15 hand-written missions (5 easy / 5 medium / 5 hard),
# written blind to the reading/grounding rules, measured once by the lead. Annotators' habits: terse
# (000, 003, 004, 014); chatty (001, 005, 011); directions from a named place (007, 008, 013); sizes
# in m2 or against a football pitch (005, 009, 011, 013, 014); counting (012); storey counts (004,
# 009, 014); a superlative (010, 011, 012, 013). Map-only cues: names, relations (east of, south of,
# near, next to), areas, storeys, sport and parking tags; no colours. 12 of 15 targets are not
# buildings (parks, gardens, a fountain, a church, a square, car parks, a sports centre, a pitch, a
# pool). Each mission's facts are checked by `worlds bench check-missions`
# (worlds_flow.eval.mission_check); the numbers behind each (map data (c) OpenStreetMap
# contributors, ODbL):
#   000 osm:way/215304932 (easy): area 14815 m2; 470 park objects within 2.5 km, 1 meet the
#       plain facts; unique: True; start 320 m
#   001 osm:way/226642490 (easy): area 181 m2; 55 water objects within 2.5 km, 1 meet the plain
#       facts; unique: True; start 280 m
#   002 osm:way/211136672 (easy): area 1761 m2; 67 place_of_worship objects within 2.5 km, 1
#       meet the plain facts; unique: True; start 360 m
#   003 osm:way/710522678 (easy): area 5372 m2; 1219 plaza objects within 2.5 km, 1 meet the
#       plain facts; unique: True; start 250 m
#   004 osm:way/210558069 (easy): area 323 m2; building:levels 6; 10983 building objects within
#       2.5 km, 1 meet the plain facts; unique: True; start 300 m
#   005 osm:way/36910065 (medium): area 10875 m2; 437 park objects within 2.5 km, 1 meet the
#       plain facts; unique: True; start 400 m
#   006 osm:way/649275711 (medium): area 1232 m2; 305 parking objects within 2.5 km, 1 meet the
#       plain facts; unique: True; start 330 m
#   007 osm:way/27293329 (medium): area 3815 m2; east_of Praça de Táxis do Campo 24 de Agosto: 9
#       m apart; 445 park objects within 2.5 km, 1 meet the plain facts; unique: True; start 420
#       m
#   008 osm:way/467554836 (medium): area 1634 m2; near Terminal Rodoviário da Batalha: 0 m
#       apart; 37 pitch objects within 2.5 km, 1 meet the plain facts; unique: True; start 230 m
#   009 osm:way/210571326 (medium): area 227 m2; building:levels 6; 10983 building objects
#       within 2.5 km, 1 meet the plain facts; unique: True; start 380 m
#   010 osm:way/465963664 (hard): area 400 m2; distance Igreja de Nossa Senhora da Esperança: 12
#       m apart; 37 pitch objects within 2.5 km, 17 meet the plain facts; next nearest: 19 m,
#       152 m; unique: True; start 300 m
#   011 osm:relation/3225191 (hard): area 5976 m2; near Sé do Porto: 51 m apart; 470 park
#       objects within 2.5 km, 1 meet the plain facts; unique: True; start 350 m
#   012 osm:way/776629197 (hard): area 198 m2; 4 swimming_pool objects within 2.5 km, 1 meet the
#       plain facts; unique: True; start 260 m
#   013 osm:way/221054424 (hard): area 1374 m2; south_of Jardim de São Lázaro: 124 m apart;
#       distance Jardim de São Lázaro: 124 m apart; 305 parking objects within 2.5 km, 4 meet
#       the plain facts; next nearest: 1339 m, 1948 m; unique: True; start 310 m
#   014 osm:relation/5424595 (hard): area 3055 m2; next_to Igreja de São Francisco: 0 m apart;
#       building:levels 4; 10983 building objects within 2.5 km, 1 meet the plain facts; unique:
#       True; start 440 m
name: porto-unseen-v3
episodes:
  - episodes/porto_centre-unseen-v3.json
arms: [control]
budgets: [200]
workers: 1
executor: local
mission:
  flow: {seed: 0}
  agents: {backend: heuristic}
  contract: {action_budget: 200}
  perception: {scene_extent: reach}
