#!/usr/bin/python3
"""Median planning time against clearance, one line per planner, one panel per scenario.

Reads the runs.csv of one or more `unbolt bench --clearances ...` (or `unbolt bench-merge`) folders; runs
without a clearance (benches without --clearances, assemblies) are left out. Each point is the median time
of all runs of a (scenario, clearance, planner), an unsolved run counting as the time limit. A point whose
median run is unsolved is drawn as an open marker on the dashed time-limit line; a point with unsolved
runs carries their count ("2/5": 2 of 5 runs unsolved).

  tools/plots/clearance_sweep.py BENCH_DIR [BENCH_DIR ...] --out sweep.png
"""
import argparse
import math

import bench_runs  # tools/plots/bench_runs.py, next to this script
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def load(dirs):
    return bench_runs.load(dirs, "clearance_sweep.py", keep=lambda row: bool(row.get("clearance")),
                           empty="no runs with a clearance found; run `unbolt bench --clearances ...`")


def cells(runs):
    """(scenario, planner) -> sorted [(clearance, median time, unsolved, runs)]."""
    grouped = {}
    for r in runs:
        key = (r["scenario"], r["planner"], float(r["clearance"]))
        grouped.setdefault(key, []).append(r)
    out = {}
    for (scenario, planner, c), rs in grouped.items():
        times = sorted(float(r["time_s"]) if r["solved"] == "1" else math.inf for r in rs)
        unsolved = sum(1 for t in times if t == math.inf)
        half = len(times) // 2
        if len(times) % 2:
            median = times[half]
        else:  # the mean of the two middle runs, unsolved if one of them is
            a, b = times[half - 1], times[half]
            median = math.inf if math.inf in (a, b) else 0.5 * (a + b)
        out.setdefault((scenario, planner), []).append((c, median, unsolved, len(rs)))
    for v in out.values():
        v.sort()
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("bench_dirs", nargs="+")
    ap.add_argument("--out", required=True, help="image file (.png, .pdf, .svg)")
    args = ap.parse_args()
    runs, limit = load(args.bench_dirs)
    data = cells(runs)

    scenarios = sorted({s for s, _ in data})
    planners = []
    for r in runs:
        if r["planner"] not in planners:
            planners.append(r["planner"])
    fig, axes = bench_runs.panels(len(scenarios), "clearance (mm)", "median time (s)", size=(4.2, 3.5), sharey=True)
    colours = plt.get_cmap("tab10")
    t_min = min([m for v in data.values() for _, m, _, _ in v if m != math.inf] + [limit]) / 2
    for k, scenario in enumerate(scenarios):
        ax = axes[k]
        for j, planner in enumerate(planners):
            points = data.get((scenario, planner))
            if not points:
                continue
            colour = colours(j % 10)
            xs = [c for c, _, _, _ in points]
            ys = [min(m, limit) for _, m, _, _ in points]
            ax.plot(xs, ys, "-", color=colour, lw=2 if planner == "mabrrt" else 1.2, label=planner)
            for c, m, unsolved, total in points:
                if m == math.inf:  # most runs unsolved: an open marker on the time limit
                    ax.plot([c], [limit], "o", mfc="white", mec=colour, ms=7, mew=1.5)
                else:
                    ax.plot([c], [m], "o", color=colour, ms=4)
                if unsolved:
                    ax.annotate(f"{unsolved}/{total}", (c, min(m, limit)), textcoords="offset points",
                                xytext=(3, -10 - 8 * j), fontsize=6, color=colour)
        ax.axhline(limit, color="grey", ls="--", lw=0.8)
        ax.text(0.02, 0.97, f"time limit {limit:g} s", transform=ax.transAxes, fontsize=6, va="top", color="grey")
        ax.set_xscale("log")
        ax.set_yscale("log")
        swept = sorted({c for (s, _), v in data.items() if s == scenario for c, _, _, _ in v})
        ax.set_xticks(swept)
        ax.set_xticklabels([f"{c:g}" for c in swept], fontsize=7)
        ax.minorticks_off()
        ax.set_ylim(t_min, limit * 2)
        ax.invert_xaxis()  # tighter to the right
        ax.set_title(scenario)
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=6, loc="lower left")
    fig.suptitle(f"Median time against clearance ({len(runs)} runs)\n"
                 "open marker: the median run is unsolved\nn/N: n of N runs unsolved",
                 fontsize=8)
    fig.tight_layout()
    fig.savefig(args.out, dpi=130)
    print(f"wrote        {args.out}")


if __name__ == "__main__":
    main()
