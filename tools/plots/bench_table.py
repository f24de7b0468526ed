#!/usr/bin/env python3
"""The target table of an `unbolt bench`: per scenario (and swept clearance), each planner's median time of
its solved runs with solved/total, and for one planner (--ours, default mabrrt) how it compares.

    python3 tools/plots/bench_table.py OUT [OUT ...] [--ours mabrrt] [--planners a,b]

Columns for --ours: `x best other` = the best other planner's median / ours (above 1: ours is faster;
a planner with no solved run does not count), `tail` = ours' slowest solved run / its median, and
`simplify` = median of (simplification time / planning time) over ours' solved runs. Markdown on stdout.
"""
import argparse
import os
import statistics
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import bench_runs  # noqa: E402


def fmt(seconds):
    return f"{seconds:.3g} s"


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("dirs", nargs="+", help="--out folders of `unbolt bench`")
    ap.add_argument("--ours", default="mabrrt", help="the planner compared with the others (default mabrrt)")
    ap.add_argument("--planners", help="comma-separated planners to show, in this order (default: all found)")
    a = ap.parse_args()
    runs, _ = bench_runs.load(a.dirs, "bench_table.py")
    planners = a.planners.split(",") if a.planners else sorted({r["planner"] for r in runs})
    cells = {}
    for r in runs:
        key = r["scenario"] + (f"@{r['clearance']}" if r.get("clearance") else "")
        cells.setdefault(key, {}).setdefault(r["planner"], []).append(r)
    ours = a.ours if a.ours in planners else None
    head = ["scenario"] + planners + (["x best other", "tail", "simplify"] if ours else [])
    print("| " + " | ".join(head) + " |")
    print("|" + "---|" * len(head))
    for key in sorted(cells):
        row, medians = [key], {}
        for p in planners:
            rs = cells[key].get(p, [])
            solved = [float(r["time_s"]) for r in rs if r["solved"] == "1"]
            if not rs:
                row.append("-")
                continue
            if solved:
                medians[p] = statistics.median(solved)
            cell = fmt(medians[p]) if solved else "none"
            row.append(cell if len(solved) == len(rs) else f"{len(solved)}/{len(rs)}, {cell}")
        if ours:
            others = [m for p, m in medians.items() if p != ours]
            mine = medians.get(ours)
            solved = [r for r in cells[key].get(ours, []) if r["solved"] == "1"]
            row.append(f"{min(others) / mine:.3g}x" if mine and others else "-")
            row.append(f"{max(float(r['time_s']) for r in solved) / mine:.3g}" if mine else "-")
            shares = [float(r["simplification_time_s"]) / float(r["time_s"]) for r in solved
                      if r.get("simplification_time_s") not in (None, "") and float(r["time_s"]) > 0]
            row.append(f"{statistics.median(shares):.2f}" if shares else "-")
        print("| " + " | ".join(row) + " |")


if __name__ == "__main__":
    main()
