# Malformed: a tag that is not one of YAML's core tags
name: bad
duration: 10
robot: {start: !point [0, 0, 0]}
goals: [{time: 0, pose: [1, 1, 0]}]
