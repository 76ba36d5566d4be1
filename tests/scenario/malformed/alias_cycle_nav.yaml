# Malformed: an alias inside the node it names (endless recursion when read, before the fix)
name: bad
duration: 10
robot: {start: [0, 0, 0]}
goals: [{time: 0, pose: [1, 1, 0]}]
nav: &n {x: *n}
