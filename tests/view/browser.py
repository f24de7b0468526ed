"""A small client of the DevTools protocol for tests: Debian's headless chromium, driven over
--remote-debugging-pipe (no port, no extra package), network emulated offline, SwiftShader WebGL.

    with Browser(1200, 800) as b:
        b.open("file:///.../view.html")          # waits for window.unbolt.ready (or an error)
        b.eval("window.unbolt.duration")
        b.screenshot("view.png")
        b.errors   # console errors, uncaught exceptions, page errors
"""
import base64
import json
import os
import shutil
import subprocess
import tempfile
import time

SKIP = 77  # ctest SKIP_RETURN_CODE


def chromium():
    return shutil.which("chromium") or shutil.which("chromium-browser")


class Browser:
    def __init__(self, width=1200, height=800, wait_s=120):
        exe = chromium()
        if not exe:
            raise RuntimeError("chromium not installed")
        self.wait_s = wait_s
        self.profile = tempfile.mkdtemp(prefix="unbolt-chromium-")
        to_chrome_r, self._w = os.pipe()
        self._r, from_chrome_w = os.pipe()

        def fds():  # chromium reads commands on fd 3, writes replies on fd 4
            os.dup2(to_chrome_r, 3)
            os.dup2(from_chrome_w, 4)

        args = [exe, "--headless", "--no-sandbox", "--use-angle=swiftshader", "--enable-unsafe-swiftshader",
                "--disable-background-networking", "--disable-component-update", "--disable-sync",
                "--disable-default-apps", "--no-first-run", "--no-default-browser-check", "--mute-audio",
                "--disable-extensions", "--hide-scrollbars", f"--window-size={width},{height}",
                f"--user-data-dir={self.profile}", "--remote-debugging-pipe", "about:blank"]
        self.log = open(os.path.join(self.profile, "chromium.log"), "w")
        self.proc = subprocess.Popen(args, preexec_fn=fds, pass_fds=(3, 4), stdout=self.log, stderr=self.log)
        os.close(to_chrome_r)
        os.close(from_chrome_w)
        self._buf = b""
        self._id = 0
        self.events = []
        self.errors = []
        self.requests = []
        page = next(t for t in self.call("Target.getTargets")["targetInfos"] if t["type"] == "page")
        self.session = self.call("Target.attachToTarget", targetId=page["targetId"], flatten=True)["sessionId"]
        for m in ("Runtime.enable", "Log.enable", "Page.enable", "Network.enable"):
            self.call(m, session=True)
        self.call("Network.emulateNetworkConditions", session=True, offline=True, latency=0, downloadThroughput=-1,
                  uploadThroughput=-1)
        self.call("Emulation.setDeviceMetricsOverride", session=True, width=width, height=height,
                  deviceScaleFactor=1, mobile=False)

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def close(self):
        try:
            self.call("Browser.close")
        except Exception:
            pass
        try:
            self.proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            self.proc.wait()
        self.log.close()
        shutil.rmtree(self.profile, ignore_errors=True)

    def _read(self):
        while b"\0" not in self._buf:
            chunk = os.read(self._r, 1 << 20)
            if not chunk:
                raise RuntimeError("chromium closed the DevTools pipe")
            self._buf += chunk
        msg, self._buf = self._buf.split(b"\0", 1)
        return json.loads(msg)

    def _note(self, m):
        method, p = m.get("method"), m.get("params", {})
        if method == "Runtime.exceptionThrown":
            d = p["exceptionDetails"]
            self.errors.append("exception: " + d.get("exception", {}).get("description", d.get("text", "")))
        elif method == "Runtime.consoleAPICalled" and p["type"] in ("error", "assert"):
            self.errors.append("console." + p["type"] + ": " + " ".join(str(a.get("value", a.get("description", "")))
                                                                      for a in p["args"]))
        elif method == "Log.entryAdded" and p["entry"]["level"] == "error":
            self.errors.append("log: " + p["entry"]["text"])
        elif method == "Network.requestWillBeSent":
            self.requests.append(p["request"]["url"])

    def call(self, method, session=False, **params):
        self._id += 1
        msg = {"id": self._id, "method": method, "params": params}
        if session:
            msg["sessionId"] = self.session
        os.write(self._w, json.dumps(msg).encode() + b"\0")
        while True:
            m = self._read()
            if m.get("id") == self._id:
                if "error" in m:
                    raise RuntimeError(f"{method}: {m['error']}")
                return m.get("result", {})
            self._note(m)

    def eval(self, expression):
        r = self.call("Runtime.evaluate", session=True, expression=expression, returnByValue=True, awaitPromise=True)
        if "exceptionDetails" in r:
            raise RuntimeError(f"{expression}: {r['exceptionDetails']}")
        return r["result"].get("value")

    def open(self, url):
        """Loads url and waits until the page says it is ready (window.unbolt.ready) or reports an error."""
        self.call("Page.navigate", session=True, url=url)
        deadline = time.monotonic() + self.wait_s
        while time.monotonic() < deadline:
            state = self.eval("window.unbolt ? {ready: window.unbolt.ready, errors: window.unbolt.errors} : null")
            if state and (state["ready"] or state["errors"]):
                self.errors += state["errors"]
                return state["ready"]
            time.sleep(0.05)
        raise RuntimeError(f"{url}: not ready after {self.wait_s} s")

    def screenshot(self, file, max_height=0):
        """The viewport as PNG; with max_height, the page from its top down to that height (or its end)."""
        params = {"format": "png"}
        if max_height:
            size = self.call("Page.getLayoutMetrics", session=True)["cssContentSize"]
            params.update(captureBeyondViewport=True,
                          clip={"x": 0, "y": 0, "width": size["width"], "height": min(size["height"], max_height), "scale": 1})
        png = base64.b64decode(self.call("Page.captureScreenshot", session=True, **params)["data"])
        with open(file, "wb") as f:
            f.write(png)

    def external_requests(self):
        """Requests to anything but the local file and inline data (the pages must need no network)."""
        return [u for u in self.requests if not u.startswith(("file:", "data:", "blob:", "about:"))]
