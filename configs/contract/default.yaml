# The sensing/navigation contract κ (paper §III-A), as worlds_flow.planning.contract.Contract reads
# it (load_contract). Every key is optional; these are the defaults. Unknown keys are errors.

observation:               # north-up orthographic views
  gsd_m: 0.1               # source raster ground sampling distance, metres per pixel
  max_render_px: 2048      # the crop is capped at this many pixels ...
  image_px: 2016           # ... then resampled to image_px × image_px
  footprint_factor: 2.0    # footprint width = factor × height above ground (nominal 90° FOV)
  alt_min_m: 10.0          # views fly between these heights above ground
  alt_max_m: 120.0

motion:                    # CityNav's discrete actions (turn applied before the move)
  forward_m: 5.0
  turn_deg: 30.0
  vertical_m: 2.0
  speed_m_s: 5.0           # cruise speed for flight-time estimates
  climb_m_s: 2.0           # climb/descent rate; a leg takes max(horizontal/speed, |dz|/climb)
  dwell_s: 2.0             # hover time per stop to capture the view (also the mission hold time)

coverage:                  # the tour planner's coverage rule (worlds_flow/planning/views.py)
  margin_m: 2.0            # the object's bbox must lie this far inside the footprint
  point_radius_m: 5.0      # a point object (POI, tree) is a disc of this radius
  line_halfwidth_m: 4.0    # a line object (road, waterway) is a corridor of this half-width
  min_object_px: 16.0      # its smallest dimension must span this many delivered pixels
  tile_overlap_m: 5.0      # overlap between tiles of an object larger than the largest footprint
  merge_steps: 64          # growth steps per seed when building merged (multi-object) views

# The action budget the policy plans its sensing under (CityNav: 200 actions of 5 m / 30° / 2 m).
# Unset (null): tours and extensions are not trimmed. Set: the tour drops the stops over the
# lowest-ranked candidates and the Judge skips an extension until the estimated cost of the stops
# plus the commitment leg fits the budget less budget_margin (worlds_flow/planning/budget.py).
action_budget: null
budget_margin: 0.1         # share of the budget kept in reserve for estimate errors

# Map-to-world transform: the local ENU frame's origin. Normally left out and taken from the
# prior map's frame (Contract.with_frame(prior.frame)).
# origin_lat: 51.517
# origin_lon: -0.1037
