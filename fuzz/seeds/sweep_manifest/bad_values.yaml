name: bad
scenarios: ["worlds/none*.yaml", {generate: maze, count: 0}]
seeds: ["1", -2, 1.5]
parameters:
  nav.max_vel_x: fast
  nav.unknown_key: 1
  sensors.depth.width: [0x10]
