# A named building on a city-sized map (vancouver: 18 x 14 km, © OpenStreetMap contributors, ODbL;
# needs ../shared/data): the Vancouver Post Office, 320 m from the start, 50 m above ground. The
# target is for scoring only. With a 200-action budget the drone can reach and see at most ~1.2 km
# around its start, so the synthetic scene is generated over that square (`scene_extent: reach`,
# worlds_flow/sim/window.py) instead of the whole city (~464 k scene items, ~1.5 min per seed).
mission:
  name: vancouver-post-office
  instruction: >-
    The Vancouver Post Office, the 5-story block on Dunsmuir Street between Homer Street and
    Hamilton Street.
  map: vancouver
  scene_seed: 1
  start: {lat: 49.278160, lon: -123.115277, z: 50.0, yaw_deg: 20.0}
  target:
    object_id: osm:way/50259711
    description: building "Vancouver Post Office" (5 levels)
flow:
  seed: 0
agents:
  backend: heuristic
contract:
  action_budget: 200
perception:
  scene_extent: reach
