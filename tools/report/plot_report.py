#!/usr/bin/env python3
"""Plots of a bipednav sweep report, drawn with matplotlib (Debian's python3-matplotlib).

Usage: plot_report.py PLOT_DATA.json OUT_DIR

PLOT_DATA.json is written by `bipednav report` (tools/report/plot_data.hpp). Writes into OUT_DIR:
rates.png (outcome rates per family with Wilson 95 % intervals, BARN score per family),
difficulty.png (success against difficulty), distributions.png (time, time over optimal, path
length, clearance), parameters.png (with more than one parameter set), against.png (with
--against) and worst_N.png (top-down sketches of the worst runs' worlds), and prints each file
name on a line. The same data gives the same bytes (no timestamps in the PNGs).
"""
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import Circle, Polygon, Rectangle  # noqa: E402

GREEN, RED, ORANGE, BLUE, GREY = "#2e8b57", "#c0392b", "#e69f00", "#3b6fb6", "#8c8c8c"
plt.rcParams.update({"font.size": 10, "axes.spines.top": False, "axes.spines.right": False,
                     "axes.grid": True, "grid.alpha": 0.3, "figure.dpi": 100})


def save(fig, out_dir, name, written):
    fig.tight_layout()
    fig.savefig(os.path.join(out_dir, name), dpi=100, metadata={"Software": None})
    plt.close(fig)
    written.append(name)


def errorbars(intervals):
    """Wilson intervals [value, lower, upper, n] as percentages and asymmetric error bars."""
    values = [100.0 * i[0] for i in intervals]
    low = [100.0 * (i[0] - i[1]) for i in intervals]
    high = [100.0 * (i[2] - i[0]) for i in intervals]
    return values, [low, high]


def plot_rates(data, out_dir, written):
    fams = data["families"]
    names = [f["name"] for f in fams]
    fig, (ax, bx) = plt.subplots(1, 2, figsize=(11, 4.2), gridspec_kw={"width_ratios": [3, 1.3]})
    width = 0.26
    for k, (key, colour, label) in enumerate([("success", GREEN, "success"), ("collision", RED, "collision"),
                                              ("timeout", ORANGE, "timeout")]):
        values, err = errorbars([f[key] for f in fams])
        xs = [i + (k - 1) * width for i in range(len(fams))]
        ax.bar(xs, values, width, yerr=err, capsize=3, color=colour, label=label, edgecolor="white")
    ax.set_xticks(range(len(fams)))
    ax.set_xticklabels(["%s\n(n = %d)" % (f["name"], f["success"][3]) for f in fams])
    ax.set_ylim(0, 122)
    ax.set_yticks(range(0, 101, 20))
    ax.set_ylabel("share of runs (%)")
    ax.set_title("Outcomes per family (Wilson 95 %)")
    ax.legend(loc="upper center", frameon=False, ncol=3)
    means = [sum(f["scores"]) / len(f["scores"]) if f["scores"] else 0.0 for f in fams]
    bx.bar(range(len(fams)), means, 0.6, color=BLUE)
    for i, f in enumerate(fams):
        if f["scores"]:
            bx.scatter([i] * len(f["scores"]), f["scores"], s=9, color="black", alpha=0.45, zorder=3)
    bx.set_xticks(range(len(fams)))
    bx.set_xticklabels(names, rotation=20)
    bx.set_ylim(0, 0.55)
    bx.set_title("BARN score (max 0.5)")
    save(fig, out_dir, "rates.png", written)


def plot_difficulty(data, out_dir, written):
    fams = [f for f in data["families"] if f["difficulty"]]
    if not fams:
        return
    fig, ax = plt.subplots(figsize=(8.5, 4.2))
    colours = [GREEN, RED, BLUE, ORANGE, GREY, "#7b3fa0"]
    for k, f in enumerate(fams):
        xs = [d[0] for d in f["difficulty"]]
        values, err = errorbars([d[1] for d in f["difficulty"]])
        offset = (k - (len(fams) - 1) / 2.0) * 0.008
        ax.errorbar([x + offset for x in xs], values, yerr=err, marker="o", capsize=3, label=f["name"],
                    color=colours[k % len(colours)])
    ax.set_xlim(-0.05, 1.05)
    ax.set_ylim(-5, 105)
    ax.set_xlabel("difficulty")
    ax.set_ylabel("success (%)")
    ax.set_title("Success against difficulty (Wilson 95 %)")
    ax.legend(frameon=False, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    save(fig, out_dir, "difficulty.png", written)


def strip(ax, groups, names, title, unit, colour):
    present = [(n, g) for n, g in zip(names, groups) if g]
    if present:
        ax.boxplot([g for _, g in present], labels=[n for n, _ in present], widths=0.5, showfliers=False,
                   medianprops={"color": "black"})
        for i, (_, g) in enumerate(present):
            xs = [i + 1 + 0.18 * math.sin(7.3 * j) for j in range(len(g))]  # fixed spread, same every time
            ax.scatter(xs, g, s=10, color=colour, alpha=0.6, zorder=3)
    ax.set_title(title)
    ax.set_ylabel(unit)


def plot_distributions(data, out_dir, written):
    fams = data["families"]
    names = [f["name"] for f in fams]
    fig, axes = plt.subplots(2, 2, figsize=(11, 7))
    strip(axes[0][0], [f["sim_time_s"] for f in fams], names, "Time to goal (succeeded runs)", "s", BLUE)
    strip(axes[0][1], [f["time_over_optimal"] for f in fams], names, "Time over optimal (succeeded runs)",
          "time / optimal time", BLUE)
    axes[0][1].axhline(2.0, color=GREY, lw=1, ls="--")
    strip(axes[1][0], [f["path_length_m"] for f in fams], names, "Path length (succeeded runs)", "m", GREEN)
    strip(axes[1][1], [f["min_clearance_m"] for f in fams], names, "Minimum clearance (all runs)", "m", ORANGE)
    axes[1][1].axhline(0.0, color=RED, lw=1)
    save(fig, out_dir, "distributions.png", written)


def plot_parameters(data, out_dir, written):
    sets = data["parameter_sets"]
    if len(sets) < 2:
        return
    fig, ax = plt.subplots(figsize=(8, 0.55 * len(sets) + 1.6))
    values, err = errorbars([s["success"] for s in sets])
    ax.barh(range(len(sets)), values, xerr=err, capsize=3, color=GREEN)
    ax.set_yticks(range(len(sets)))
    ax.set_yticklabels([s["label"] for s in sets], fontsize=9)
    ax.set_xlim(0, 105)
    ax.set_xlabel("success (%)")
    ax.set_title("Success per parameter set (Wilson 95 %)")
    save(fig, out_dir, "parameters.png", written)


def plot_against(data, out_dir, written):
    against = data.get("against")
    if not against or not against["families"]:
        return
    fams = against["families"]
    fig, ax = plt.subplots(figsize=(8, 4.2))
    width = 0.38
    for k, (key, colour, label) in enumerate([("here", BLUE, "this sweep"), ("there", GREY, against["label"])]):
        values, err = errorbars([f[key] for f in fams])
        ax.bar([i + (k - 0.5) * width for i in range(len(fams))], values, width, yerr=err, capsize=3,
               color=colour, label=label)
    ax.set_xticks(range(len(fams)))
    ax.set_xticklabels(["%s\nMcNemar p = %.3f" % (f["name"], f["p"]) for f in fams])
    ax.set_ylim(0, 105)
    ax.set_ylabel("success (%)")
    ax.set_title("Paired success per family")
    ax.legend(frameon=False)
    save(fig, out_dir, "against.png", written)


def box_corners(xy, size, yaw):
    c, s = math.cos(yaw), math.sin(yaw)
    half = [(-size[0] / 2, -size[1] / 2), (size[0] / 2, -size[1] / 2), (size[0] / 2, size[1] / 2),
            (-size[0] / 2, size[1] / 2)]
    return [(xy[0] + c * a - s * b, xy[1] + s * a + c * b) for a, b in half]


def world_extent(world):
    """(width, height) of what the sketch shows, in metres."""
    xs = [world["start"][0]] + [g[0] for g in world["goals"]] + [o["xy"][0] for o in world["obstacles"]]
    ys = [world["start"][1]] + [g[1] for g in world["goals"]] + [o["xy"][1] for o in world["obstacles"]]
    if world["walls"]:
        xs += [world["walls"][0][0], world["walls"][1][0]]
        ys += [world["walls"][0][1], world["walls"][1][1]]
    return max(xs) - min(xs) + 1.0, max(ys) - min(ys) + 1.0


def plot_world(world, out_dir, written):
    width, height = world_extent(world)
    fig, ax = plt.subplots(figsize=(5.6, min(5.0, max(2.6, 5.6 * height / width + 0.9))))
    if world["walls"]:
        (x0, y0), (x1, y1) = world["walls"]
        ax.add_patch(Rectangle((x0, y0), x1 - x0, y1 - y0, fill=False, lw=2, color="#333333"))
    for o in world["obstacles"]:
        moving = "path" in o
        colour = RED if moving else GREY
        if o["shape"] == "cylinder":
            ax.add_patch(Circle(o["xy"], o["radius"], color=colour, alpha=0.75))
        else:
            ax.add_patch(Polygon(box_corners(o["xy"], o["size"], o["yaw"]), color=colour, alpha=0.75))
        if moving:
            ax.plot([p[0] for p in o["path"]], [p[1] for p in o["path"]], ls="--", lw=0.9, color=RED)
    if world["route"]:
        ax.plot([p[0] for p in world["route"]], [p[1] for p in world["route"]], color=GREEN, lw=1.6,
                label="optimal route")
    sx, sy, syaw = world["start"]
    ax.add_patch(Circle((sx, sy), 0.3, fill=False, color=BLUE, lw=1.5))
    ax.arrow(sx, sy, 0.45 * math.cos(syaw), 0.45 * math.sin(syaw), width=0.03, color=BLUE)
    for g in world["goals"]:
        ax.plot(g[0], g[1], marker="*", ms=13, color=GREEN, markeredgecolor="black")
    ax.set_aspect("equal")
    ax.autoscale_view()
    ax.set_title(world["title"], fontsize=9)
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    save(fig, out_dir, world["file"], written)


def main():
    if len(sys.argv) != 3:
        sys.exit("usage: plot_report.py PLOT_DATA.json OUT_DIR")
    with open(sys.argv[1], encoding="utf-8") as f:
        data = json.load(f)
    out_dir = sys.argv[2]
    os.makedirs(out_dir, exist_ok=True)
    written = []
    plot_rates(data, out_dir, written)
    plot_difficulty(data, out_dir, written)
    plot_distributions(data, out_dir, written)
    plot_parameters(data, out_dir, written)
    plot_against(data, out_dir, written)
    for world in data["worlds"]:
        plot_world(world, out_dir, written)
    print("\n".join(written))


if __name__ == "__main__":
    main()
