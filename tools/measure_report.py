#!/usr/bin/env python3
"""The report's size and load time, measured by hand on a `simulate` output folder (a benchmark, not a test).

    python3 tools/measure_report.py OUT [--loads N] [--chromium PATH]

OUT is the folder `simulate --all --out OUT` wrote. Prints:
  - sizes: the whole folder, the 3D view's part (object.glb, grasp_*.glb, miss_*.glb, viewer/grasps.js
    and the viewer's scripts three.min.js, GLTFLoader.js, OrbitControls.js, viewer.js) and the charts'
    scripts (chart.min.js, charts.js), in total and per object;
  - the 3D view's export per object and per grasp, from each page's Timings row (report.html);
  - the load time of each report.html from disk in headless Chromium (software WebGL, as the browser
    test): N loads, each in a fresh browser, the page's own data-loaded-ms (performance.now() after
    its first frame, from the navigation's start) and the time until #viewer-status is "ok" seen from
    outside over the DevTools protocol (Chromium's --remote-debugging-pipe). Median and largest. First the
    floor: a page with three.js alone drawing one box, loaded the same way (software WebGL and a
    shared machine make the floor most of a load); last the machine's load average.
Exit 0, or 1 when a page does not reach the state ok within 60 s.
"""
import argparse
import json
import os
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

VIEWER_SCRIPTS = ("three.min.js", "GLTFLoader.js", "OrbitControls.js", "viewer.js")
CHART_SCRIPTS = ("chart.min.js", "charts.js")


def folder_bytes(path):
    return sum(os.path.getsize(os.path.join(d, f)) for d, _, files in os.walk(path) for f in files)


def view_bytes(folder):
    """(grasp data, viewer scripts, chart scripts) of one page's folder."""
    data = sum(os.path.getsize(os.path.join(folder, f)) for f in os.listdir(folder)
               if re.fullmatch(r"(object|grasp_\d+|miss_\d+)\.glb", f))
    viewer = os.path.join(folder, "viewer")
    def size(name):
        p = os.path.join(viewer, name)
        return os.path.getsize(p) if os.path.exists(p) else 0
    return data + size("grasps.js"), sum(size(n) for n in VIEWER_SCRIPTS), sum(size(n) for n in CHART_SCRIPTS)


class Browser:
    """Headless Chromium driven over --remote-debugging-pipe (fd 3 in, fd 4 out, NUL-terminated JSON)."""

    def __init__(self, chromium):
        self.profile = tempfile.TemporaryDirectory()
        to_chromium_r, self.to_chromium = os.pipe()
        self.from_chromium, from_chromium_w = os.pipe()
        def fds():  # in the child: fd 3 and 4, kept across exec (a dup2 onto itself keeps close-on-exec)
            os.dup2(to_chromium_r, 3)
            os.dup2(from_chromium_w, 4)
            os.set_inheritable(3, True)
            os.set_inheritable(4, True)
        self.proc = subprocess.Popen(
            [chromium, "--headless", "--no-sandbox", "--use-angle=swiftshader", "--enable-unsafe-swiftshader",
             "--user-data-dir=" + self.profile.name, "--no-first-run", "--disable-background-networking",
             "--disable-component-update", "--disable-sync", "--window-size=1280,800", "--hide-scrollbars",
             "--remote-debugging-pipe", "about:blank"],
            preexec_fn=fds, pass_fds=(), close_fds=False, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        os.close(to_chromium_r)
        os.close(from_chromium_w)
        self.next_id, self.buffer = 0, b""
        target = self.call("Target.createTarget", {"url": "about:blank"})["targetId"]
        self.session = self.call("Target.attachToTarget", {"targetId": target, "flatten": True})["sessionId"]

    def call(self, method, params=None, session=None):
        self.next_id += 1
        message = {"id": self.next_id, "method": method, "params": params or {}}
        if session:
            message["sessionId"] = session
        os.write(self.to_chromium, json.dumps(message).encode() + b"\0")
        while True:
            while b"\0" not in self.buffer:
                chunk = os.read(self.from_chromium, 1 << 16)
                if not chunk:
                    raise RuntimeError("chromium closed the pipe")
                self.buffer += chunk
            raw, self.buffer = self.buffer.split(b"\0", 1)
            reply = json.loads(raw)
            if reply.get("id") == self.next_id:
                if "error" in reply:
                    raise RuntimeError(method + ": " + reply["error"]["message"])
                return reply["result"]

    def evaluate(self, expression):
        r = self.call("Runtime.evaluate", {"expression": expression, "returnByValue": True}, self.session)
        return r["result"].get("value")

    def close(self):
        try:
            self.call("Browser.close")
        except RuntimeError:
            pass
        self.proc.wait(timeout=30)
        self.profile.cleanup()


# The floor of a load on this machine and browser: a page with three.js alone drawing one box
# (a WebGL context, one shader, one frame read back as the viewer does), from the output's viewer/.
BASELINE = """<!DOCTYPE html><html><head><meta charset="utf-8"></head><body>
<canvas id="c" style="width:800px;height:560px"></canvas><p id="viewer-status" data-state="loading"></p>
<script src="%s"></script>
<script>
var r = new THREE.WebGLRenderer({canvas: document.getElementById('c'), antialias: true, preserveDrawingBuffer: true});
r.setSize(800, 560, false);
var s = new THREE.Scene(), camera = new THREE.PerspectiveCamera(35, 800 / 560, 0.1, 10);
camera.position.z = 3;
s.add(new THREE.Mesh(new THREE.BoxGeometry(1, 1, 1), new THREE.MeshStandardMaterial()));
s.add(new THREE.HemisphereLight(0xffffff, 0x777777, 0.65));
r.render(s, camera);
var gl = r.getContext(), px = new Uint8Array(800 * 560 * 4);
gl.readPixels(0, 0, 800, 560, gl.RGBA, gl.UNSIGNED_BYTE, px);
var line = document.getElementById('viewer-status');  // not "status": window.status is a string
line.setAttribute('data-loaded-ms', performance.now().toFixed(0));
line.setAttribute('data-state', 'ok');
</script></body></html>
"""

STATUS = """(function () {
  var s = document.getElementById('viewer-status');
  return s ? [s.getAttribute('data-state'), s.getAttribute('data-loaded-ms'), document.documentElement.getAttribute('data-error')] : null;
})()"""


def load(chromium, page):
    """(data-loaded-ms, seconds until ok seen from outside) of one load of `page` in a fresh browser."""
    browser = Browser(chromium)
    try:
        t0 = time.monotonic()
        browser.call("Page.navigate", {"url": "file://" + os.path.realpath(page)}, browser.session)
        while time.monotonic() - t0 < 60:
            status = browser.evaluate(STATUS)
            if status and status[0] == "ok":
                return float(status[1]), time.monotonic() - t0
            if status and status[0] == "error":
                raise RuntimeError(page + ": " + str(status[2]))
            time.sleep(0.02)
        raise RuntimeError(page + ": not ok within 60 s")
    finally:
        browser.close()


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("out")
    parser.add_argument("--loads", type=int, default=5)
    parser.add_argument("--chromium", default="chromium")
    a = parser.parse_args()
    pages = [os.path.join(a.out, "report.html")] if os.path.exists(os.path.join(a.out, "report.html")) else []
    objects = sorted(d for d in os.listdir(a.out) if os.path.exists(os.path.join(a.out, d, "report.html")))
    pages += [os.path.join(a.out, d, "report.html") for d in objects]
    total = folder_bytes(a.out)
    print("report folder %s: %.1f MB" % (a.out, total / 1e6))
    sums = [0, 0, 0]
    print("%-8s %10s %12s %10s %8s %7s %5s %12s %12s" % ("object", "folder MB", "3D data MB", "3D js MB", "grasps", "misses",
                                                         "runs", "export (s)", "ms/grasp"))
    export_s, shown = 0.0, 0
    for d in [""] + objects:
        folder = os.path.join(a.out, d) if d else a.out
        data, viewer, charts = view_bytes(folder)
        sums = [sums[0] + data, sums[1] + viewer, sums[2] + charts]
        row = re.search(r"3D view \((\d+) grasps, (\d+) misses, (\d+) runs, [0-9.]+ MB\)</td><td>([0-9.]+)</td>",
                        open(os.path.join(folder, "report.html")).read()) if d else None
        if row:
            g, m, r, s = int(row[1]), int(row[2]), int(row[3]), float(row[4])
            export_s += s
            shown += g + m
        own = folder_bytes(folder) if d else total - sum(folder_bytes(os.path.join(a.out, o)) for o in objects)
        print("%-8s %10.2f %12.2f %10.2f %8s %7s %5s %12s %12s" % (
            d or "(page)", own / 1e6, data / 1e6, viewer / 1e6, row[1] if row else "-", row[2] if row else "-",
            row[3] if row else "-", "%.3f" % s if row else "-", "%.1f" % (1e3 * s / (g + m)) if row and g + m else "-"))
    print("3D view: %.1f MB (grasp data %.1f MB, viewer scripts %.1f MB); charts' scripts %.2f MB; of %.1f MB" % (
        (sums[0] + sums[1]) / 1e6, sums[0] / 1e6, sums[1] / 1e6, sums[2] / 1e6, total / 1e6))
    if shown:
        print("export: %.3f s for %d grasps and misses with their runs: %.1f ms a grasp" % (export_s, shown, 1e3 * export_s / shown))
    three = os.path.realpath(os.path.join(a.out, "viewer", "three.min.js"))
    baseline_dir = tempfile.TemporaryDirectory()
    if os.path.exists(three):  # beside its own copy of three.min.js, as the report's pages have theirs
        shutil.copy(three, os.path.join(baseline_dir.name, "three.min.js"))
        baseline = os.path.join(baseline_dir.name, "three_js_alone.html")
        with open(baseline, "w") as f:
            f.write(BASELINE % "three.min.js")
        pages.insert(0, baseline)
    for page in pages:
        inside, outside = [], []
        for _ in range(a.loads):
            ms, seconds = load(a.chromium, page)
            inside.append(ms)
            outside.append(seconds)
            name = "three.js alone (one box, the floor)" if page.startswith(baseline_dir.name) else os.path.relpath(page, a.out)
        print("load %s: data-loaded-ms median %.0f (largest %.0f); ok seen after %.2f s median (largest %.2f), %d loads" % (
            name, statistics.median(inside), max(inside), statistics.median(outside), max(outside), a.loads))
    print("load average: %.2f %.2f %.2f on %d cores" % (os.getloadavg() + (os.cpu_count(),)))
    baseline_dir.cleanup()
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main())
    except RuntimeError as e:
        print("measure_report: %s" % e, file=sys.stderr)
        sys.exit(1)
