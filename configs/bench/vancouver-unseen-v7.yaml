# vancouver-unseen-v7: 15 hand-written blind missions on vancouver (checked by worlds_flow.eval.mission_check).
# map data (c) OpenStreetMap contributors, ODbL. Verification per mission:
#   000 easy osm:way/23102299 - park/park Fraserview Park area 8223 m2; start 180 m; satisfying=['osm:way/23102299']
#   001 easy osm:way/149965272 - water/lake Cypress Pond area 1847 m2; start 203 m; satisfying=['osm:way/149965272']; gap to osm:way/316008597 0 m; inside Van Dusen Botanical Garden (way/316008597)
#   002 easy osm:way/47398606 - plaza/pedestrian Leg-in-boot Square area 1507 m2; start 226 m; satisfying=['osm:way/47398606']
#   003 easy osm:way/341691644 - swimming_pool/None Empire Pool area 751 m2; start 249 m; satisfying=['osm:way/341691644']; gap to osm:relation/1424987 0 m; inside UBC (relation/1424987)
#   004 easy osm:way/229739184 - place_of_worship/buddhist Tung Lin Kok Yuen Buddhist Temple area 1210 m2; start 272 m; satisfying=['osm:way/229739184']
#   005 medium osm:way/315695807 - water/pond Heather Pond area 507 m2; start 295 m; satisfying=['osm:way/315695807']; gap to osm:way/315700524 138 m; gap to osm:way/315700524 138 m; Cypress Pond 1847 m2 > 507 m2
#   006 medium osm:way/99135915 - parking/multi-storey Thunderbird Parkade area 10255 m2; start 318 m; satisfying=['osm:way/99135915']
#   007 medium osm:way/125089237 - pitch/bmx;mountain_biking;cycling Vanier Bike Park area 2162 m2; start 341 m; satisfying=['osm:way/125089237']; gap to osm:way/23198536 0 m
#   008 medium osm:way/165451422 - place_of_worship/christian Holy Trinity area 426 m2; start 364 m; satisfying=['osm:way/165451422']; gap to osm:way/165450791 1 m; Holy Trinity 426 m2 > Ukranian Orthodox Centre 415 m2
#   009 medium osm:way/89121115 - water/water Belugas area 524 m2; start 387 m; satisfying=['osm:way/89121115']; gap to osm:way/58305151 0 m
#   010 hard osm:way/23716772 - park/park Lynnmouth Park area 2934 m2; start 410 m; satisfying=['osm:way/23716772']; gap to osm:way/23716768 47 m; Harbourview Park 11545 m2: ratio 0.25
#   011 hard osm:way/326976675 - park/garden Shifting Growth Community Garden area 1852 m2; start 433 m; satisfying=['osm:way/326976675']; gap to osm:way/47398606 409 m
#   012 hard osm:way/288580199 - pitch/tennis  area 1161 m2; start 456 m; satisfying=['osm:way/288580199']; gap to osm:way/36895706 0 m; gap to osm:way/221401034 619 m; the only sport=tennis pitch inside Guelph Park (way/36895706)
#   013 hard osm:node/3248778038 - tree/None  area 0 m2; start 479 m; satisfying=['osm:node/3248778038']; gap to osm:way/28841984 1741 m
#   014 hard osm:way/123823123 - park/playground  area 506 m2; start 202 m; satisfying=['osm:way/123823123']; gap to osm:way/26378677 0 m; gap to osm:way/23592376 10 m; inside Oppenheimer Park: 1 baseball pitch (way/123823119), 1 playground (this)
name: vancouver-unseen-v7
episodes:
  - episodes/vancouver-unseen-v7.json
arms: [control]
budgets: [200]
workers: 1
executor: local
mission:
  flow: {seed: 0}
  agents: {backend: heuristic}
  contract: {action_budget: 200}
  perception: {scene_extent: reach}
