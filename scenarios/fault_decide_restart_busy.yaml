# Reliability: the small flat, two robots; the decision-maker is killed at t=16 s, while both
# robots drive to their targets, and started again 1 s later. The new one adopts the targets
# the robots report they follow and sends them no new one until they are done.
name: fault_decide_restart_busy
floor_plan: {image: small.png, resolution: 0.05}
robots:
  - {name: Jade, pose: [1.0, 1.0, 0.0]}
  - {name: Luna, pose: [1.5, 1.0, 1.57]}
time_limit: 300
seed: 1
faults:
  events:
    - {at: 16, kill: decide, restart_after: 1}
