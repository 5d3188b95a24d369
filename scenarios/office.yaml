# The default scenario: a 20 m x 15 m office with rooms, corridors and doors, explored by the
# paper's three robots. Every section below `seed` is optional and shows its defaults.
name: office
floor_plan: {image: office.png, resolution: 0.05}
robots:
  - {name: Jade, pose: [2.0, 3.0, 0.0]}
  - {name: Luna, pose: [2.5, 2.5, 1.57]}
  - {name: Mars, pose: [3.0, 3.0, 3.14]}
time_limit: 900
seed: 1
laser: {fov_deg: 240, beams: 683, range_min: 0.02, range_max: 5.6, rate_hz: 10}
robot: {radius: 0.177, max_linear: 0.7, max_angular: 3.14}
odometry_noise: {x: 0.03, y: 0.03, theta: 0.05, rate_hz: 50}
sim: {physics_hz: 100, tick_period: 0.1}
faults: {drop_rate: 0, drop_channels: [SCAN, MAP, STATUS], events: []}   # README "Faults"
launcher: {restart: never, max_restarts: 3}
# The processes' own sections, each read by the process (and checked by `mrslam run` before it
# starts anything); every key, with its default, is in the module's README.
slam: {map_period: 1, map: {resolution: 0.05, num_levels: 3}, loop_closure: {enabled: true}}
merge:
  {method: paper-first, period: 2, transforms_period: 1, hysteresis: {confirmations_to_accept: 2}}
nav: {goal_tolerance: 0.3, replan_period: 2, progress_timeout: 25, self_explore_after: 5}
decide: {policy: paper, period: 1, min_frontier_size: 0.4, status_timeout: 5}
render: {every: 10, width: 1024, video: false, video_period: 1, video_fps: 10}
logplay: {settle_time: 20}   # log robots only (README "Log robots in mrslam run")
