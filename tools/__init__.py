"""Tool nodes: SWS retrieval (Find, Inspect, record), perception (observe), the MAVLink actuator."""
