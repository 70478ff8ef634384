# A parking lot by relation to a named building: the surface lot west of Helsinki Central
# railway station. Demo map (© OpenStreetMap contributors, ODbL). Start 297 m SE of the target,
# 50 m above ground. The target is for scoring only.
mission:
  name: helsinki-station-parking
  instruction: >-
    Go to the parking lot on the west side of Helsingin päärautatieasema, the central
    railway station.
  map: demo
  scene_seed: 1
  start: {lat: 60.169906, lon: 24.942664, z: 50.0, yaw_deg: 135.0}
  target:
    object_id: osm:way/27558514
    description: surface parking (1035 m²) 105 m west of the station building
flow:
  seed: 0
  reasoners: {launched: 5, retained: 3, order: deterministic}
  max_extensions: 2
agents:
  backend: heuristic
