#!/usr/bin/python3
"""Bandit dynamics of one MAB-RRT run: UCB score and cumulative reward of every arm per iteration (symlog).

Reads the trace.csv of `unbolt plan --planner mabrrt --trace` or a trace_*.csv of unbolt-figure-data.

  tools/plots/bandit_dynamics.py RUN/trace.csv --out bandit.png
"""
import argparse
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("trace")
    ap.add_argument("--out", required=True)
    ap.add_argument("--title", default=None)
    args = ap.parse_args()
    try:
        with open(args.trace, newline="") as f:
            rows = list(csv.DictReader(f))
    except OSError as e:
        sys.exit(f"bandit_dynamics.py: {args.trace}: {e.strerror}")
    if not rows:
        sys.exit(f"bandit_dynamics.py: {args.trace}: no iterations (was the run traced?)")
    score_cols = sorted((c for c in rows[0] if c.startswith("score_")), key=lambda c: int(c[6:]))
    names = {}
    for r in rows:
        names[int(r["arm"])] = r["arm_name"]
    arms = list(range(len(score_cols)))
    it = [int(r["iteration"]) for r in rows]
    fig, (a1, a2, a3) = plt.subplots(3, 1, figsize=(8, 8.5), sharex=True)
    colours = ["tab:grey", "tab:orange", "tab:blue", "tab:green"]
    for a in arms:
        label = names.get(a, f"arm {a}")
        a1.plot(it, [float(r[score_cols[a]]) for r in rows], color=colours[a % 4], lw=1, label=label)
        total, cum = 0.0, []
        for r in rows:
            if int(r["arm"]) == a:
                total += float(r["reward"])
            cum.append(total)
        a2.plot(it, cum, color=colours[a % 4], lw=1.5, label=label)
        a3.plot([i for i, r in zip(it, rows) if int(r["arm"]) == a], [a] * sum(1 for r in rows if int(r["arm"]) == a),
                "|", color=colours[a % 4], ms=8)
    a1.set_yscale("symlog", linthresh=1.0)
    a1.set_ylabel("UCB score")
    a1.legend(fontsize=8)
    a2.set_yscale("symlog", linthresh=1.0)
    a2.set_ylabel("cumulative reward")
    a2.legend(fontsize=8)
    a3.set_yticks(arms)
    a3.set_yticklabels([names.get(a, str(a)) for a in arms])
    a3.set_ylabel("arm pulled")
    a3.set_xlabel("iteration")
    for a in (a1, a2, a3):
        a.grid(True, alpha=0.3)
    fig.suptitle(args.title or f"Bandit dynamics ({len(rows)} iterations): {args.trace}")
    fig.tight_layout()
    fig.savefig(args.out, dpi=130)
    print(f"wrote        {args.out}")


if __name__ == "__main__":
    main()
