"""Evaluation (paper §IV-A), outside the policy graph: recorded decisions in, scores out.

- `executor`: CityNav's discrete actions replaying sensing stops and the commitment leg under an
  action budget (200 primary, 100 as a replay); leg arrival errors.
- `metrics`: SR, OSR, SPL and navigation error (planar, 20 m radius).
- `episodes`: our JSON/YAML episode sets and CityNav's official records (+ objects file).
- `generator`: fixed, versioned synthetic episode sets on real maps with the scene truth layer.
- `outcome` / `arms`: the one recorded-decisions shape and the benchmark arms producing it.
- `suite`: arms over episodes, local process pool or Ray, resumable; `report`: tables and plots;
  `score`: one run scored again (`worlds eval score`).
"""
