#!/usr/bin/env python3
"""suitkf view in a real browser: headless Chromium driven through ChromeDriver's W3C WebDriver
HTTP API (standard library only).

1. A log made from a real clip (make_view_test_log) is served with `suitkf view LOG --raw CLIP`:
   the page loads, frames advance while playing, pause/seek/speed work, the drawn joint positions
   (window.suitkfView.jointPositions()) match the log's forward kinematics and the raw clip's, the
   injected out-of-range joint is red, and a screenshot is saved (view_screenshot.png).
2. The same poses streamed by a fake controller over TCP are viewed with `suitkf view --live`:
   live frames advance, match the forward kinematics, and the latency readout is a number.

Fails, never skips, when chromium or chromedriver is missing, or when the page is incomplete
(three.js could not be installed from npm at build time: suitkf view says why).
"""
import argparse
import base64
import json
import os
import shutil
import socket
import subprocess
import sys
import tempfile
import threading
import time
import urllib.error
import urllib.request

CHROMIUM_FLAGS = [
    "--headless", "--no-sandbox", "--disable-gpu", "--no-first-run",
    "--disable-background-networking", "--disable-component-update", "--disable-sync",
    "--disable-quic", "--window-size=1280,800",
]
FK_TOLERANCE_M = 0.002  # Q14 quaternions (0.007 deg each) compounded down a chain, JSON rounding
VIOLATION_COLOR = 0xFF2A2A


class TestFailure(Exception):
    pass


def check(condition, message):
    if not condition:
        raise TestFailure(message)


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def http_json(method, url, body=None, timeout=30):
    data = None if body is None else json.dumps(body).encode()
    req = urllib.request.Request(url, data=data, method=method,
                                 headers={"Content-Type": "application/json"})
    try:
        with urllib.request.urlopen(req, timeout=timeout) as r:
            return json.loads(r.read().decode())
    except urllib.error.HTTPError as e:
        raise TestFailure(f"{method} {url}: HTTP {e.code}: {e.read().decode()[:500]}")


class Browser:
    """One Chromium session through ChromeDriver."""

    def __init__(self, chromium, chromedriver, out_dir):
        self.port = free_port()
        self.profile = tempfile.mkdtemp(prefix="suitkf-chromium-")
        self.log = open(os.path.join(out_dir, "chromedriver.log"), "ab")
        self.driver = subprocess.Popen([chromedriver, f"--port={self.port}"], stdout=self.log,
                                       stderr=subprocess.STDOUT)
        self.base = f"http://127.0.0.1:{self.port}"
        deadline = time.time() + 10
        while True:
            try:
                if http_json("GET", self.base + "/status", timeout=2)["value"]["ready"]:
                    break
            except (OSError, TestFailure, KeyError):
                pass
            check(time.time() < deadline, "chromedriver did not become ready in 10 s")
            time.sleep(0.1)
        caps = {"capabilities": {"alwaysMatch": {
            "browserName": "chrome",
            "goog:chromeOptions": {"binary": chromium,
                                   "args": CHROMIUM_FLAGS + [f"--user-data-dir={self.profile}"]},
        }}}
        self.session = http_json("POST", self.base + "/session", caps)["value"]["sessionId"]
        self.url = f"{self.base}/session/{self.session}"

    def go(self, url):
        http_json("POST", self.url + "/url", {"url": url})

    def run(self, script, *args):
        return http_json("POST", self.url + "/execute/sync",
                         {"script": script, "args": list(args)})["value"]

    def screenshot(self, path):
        png = base64.b64decode(http_json("GET", self.url + "/screenshot")["value"])
        with open(path, "wb") as f:
            f.write(png)
        return png

    def close(self):
        try:
            http_json("DELETE", self.url, timeout=10)
        except (OSError, TestFailure):
            pass
        self.driver.terminate()
        try:
            self.driver.wait(5)
        except subprocess.TimeoutExpired:
            self.driver.kill()
        self.log.close()
        shutil.rmtree(self.profile, ignore_errors=True)


class View:
    """A running `suitkf view`."""

    def __init__(self, suitkf, args):
        self.proc = subprocess.Popen([suitkf, "view", "--port", "0"] + args,
                                     stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        line = self.proc.stdout.readline()
        if "serving http://" not in line:
            self.proc.wait(5)
            raise TestFailure(f"suitkf view did not start: {line.strip()} "
                              f"{self.proc.stderr.read().strip()}")
        self.url = line.split("serving ", 1)[1].strip()
        check(self.url.startswith("http://127.0.0.1:"), f"not bound to 127.0.0.1: {self.url}")

    def close(self):
        self.proc.terminate()
        try:
            self.proc.wait(5)
        except subprocess.TimeoutExpired:
            self.proc.kill()


def wait_for(browser, script, what, timeout=15.0):
    deadline = time.time() + timeout
    while True:
        value = browser.run(script)
        if value:
            return value
        err = browser.run("return window.suitkfView ? window.suitkfView.error : 'no suitkfView'")
        check(not err or err == "no suitkfView", f"page error: {err}")
        check(time.time() < deadline, f"timed out waiting for {what}")
        time.sleep(0.1)


def max_distance(a, b):
    check(len(a) == len(b), f"{len(a)} joints drawn, {len(b)} expected")
    return max(sum((x - y) ** 2 for x, y in zip(p, q)) ** 0.5 for p, q in zip(a, b))


def check_fk(drawn, expected, what):
    d = max_distance(drawn["positions"], expected)
    check(d < FK_TOLERANCE_M, f"{what}: drawn joints {d * 1000:.2f} mm from the forward kinematics")
    return d


def bright_pixels(browser):
    """Pixels of the WebGL canvas much brighter than the background and grid: the bones."""
    return browser.run("""
        const c = document.querySelector('#scene canvas');
        const t = document.createElement('canvas');
        t.width = c.width; t.height = c.height;
        const g = t.getContext('2d');
        g.drawImage(c, 0, 0);
        const d = g.getImageData(0, 0, t.width, t.height).data;
        let n = 0;
        for (let i = 0; i < d.length; i += 4) if (d[i] + d[i + 1] + d[i + 2] > 450) ++n;
        return n;""")


def test_log(opts, expected, browser):
    view = View(opts.suitkf, [opts.log, "--raw", opts.clip])
    try:
        browser.go(view.url)
        st = wait_for(browser, "const v = window.suitkfView; return v && v.ready && "
                      "v.state().loaded === v.state().total && v.state().total > 0 && v.state()",
                      "the page to load every frame")
        check(st["mode"] == "log" and st["tracks"] == 2, f"unexpected page state {st}")
        check(st["total"] == len(expected["log_sequences"]),
              f"page has {st['total']} frames, the log {len(expected['log_sequences'])}")

        # Playing: frames advance.
        a = browser.run("return window.suitkfView.state()")
        time.sleep(0.6)
        b = browser.run("return window.suitkfView.state()")
        check(b["framesDrawn"] > a["framesDrawn"] + 10 and b["frame"] != a["frame"],
              f"frames do not advance while playing: {a} -> {b}")

        # While playing, what is drawn is the forward kinematics of the frame it says it is.
        worst = 0
        for _ in range(5):
            both = browser.run("const v = window.suitkfView;"
                               "return [v.jointPositions(0), v.jointPositions(1)]")
            worst = max(worst, check_fk(both[0], expected["log_fk"][str(both[0]["sequence"])],
                                        f"log frame seq {both[0]['sequence']}"))
            check_fk(both[1], expected["clip_fk"][both[1]["frame"]], f"clip frame {both[1]['frame']}")
            # The raw clip is aligned by time: its frame is the log's frame at the same time.
            check(abs(both[1]["time"] - both[0]["time"]) < 0.0251,
                  f"raw at {both[1]['time']} s, filtered at {both[0]['time']} s")
            time.sleep(0.1)

        # Paused, seek: the requested frame is drawn and stays.
        seqs = expected["log_sequences"]
        browser.run("window.suitkfView.pause()")
        for index in [0, 39, 40, 100, 160, len(seqs) - 1]:
            browser.run("window.suitkfView.seek(arguments[0])", index)
            drawn = browser.run("return window.suitkfView.jointPositions(0)")
            check(drawn["frame"] == index and drawn["sequence"] == seqs[index],
                  f"seek({index}) drew frame {drawn['frame']} seq {drawn['sequence']}")
            worst = max(worst, check_fk(drawn, expected["log_fk"][str(seqs[index])],
                                        f"seek({index})"))
        time.sleep(0.3)
        still = browser.run("return window.suitkfView.state()")
        check(still["frame"] == len(seqs) - 1 and not still["playing"],
              f"paused but moved: {still}")

        # Speed: the clip time advances `speed` seconds per second of the page's playback clock
        # (wall time with each frame's step capped at 0.1 s, so that a stalled page does not
        # jump), read in one call with the clip time: a loaded machine changes neither. The
        # clock follows the wall (performance.now()) where the page drew at 20 frames per second
        # or more on average: at fewer, the uneven frames of a loaded machine cross the cap
        # (measured in CI beside the firmware bench: 14 frames per second, the clock at 0.70 s
        # per s); a window that wrapped round the clip's end is measured again.
        rates, walls = {}, {}
        sample = ("const v = window.suitkfView, s = v.state();"
                  "return [s.time, s.clock, s.framesDrawn, performance.now() / 1000];")
        for speed in (1, 2):
            for _ in range(5):
                browser.run("const v = window.suitkfView; v.seek(0); v.setSpeed(arguments[0]); v.play()",
                            speed)
                t0, c0, f0, p0 = browser.run(sample)
                time.sleep(0.4)
                t1, c1, f1, p1 = browser.run(sample)
                if t1 >= t0 and c1 > c0 and p1 > p0:
                    rates[speed] = (t1 - t0) / (c1 - c0)
                    walls[speed] = ((c1 - c0) / (p1 - p0), (p1 - p0) / max(1, f1 - f0))
                    break
            check(speed in rates, f"could not measure {speed}x: the clip kept wrapping")
        browser.run("window.suitkfView.pause(); window.suitkfView.setSpeed(1)")
        rates.setdefault(1, 1.0)
        rates.setdefault(2, 2.0)
        check(abs(rates[1] - 1) < 0.05, f"1x plays {rates[1]:.3f} s of clip per s of its clock")
        check(abs(rates[2] / rates[1] - 2) < 0.1, f"2x is {rates[2] / rates[1]:.3f} times 1x")
        for speed, (clock_per_wall, frame_interval_s) in walls.items():
            if frame_interval_s < 0.05:
                check(0.7 < clock_per_wall < 1.3,
                      f"at {speed}x the clock ran {clock_per_wall:.2f} s per s at "
                      f"{1 / frame_interval_s:.0f} frames per second")
            else:
                print(f"note: at {speed}x the page drew {1 / frame_interval_s:.1f} frames per "
                      "second (a loaded machine): its clock is capped, not compared with the wall")

        # The injected out-of-range joint is red, the others are not.
        twist = expected["twist"]
        index = seqs.index(twist["first_seq"] + 5)
        browser.run("const v = window.suitkfView; v.seek(arguments[0]); v.setLayout('side')", index)
        drawn = browser.run("return window.suitkfView.jointPositions(0)")
        violated = {j for j, _ in drawn["violations"]}
        check(twist["joint"] in violated, f"{expected['names'][twist['joint']]} twisted 30 deg "
              f"is not flagged: {drawn['violations']}")
        for j, color in enumerate(drawn["colors"]):
            check((color == VIOLATION_COLOR) == (j in violated),
                  f"joint {expected['names'][j]}: colour {color:06x}, flagged {j in violated}")
        text = browser.run("return document.getElementById('violations').textContent")
        check(expected["names"][twist["joint"]] in text, f"violation readout: '{text}'")
        links = browser.run("return [...document.querySelectorAll('#figure-list a')]"
                            ".map(a => a.getAttribute('href'))")
        check(any(l.startswith("/figures/") and l.endswith(".svg") for l in links),
              f"no links to the editor's figures: {links}")

        time.sleep(0.3)  # a few animation frames in the new layout
        bright = bright_pixels(browser)
        check(bright > 2000, f"the canvas shows almost nothing bright ({bright} pixels)")
        png = browser.screenshot(opts.screenshot)
        check(png[:8] == b"\x89PNG\r\n\x1a\n" and len(png) > 10000, "screenshot is not a PNG")
        print(f"log view: FK within {worst * 1000:.3f} mm, 1x {rates[1]:.2f}, "
              f"2x/1x {rates[2] / rates[1]:.2f}, {bright} skeleton pixels, "
              f"screenshot {opts.screenshot}")
    finally:
        view.close()


def serve_controller(wire_path, stop, ready):
    """A fake controller: listens, and sends the hello and the pose frames at 120 Hz, looping."""
    with open(wire_path, "rb") as f:
        frames = [fr + b"\x00" for fr in f.read().split(b"\x00") if fr]
    hello, poses = frames[0], frames[1:]
    listener = socket.socket()
    listener.bind(("127.0.0.1", 0))
    listener.listen(1)
    listener.settimeout(0.2)
    ready.append(listener.getsockname()[1])
    try:
        while not stop.is_set():
            try:
                conn, _ = listener.accept()
            except socket.timeout:
                continue
            with conn:
                conn.sendall(b"\x00" + hello)
                k, t = 0, time.time()
                while not stop.is_set():
                    try:
                        conn.sendall(poses[k % len(poses)])
                    except OSError:
                        break
                    k += 1
                    t += 1 / 120
                    time.sleep(max(0, t - time.time()))
    finally:
        listener.close()


def test_live(opts, expected, browser):
    stop, ready = threading.Event(), []
    controller = threading.Thread(target=serve_controller, args=(opts.wire, stop, ready))
    controller.start()
    while not ready:
        time.sleep(0.01)
    view = View(opts.suitkf, ["--live", f"tcp:127.0.0.1:{ready[0]}"])
    try:
        browser.go(view.url)
        wait_for(browser, "const v = window.suitkfView; return v && v.ready && v.mode === 'live' "
                 "&& v.jointPositions(0)", "live frames")
        first = browser.run("return window.suitkfView.jointPositions(0)")
        time.sleep(0.5)
        later = browser.run("return window.suitkfView.jointPositions(0)")
        check(later["sequence"] != first["sequence"],
              f"live frames do not advance (seq {first['sequence']})")
        for _ in range(5):
            drawn = browser.run("return window.suitkfView.jointPositions(0)")
            # The controller sends every clip frame, also the two the log lacks.
            seq = str(drawn["sequence"])
            if seq in expected["log_fk"]:
                check_fk(drawn, expected["log_fk"][seq], f"live seq {seq}")
            time.sleep(0.05)
        state = browser.run("return window.suitkfView.state()")
        latency = state["hostToPageMs"]
        check(isinstance(latency, (int, float)) and -5 < latency < 1000,
              f"host-to-page latency readout {latency}")
        readout = browser.run("return document.getElementById('latency').textContent")
        check("latency" in readout and "ms" in readout, f"latency readout '{readout}'")
        print(f"live view: seq {first['sequence']} -> {later['sequence']}, {readout}")
    finally:
        view.close()
        stop.set()
        controller.join()


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--suitkf", required=True)
    p.add_argument("--make-log", required=True)
    p.add_argument("--clip", required=True)
    p.add_argument("--out", required=True)
    opts = p.parse_args()
    os.makedirs(opts.out, exist_ok=True)
    chromium = shutil.which("chromium") or shutil.which("chromium-browser")
    chromedriver = shutil.which("chromedriver")
    if not chromium or not chromedriver:
        print("FAIL: chromium and chromedriver are needed: apt-get install chromium chromium-driver")
        return 1
    prefix = os.path.join(opts.out, "view_test")
    made = subprocess.run([opts.make_log, opts.clip, prefix], capture_output=True, text=True)
    if made.returncode != 0:
        print(f"FAIL: making the test log: {made.stderr.strip()}")
        return 1
    print(made.stdout.strip())
    opts.log, opts.wire = prefix + ".skflog", prefix + ".wire"
    opts.screenshot = os.path.join(opts.out, "view_screenshot.png")
    with open(prefix + ".expected.json") as f:
        expected = json.load(f)
    browser = Browser(chromium, chromedriver, opts.out)
    failed = 0
    try:
        for test in (test_log, test_live):
            try:
                test(opts, expected, browser)
                print(f"ok {test.__name__}")
            except TestFailure as e:
                failed += 1
                print(f"FAIL {test.__name__}: {e}")
    finally:
        browser.close()
    print(f"{2 - failed} passed, {failed} failed")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
