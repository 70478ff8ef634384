"""Flight settings and the ArduPilot SITL launcher (the real peer the actuator flies against)."""
