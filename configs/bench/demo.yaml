# The embedded demo map only (no ../shared needed): the quick benchmark.
name: demo-v1
episodes:
  - episodes/demo-v1.json
episodes_per_set: 24
arms: [control, k1, k2, k4, k8, no_examiner, commit_first, nearest_match]
budgets: [200, 100]
workers: 1
executor: local
mission:
  flow: {seed: 0}
  agents: {backend: heuristic}
