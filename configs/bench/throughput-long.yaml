# A longer throughput run for `worlds bench scaling` (issue 14): the real-map mission suite and the
# four synthetic sets, 139 episodes of the control arm, so the workers' start-up (paid once per
# worker) is a smaller share of the wall than on real-maps' 43. No unseen or blind set is in it.
#   worlds bench scaling configs/bench/throughput-long.yaml --episodes 100 --executors local,ray
# (--episodes caps each set: 100 keeps every episode of all five).
name: throughput-long
episodes:
  - episodes/real-maps-v1.json
  - episodes/demo-v1.json
  - episodes/london_city-v1.json
  - episodes/munich_altstadt-v1.json
  - episodes/porto_centre-v1.json
arms: [control]
budgets: [200]
workers: 1
executor: local
mission:
  flow: {seed: 0}
  agents: {backend: heuristic}
  contract: {action_budget: 200}
