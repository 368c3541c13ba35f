#!/usr/bin/env python3
"""Opens a run's report.html in headless Chromium (Debian's `chromium`) and checks that it
loads with no console error, no exception and no network request, that every image decodes
and that the map shows; takes a screenshot from the top of the page through the map.

Drives Chromium over the DevTools protocol on a pipe (--remote-debugging-pipe: commands on
fd 3, replies and events on fd 4, each a JSON message ended by a NUL byte), with the
standard library only.

  report_browser_test.py --report DIR/report.html [--screenshot FILE]
  report_browser_test.py --mjrescue BIN --scenario YAML --duration S [--screenshot FILE]
      (runs the scenario first into a temporary folder, then checks its report)

Exit 0 when every check holds, 1 when one fails, 77 (CTest's skip) when chromium is absent.
"""

import argparse
import base64
import json
import os
import shutil
import struct
import subprocess
import sys
import tempfile
import time

SKIP = 77


class Browser:
    """A headless Chromium spoken to over the DevTools pipe."""

    def __init__(self, exe, profile_dir):
        to_child_r, self._to_child = os.pipe()
        self._from_child, from_child_w = os.pipe()
        # The child's fd 3 reads our commands, its fd 4 writes replies.
        def wire():
            os.dup2(to_child_r, 3)
            os.dup2(from_child_w, 4)

        self.proc = subprocess.Popen(
            [exe, "--headless=new", "--no-sandbox", "--disable-gpu", "--remote-debugging-pipe",
             "--user-data-dir=" + profile_dir, "--no-first-run", "--no-default-browser-check",
             "--disable-background-networking", "--disable-component-update", "--disable-sync",
             "--disable-default-apps", "--disable-extensions", "--window-size=1200,900",
             "about:blank"],
            preexec_fn=wire, pass_fds=(3, 4),
            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        os.close(to_child_r)
        os.close(from_child_w)
        self._next_id = 0
        self._buffer = b""
        self.events = []

    def _read_message(self, deadline):
        while b"\0" not in self._buffer:
            if time.time() > deadline:
                raise TimeoutError("no reply from chromium")
            chunk = os.read(self._from_child, 1 << 16)
            if not chunk:
                raise RuntimeError("chromium closed the DevTools pipe")
            self._buffer += chunk
        message, self._buffer = self._buffer.split(b"\0", 1)
        return json.loads(message)

    def send(self, method, params=None, session=None, timeout=30):
        self._next_id += 1
        msg = {"id": self._next_id, "method": method, "params": params or {}}
        if session:
            msg["sessionId"] = session
        os.write(self._to_child, json.dumps(msg).encode() + b"\0")
        deadline = time.time() + timeout
        while True:
            reply = self._read_message(deadline)
            if reply.get("id") == self._next_id:
                if "error" in reply:
                    raise RuntimeError(f"{method}: {reply['error']}")
                return reply.get("result", {})
            self.events.append(reply)

    def wait_event(self, method, timeout=60):
        deadline = time.time() + timeout
        for e in self.events:
            if e.get("method") == method:
                return e
        while True:
            e = self._read_message(deadline)
            self.events.append(e)
            if e.get("method") == method:
                return e

    def close(self):
        try:
            self.send("Browser.close", timeout=5)
        except Exception:
            pass
        try:
            self.proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            self.proc.kill()


def png_size(data):
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        return None
    return struct.unpack(">II", data[16:24])


def check_report(report, screenshot):
    exe = shutil.which("chromium") or shutil.which("chromium-browser")
    if not exe:
        print("SKIP: chromium is not installed (scripts/setup.sh installs Debian's chromium)")
        return SKIP
    failures = []
    with tempfile.TemporaryDirectory() as profile:
        b = Browser(exe, profile)
        try:
            target = b.send("Target.createTarget", {"url": "about:blank"})["targetId"]
            session = b.send("Target.attachToTarget", {"targetId": target, "flatten": True})["sessionId"]
            for domain in ("Page", "Runtime", "Log", "Network"):
                b.send(domain + ".enable", session=session)
            b.send("Emulation.setDeviceMetricsOverride",
                   {"width": 1200, "height": 900, "deviceScaleFactor": 1, "mobile": False},
                   session=session)
            url = "file://" + os.path.abspath(report)
            b.send("Page.navigate", {"url": url}, session=session)
            b.wait_event("Page.loadEventFired")
            # Let late messages (CSP reports, image decode errors) arrive.
            b.send("Runtime.evaluate", {"expression": "new Promise(r => setTimeout(r, 500))",
                                        "awaitPromise": True}, session=session)

            def evaluate(expr):
                r = b.send("Runtime.evaluate", {"expression": expr, "returnByValue": True},
                           session=session)
                return r["result"].get("value")

            for e in b.events:
                m, p = e.get("method"), e.get("params", {})
                if m == "Runtime.consoleAPICalled" and p.get("type") in ("error", "assert", "warning"):
                    text = " ".join(str(a.get("value", a.get("description", ""))) for a in p.get("args", []))
                    failures.append(f"console {p['type']}: {text}")
                elif m == "Runtime.exceptionThrown":
                    failures.append("exception: " + json.dumps(p.get("exceptionDetails", {}))[:300])
                elif m == "Log.entryAdded" and p["entry"].get("level") in ("error", "warning"):
                    failures.append(f"log {p['entry']['level']}: {p['entry'].get('text', '')}")
                elif m == "Network.requestWillBeSent":
                    req = p["request"]["url"]
                    if not (req.startswith("file://") or req.startswith("data:")):
                        failures.append("network request: " + req)
            n_images = evaluate("document.images.length")
            broken = evaluate("Array.from(document.images).filter(i => !(i.complete && i.naturalWidth > 0)).length")
            map_box = evaluate("(() => { const m = document.querySelector('img.map');"
                               " if (!m) return null; const r = m.getBoundingClientRect();"
                               " return [r.x, r.y + window.scrollY, r.width, r.height, m.naturalWidth]; })()")
            title = evaluate("document.title")
            verdict = evaluate("(document.querySelector('p.pass, p.fail') || {}).textContent")
            print(f"report: {report}")
            print(f"title: {title}")
            print(f"verdict: {verdict}")
            print(f"images: {n_images}, broken: {broken}")
            if not n_images:
                failures.append("no image in the report")
            if broken:
                failures.append(f"{broken} images did not decode")
            if not map_box:
                failures.append("no map image (img.map)")
            elif map_box[2] < 100 or map_box[3] < 100 or not map_box[4]:
                failures.append(f"the map is not shown (box {map_box})")
            else:
                print(f"map: {map_box[2]:.0f} x {map_box[3]:.0f} px at y {map_box[1]:.0f}")
                bottom = map_box[1] + map_box[3] + 16
                shot = b.send("Page.captureScreenshot",
                              {"format": "png", "captureBeyondViewport": True,
                               "clip": {"x": 0, "y": 0, "width": 1200, "height": bottom, "scale": 1}},
                              session=session)
                data = base64.b64decode(shot["data"])
                size = png_size(data)
                if not size or size[1] < map_box[3]:
                    failures.append(f"screenshot has the wrong size {size}")
                if screenshot:
                    os.makedirs(os.path.dirname(os.path.abspath(screenshot)), exist_ok=True)
                    with open(screenshot, "wb") as f:
                        f.write(data)
                    print(f"screenshot: {screenshot} ({size[0]} x {size[1]})")
        finally:
            b.close()
    for f in failures:
        print("FAIL:", f)
    print("ok" if not failures else f"{len(failures)} failures")
    return 0 if not failures else 1


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--report")
    ap.add_argument("--mjrescue")
    ap.add_argument("--scenario")
    ap.add_argument("--duration", default="10")
    ap.add_argument("--screenshot")
    a = ap.parse_args()
    if a.report:
        return check_report(a.report, a.screenshot)
    if not (a.mjrescue and a.scenario):
        ap.error("give --report, or --mjrescue and --scenario")
    if not (shutil.which("chromium") or shutil.which("chromium-browser")):
        print("SKIP: chromium is not installed (scripts/setup.sh installs Debian's chromium)")
        return SKIP
    with tempfile.TemporaryDirectory() as out:
        env = dict(os.environ, EGL_PLATFORM=os.environ.get("EGL_PLATFORM", "surfaceless"))
        run = subprocess.run([a.mjrescue, "run", a.scenario, "--out", out, "--duration", a.duration,
                              "--quiet"], env=env, capture_output=True, text=True)
        print(run.stdout, end="")
        # 3: expectations failed, which a cut-short run may; the report is still written.
        if run.returncode not in (0, 3):
            print(run.stderr)
            print(f"FAIL: mjrescue run exited {run.returncode}")
            return 1
        return check_report(os.path.join(out, "report.html"), a.screenshot)


if __name__ == "__main__":
    sys.exit(main())
