#!/usr/bin/env python3
"""Times pages in headless chromium (not a test): for each page, REPEAT fresh browsers; per load the time from
navigation to the page's first frame (view.html: window.unbolt.firstFrameMs; report.html: ready, both
performance.now() since navigation start), the wall time of Page.navigate until ready, and for a view the mean
time of a frame drawn to completion while the camera turns (window.unbolt.frameMs).

    measure.py [--repeat N] PAGE.html [PAGE.html ...]
"""
import argparse
import os
import statistics
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import browser  # noqa: E402


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("pages", nargs="+")
    a = ap.parse_args()
    for page in a.pages:
        first, wall, frame = [], [], []
        for _ in range(a.repeat):
            with browser.Browser(1200, 800, wait_s=300) as b:
                t0 = time.monotonic()
                if not b.open("file://" + os.path.abspath(page)):
                    sys.exit(f"{page}: {b.errors}")
                wall.append(time.monotonic() - t0)
                first.append(b.eval("window.unbolt.firstFrameMs || performance.now()") / 1000)
                if b.eval("!!window.unbolt.frameMs"):
                    frame.append(b.eval("window.unbolt.frameMs(10)"))
                if b.errors:
                    sys.exit(f"{page}: {b.errors}")
        print(f"{page}: {os.path.getsize(page) / 1e6:.2f} MB, first frame {statistics.median(first):.2f} s "
              f"(runs {', '.join(f'{v:.2f}' for v in first)}), navigate-to-ready {statistics.median(wall):.2f} s" +
              (f", a frame {statistics.median(frame):.0f} ms" if frame else ""))


if __name__ == "__main__":
    main()
