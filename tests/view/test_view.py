#!/usr/bin/env python3
"""view.html in a real browser: `unbolt plan` the cross-pin, `unbolt view` it, open the page in headless chromium
(network offline) and check that the moving part's pixels move with the slider, that the path's clearance
colours and its minimum marker are drawn, that the raw path and the tree are there, and that the console has
no error. Then the view of a disassembly (a sequence.json of two steps on the exported cross-pin): the steps are
listed and each part leaves in turn. Saves the screenshot (view.png) in the output folder.

    test_view.py UNBOLT_EXE OUT_DIR
"""
import json
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import browser  # noqa: E402


def fail(msg):
    print("FAIL:", msg)
    sys.exit(1)


def main():
    exe, out = sys.argv[1], os.path.abspath(sys.argv[2])
    if not browser.chromium():
        print("SKIP: chromium is not installed (tools/install-deps.sh installs it)")
        sys.exit(browser.SKIP)
    os.makedirs(out, exist_ok=True)
    plan = os.path.join(out, "plan")
    subprocess.run([exe, "plan", "--scenario", "cross-pin", "--seed", "1", "--max-checks", "20000", "--out", plan],
                   check=True, stdout=subprocess.DEVNULL)
    if not os.path.exists(os.path.join(plan, "planner.json")):
        fail("plan wrote no planner.json")
    subprocess.run([exe, "view", plan], check=True)
    page = os.path.join(plan, "view.html")

    with browser.Browser(1200, 800) as b:
        if not b.open("file://" + page):
            fail(f"the page did not get ready: {b.errors}")
        duration = b.eval("window.unbolt.duration")
        if not duration > 0:
            fail(f"the path has no duration ({duration})")
        b.eval("window.unbolt.setTime(0)")
        start = b.eval("window.unbolt.pixels()")
        b.eval(f"window.unbolt.setTime({duration})")
        end = b.eval("window.unbolt.pixels()")
        print("pixels at t=0:", json.dumps(start))
        print(f"pixels at t={duration:.3g}:", json.dumps(end))
        if start["part"]["count"] < 100 or end["part"]["count"] < 100:
            fail("the moving part is not drawn (too few of its pixels)")
        shift = ((start["part"]["cx"] - end["part"]["cx"]) ** 2 + (start["part"]["cy"] - end["part"]["cy"]) ** 2) ** 0.5
        if shift < 10:
            fail(f"the moving part's pixels moved {shift:.1f} px between the path's ends")
        ramp = sum(1 for k in ("red", "yellow", "green") if start[k] > 0)
        if ramp < 2 or start["red"] + start["yellow"] + start["green"] < 30:
            fail("the path's clearance colours are not drawn")
        if start["magenta"] < 5:
            fail("the clearance minimum is not marked")
        # The slider drives the same state: halfway along it, the part is between the two ends.
        b.eval("(() => { const s = document.getElementById('slider'); s.value = s.max / 2;"
               " s.dispatchEvent(new Event('input')); })()")
        mid = b.eval("window.unbolt.pixels()")
        b.screenshot(os.path.join(out, "view.png"))
        if not min(start["part"]["cx"], end["part"]["cx"]) - 2 <= mid["part"]["cx"] <= max(start["part"]["cx"], end["part"]["cx"]) + 2:
            fail(f"halfway on the slider the part is not between the ends: {mid['part']}")
        # The raw path plays the planner's own path; the tree draws its (sampled) edges.
        raw = b.eval("window.unbolt.rawDuration")
        if not raw > 0:
            fail("the raw path is missing")
        b.eval("document.getElementById('show-tree').click()")
        tree = b.eval("window.unbolt.pixels()")
        if tree == mid:
            fail("showing the tree changed no pixel")
        for id in ("show-raw", "show-pieces", "show-section"):
            b.eval(f"document.getElementById('{id}').click()")
        b.eval("window.unbolt.render()")
        if b.external_requests():
            fail(f"the page asked the network for {b.external_requests()}")
        errors = b.errors + b.eval("window.unbolt.errors")
        if errors:
            fail(f"JavaScript errors: {errors}")
        check_sequence(exe, out, b)
    print("PASS")


def check_sequence(exe, out, b):
    """`unbolt disassemble`'s output layout: sequence.json naming the assembly, steps with part, path, centre."""
    folder, seq = os.path.join(out, "assembly"), os.path.join(out, "sequence")
    subprocess.run([exe, "export", "--scenario", "cross-pin", "--out", folder], check=True, stdout=subprocess.DEVNULL)
    os.makedirs(seq, exist_ok=True)
    steps = [{"part": "0.obj", "time_s": 0.01, "rotation_center": [0, 0, 0], "path": [[0, 0, 0], [0, 0, -40]]},
             {"part": "1.obj", "time_s": 0.02, "blocked_by": ["0.obj"], "path": [[0, 0, 0], [40, 0, 0]]}]
    with open(os.path.join(seq, "sequence.json"), "w") as f:
        json.dump({"assembly": folder, "steps": steps}, f)
    subprocess.run([exe, "view", seq], check=True, stdout=subprocess.DEVNULL)
    if not b.open("file://" + os.path.join(seq, "view.html")):
        fail(f"the disassembly page did not get ready: {b.errors}")
    items = b.eval("[...document.querySelectorAll('#steps li')].map((li) => li.textContent)")
    if len(items) != 2 or not items[0].startswith("0.obj") or "blocked earlier by 0.obj" not in items[1]:
        fail(f"the steps listed: {items}")
    # Both parts are drawn in the moving colour (each moves in its step); their pixels shift at each step's end.
    duration = b.eval("window.unbolt.duration")
    frames = []
    for t in (0, duration / 2, duration):
        b.eval(f"window.unbolt.setTime({t})")
        frames.append(b.eval("window.unbolt.pixels()")["part"])
    print("disassembly frames:", json.dumps(frames))
    if frames[0]["cx"] == frames[1]["cx"] or frames[1]["cx"] == frames[2]["cx"]:
        fail("a step moved no part")
    current = b.eval("document.querySelector('#steps li.current').textContent")
    if not current.startswith("1.obj"):
        fail(f"at the end the current step is {current!r}")
    errors = b.errors + b.eval("window.unbolt.errors")
    if errors:
        fail(f"JavaScript errors in the disassembly page: {errors}")


if __name__ == "__main__":
    main()
