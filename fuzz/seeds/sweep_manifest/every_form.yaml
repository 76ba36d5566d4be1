name: forest_vs_speed
description: every form of entry
scenarios:
  - "worlds/*.yaml"
  - {glob: "worlds/a.yaml", family: paper}
  - {generate: forest, count: 20, seed: 1, difficulty: [0.2, 0.5, 0.8]}
  - {generate: open, count: 2, difficulty: 1}
seeds: [1, 2, 3]
parameters:
  nav.max_vel_x: [0.4, 0.6]
  nav.localization: [loam, ground_truth]
  sensors.lidar.enabled: true
