# Malformed: the start pose on a dynamic obstacle's position at t = 0
name: bad
duration: 10
world:
  obstacles:
    - shape: box
      size: [1.0, 1.0]
      height: 1.0
      motion: {waypoints: [[1.0, 1.5], [5.0, 1.5]], speed: 0.5, start: 2.0}
robot: {start: [1.0, 1.0, 0]}
goals: [{time: 0, pose: [4, 4, 0]}]
