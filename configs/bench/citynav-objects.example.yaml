# Format example of a CityNav objects file (worlds-citynav-objects/1); see
# worlds_flow/eval/episodes.py. CityNav's episodes live in SensatUrban's local frame over 3-D
# reconstructions of Birmingham and Cambridge; to run one here, say which OSM map stands for each
# block and how SensatUrban xy maps into that map's local ENU frame:
#   local = R(rotation_deg) . (x, y) + offset_xy        ground_z: SensatUrban z of the ground
# The binding below is a FORMAT EXAMPLE (it places the block on the demo map): it is not a real
# registration of Birmingham block 1. Use with:
#   worlds eval episodes show ../shared/data/citynav/sample_episodes.json \
#       --citynav-objects configs/bench/citynav-objects.example.yaml
format: worlds-citynav-objects/1
maps:
  birmingham_block_1:
    map: demo
    offset_xy: [-200.0, -600.0]
    rotation_deg: 0.0
    ground_z: 16.04
objects:            # optional CityRefer object annotations ("<map_name>/<object_id>")
  birmingham_block_1/1:
    cls: building
    name: null
    footprint: [[28.0, 556.0], [46.0, 556.0], [46.0, 571.0], [28.0, 571.0]]
