# A vehicle absent from the map (a scene vehicle): the only yellow SUV in the surface lot west of
# Helsinki Central railway station, in scene seed 1. Demo map (© OpenStreetMap contributors,
# ODbL). Start 300 m NW of the target, 50 m above ground. The target is for scoring only.
mission:
  name: helsinki-yellow-suv
  instruction: >-
    My yellow SUV is parked in the parking lot west of Helsingin päärautatieasema,
    the central railway station. Find it.
  map: demo
  scene_seed: 1
  start: {lat: 60.174041, lon: 24.935991, z: 50.0, yaw_deg: 300.0}
  target:
    object_id: scene:vehicle/26
    description: yellow SUV in parking osm:way/27558514 (scene seed 1)
flow:
  seed: 0
  reasoners: {launched: 5, retained: 3, order: deterministic}
  max_extensions: 2
agents:
  backend: heuristic
