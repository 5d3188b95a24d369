# Reliability (combined faults): the small flat, three robots; Luna's processes are killed at
# t=8 s, then the merger at t=14 s, started again 3 s later. Luna never sends her map again:
# the restarted merger has it from its checkpoint, so it stays in the global map.
name: fault_dead_robot_merge_restart
floor_plan: {image: small.png, resolution: 0.05}
robots:
  - {name: Jade, pose: [1.0, 1.0, 0.0]}
  - {name: Luna, pose: [1.5, 1.0, 1.57]}
  - {name: Mars, pose: [2.0, 1.0, 3.14]}
time_limit: 300
seed: 1
faults:
  events:
    - {at: 8, kill: Luna}
    - {at: 14, kill: merge, restart_after: 3}
