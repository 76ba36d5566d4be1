#!/usr/bin/python3
"""Could any robot have avoided the people of a scenario? A space-time reachability oracle (issue 17).

Scripted pedestrians (waypoint motion) never give way, so some encounters may be unavoidable by
construction. For each scenario file this searches every schedule of a disc robot (the footprint,
radius 0.3 m) that walks at most `--speed` m/s (0.5: nav.max_vel_x) from the start to the goal
within the duration, never touching a wall, a static obstacle or a person, on a grid of
`--cell` m and `--dt` s: the set of cells the robot can occupy at time t + dt is the set it can
occupy at t grown by one cell (8-neighbours, or staying), minus the cells blocked at t + dt. The
people are where their schedules put them (the waypoint motion of docs/scenario-format.md:
modes once, loop and pingpong, `start`, `appear`, `vanish`), as in sim/scenario/obstacle_motion.cpp.

The oracle is optimistic, never pessimistic, so "unavoidable" is a proof: the robot is
holonomic with no acceleration limit, a diagonal step is sqrt(2) faster than `--speed`, people
are checked only at the time samples, and the contact distance is shortened by half a cell's
diagonal so that no real path within the clearance is lost to the grid. "Avoidable" means an
(optimistic) collision-free schedule exists, and its earliest arrival is printed beside the
same search with the people taken out.

Scenarios with reactive pedestrians (model: social_force) or several goals are skipped
("n/a"). Runs with /usr/bin/python3 (numpy and yaml come with python3-matplotlib).

Usage: scripts/pedestrian-oracle.py SCENARIO.yaml [...] [--speed 0.5] [--cell 0.05] [--start-delay 0]
Prints one line per scenario and a summary; exit 0, 2 on an unreadable file.
"""
import argparse
import math
import sys

import numpy as np
import yaml

ROBOT_RADIUS = 0.3  # m, kRobotFootprintRadius
WALL_THICKNESS = 0.1  # m (world_xml.hpp)


def motion_at(m, t):
    """Position of a waypoint motion at time t (obstacle_motion.cpp's MotionAt)."""
    w = [np.array(p, dtype=float) for p in m["waypoints"]]
    speed, start, mode = float(m["speed"]), float(m.get("start", 0.0)), m.get("mode", "once")
    if t < start or len(w) < 2:
        return w[0]
    pts = w + ([w[0]] if mode == "loop" else [])
    seg = [(pts[k], pts[k + 1], float(np.linalg.norm(pts[k + 1] - pts[k]))) for k in range(len(pts) - 1)]
    total = sum(length for _, _, length in seg)
    if total <= 0.0:
        return w[0]
    s = speed * (t - start)
    if mode == "once":
        if s >= total:
            return w[-1]
    elif mode == "loop":
        s = math.fmod(s, total)
    elif mode == "pingpong":
        phase = math.fmod(s, 2.0 * total)
        s = phase if phase < total else 2.0 * total - phase
    for a, b, length in seg:
        if length <= 0.0:
            continue
        if s <= length:
            return a + (b - a) * (s / length)
        s -= length
    return pts[-1]


class Field:
    """Cell centres of the grid and distances to shapes, vectorised."""

    def __init__(self, lo, hi, cell):
        self.lo, self.cell = lo, cell
        self.nx = int(math.ceil((hi[0] - lo[0]) / cell))
        self.ny = int(math.ceil((hi[1] - lo[1]) / cell))
        xs = lo[0] + (np.arange(self.nx) + 0.5) * cell
        ys = lo[1] + (np.arange(self.ny) + 0.5) * cell
        self.x, self.y = np.meshgrid(xs, ys, indexing="ij")

    def index(self, p):
        return (int((p[0] - self.lo[0]) / self.cell), int((p[1] - self.lo[1]) / self.cell))

    def near_circle(self, c, r):
        return (self.x - c[0]) ** 2 + (self.y - c[1]) ** 2 < r * r

    def near_box(self, c, size, yaw, r):
        dx, dy = self.x - c[0], self.y - c[1]
        cs, sn = math.cos(yaw), math.sin(yaw)
        u, v = cs * dx + sn * dy, -sn * dx + cs * dy
        ex = np.maximum(np.abs(u) - 0.5 * size[0], 0.0)
        ey = np.maximum(np.abs(v) - 0.5 * size[1], 0.0)
        return ex * ex + ey * ey < r * r


def grow(mask):
    """Cells within one 8-neighbour step of a cell of mask (mask included)."""
    out = mask.copy()
    out[1:, :] |= mask[:-1, :]
    out[:-1, :] |= mask[1:, :]
    g = out.copy()
    g[:, 1:] |= out[:, :-1]
    g[:, :-1] |= out[:, 1:]
    return g


def earliest_arrival(s, args, with_people):
    world = s.get("world") or {}
    obstacles = world.get("obstacles") or []
    duration = float(s["duration"])
    start = np.array(s["robot"]["start"][:2], dtype=float)
    goal = np.array(s["goals"][0]["pose"][:2], dtype=float)
    tol = float((s.get("success") or {}).get("xy_tolerance", 0.2))
    slack = 0.5 * math.sqrt(2.0) * args.cell  # the grid may not cost a real path its clearance
    walls = world.get("walls")
    if walls:
        lo, hi = np.array(walls[0], dtype=float), np.array(walls[1], dtype=float)
    else:
        pts = [start, goal] + [np.array(o.get("xy", o.get("motion", {}).get("waypoints", [[0, 0]])[0]), dtype=float)
                               for o in obstacles]
        lo, hi = np.min(pts, axis=0) - 3.0, np.max(pts, axis=0) + 3.0
    f = Field(lo, hi, args.cell)
    static = np.zeros((f.nx, f.ny), dtype=bool)
    if walls:  # the walls' inner faces on the rectangle: keep the footprint inside
        r = ROBOT_RADIUS - slack
        static |= (f.x < lo[0] + r) | (f.x > hi[0] - r) | (f.y < lo[1] + r) | (f.y > hi[1] - r)
    timed, people = [], []
    for o in obstacles:
        shape = o.get("shape", "cylinder")
        appear, vanish = float(o.get("appear", 0.0)), float(o.get("vanish", math.inf))
        if "motion" in o:
            people.append((o, appear, vanish))
            continue
        c = np.array(o["xy"], dtype=float)
        if shape == "cylinder":
            m = f.near_circle(c, float(o["radius"]) + ROBOT_RADIUS - slack)
        else:
            m = f.near_box(c, o["size"], float(o.get("yaw", 0.0)), ROBOT_RADIUS - slack)
        if appear <= 0.0 and not math.isfinite(vanish):
            static |= m
        else:
            timed.append((m, appear, vanish))
    reach = np.zeros_like(static)
    i0 = f.index(start)
    if not (0 <= i0[0] < f.nx and 0 <= i0[1] < f.ny):
        return None
    reach[i0] = True
    at_goal = f.near_circle(goal, tol)
    steps = int(duration / args.dt)
    for k in range(1, steps + 1):
        t = k * args.dt
        blocked = static.copy()
        for m, appear, vanish in timed:
            if appear <= t < vanish:
                blocked |= m
        if with_people:
            for o, appear, vanish in people:
                if not (appear <= t < vanish):
                    continue
                p = motion_at(o["motion"], t)
                blocked |= f.near_circle(p, float(o.get("radius", 0.25)) + ROBOT_RADIUS - slack)
        reach = (grow(reach) if t > args.start_delay + 1e-9 else reach) & ~blocked
        if not reach.any():
            return math.inf
        if (reach & at_goal).any():
            return t
    return math.inf


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("scenarios", nargs="+")
    ap.add_argument("--speed", type=float, default=0.5, help="m/s, the robot's top speed (nav.max_vel_x)")
    ap.add_argument("--cell", type=float, default=0.05, help="m, grid cell")
    ap.add_argument("--start-delay", type=float, default=0.0,
                    help="s the robot stands at its start first (people keep walking; a robot that plans "
                         "and accelerates is a few seconds behind the ideal one)")
    args = ap.parse_args()
    args.dt = args.cell / args.speed  # one cell per time step: the top speed along the axes
    counts = {"avoidable": 0, "unavoidable": 0, "n/a": 0}
    for path in args.scenarios:
        try:
            with open(path) as fh:
                s = yaml.safe_load(fh)
        except (OSError, yaml.YAMLError) as e:
            print(f"pedestrian-oracle: {path}: {e}", file=sys.stderr)
            sys.exit(2)
        obstacles = (s.get("world") or {}).get("obstacles") or []
        reactive = any((o.get("motion") or {}).get("model") == "social_force" for o in obstacles)
        if reactive or len(s.get("goals", [])) != 1:
            counts["n/a"] += 1
            print(f"{path}: n/a ({'reactive pedestrians' if reactive else 'not one goal'})")
            continue
        empty = earliest_arrival(s, args, with_people=False)
        busy = earliest_arrival(s, args, with_people=True)
        verdict = "avoidable" if busy is not None and math.isfinite(busy) else "unavoidable"
        counts[verdict] += 1
        fmt = lambda v: "never" if v is None or not math.isfinite(v) else f"{v:.1f} s"
        print(f"{path}: {verdict} (earliest arrival {fmt(busy)}; without people {fmt(empty)})")
    judged = counts["avoidable"] + counts["unavoidable"]
    print(f"summary: {counts['avoidable']} of {judged} avoidable, {counts['unavoidable']} unavoidable, "
          f"{counts['n/a']} not judged (speed {args.speed} m/s, cell {args.cell} m, dt {args.dt:.3f} s, "
          f"start delay {args.start_delay} s)")


if __name__ == "__main__":
    main()
