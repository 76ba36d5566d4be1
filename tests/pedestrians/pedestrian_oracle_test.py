#!/usr/bin/python3
"""scripts/pedestrian-oracle.py against encounters whose answer is known by hand.

A 1 m wide corridor (walls y = +-0.5), robot at x = 0, goal at x = 6 (12 s at 0.5 m/s):
- a person (r 0.25) walking head-on down the corridor's axis from x = 8 at 0.5 m/s from t = 0:
  nothing can pass (0.3 + 0.25 > 0.5 from either wall) and backing off only delays the contact
  (the back wall is at x = -1): unavoidable;
- the same person setting off at t = 30 s: the robot is at the goal long before: avoidable, in
  (6 - 0.2) / 0.5 = 11.6 s, the same as without people;
- a person crossing a 4 m wide hall at x = 3 while the robot would be there (t = 6 s), then
  gone: avoidable, by waiting for it (later than without people) or passing in front.
"""
import os
import re
import subprocess
import sys
import tempfile

ORACLE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts", "pedestrian-oracle.py")

CORRIDOR = """name: {name}
duration: 40
world:
  walls: [[-1, -0.5], [9, 0.5]]
  obstacles:
    - {{shape: cylinder, radius: 0.25, height: 1.7, motion: {{waypoints: [[8, 0], [-1, 0]], speed: 0.5, start: {start}}}}}
robot: {{start: [0, 0, 0]}}
goals: [{{time: 0, pose: [6, 0, 0]}}]
"""
HALL = """name: crossing
duration: 40
world:
  walls: [[-1, -2], [9, 2]]
  obstacles:
    - {shape: cylinder, radius: 0.25, height: 1.7, vanish: 16, motion: {waypoints: [[3, -1.9], [3, 1.9]], speed: 0.8, start: 3.6}}
robot: {start: [0, 0, 0]}
goals: [{time: 0, pose: [6, 0, 0]}]
"""


def oracle(text):
    with tempfile.NamedTemporaryFile("w", suffix=".yaml", delete=False) as f:
        f.write(text)
    try:
        out = subprocess.run([sys.executable, ORACLE, f.name], capture_output=True, text=True, check=True).stdout
    finally:
        os.unlink(f.name)
    return out.splitlines()[0]


def main():
    failures = []
    head_on = oracle(CORRIDOR.format(name="head_on", start=0))
    if ": unavoidable (" not in head_on:
        failures.append("head-on in a 1 m corridor must be unavoidable: " + head_on)
    late = oracle(CORRIDOR.format(name="late", start=30))
    m = re.search(r"avoidable \(earliest arrival ([\d.]+) s; without people ([\d.]+) s\)", late)
    if not m or abs(float(m.group(1)) - 11.6) > 0.11 or m.group(1) != m.group(2):
        failures.append("a person setting off after the robot arrived changes nothing (11.6 s): " + late)
    crossing = oracle(HALL)
    m = re.search(r": avoidable \(earliest arrival ([\d.]+) s; without people ([\d.]+) s\)", crossing)
    if not m:
        failures.append("a person crossing a wide hall must be avoidable: " + crossing)
    for f in failures:
        print("FAIL:", f)
    print("pedestrian oracle:", "ok" if not failures else f"{len(failures)} failed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
