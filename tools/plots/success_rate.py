#!/usr/bin/python3
"""Success rate against time (log axis) for every scenario and planner: the paper's results figure.

Reads the runs.csv of one or more `unbolt bench` (or `unbolt bench-merge`) folders.

  tools/plots/success_rate.py BENCH_DIR [BENCH_DIR ...] --out success.png
"""
import argparse
import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def load(dirs):
    runs, limit = [], 0.0
    for d in dirs:
        path = os.path.join(d, "runs.csv")
        if not os.path.exists(path):
            sys.exit(f"success_rate.py: {path}: missing; pass the --out folder of `unbolt bench`")
        with open(path, newline="") as f:
            for row in csv.DictReader(f):
                if row.get("end") != "end":
                    continue  # a line cut short by a kill
                runs.append(row)
        try:
            with open(os.path.join(d, "bench.json")) as f:
                limit = max(limit, float(json.load(f)["time_limit"]))
        except (OSError, KeyError, ValueError):
            pass
    if not runs:
        sys.exit("success_rate.py: no runs found")
    if limit <= 0:
        limit = max(float(r["time_s"]) for r in runs)
    return runs, limit


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("bench_dirs", nargs="+")
    ap.add_argument("--out", required=True, help="image file (.png, .pdf, .svg)")
    ap.add_argument("--t-min", type=float, default=1e-2, help="left end of the time axis, seconds (0.01)")
    args = ap.parse_args()
    runs, limit = load(args.bench_dirs)

    for r in runs:  # a scenario at a swept clearance (bench --clearances) is its own panel
        r["scenario"] = f'{r["scenario"]}@{r["clearance"]}' if r.get("clearance") else r["scenario"]
    scenarios = sorted({r["scenario"] for r in runs})
    planners = []
    for r in runs:
        if r["planner"] not in planners:
            planners.append(r["planner"])
    n = len(scenarios)
    cols = min(4, n)
    rows = math.ceil(n / cols)
    fig, axes = plt.subplots(rows, cols, figsize=(4.2 * cols, 3.2 * rows), squeeze=False, sharey=True)
    t_min = min(args.t_min, limit / 10)
    ts = [t_min * (limit / t_min) ** (i / 199) for i in range(200)]
    colours = plt.get_cmap("tab10")
    for k, scenario in enumerate(scenarios):
        ax = axes[k // cols][k % cols]
        for j, planner in enumerate(planners):
            mine = [r for r in runs if r["scenario"] == scenario and r["planner"] == planner]
            if not mine:
                continue
            times = [float(r["time_s"]) for r in mine if r["solved"] == "1"]
            rate = [100.0 * sum(1 for t in times if t <= x) / len(mine) for x in ts]
            ax.step(ts, rate, where="post", color=colours(j % 10), lw=2 if planner == "mabrrt" else 1.2,
                    label=f"{planner} ({len(times)}/{len(mine)})")
        ax.set_xscale("log")
        ax.set_xlim(t_min, limit)
        ax.set_ylim(-3, 103)
        ax.set_title(scenario)
        ax.grid(True, which="both", alpha=0.3)
        if k % cols == 0:
            ax.set_ylabel("success rate (%)")
        if k // cols == rows - 1:
            ax.set_xlabel("time (s)")
        ax.legend(fontsize=6, loc="upper left")
    for k in range(n, rows * cols):
        axes[k // cols][k % cols].axis("off")
    fig.suptitle(f"Success rate against planning time ({len(runs)} runs, {limit:g} s limit)")
    fig.tight_layout()
    fig.savefig(args.out, dpi=130)
    print(f"wrote        {args.out}")


if __name__ == "__main__":
    main()
