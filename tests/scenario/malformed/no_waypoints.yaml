# Malformed: motion with an empty waypoint list
name: bad
duration: 10
world:
  obstacles:
    - shape: cylinder
      radius: 0.2
      height: 1.0
      motion: {waypoints: [], speed: 0.5}
robot: {start: [0, 0, 0]}
goals: [{time: 0, pose: [1, 1, 0]}]
