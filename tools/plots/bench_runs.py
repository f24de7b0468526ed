"""Reading `unbolt bench` outputs for the plot scripts: the complete rows of runs.csv and the time limit."""
import csv
import math
import json
import os
import sys


def load(dirs, script, keep=lambda row: True, empty="no runs found"):
    """Rows of every DIR/runs.csv that were written in full and pass `keep`, and the largest time limit
    of the benches (bench.json; else the longest run). Exits naming `script` on a missing file or no rows."""
    runs, limit = [], 0.0
    for d in dirs:
        path = os.path.join(d, "runs.csv")
        if not os.path.exists(path):
            sys.exit(f"{script}: {path}: missing; pass the --out folder of `unbolt bench`")
        with open(path, newline="") as f:
            for row in csv.DictReader(f):
                if row.get("end") == "end" and keep(row):  # else a line cut short by a kill, or not wanted
                    runs.append(row)
        try:
            with open(os.path.join(d, "bench.json")) as f:
                limit = max(limit, float(json.load(f)["time_limit"]))
        except (OSError, KeyError, ValueError):
            pass
    if not runs:
        sys.exit(f"{script}: {empty}")
    if limit <= 0:
        limit = max(float(r["time_s"]) for r in runs)
    return runs, limit


def panels(n, xlabel, ylabel, size=(4.2, 3.2), **subplots):
    """A figure of n panels, 4 a row, the unused cells hidden, the left column labelled `ylabel` and the
    bottom row `xlabel`. Returns the figure and the n axes. (Call matplotlib.use("Agg") first.)"""
    import matplotlib.pyplot as plt

    cols = min(4, n)
    rows = math.ceil(n / cols)
    fig, grid = plt.subplots(rows, cols, figsize=(size[0] * cols, size[1] * rows), squeeze=False, **subplots)
    axes = []
    for k in range(rows * cols):
        ax = grid[k // cols][k % cols]
        if k >= n:
            ax.axis("off")
            continue
        if k % cols == 0:
            ax.set_ylabel(ylabel)
        if k // cols == rows - 1:
            ax.set_xlabel(xlabel)
        axes.append(ax)
    return fig, axes
