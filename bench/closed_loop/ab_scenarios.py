#!/usr/bin/env python3
"""A/B over the repository's scenarios: several `bipednav` binaries (or thread counts) side by side.

Every scenario in scenarios/*.yaml is run to its end once per configuration, the configurations
interleaved scenario by scenario (the order rotates, so a load change hits each one alike). For
each run it keeps the real-time factor, the process CPU time (user + system, from wait4) and the
metrics' per-stage wall milliseconds; it prints a table per scenario, the medians, the per-stage
milliseconds per simulated second over all runs, the load average before and after, and whether
every configuration gave the same metrics (all fields but wall_time_s, real_time_factor and
timing_ms) as the first one.

  bench/closed_loop/ab_scenarios.py --config main=build/tools/bipednav_main:2 \
      --config new=build/tools/bipednav:2 --config new_t1=build/tools/bipednav:1

NAME=BINARY[:THREADS[:ARGS]] (THREADS: the --threads value, default 0 = every core; ARGS: more
`bipednav run` arguments, comma separated, e.g. pipe=build/tools/bipednav:2:--pipelined). Only the
configurations without ARGS take part in the identity check.
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time

WALL_FIELDS = ("wall_time_s", "real_time_factor", "timing_ms")


def parse_config(text):
    name, _, rest = text.partition("=")
    binary, _, rest = rest.partition(":")
    threads, _, args = rest.partition(":")
    if not name or not binary:
        raise argparse.ArgumentTypeError("expected NAME=BINARY[:THREADS[:ARGS]], got " + text)
    return name, binary, int(threads or 0), [a for a in args.split(",") if a]


def run_once(binary, threads, scenario, extra):
    """One `bipednav run` to the scenario's end: its metrics, wall and process CPU seconds."""
    with tempfile.NamedTemporaryFile(suffix=".json", delete=False) as f:
        path = f.name
    cmd = [binary, "run", scenario, "--metrics", path, "--no-progress", "--threads", str(threads)] + extra
    start = time.monotonic()
    err = tempfile.TemporaryFile()
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=err)
    # The main thread's on-CPU time (schedstat, ns), sampled every 10 ms until the process ends:
    # the part of the work that did not run beside it, a load-robust view of the critical path
    # (it includes the time the thread polls for the pool's last blocks, up to 200 us a loop).
    main_run_ns = 0
    status = usage = None
    while True:
        try:
            with open(f"/proc/{proc.pid}/task/{proc.pid}/schedstat") as f:
                main_run_ns = max(main_run_ns, int(f.read().split()[0]))
        except (OSError, ValueError, IndexError):
            pass
        pid, status, usage = os.wait4(proc.pid, os.WNOHANG)
        if pid:
            break
        time.sleep(0.01)
    wall = time.monotonic() - start
    try:
        with open(path) as f:
            metrics = json.load(f)
    except (OSError, ValueError):
        err.seek(0)
        tail = err.read().decode(errors="replace").strip().splitlines()[-5:]
        sys.exit("ab_scenarios.py: no metrics from " + " ".join(cmd) + "\n  " + "\n  ".join(tail))
    finally:
        if os.path.exists(path):
            os.unlink(path)
    return {"status": status, "wall": wall, "cpu": usage.ru_utime + usage.ru_stime, "main_cpu": main_run_ns * 1e-9,
            "metrics": metrics}


def stripped(metrics):
    return json.dumps({k: v for k, v in metrics.items() if k not in WALL_FIELDS}, sort_keys=True)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--config", action="append", type=parse_config, required=True)
    ap.add_argument("--scenarios", nargs="*", help="default: scenarios/*.yaml")
    ap.add_argument("--set", action="append", default=[], help="passed on to bipednav run --set")
    ap.add_argument("--json", help="write every run's figures to this file")
    args = ap.parse_args()
    scenarios = args.scenarios or sorted(
        os.path.join("scenarios", s) for s in os.listdir("scenarios") if s.endswith(".yaml"))
    extra = [a for s in args.set for a in ("--set", s)]
    names = [c[0] for c in args.config]
    compared = [c[0] for c in args.config if not c[3]]
    results = {n: {} for n in names}
    load_before = os.getloadavg()
    for i, scenario in enumerate(scenarios):
        order = args.config[i % len(args.config):] + args.config[:i % len(args.config)]
        for name, binary, threads, more in order:
            results[name][scenario] = run_once(binary, threads, scenario, extra + more)
        print("done", scenario, " ".join(f"{n} {results[n][scenario]['metrics']['real_time_factor']:.2f}"
                                         for n in names), "load %.2f" % os.getloadavg()[0], file=sys.stderr)
    load_after = os.getloadavg()

    print(f"load average before {load_before[0]:.2f} {load_before[1]:.2f} {load_before[2]:.2f}, "
          f"after {load_after[0]:.2f} {load_after[1]:.2f} {load_after[2]:.2f}")
    print("| scenario | sim s | " + " | ".join(f"{n} RTF | {n} sim s/CPU s | {n} sim s/main-thread CPU s" for n in names)
          + " | metrics |")
    print("|---|---:|" + "---:|---:|---:|" * len(names) + "---|")
    identical = 0
    for s in scenarios:
        first = results[compared[0]][s]
        same = all(stripped(results[n][s]["metrics"]) == stripped(first["metrics"]) for n in compared)
        identical += same
        sim = first["metrics"]["sim_time_s"]
        cells = []
        for n in names:
            r = results[n][s]
            sim_s = r["metrics"]["sim_time_s"]
            cells.append(f"{r['metrics']['real_time_factor']:.2f} | {sim_s / r['cpu']:.2f} | {sim_s / r['main_cpu']:.2f}")
        label = "identical" if same else "DIFFER"
        print(f"| {os.path.basename(s)} | {sim:.1f} | " + " | ".join(cells) + f" | {label} |")
    med = []
    for n in names:
        rtf = statistics.median(results[n][s]["metrics"]["real_time_factor"] for s in scenarios)
        eff = statistics.median(results[n][s]["metrics"]["sim_time_s"] / results[n][s]["cpu"] for s in scenarios)
        crit = statistics.median(results[n][s]["metrics"]["sim_time_s"] / results[n][s]["main_cpu"] for s in scenarios)
        med.append(f"**{rtf:.2f}** | **{eff:.2f}** | **{crit:.2f}**")
    print("| **median** | | " + " | ".join(med) + f" | {identical}/{len(scenarios)} identical ({', '.join(compared)}) |")

    print()
    print("| wall ms per sim s (all scenarios) | " + " | ".join(names) + " |")
    print("|---|" + "---:|" * len(names))
    stages = sorted({k for n in names for s in scenarios for k in results[n][s]["metrics"].get("timing_ms", {})})
    for stage in stages + ["(process wall)", "(process CPU)", "(main thread CPU)"]:
        cells = []
        for n in names:
            sim = sum(results[n][s]["metrics"]["sim_time_s"] for s in scenarios)
            if stage == "(process wall)":
                ms = sum(results[n][s]["wall"] for s in scenarios) * 1000
            elif stage == "(process CPU)":
                ms = sum(results[n][s]["cpu"] for s in scenarios) * 1000
            elif stage == "(main thread CPU)":
                ms = sum(results[n][s]["main_cpu"] for s in scenarios) * 1000
            else:
                ms = 0.0
                for s in scenarios:
                    t = results[n][s]["metrics"].get("timing_ms", {}).get(stage)
                    if t:
                        ms += t["mean"] * t["count"]
            cells.append(f"{ms / sim:.1f}")
        print(f"| {stage} | " + " | ".join(cells) + " |")
    if args.json:
        with open(args.json, "w") as f:
            json.dump({n: {s: {k: v for k, v in r.items()} for s, r in results[n].items()} for n in names}, f)


if __name__ == "__main__":
    main()
