#!/usr/bin/python3
"""Scale-search convergence on the 2-D environments, from r0 = 1e-6 and from r0 = 25.

Reads DIR/scale_search.csv of `unbolt-figure-data --out DIR`.

  tools/plots/scale_search.py DIR/scale_search.csv --out scale_search.png
"""
import argparse
import csv
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("csv")
    ap.add_argument("--out", required=True)
    args = ap.parse_args()
    try:
        with open(args.csv, newline="") as f:
            rows = list(csv.DictReader(f))
    except OSError as e:
        sys.exit(f"scale_search.py: {args.csv}: {e.strerror}")
    envs = []
    for r in rows:
        if r["environment"] not in envs:
            envs.append(r["environment"])
    cols = min(3, len(envs))
    nrows = math.ceil(len(envs) / cols)
    fig, axes = plt.subplots(nrows, cols, figsize=(4.3 * cols, 3.3 * nrows), squeeze=False)
    for k, env in enumerate(envs):
        ax = axes[k // cols][k % cols]
        for r0, colour in (("1e-06", "tab:blue"), ("25", "tab:red")):
            mine = [r for r in rows if r["environment"] == env and r["r0"] == r0]
            if not mine:
                continue
            steps = [int(r["step"]) for r in mine]
            radii = [float(r["radius"]) for r in mine]
            ok = [0.1 <= float(r["validity_rate"]) <= 0.5 for r in mine]
            conv = mine[-1]["converged"] == "1"
            ax.plot(steps, radii, "-o", color=colour, ms=3, lw=1.2,
                    label=f"r0 = {float(r0):g}: r* = {float(mine[-1]['r_star']):.3g}" + ("" if conv else " (no conv.)"))
            ax.plot([s for s, o in zip(steps, ok) if o], [x for x, o in zip(radii, ok) if o], "*", color=colour, ms=11)
        ax.set_yscale("log")
        ax.set_title(env)
        ax.set_xlabel("grow / shrink step")
        ax.set_ylabel("radius r")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=7)
    for k in range(len(envs), nrows * cols):
        axes[k // cols][k % cols].axis("off")
    fig.suptitle("Scale search (Alg. 1): radius per step; * = validity rate in [0.1, 0.5]")
    fig.tight_layout()
    fig.savefig(args.out, dpi=130)
    print(f"wrote        {args.out}")


if __name__ == "__main__":
    main()
