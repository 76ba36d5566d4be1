#!/usr/bin/env python3
"""Pedestrian archetypes, time-aware passing against today's planner, side by side (issue 17).

Runs every scenario of scenarios/pedestrians/ for each seed three ways, in the same invocation:
  new    time-aware passing on (the default),
  today  nav.time_aware_passing: false (purely spatial avoidance, the planner before issue 17),
  empty  the same world without its pedestrians (obstacles with `motion`), new planner: the
         reference time-to-goal.
and prints one table per planner (success rate, collisions split by fault, median time-to-goal
of the successful runs divided by the empty world's for the same scenario and seed, minimum
distance to a pedestrian, personal-space time, stopped time, recoveries). Writes every run's
metrics to OUT/<planner>/<scenario>_<seed>.json and the tables to OUT/summary.md.

Usage: scripts/measure-pedestrians.py [--bipednav build/tools/bipednav] [--seeds 1-5]
                                      [--jobs 2] [--out build/pedestrian_measure] [--reuse-empty]
                                      [--scenarios DIR] [--set KEY=VALUE ...]
"""
import argparse
import concurrent.futures as futures
import json
import os
import statistics
import subprocess
import sys
import tempfile

import yaml

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def seeds_arg(text):
    out = []
    for part in text.split(","):
        if "-" in part:
            lo, hi = part.split("-")
            out.extend(range(int(lo), int(hi) + 1))
        else:
            out.append(int(part))
    return out


def variant(doc, planner):
    doc = json.loads(json.dumps(doc))  # deep copy
    if planner == "today":
        doc.setdefault("nav", {})["time_aware_passing"] = False
    if planner == "empty":
        world = doc.get("world") or {}
        world["obstacles"] = [o for o in world.get("obstacles") or [] if "motion" not in o]
        doc["world"] = world
    return doc


def run_one(bipednav, doc, planner, seed, out_dir, reuse, threads, sets):
    name = doc["name"]
    path = os.path.join(out_dir, planner, f"{name}_{seed}.json")
    if reuse and os.path.exists(path):
        with open(path) as f:
            return planner, name, seed, json.load(f)
    with tempfile.NamedTemporaryFile("w", suffix=".yaml", delete=False) as f:
        yaml.safe_dump(variant(doc, planner), f)
        scenario = f.name
    try:
        subprocess.run([bipednav, "run", scenario, "--seed", str(seed), "--metrics", path, "--no-progress",
                        "--threads", str(threads)] + [a for s in sets for a in ("--set", s)],
                       stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=False)
    finally:
        os.unlink(scenario)
    with open(path) as f:
        return planner, name, seed, json.load(f)


def table(runs, empty):
    ok = [r for r in runs if r["success"]]
    ratios = []
    for r in ok:
        e = empty.get((r["scenario"], r["seed"]))
        if e and e["success"]:
            ratios.append(r["sim_time_s"] / e["sim_time_s"])
    ped = [r["pedestrians"] for r in runs]
    mins = [p["min_distance_m"] for p in ped if p["min_distance_m"] is not None]
    med = lambda xs: statistics.median(xs) if xs else float("nan")
    return {
        "runs": len(runs),
        "success_rate": len(ok) / len(runs) if runs else float("nan"),
        "collisions": sum(r["collisions"] > 0 for r in runs),
        "robot_at_fault": sum(r["robot_at_fault"] for r in runs),
        "obstacle_at_fault": sum(r["obstacle_at_fault"] for r in runs),
        "timeouts_failures": sum(r["outcome"] in ("timeout", "failed") for r in runs),
        "median_time_ratio": med(ratios),
        "median_min_distance_m": med(mins),
        "worst_min_distance_m": min(mins) if mins else float("nan"),
        "median_personal_space_s": med([p["time_in_personal_space_s"] for p in ped]),
        "median_stopped_s": med([p["time_stopped_s"] for p in ped]),
        "recoveries": sum(r["recoveries"] for r in runs),
    }


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--bipednav", default=os.path.join(ROOT, "build/tools/bipednav"))
    ap.add_argument("--seeds", type=seeds_arg, default=seeds_arg("1-5"))
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--out", default=os.path.join(ROOT, "build/pedestrian_measure"))
    ap.add_argument("--scenarios", default=os.path.join(ROOT, "scenarios/pedestrians"))
    ap.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                    help="passed to every run as `bipednav run --set KEY=VALUE` (repeatable), after the planner's own switch, "
                         "e.g. --set nav.max_vel_theta=0.5 to measure other defaults")
    ap.add_argument("--reuse-empty", action="store_true",
                    help="keep the runs without pedestrians already in OUT/empty (the passing switch does not act there)")
    args = ap.parse_args()
    docs = []
    for f in sorted(os.listdir(args.scenarios)):
        if f.endswith(".yaml"):
            with open(os.path.join(args.scenarios, f)) as fh:
                docs.append(yaml.safe_load(fh))
    planners = ["new", "today", "empty"]
    for p in planners:
        os.makedirs(os.path.join(args.out, p), exist_ok=True)
    jobs = [(d, p, s) for d in docs for s in args.seeds for p in planners]
    results = {p: [] for p in planners}
    done = 0
    # Each run gets its share of the cores (any thread count gives the same run).
    threads = max(1, (os.cpu_count() or 1) // args.jobs)
    with futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
        pending = [pool.submit(run_one, args.bipednav, d, p, s, args.out, args.reuse_empty and p == "empty", threads, args.set)
                   for d, p, s in jobs]
        for fut in futures.as_completed(pending):
            planner, _, _, metrics = fut.result()
            results[planner].append(metrics)
            done += 1
            print(f"\r{done}/{len(jobs)} runs", end="", file=sys.stderr, flush=True)
    print(file=sys.stderr)
    empty = {(r["scenario"], r["seed"]): r for r in results["empty"]}
    rows = {p: table(results[p], empty) for p in ("new", "today")}
    keys = list(rows["new"].keys())
    lines = [f"Pedestrian archetypes: {len(docs)} scenarios x seeds {args.seeds}, same build, same run", "",
             "| metric | time-aware passing (new) | spatial only (today) |", "|---|---|---|"]
    fmt = lambda v: f"{v:.3f}" if isinstance(v, float) else str(v)
    for k in keys:
        lines.append(f"| {k} | {fmt(rows['new'][k])} | {fmt(rows['today'][k])} |")
    lines += ["", "| scenario | new: outcomes | today: outcomes |", "|---|---|---|"]
    for d in docs:
        def outcomes(p):
            rs = sorted((r for r in results[p] if r["scenario"] == d["name"]), key=lambda r: r["seed"])
            return " ".join(f"{r['seed']}:{r['outcome'][:4]}" + (f"(R{r['robot_at_fault']}/O{r['obstacle_at_fault']})" if r["collisions"] else "") for r in rs)
        lines.append(f"| {d['name']} | {outcomes('new')} | {outcomes('today')} |")
    text = "\n".join(lines) + "\n"
    tmp = os.path.join(args.out, "summary.md.tmp")
    with open(tmp, "w") as f:
        f.write(text)
    os.replace(tmp, os.path.join(args.out, "summary.md"))
    print(text)


if __name__ == "__main__":
    main()
