"""The MAVLink actuator (pymavlink, LGPL: imported, never vendored): link, commands, mission
protocol, geofence, the vehicle's flight sequence, and the flight observer tool node."""
