# willow_2010: a floor plan made from a real map in the data directory (MRSLAM_DATA_DIR,
# default ../shared; see its PROVENANCE.md), read from there and never committed. Unknown and
# occupied cells are walls; the robots start as far apart as the free
# space allows. Data half: validation (docs/data_split.md).
name: willow_2010
floor_plan: {image: data:maps/willow_2010/willow-2010-02-18-0.10.yaml, unknown_as_wall: true}
robots:
  - {name: Jade, pose: far_apart}
  - {name: Luna, pose: far_apart}
  - {name: Mars, pose: far_apart}
time_limit: 1800
seed: 1
