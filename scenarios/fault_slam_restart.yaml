# Reliability: the small flat, two robots; Luna's SLAM is killed at t=12 s and started again
# 2 s later. It restores its checkpoint (OUT/state/slam_Luna.ckpt) and continues in the map
# frame it had, from the odometry since, so the merger and the report keep one frame for her.
name: fault_slam_restart
floor_plan: {image: small.png, resolution: 0.05}
robots:
  - {name: Jade, pose: [1.0, 1.0, 0.0]}
  - {name: Luna, pose: [1.5, 1.0, 1.57]}
time_limit: 300
seed: 1
faults:
  events:
    - {at: 12, kill: slam_Luna, restart_after: 2}
