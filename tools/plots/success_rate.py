#!/usr/bin/python3
"""Success rate against time (log axis) for every scenario and planner: the paper's results figure.

Reads the runs.csv of one or more `unbolt bench` (or `unbolt bench-merge`) folders.

  tools/plots/success_rate.py BENCH_DIR [BENCH_DIR ...] --out success.png
"""
import argparse

import bench_runs  # tools/plots/bench_runs.py, next to this script
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def load(dirs):
    return bench_runs.load(dirs, "success_rate.py")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("bench_dirs", nargs="+")
    ap.add_argument("--out", required=True, help="image file (.png, .pdf, .svg)")
    ap.add_argument("--t-min", type=float, default=None,
                    help="left end of the time axis, seconds (default: from the data, below the fastest solve)")
    args = ap.parse_args()
    runs, limit = load(args.bench_dirs)

    for r in runs:  # a scenario at a swept clearance (bench --clearances) is its own panel
        r["scenario"] = f'{r["scenario"]}@{r["clearance"]}' if r.get("clearance") else r["scenario"]
    scenarios = sorted({r["scenario"] for r in runs})
    planners = []
    for r in runs:
        if r["planner"] not in planners:
            planners.append(r["planner"])
    fig, axes = bench_runs.panels(len(scenarios), "time (s)", "success rate (%)", sharey=True)
    solved = [float(r["time_s"]) for r in runs if r["solved"] == "1" and float(r["time_s"]) > 0]
    t_min = args.t_min if args.t_min else min(solved + [limit / 10]) / 2  # every solve inside the axis
    t_min = min(t_min, limit / 10)
    ts = [t_min * (limit / t_min) ** (i / 199) for i in range(200)]
    colours = plt.get_cmap("tab10")
    for k, scenario in enumerate(scenarios):
        ax = axes[k]
        counts = []
        for j, planner in enumerate(planners):
            mine = [r for r in runs if r["scenario"] == scenario and r["planner"] == planner]
            if not mine:
                continue
            times = [float(r["time_s"]) for r in mine if r["solved"] == "1"]
            rate = [100.0 * sum(1 for t in times if t <= x) / len(mine) for x in ts]
            ax.step(ts, rate, where="post", color=colours(j % 10), lw=2 if planner == "mabrrt" else 1.2,
                    label=planner)
            counts.append(f"{len(times)}/{len(mine)}")
        ax.set_xscale("log")
        ax.set_xlim(t_min, limit)
        ax.set_ylim(-3, 103)
        ax.set_title(f"{scenario}\nsolved " + "  ".join(counts), fontsize=8)
        ax.grid(True, which="both", alpha=0.3)
    # One legend for every panel, beside them, so it covers no curve.
    handles, labels = [], []
    for ax in axes[:len(scenarios)]:
        for h, lab in zip(*ax.get_legend_handles_labels()):
            if lab not in labels:
                handles.append(h)
                labels.append(lab)
    fig.legend(handles, labels, fontsize=7, loc="center left", bbox_to_anchor=(1.0, 0.5),
               title="planner (\"solved\" in\nthis order)", title_fontsize=7)
    fig.suptitle(f"Success rate against planning time ({len(runs)} runs, {limit:g} s limit)")
    fig.tight_layout()
    fig.savefig(args.out, dpi=130, bbox_inches="tight")
    print(f"time axis    {t_min:.6g} to {limit:g} s")
    print(f"wrote        {args.out}")


if __name__ == "__main__":
    main()
