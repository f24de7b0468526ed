#!/usr/bin/env python3
"""report.html in a real browser: a bench folder (a runs.csv of known times: two scenarios, one swept at two
clearances, three planners, failures among them; one run's view.html), `unbolt report` on it, the page in
headless chromium (network offline). Checks one series per planner in every chart, the medians table's figures
against the ones computed here, the link to the run's view.html, and no console error; saves report.png.
Also the command's errors (no folder, no runs.csv) before the browser.

    test_report.py UNBOLT_EXE OUT_DIR
"""
import json
import os
import random
import shutil
import statistics
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import browser  # noqa: E402

HEADER = ("scenario,planner,run,seed,solved,status,time_s,iterations,collision_checks,path_length,path_valid,"
          "exit_code,max_rss_kb,wall_s,simplified_length,simplification_time_s,clearance,end")


def fail(msg):
    print("FAIL:", msg)
    sys.exit(1)


def bench(folder):
    """A bench's runs: (scenario, clearance, planner) -> list of (solved, time)."""
    rng = random.Random(7)
    cells = {("cross-pin", 0.0): ["mabrrt", "rrt", "matevec-trrt"],
             ("t-bolt", 0.5): ["mabrrt", "rrt"], ("t-bolt", 0.1): ["mabrrt", "rrt"]}
    runs, lines = {}, [HEADER]
    for (scenario, clearance), planners in cells.items():
        for k, planner in enumerate(planners):
            for run in range(5):
                solved = not (planner == "rrt" and run >= 3)  # rrt: 3/5
                t = round((0.01 + 0.05 * k) * (1 + rng.random()) / (clearance or 1), 6) if solved else 10.0
                runs.setdefault((scenario, clearance, planner), []).append((solved, t))
                lines.append(",".join(str(v) for v in [
                    scenario, planner, run, 1000 + run, int(solved), "Exact solution" if solved else "Timeout", t,
                    100, 1000, 12.5, int(solved), 0 if solved else 1, 50000, t + 0.2, 10.0 if solved else "",
                    0.001 if solved else "", clearance if clearance else "", "end"]))
    os.makedirs(folder)
    with open(os.path.join(folder, "runs.csv"), "w") as f:
        f.write("\n".join(lines) + "\n")
    with open(os.path.join(folder, "bench.json"), "w") as f:
        json.dump({"time_limit": 10.0}, f)
    view = os.path.join(folder, "runs", "cross-pin", "mabrrt", "0")
    os.makedirs(view)
    open(os.path.join(view, "view.html"), "w").write("<html></html>")
    return runs


def expect_exit(args, code, words):
    p = subprocess.run(args, capture_output=True, text=True)
    if p.returncode != code or not all(w in p.stderr for w in words):
        fail(f"{' '.join(args)}: exit {p.returncode}, stderr {p.stderr!r}; expected exit {code} naming {words}")


def check_views(exe, out):
    """A real bench of one run: `report --views` writes the run's view.html and links it."""
    folder = os.path.join(out, "real")
    subprocess.run([exe, "bench", "--scenarios", "cross-pin", "--planners", "mabrrt", "--runs", "1", "--time-limit", "10",
                    "--max-checks", "20000", "--out", folder], check=True, stdout=subprocess.DEVNULL)
    subprocess.run([exe, "report", folder, "--views"], check=True, stdout=subprocess.DEVNULL)
    view = os.path.join(folder, "runs", "cross-pin", "mabrrt", "0", "view.html")
    if not os.path.exists(view):
        fail("report --views wrote no view.html for the solved run")
    page = open(os.path.join(folder, "report.html")).read()
    if '"cross-pin/mabrrt/0":"runs/cross-pin/mabrrt/0/view.html"' not in page.replace("<\\/", "</"):
        fail("report.html does not link the run's view.html")


def main():
    exe, out = sys.argv[1], os.path.abspath(sys.argv[2])
    shutil.rmtree(out, ignore_errors=True)
    os.makedirs(out)
    expect_exit([exe, "report", os.path.join(out, "none")], 2, ["none", "not a folder"])
    expect_exit([exe, "report", out], 2, ["runs.csv", "not found"])
    expect_exit([exe, "view", out], 2, ["result.json"])
    check_views(exe, out)
    folder = os.path.join(out, "bench")
    runs = bench(folder)
    subprocess.run([exe, "report", folder], check=True)
    if not browser.chromium():
        print("SKIP: chromium is not installed (tools/install-deps.sh installs it)")
        sys.exit(browser.SKIP)

    with browser.Browser(1200, 900) as b:
        if not b.open("file://" + os.path.join(folder, "report.html")):
            fail(f"the page did not get ready: {b.errors}")
        b.screenshot(os.path.join(out, "report.png"), max_height=1500)
        charts = b.eval("""[...document.querySelectorAll('svg.success, svg.boxes, svg.sweep')].map((s) => ({
            kind: s.classList[1], cell: s.dataset.cell || s.dataset.scenario,
            series: [...s.querySelectorAll('.series')].map((e) => e.dataset.planner)}))""")
        want = {}
        for (scenario, clearance, planner) in runs:
            cell = f"{scenario}@{clearance:g}" if clearance else scenario
            want.setdefault(cell, set()).add(planner)
        seen = {"success": 0, "boxes": 0, "sweep": 0}
        for c in charts:
            seen[c["kind"]] += 1
            planners = want.get(c["cell"]) if c["kind"] != "sweep" else {"mabrrt", "rrt"}
            if sorted(c["series"]) != sorted(planners):
                fail(f"{c['kind']} chart of {c['cell']}: series {c['series']}, expected one per planner {sorted(planners)}")
        if seen != {"success": 3, "boxes": 3, "sweep": 1}:
            fail(f"charts drawn: {seen}")
        # The table: rrt's median on the cross-pin (3/5 solved) and mabrrt's x best other.
        table = b.eval("[...document.querySelectorAll('#medians tr')].map((r) => [...r.cells].map((c) => c.textContent))")
        head, rows = table[0], {r[0]: r for r in table[1:]}
        med = {p: statistics.median(t for s, t in runs[("cross-pin", 0.0, p)] if s) for p in ("mabrrt", "rrt", "matevec-trrt")}
        rrt = rows["cross-pin"][head.index("rrt")]
        if not rrt.startswith("3/5, ") or abs(float(rrt.split(", ")[1].split()[0]) - med["rrt"]) > 0.01 * med["rrt"]:
            fail(f"rrt's cross-pin cell reads {rrt!r}, expected 3/5 and {med['rrt']:.3g} s")
        ratio = float(rows["cross-pin"][head.index("x best other (mabrrt)")].rstrip("x"))
        if abs(ratio - min(med["rrt"], med["matevec-trrt"]) / med["mabrrt"]) > 0.01 * ratio:
            fail(f"x best other reads {ratio}, expected {min(med['rrt'], med['matevec-trrt']) / med['mabrrt']:.3g}")
        links = b.eval("[...document.querySelectorAll('.runs a')].map((a) => a.getAttribute('href'))")
        if links != ["runs/cross-pin/mabrrt/0/view.html"]:
            fail(f"links to the runs' view.html: {links}")
        if b.external_requests():
            fail(f"the page asked the network for {b.external_requests()}")
        errors = b.errors + b.eval("window.unbolt.errors")
        if errors:
            fail(f"JavaScript errors: {errors}")
    print("PASS")


if __name__ == "__main__":
    main()
