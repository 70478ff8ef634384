# The synthetic benchmark: fixed, versioned episode sets on real OSM maps (demo always; the three
# ../shared maps) with the seeded truth layer, every arm on the same episode ids (paired).
# worlds bench run configs/bench/synthetic.yaml [--arms control,k1] [--episodes N] [--workers N]
name: synthetic-v1
episodes:
  - episodes/demo-v1.json
  - episodes/london_city-v1.json
  - episodes/munich_altstadt-v1.json
  - episodes/porto_centre-v1.json
episodes_per_set: 24
arms: [control, k1, k2, k4, k8, no_examiner, commit_first, nearest_match]
budgets: [200, 100]          # primary first; 100 replays the same recorded decisions
workers: 1
executor: local              # or ray (ray_address: auto / ray://host:10001 joins a cluster)
mission:                     # base keys for every episode's mission config
  flow: {seed: 0}
  agents: {backend: heuristic}
