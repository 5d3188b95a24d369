# The small flat with Jade's start boxed in on three sides and chairs strewn around
# (tools/make_floor_plans.py): Jade has to back out of a pocket narrower than the planner's
# clearance before it can explore.
name: small_clutter
floor_plan: {image: small_clutter.png, resolution: 0.05}
robots:
  - {name: Jade, pose: [0.98, 1.0, 0.0]}
  - {name: Luna, pose: [2.5, 1.5, 1.57]}
time_limit: 150
seed: 1
