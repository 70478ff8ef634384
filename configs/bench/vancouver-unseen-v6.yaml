# vancouver-unseen-v6: 15 hand-written missions on vancouver, written blind to the reading and
# grounding rules (issue 11); 13 of 15 targets are not buildings. Every stated fact was checked by
# geometry over the SWS (`worlds bench check-missions`); each mission's verification line:
#   000 [easy] baseball pitch in Riley Park: the only baseball pitch inside Riley Park (way/22824179); 4488 m2
#   001 [hard] smallest baseball pitch in Carnarvon Park: 3 baseball pitches inside Carnarvon Park: 2428, 2409 and 1979 m2 (target, the smallest)
#   002 [easy] swimming pool in Carnarvon Park: the only swimming pool inside Carnarvon Park; 452 m2
#   003 [hard] cricket pitch in Connaught Park: largest of the 8 pitches inside Connaught Park: 13480 m2 (next 6172 m2); sport=cricket
#   004 [medium] tennis courts in Memorial Park West: the only tennis pitch inside Memorial Park West; near (20.7 m) Dunbar Lawn Bowling; 3277 m2
#   005 [easy] Dunbar Lawn Bowling: named pitch (sport=bowls), 1733 m2
#   006 [hard] smaller bowls pitch in Trimble Park: 2 bowls pitches inside Trimble Park: 1272 m2 (target) and 1401 m2
#   007 [hard] baseball pitch nearest Douglas Park Community Centre: 4 baseball pitches inside Douglas Park (1949, 3421, 3351, 3525 m2); the target (3421 m2) is 13.4 m from Douglas Park Community Centre, the others 57.5, 84.3, 93.0 m
#   008 [hard] larger pond in Strathcona Park: 2 ponds inside Strathcona Park: 371 m2 (target) and 14 m2
#   009 [medium] pond in Charleson Park: the only water inside Charleson Park; 2673 m2
#   010 [easy] Shaughnessy Lake: named water (lake), 4066 m2
#   011 [medium] parking lot in Hadden Park: the only parking inside Hadden Park; touches (0.0 m) the Vancouver Maritime Museum; 2316 m2
#   012 [medium] plaza in Robson Park: the only plaza inside Robson Park; 21.7 m from East 13th Avenue; 562 m2 (two 261 m2 doubles courts = 522 m2)
#   013 [easy] 30-storey tower by Harbour Green Park: building:levels 30, 21.5 m from Harbour Green Park (near), no other 30-storey building near it; 831 m2
#   014 [medium] 10-storey building by English Bay Beach Park: building:levels 10, 13.3 m from English Bay Beach Park (near), no other 10-storey building near it; 412 m2
# Map data (c) OpenStreetMap contributors, ODbL.
name: vancouver-unseen-v6
episodes:
  - episodes/vancouver-unseen-v6.json
arms: [control]
budgets: [200]
workers: 1
executor: local
mission:
  flow: {seed: 0}
  agents: {backend: heuristic}
  contract: {action_budget: 200}
  perception: {scene_extent: reach}
