# Reliability: the small flat, two robots; Jade's navigator is killed at t=16 s, while she
# drives to her target, and started again 1 s later. Decide sends the new one the target it
# holds for her, with the same id.
name: fault_nav_restart
floor_plan: {image: small.png, resolution: 0.05}
robots:
  - {name: Jade, pose: [1.0, 1.0, 0.0]}
  - {name: Luna, pose: [1.5, 1.0, 1.57]}
time_limit: 300
seed: 1
# A restarted process joins after some wall time, during which the clock runs on without it:
# the longer timeout keeps decide from declaring Jade failed (and freeing her target) while
# her navigator starts.
decide: {status_timeout: 10}
faults:
  events:
    - {at: 16, kill: nav_Jade, restart_after: 1}
