#!/usr/bin/python3
"""The tunnel figures: obstacles, the MAB-RRT tree coloured by the arm that grew it, the burn-in radius,
the principal axis and the path.

Reads DIR/tunnel_*.json of `unbolt-figure-data --out DIR`.

  tools/plots/tunnels.py DIR --out tunnels.png
"""
import argparse
import glob
import json
import math
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.collections import LineCollection  # noqa: E402
from matplotlib.patches import Circle, Polygon  # noqa: E402

# The vertex tags of planners/MabRrt.h: the arm that added a vertex (Arm), or kTagBurnIn ... kTagRotate.
ARMS = {0: ("uniform", "tab:grey"), 1: ("pc-positive", "tab:orange"), 2: ("pc-negative", "tab:blue"),
        3: ("connect-positive", "gold"), 4: ("connect-negative", "tab:cyan"), 5: ("burn-in", "tab:green"),
        6: ("start", "black"), 7: ("axis probe", "tab:purple"), 8: ("re-anchoring", "tab:brown"),
        9: ("rotation", "tab:pink")}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("dir")
    ap.add_argument("--out", required=True)
    args = ap.parse_args()
    files = sorted(glob.glob(os.path.join(args.dir, "tunnel_*.json")),
                   key=lambda f: float((re.findall(r"\d+(?:_\d+)?", os.path.basename(f)) or ["0"])[0].replace("_", ".")))
    if not files:
        sys.exit(f"tunnels.py: {args.dir}: no tunnel_*.json (run unbolt-figure-data --out {args.dir})")
    fig, axes = plt.subplots(1, len(files), figsize=(5 * len(files), 5), squeeze=False)
    for ax, f in zip(axes[0], files):
        with open(f) as fh:
            t = json.load(fh)
        for poly in t["obstacles"]:
            ax.add_patch(Polygon(poly, closed=True, color="0.35"))
        unknown = sorted({int(e[4]) for e in t["edges"]} - set(ARMS))
        if unknown:
            sys.exit(f"tunnels.py: {f}: unknown vertex tags {unknown} (see planners/MabRrt.h)")
        counts = []
        for tag, (name, colour) in ARMS.items():
            segs = [[(e[0], e[1]), (e[2], e[3])] for e in t["edges"] if int(e[4]) == tag]
            if segs:
                ax.add_collection(LineCollection(segs, colors=colour, linewidths=0.6, label=f"{name} ({len(segs)})"))
                counts.append(f"{name} {len(segs)}")
        print(f"{os.path.basename(f)}: {len(t['edges'])} edges = " + " + ".join(counts))
        sx, sy = t["start"]
        ax.add_patch(Circle((sx, sy), t["burn_in_radius"], fill=False, ls="--", color="tab:green", lw=1.2,
                            label=f"burn-in radius (scale search) {t['burn_in_radius']:.3g}"))
        if len(t.get("axis", [])) >= 2 and any(t["axis"]):
            ax_len = t["burn_in_radius"]
            ax.annotate("", xy=(sx + ax_len * t["axis"][0], sy + ax_len * t["axis"][1]), xytext=(sx, sy),
                        arrowprops=dict(arrowstyle="->", color="tab:red", lw=1.5))
            ax.plot([], [], color="tab:red", lw=1.5, label="principal axis")
        if t["path"]:
            px, py = zip(*t["path"])
            ax.plot(px, py, color="crimson", lw=2, label="path")
        ax.plot([sx], [sy], "ko", ms=5, label="start state")
        ax.plot([t["goal"][0]], [t["goal"][1]], "r*", ms=12, label="goal")
        (x0, y0), (x1, y1) = t["bounds"]
        ax.set_xlim(x0, x1)
        ax.set_ylim(y0, y1)
        ax.set_aspect("equal")
        r_star = f", r* {t['r_star']:.4g}" if "r_star" in t else ""
        ax.set_title(f"{t['title']}: {t['status']}\n{t['iterations']} loop iterations, {len(t['edges'])} tree edges"
                     f"{r_star}", fontsize=9)
        ax.legend(fontsize=6, loc="upper left", bbox_to_anchor=(0.0, -0.05), ncol=3)
    fig.tight_layout()
    fig.savefig(args.out, dpi=130, bbox_inches="tight")
    print(f"wrote        {args.out}")


if __name__ == "__main__":
    main()
