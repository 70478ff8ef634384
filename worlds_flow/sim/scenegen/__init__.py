"""The scene generator (`generate.generate_scene`), by concept: the site every generator works on
(the prior's roads and blockers, the seeded streams, drafts), vehicles (lot stalls with their
markings, kerbs), landscape (pools, courts, trees) and surfaces (roofs, area colours). The truth
layer they produce is `worlds_flow.sim.scene.Scene`."""
