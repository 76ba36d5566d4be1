#!/usr/bin/env python3
"""Draws a bipednav run card (`bipednav run --card F.png`).

Usage: run_card.py DATA.json OUT.png

DATA.json is written by the program (tools/cli/run_card.cpp): the scenario's geometry, the run's
metrics, and the run's channels as recorded for Foxglove (docs/recording.md): /nav/status (20 Hz:
executive state, commanded and measured body velocity, clearance, localisation error, per-stage
compute time since the previous status), both poses (truth in "world", estimate in "odom", which
is anchored at the start so the two frames coincide) and the last global map (a foxglove.Grid,
cost byte first) and the last /scene/obstacles (a foxglove.SceneUpdate: every obstacle and wall
where it was at the end). Units: m, s, rad, m/s, rad/s, ms. Needs Debian's python3-matplotlib (and numpy).
"""
import base64
import json
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib import patches, transforms  # noqa: E402

# The paper's figure colours (sim/render/overlay_scene.hpp) and the world's (sim/world/world_xml.hpp).
ROUTE = (0.6, 0.2, 0.8)
ESTIMATE = (1.0, 0.0, 0.0)
GOAL = (1.0, 0.1, 0.1)
OTHER_GOAL = (0.1, 0.2, 1.0)
CYLINDER = (0.85, 0.45, 0.15)
BOX = (0.35, 0.55, 0.85)
WALL = (0.45, 0.45, 0.42)
MOVER_PATH = (0.9, 0.45, 0.0)
# A framed world wider than this many times its height gets the map across the top of the card.
WIDE = 2.5
STATE_COLOURS = {"idle": "0.8", "planning": "#f2c14e", "following": "#5fad56", "recovering": "#d1495b",
                 "succeeded": "#2e86ab", "failed": "#000000"}
# The stages in pipeline order; stages the data has beyond these follow, sorted.
STAGES = ["sensor_simulation", "filtering", "segmentation", "odometry", "global_costmap", "local_costmap",
          "global_planner", "local_planner"]


def stamp(msg):
    t = msg["timestamp"]
    return t["sec"] + 1e-9 * t["nsec"]


def poses(msgs):
    """(t, x, y) arrays of PoseInFrame messages."""
    if not msgs:
        return np.zeros(0), np.zeros(0), np.zeros(0)
    t = np.array([stamp(m) for m in msgs])
    x = np.array([m["pose"]["position"]["x"] for m in msgs])
    y = np.array([m["pose"]["position"]["y"] for m in msgs])
    return t, x, y


def framed_extent(data, margin=0.6):
    """(x0, x1, y0, y1) m: the scenario (start, goals, obstacles at every waypoint, walls) and the
    route walked plus `margin`, as the figures frame it (not the whole map grid)."""
    s = data["scenario"]
    _, tx, ty = poses(data["truth"])
    xs = [s["start"][0]] + [g["pose"][0] for g in s["goals"]] + list(tx)
    ys = [s["start"][1]] + [g["pose"][1] for g in s["goals"]] + list(ty)
    for o in s["obstacles"]:
        for w in [o["xy"]] + o.get("waypoints", []):
            xs.append(w[0])
            ys.append(w[1])
    if "walls" in s:
        xs += [s["walls"][0][0], s["walls"][1][0]]
        ys += [s["walls"][0][1], s["walls"][1][1]]
    return min(xs) - margin, max(xs) + margin, min(ys) - margin, max(ys) + margin


def draw_obstacles_at_end(ax, data):
    """Fills every obstacle where the last /scene/obstacles SceneUpdate put it, in the world's
    colours (the outlines drawn from the scenario mark where obstacles start), so a moving
    obstacle shows where it was when the run ended. The walls (the boxes outside the walls'
    inner rectangle) are left to their outline."""
    scene = data.get("obstacles_at_end")
    if not scene:
        return
    walls = data["scenario"].get("walls")
    inside = lambda x, y: walls is None or (walls[0][0] < x < walls[1][0] and walls[0][1] < y < walls[1][1])  # noqa
    for entity in scene.get("entities", []):
        for c in entity.get("cylinders", []):
            p = c["pose"]["position"]
            ax.add_patch(patches.Circle((p["x"], p["y"]), 0.5 * c["size"]["x"], lw=0, fc=(*CYLINDER, 0.45), zorder=1))
        for b in entity.get("cubes", []):
            p, q = b["pose"]["position"], b["pose"]["orientation"]
            if not inside(p["x"], p["y"]):
                continue
            yaw = math.atan2(2.0 * (q["w"] * q["z"] + q["x"] * q["y"]), 1.0 - 2.0 * (q["y"] ** 2 + q["z"] ** 2))
            sx, sy = b["size"]["x"], b["size"]["y"]
            c, s = math.cos(yaw), math.sin(yaw)
            corner = (p["x"] - 0.5 * (sx * c - sy * s), p["y"] - 0.5 * (sx * s + sy * c))
            ax.add_patch(patches.Rectangle(corner, sx, sy, angle=math.degrees(yaw), lw=0, fc=(*BOX, 0.45), zorder=1))
    ax.add_patch(patches.Rectangle((0, 0), 0, 0, lw=0, fc=(*CYLINDER, 0.45), label="obstacles at the end"))


def draw_map(ax, data):
    grid = data.get("global_map")
    if grid:
        raw = base64.b64decode(grid["data"])
        cols = grid["column_count"]
        cost = np.frombuffer(raw, dtype=np.uint8)[0::grid["cell_stride"]]
        rows = cost.size // cols
        cost = cost[: rows * cols].reshape(rows, cols).astype(float)
        res = grid["cell_size"]["x"]
        ox, oy = grid["pose"]["position"]["x"], grid["pose"]["position"]["y"]
        shade = np.ones_like(cost)  # white: free or unknown
        inflated = (cost > 0) & (cost < 253)
        shade[inflated] = 1.0 - 0.35 * cost[inflated] / 252.0
        shade[cost == 253] = 0.45  # the robot's inscribed circle would touch an obstacle
        shade[cost == 254] = 0.0  # an obstacle
        ax.imshow(shade, cmap="gray", vmin=0, vmax=1, origin="lower", interpolation="nearest",
                  extent=[ox, ox + cols * res, oy, oy + rows * res], zorder=0)
    s = data["scenario"]
    if "walls" in s:
        (x0, y0), (x1, y1) = s["walls"]
        ax.add_patch(patches.Rectangle((x0, y0), x1 - x0, y1 - y0, fill=False, lw=2.5, ec=WALL, zorder=1))
    for o in s["obstacles"]:
        x, y = o["xy"]
        if o["shape"] == "cylinder":
            ax.add_patch(patches.Circle((x, y), o["radius"], fill=False, lw=1.5, ec=CYLINDER, zorder=2))
        else:
            sx, sy = o["size"]
            yaw = o.get("yaw", 0.0)
            c, si = math.cos(yaw), math.sin(yaw)
            corner = (x - 0.5 * (sx * c - sy * si), y - 0.5 * (sx * si + sy * c))
            ax.add_patch(patches.Rectangle(corner, sx, sy, angle=math.degrees(yaw), fill=False, lw=1.5, ec=BOX,
                                           zorder=2))
        if len(o.get("waypoints", [])) > 1:
            w = np.array(o["waypoints"] + ([o["waypoints"][0]] if o.get("mode") == "loop" else []))
            ax.plot(w[:, 0], w[:, 1], ls="--", lw=1.2, color=MOVER_PATH, zorder=2)
    draw_obstacles_at_end(ax, data)
    tt, tx, ty = poses(data["truth"])
    _, ex, ey = poses(data["estimate"])
    ax.plot(ex, ey, lw=1.0, ls=":", color=ESTIMATE, label="estimate", zorder=3)
    ax.plot(tx, ty, lw=1.8, color=ROUTE, label="route walked (truth)", zorder=4)
    sx, sy, syaw = s["start"]
    ax.annotate("", xy=(sx + 0.4 * math.cos(syaw), sy + 0.4 * math.sin(syaw)), xytext=(sx, sy),
                arrowprops=dict(arrowstyle="-|>", color="0.15", lw=2), zorder=5)
    ax.plot([], [], color="0.15", lw=2, label="start")
    for k, g in enumerate(s["goals"]):
        last = k == len(s["goals"]) - 1
        gx, gy, _ = g["pose"]
        ax.add_patch(patches.Circle((gx, gy), s["xy_tolerance"], fill=False, lw=2, ec=GOAL if last else OTHER_GOAL,
                                    zorder=5))
    if tx.size:
        ax.plot(tx[-1], ty[-1], "o", ms=6, color=ROUTE, zorder=6, label="end")
    x0, x1, y0, y1 = framed_extent(data)
    ax.set_xlim(x0, x1)
    ax.set_ylim(y0, y1)
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_title("route over the final global map (black: obstacle, dark grey: inscribed, grey: inflated)",
                 fontsize=10)
    # Under the axis label, a fixed distance below the axes whatever their height.
    below = transforms.offset_copy(ax.transAxes, fig=ax.figure, y=-42, units="dots")
    ax.legend(loc="upper left", bbox_to_anchor=(0.0, 0.0), bbox_transform=below, ncol=5, fontsize=8,
              frameon=False)
    ax.grid(alpha=0.3)


def draw_series(axes, data):
    st = data["status"]
    t = np.array([stamp(m) for m in st])
    get = lambda f: np.array([f(m) for m in st])  # noqa: E731
    ax_v, ax_w, ax_c, ax_l, ax_s, ax_t = axes
    ax_v.plot(t, get(lambda m: m["command"]["vx"]), color="C0", lw=1.2, label="commanded vx")
    ax_v.plot(t, get(lambda m: m["measured"]["vx"]), color="C1", lw=1.0, label="measured vx")
    ax_v.set_ylabel("vx\n[m/s]")
    ax_w.plot(t, get(lambda m: m["command"]["wz"]), color="C0", lw=1.2, label="commanded ωz")
    ax_w.plot(t, get(lambda m: m["measured"]["wz"]), color="C1", lw=1.0, label="measured ωz")
    ax_w.set_ylabel("ωz\n[rad/s]")
    clearance = get(lambda m: m["clearance_m"])
    clearance = np.where(clearance >= 1000.0, np.nan, clearance)  # 1000: nothing in range
    ax_c.plot(t, clearance, color="k", lw=1.2, label="clearance")
    ax_c.axhline(data["metrics"].get("min_clearance_m", np.nan), color="C3", ls="--", lw=1, label="minimum")
    ax_c.set_ylabel("clearance\n[m]")
    ax_c.set_ylim(bottom=0)
    ax_l.plot(t, get(lambda m: m["localization_error_m"]), color=ESTIMATE, lw=1.2, label="|estimate − truth|")
    ax_l.set_ylabel("loc. error\n[m]")
    ax_l.set_ylim(bottom=0)
    states = get(lambda m: m["state"])
    start = 0
    seen = set()
    for k in range(1, len(states) + 1):
        if k == len(states) or states[k] != states[start]:
            end = t[k] if k < len(t) else t[-1]
            name = states[start]
            ax_s.broken_barh([(t[start], max(end - t[start], 1e-3))], (0, 1), color=STATE_COLOURS.get(name, "0.5"),
                             label=None if name in seen else name)
            seen.add(name)
            start = k
    ax_s.set_yticks([])
    ax_s.set_ylabel("executive", rotation=0, ha="right", va="center")
    # Stages run at 10, 5 and 2 Hz: sum each stage's compute time over 1 s bins of sim time.
    edges = np.arange(math.floor(t[0]), math.ceil(t[-1]) + 1.0, 1.0) if len(t) else np.zeros(1)
    bottom = np.zeros(max(len(edges) - 1, 0))
    present = {name for m in st for name in m["timing_ms"]}
    stages = [x for x in STAGES if x in present] + sorted(present - set(STAGES))
    for k, stage in enumerate(stages):
        ms = get(lambda m, s=stage: m["timing_ms"].get(s, 0.0))
        load, _ = np.histogram(t, bins=edges, weights=ms)  # ms of compute per s of sim time
        ax_t.bar(edges[:-1], load, width=1.0, bottom=bottom, align="edge", color=plt.cm.tab10(k), lw=0,
                 label=stage)
        bottom = bottom + load
    ax_t.set_ylabel("compute\n[ms/s]")
    ax_t.set_xlabel("sim time [s]")
    for ax in axes:
        ax.grid(alpha=0.3)
        ax.legend(loc="upper left", bbox_to_anchor=(1.005, 1.0), fontsize=8, frameon=False)
        if len(t):
            ax.set_xlim(t[0], t[-1])
    for ax in axes[:-1]:
        ax.tick_params(labelbottom=False)
    axes[0].figure.align_ylabels([ax for ax in axes if ax is not ax_s])  # the state's label is horizontal


def main(argv):
    if len(argv) != 3:
        sys.stderr.write("usage: run_card.py DATA.json OUT.png\n")
        return 2
    with open(argv[1]) as f:
        data = json.load(f)
    m = data["metrics"]
    loc = m.get("localization", {})
    fig = plt.figure(figsize=(17, 9.5), dpi=100)
    series_heights = [1, 1, 1, 1, 0.35, 1.3]
    x0, x1, y0, y1 = framed_extent(data)
    if (x1 - x0) > WIDE * (y1 - y0):
        # A long world (a corridor): the map across the top, the time plots under it. Inches: the
        # map as tall as its width makes it (at most 2.5), 1 in under it for its labels and legend.
        left, right, top, bottom, gap = 0.06, 0.88, 0.91, 0.06, 1.0
        avail = (top - bottom) * 9.5 - gap
        map_in = min(2.5, (right - left) * 17.0 * (y1 - y0) / (x1 - x0))
        outer = fig.add_gridspec(2, 1, height_ratios=[map_in, avail - map_in], hspace=gap / (0.5 * avail),
                                 left=left, right=right, top=top, bottom=bottom)
        draw_map(fig.add_subplot(outer[0, 0]), data)
        inner = outer[1, 0].subgridspec(6, 1, height_ratios=series_heights, hspace=0.15)
        series = [inner[k, 0] for k in range(6)]
    else:
        gs = fig.add_gridspec(6, 2, width_ratios=[1.0, 1.2], height_ratios=series_heights, hspace=0.15,
                              wspace=0.12, left=0.04, right=0.88, top=0.91, bottom=0.06)
        draw_map(fig.add_subplot(gs[:, 0]), data)
        series = [gs[k, 1] for k in range(6)]
    first = fig.add_subplot(series[0])
    axes = [first] + [fig.add_subplot(cell, sharex=first) for cell in series[1:]]
    if data["status"]:
        draw_series(axes, data)
    fig.suptitle(f"{m.get('scenario', '?')} (seed {m.get('seed', '?')}): {m.get('outcome', '?')} at "
                 f"{m.get('sim_time_s', 0):.1f} s, goals {m.get('goals_reached', 0)}, path "
                 f"{m.get('path_length_m', 0):.2f} m, min clearance {m.get('min_clearance_m', 0):.2f} m, "
                 f"collisions {m.get('collisions', 0)}, replans {m.get('replans', 0)}, recoveries "
                 f"{m.get('recoveries', 0)}, localisation {loc.get('source', '?')} ATE "
                 f"{loc.get('ate_rmse_m', 0):.3f} m", fontsize=12)
    if m.get("outcome_detail"):
        fig.text(0.5, 0.935, m["outcome_detail"], ha="center", fontsize=9, color="0.3")
    fig.savefig(argv[2], format="png")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
