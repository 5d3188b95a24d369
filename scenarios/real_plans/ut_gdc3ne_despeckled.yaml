# ut_gdc3ne_despeckled: a floor plan made from a real map in the data directory (MRSLAM_DATA_DIR,
# default ../shared; see its PROVENANCE.md), read from there and never committed. Unknown and
# occupied cells are walls, and wall blobs under 40 cells are removed; the robots start as
# far apart as the free space allows. Data half: tuning (docs/data_split.md).
name: ut_gdc3ne_despeckled
floor_plan: {image: data:maps/ut_gdc3/3ne.yaml, unknown_as_wall: true, despeckle_cells: 40}
robots:
  - {name: Jade, pose: far_apart}
  - {name: Luna, pose: far_apart}
  - {name: Mars, pose: far_apart}
time_limit: 1800
seed: 1
