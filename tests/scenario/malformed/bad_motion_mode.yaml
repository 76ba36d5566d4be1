# Malformed: an unknown motion mode
name: bad
duration: 10
world:
  obstacles:
    - shape: cylinder
      radius: 0.2
      height: 1.0
      motion:
        waypoints: [[3, 3], [3, 6]]
        speed: 0.5
        mode: bounce
robot: {start: [0, 0, 0]}
goals: [{time: 0, pose: [1, 1, 0]}]
