# A named building by relation: the large block just east of Helsinki Cathedral (Senate Square).
# Demo map (Helsinki centre, © OpenStreetMap contributors, ODbL). Start 292 m SW of the target,
# 50 m above ground. The target is for scoring only: the agents never see it.
mission:
  name: helsinki-cathedral-east
  instruction: >-
    Find the large building right next to Helsingin tuomiokirkko, the white cathedral,
    on its east side.
  map: demo
  scene_seed: 3
  start: {lat: 60.168347, lon: 24.949827, z: 50.0, yaw_deg: 45.0}
  target:
    object_id: osm:way/22115431
    description: building (2320 m²) 50 m east of the cathedral
flow:
  seed: 0
  reasoners: {launched: 5, retained: 3, order: deterministic}
  max_extensions: 2
agents:
  backend: heuristic
