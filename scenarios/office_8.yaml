# The default office with eight robots, for the speed-and-scale table (README "Speed and
# scale"): its first three are the office's own, so that 1 and 3 robots are the office runs,
# and the others start in the same room. Every other section is the office's default.
name: office_8
floor_plan: {image: office.png, resolution: 0.05}
robots:
  - {name: Jade, pose: [2.0, 3.0, 0.0]}
  - {name: Luna, pose: [2.5, 2.5, 1.57]}
  - {name: Mars, pose: [3.0, 3.0, 3.14]}
  - {name: Nova, pose: [1.0, 2.0, 0.0]}
  - {name: Onyx, pose: [1.0, 4.0, 0.0]}
  - {name: Ruby, pose: [2.0, 5.0, 1.57]}
  - {name: Sage, pose: [3.5, 5.0, 3.14]}
  - {name: Tara, pose: [3.5, 1.5, 1.57]}
time_limit: 900
seed: 1
