#!/usr/bin/env python3
"""End-to-end test of `formflight live` in headless Chromium, driven through chromedriver's
WebDriver HTTP API (python3 standard library only).

1. Starts `formflight live` on a free loopback port with --record and --hash-log, and chromedriver.
2. Loads the page in headless Chromium and waits until a frame has arrived (drawn into its canvas).
3. Drags the "Epsilon" slider from 25 % to 75 % of its track with WebDriver pointer actions on the
   canvas (page pixels are frame pixels: the page shows the frame at its own size).
4. Checks that the simulation's epsilon (GET /state) changed to about 10^(-9 + 0.75 * 6), that the
   frames after the drag differ from the one before, and that the page shows newer frames.
5. Stops formflight with SIGINT and checks the recording (input events, an `applied thrust.epsilon`
   line) and the hash log (one line per frame and a final line) were written.
6. Replays the recording with `formflight replay session.replay --out DIR --hash` and checks that
   its per-frame sim hashes, and its image hashes (same size, same renderer), equal the session's
   hash log, and its final line too (docs/REPLAY.md "Recordings": the recording contract).
7. Starts formflight on a non-loopback bind and checks that requests without the printed token get
   403 and with it 200; then opens the printed URL in Chromium: the server moves the token into an
   HttpOnly cookie (the page's URL drops it, its script cannot read it) and the page still gets
   frames and posts input with the cookie alone.
Exit status 0 when every check passed. --out DIR keeps session.replay and hashes.txt there.
"""
import argparse
import json
import os
import re
import signal
import socket
import subprocess
import sys
import tempfile
import time
import urllib.error
import urllib.request

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def http(method, url, body=None, timeout=30):
    data = None if body is None else (body if isinstance(body, bytes) else json.dumps(body).encode())
    req = urllib.request.Request(url, data=data, method=method, headers={"Content-Type": "application/json"})
    try:
        with urllib.request.urlopen(req, timeout=timeout) as res:
            return res.status, res.headers, res.read()
    except urllib.error.HTTPError as e:
        return e.code, e.headers, e.read()


def wait_for(what, check, timeout_s):
    end = time.time() + timeout_s
    while time.time() < end:
        value = check()
        if value:
            return value
        time.sleep(0.1)
    raise AssertionError("timed out waiting for " + what)


def start_live(binary, args):
    proc = subprocess.Popen([binary, "live"] + args, stderr=subprocess.PIPE, text=True)
    line = proc.stderr.readline()
    m = re.search(r"formflight live: (http://\S+)", line)
    if not m:
        proc.kill()
        raise AssertionError("formflight live did not print its URL: " + line + proc.stderr.read())
    return proc, m.group(1)


class WebDriver:
    def __init__(self, chromedriver, chromium):
        self.port = free_port()
        self.proc = subprocess.Popen([chromedriver, "--port=%d" % self.port], stdout=subprocess.DEVNULL,
                                     stderr=subprocess.DEVNULL)
        self.base = "http://127.0.0.1:%d" % self.port
        wait_for("chromedriver", lambda: self._ready(), 20)
        caps = {"capabilities": {"alwaysMatch": {"browserName": "chrome", "goog:chromeOptions": {
            "binary": chromium,
            "args": ["--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
                     "--window-size=1400,900"]}}}}
        status, _, body = http("POST", self.base + "/session", caps, timeout=60)
        assert status == 200, body
        self.session = json.loads(body)["value"]["sessionId"]

    def _ready(self):
        try:
            status, _, body = http("GET", self.base + "/status", timeout=2)
            return status == 200 and json.loads(body)["value"]["ready"]
        except OSError:
            return False

    def cmd(self, method, path, body=None):
        status, _, data = http(method, "%s/session/%s%s" % (self.base, self.session, path), body)
        value = json.loads(data)["value"] if data else None
        assert status == 200, "%s %s: %s" % (method, path, value)
        return value

    def script(self, source):
        return self.cmd("POST", "/execute/sync", {"script": source, "args": []})

    def close(self):
        try:
            http("DELETE", "%s/session/%s" % (self.base, self.session), timeout=10)
        finally:
            self.proc.terminate()
            self.proc.wait(10)


def state(base):
    status, _, body = http("GET", base + "state")
    assert status == 200, body
    return json.loads(body)


def frame_jpeg(base, after=-1):
    status, headers, body = http("GET", base + "frame?after=%d" % after)
    assert status == 200 and headers["Content-Type"] == "image/jpeg", status
    return int(headers["X-Frame"]), body


def browser_session(args, out):
    replay, hashes = os.path.join(out, "session.replay"), os.path.join(out, "hashes.txt")
    port = free_port()
    live, base = start_live(args.formflight, [args.scenario, "--port", str(port), "--record", replay,
                                              "--hash-log", hashes])
    driver = None
    passed = False
    try:
        driver = WebDriver(args.chromedriver, args.chromium)
        driver.cmd("POST", "/url", {"url": base})
        wait_for("the first frame in the page",
                 lambda: driver.script("const v = document.getElementById('view');"
                                       "return v.width > 0 && v.dataset.frame !== undefined;"), 30)
        print("page shows a frame:", driver.script("return document.getElementById('view').dataset.frame;"))
        before = state(base)
        eps0 = before["epsilon"]
        frame_before, jpeg_before = frame_jpeg(base)
        x0, y0, x1, y1, track0, track1 = before["widgets"]["Epsilon"]
        w, h = before["width"], before["height"]
        y = round((y0 + y1) / 2)
        xa, xb = round(track0 + 0.25 * (track1 - track0)), round(track0 + 0.75 * (track1 - track0))
        view = driver.cmd("POST", "/element", {"using": "css selector", "value": "#view"})
        element = next(iter(view.values()))
        rect = driver.cmd("GET", "/element/%s/rect" % element)
        assert round(rect["width"]) == w and round(rect["height"]) == h, rect  # frame pixels = page pixels

        def move(x, duration=0):  # viewport coordinates of frame pixel (x, y)
            return {"type": "pointerMove", "origin": "viewport", "x": int(round(rect["x"] + x)),
                    "y": int(round(rect["y"] + y)), "duration": duration}

        def act(*steps):
            driver.cmd("POST", "/actions", {"actions": [{"type": "pointer", "id": "mouse",
                                                         "parameters": {"pointerType": "mouse"},
                                                         "actions": list(steps)}]})

        def pointer_at(x):
            # Each step waits until the page has sent the pointer's position: under load Chromium
            # can dispatch a press before an earlier move has reached the page.
            want = "%d %d" % (x, y)
            wait_for("the page to see the pointer at " + want,
                     lambda: driver.script("return document.getElementById('view').dataset.pointer;") == want, 10)
        act(move(xa))
        pointer_at(xa)
        act({"type": "pointerDown", "button": 0})
        for i in range(1, 11):
            act(move(round(xa + (xb - xa) * i / 10), 30))
        pointer_at(xb)
        act({"type": "pointerUp", "button": 0})
        after = wait_for("epsilon to change", lambda: (lambda s: s if s["epsilon"] != eps0 else None)(state(base)), 30)
        expected = 10 ** (-9 + 0.75 * 6)
        print("epsilon %g -> %g (expected about %g)" % (eps0, after["epsilon"], expected))
        # The slider maps whole pixels to a log scale: one pixel of a ~190 px track is 6/190 decades.
        assert abs(after["epsilon"] / expected - 1) < 0.1, after["epsilon"]
        frame_after, jpeg_after = frame_jpeg(base, after["frame"])
        assert frame_after > frame_before and jpeg_after != jpeg_before
        shown = wait_for("newer frames in the page",
                         lambda: (lambda f: f if f > frame_after else None)(
                             int(driver.script("return document.getElementById('view').dataset.frame;"))), 10)
        print("frames %d -> %d differ; the page shows frame %d" % (frame_before, frame_after, shown))
        passed = True
    finally:
        if driver:
            driver.close()
        live.send_signal(signal.SIGINT)
        rc = live.wait(30)
        if not passed and os.path.exists(replay):
            print("the recording after the failure:\n" + open(replay).read())
    assert rc == 0, "formflight live exited with %d: %s" % (rc, live.stderr.read())
    text = open(replay).read()
    assert "mouse press left" in text and "mouse release left" in text, text
    assert re.search(r"^applied thrust\.epsilon [0-9.e+-]+$", text, re.M), text
    lines = open(hashes).read().splitlines()
    assert re.fullmatch(r"frame 0 sim [0-9a-f]{16} image [0-9a-f]{16}", lines[0]), lines[0]
    assert re.fullmatch(r"final sim [0-9a-f]{16}", lines[-1]), lines[-1]
    frames = int(re.search(r"^frames (\d+)$", text, re.M).group(1))
    assert len(lines) == frames + 1, (len(lines), frames)
    print("recording: %d frames, %d applied lines; hash log: %d lines" %
          (frames, len(re.findall("^applied", text, re.M)), len(lines)))
    replay_and_compare(args, replay, lines, os.path.join(out, "replay"))


def hash_table(lines):
    """{frame: (sim, image)} and the final sim hash of `frame N sim H image H` / `final sim H` lines."""
    frames, final = {}, None
    for line in lines:
        m = re.fullmatch(r"frame (\d+) sim ([0-9a-f]{16}) image ([0-9a-f]{16})", line)
        if m:
            frames[int(m.group(1))] = (m.group(2), m.group(3))
        m = re.fullmatch(r"final sim ([0-9a-f]{16})", line)
        if m:
            final = m.group(1)
    return frames, final


def replay_and_compare(args, replay, session_lines, out):
    started = time.time()
    run = subprocess.run([args.formflight, "replay", replay, "--out", out, "--hash", "--quiet"],
                         capture_output=True, text=True, timeout=900)
    assert run.returncode == 0, "formflight replay exited with %d: %s" % (run.returncode, run.stderr)
    session, session_final = hash_table(session_lines)
    replayed, replayed_final = hash_table(run.stdout.splitlines())
    assert sorted(session) == list(range(len(session))) and sorted(replayed) == sorted(session), \
        (len(session), len(replayed))
    sim_diff = [q for q in session if session[q][0] != replayed[q][0]]
    image_diff = [q for q in session if session[q][1] != replayed[q][1]]
    print("replay of the recording (%.1f s): %d frames compared, sim hashes differ in %d, image hashes in %d; "
          "final sim %s" % (time.time() - started, len(session), len(sim_diff), len(image_diff),
                            "equal" if session_final == replayed_final else "differs"))
    assert not sim_diff, "sim hashes differ from frame %d on" % sim_diff[0]
    assert session_final == replayed_final, (session_final, replayed_final)
    assert not image_diff, "image hashes differ from frame %d on" % image_diff[0]


def token_check(args):
    port = free_port()
    live, url = start_live(args.formflight, [args.scenario, "--bind", "0.0.0.0", "--port", str(port),
                                             "--size", "320x180"])
    try:
        token = re.search(r"\?token=([0-9a-f]{32})$", url).group(1)
        base = "http://127.0.0.1:%d/" % port
        assert http("GET", base + "state")[0] == 403
        assert http("GET", base + "state?token=" + "0" * 32)[0] == 403
        assert http("POST", base + "input", b"wheel 1\n")[0] == 403
        assert http("GET", base + "state?token=" + token)[0] == 200
        print("token: refused without it, served with it")
        driver = WebDriver(args.chromedriver, args.chromium)
        try:
            driver.cmd("POST", "/url", {"url": base + "?token=" + token})
            wait_for("a frame in the page with the token cookie",
                     lambda: driver.script("return document.getElementById('view').dataset.frame !== undefined;"), 30)
            assert driver.script("return location.search;") == "", driver.script("return location.href;")
            assert driver.script("return document.cookie;") == ""  # HttpOnly: not for scripts
            posted = driver.cmd("POST", "/execute/async", {"script": (
                "const done = arguments[arguments.length - 1];"
                "fetch('/input', {method: 'POST', body: 'wheel 1\\n', headers: {'Content-Type': 'text/plain'}})"
                ".then(r => done(r.status), e => done(String(e)));"), "args": []})
            assert posted == 200, posted
            print("token: moved into an HttpOnly cookie; the page's URL has none; frames and input work")
        finally:
            driver.close()
    finally:
        live.send_signal(signal.SIGTERM)
        assert live.wait(30) == 0


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--formflight", default=os.path.join(ROOT, "build", "formflight"))
    p.add_argument("--scenario", default=os.path.join(ROOT, "assets", "scenarios", "tandem.toml"))
    p.add_argument("--chromedriver", default="/usr/bin/chromedriver")
    p.add_argument("--chromium", default="/usr/bin/chromium")
    p.add_argument("--out", help="keep session.replay and hashes.txt in this folder")
    args = p.parse_args()
    if args.out:
        os.makedirs(args.out, exist_ok=True)
        browser_session(args, args.out)
    else:
        with tempfile.TemporaryDirectory() as out:
            browser_session(args, out)
    token_check(args)
    print("live browser test: passed")


if __name__ == "__main__":
    sys.exit(main())
