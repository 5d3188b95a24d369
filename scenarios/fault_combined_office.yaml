# Reliability (combined faults): the office, three robots, seed 4. Every sender drops 30 % of
# what it publishes on the robots' SCAN, MAP and STATUS channels; Luna's processes are killed
# at t=40 s; the merger is killed at t=60 s and started again 5 s later, decide at t=80 s and
# started again 3 s later; Mars's SLAM is killed at t=100 s, and the launcher's restart policy
# starts it again, as after a crash.
name: fault_combined_office
floor_plan: {image: office.png, resolution: 0.05}
robots:
  - {name: Jade, pose: [2.0, 3.0, 0.0]}
  - {name: Luna, pose: [2.5, 2.5, 1.57]}
  - {name: Mars, pose: [3.0, 3.0, 3.14]}
time_limit: 900
seed: 4
faults:
  drop_rate: 0.3
  drop_channels: [SCAN, MAP, STATUS]
  events:
    - {at: 40, kill: Luna}
    - {at: 60, kill: merge, restart_after: 5}
    - {at: 80, kill: decide, restart_after: 3}
    - {at: 100, kill: slam_Mars}
launcher: {restart: on-failure}
