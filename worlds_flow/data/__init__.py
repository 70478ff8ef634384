"""Bundled data: the embedded demo map (© OpenStreetMap contributors, ODbL 1.0)."""
