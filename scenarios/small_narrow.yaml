# The small flat with a closet behind a 0.2 m slot (tools/make_floor_plans.py): the robots
# see into it and cannot enter it, so its frontiers are left as too narrow and the run still
# ends by itself.
name: small_narrow
floor_plan: {image: small_narrow.png, resolution: 0.05}
robots:
  - {name: Jade, pose: [1.0, 1.0, 0.0]}
  - {name: Luna, pose: [1.5, 1.0, 1.57]}
time_limit: 150
seed: 1
