#!/usr/bin/env python3
"""End-to-end test of `formflight live --window` under a virtual X server (run it as
`xvfb-run -a python3 tests/e2e/live_window.py`; needs xdotool).

1. Reads the overlay's widget rectangles from a short headless `formflight live` (GET /state; the
   layout depends only on the frame size).
2. Opens the desktop window with --record, and drags its "Epsilon" slider from 25 % to 75 % of the
   track with xdotool (real X pointer events through GLFW).
3. Closes the session with SIGINT and checks the recording: the press and release, and an
   `applied thrust.epsilon` of about 10^(-9 + 0.75 * 6).
4. Replays the recording with `formflight replay --hash` and checks that its sim and image hashes
   equal the session's --hash-log (live_browser.replay_and_compare).
"""
import argparse
import json
import os
import re
import signal
import subprocess
import sys
import tempfile
import time
import urllib.request

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from live_browser import ROOT, free_port, replay_and_compare, start_live, wait_for  # noqa: E402


def widget_rects(args):
    port = free_port()
    live, base = start_live(args.formflight, [args.scenario, "--port", str(port)])
    try:
        def state():
            with urllib.request.urlopen(base + "state", timeout=10) as res:
                s = json.loads(res.read())
                return s if "widgets" in s else None
        return wait_for("the first /state", state, 30)["widgets"]
    finally:
        live.send_signal(signal.SIGTERM)
        live.wait(30)


def xdotool(*words):
    return subprocess.run(["xdotool"] + [str(w) for w in words], check=True, capture_output=True, text=True).stdout


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--formflight", default=os.path.join(ROOT, "build", "formflight"))
    p.add_argument("--scenario", default=os.path.join(ROOT, "assets", "scenarios", "tandem.toml"))
    args = p.parse_args()
    x0, y0, x1, y1, track0, track1 = widget_rects(args)["Epsilon"]
    y = round((y0 + y1) / 2)
    xa, xb = round(track0 + 0.25 * (track1 - track0)), round(track0 + 0.75 * (track1 - track0))
    with tempfile.TemporaryDirectory() as out:
        replay, hashes = os.path.join(out, "window.replay"), os.path.join(out, "window.hashes")
        live = subprocess.Popen([args.formflight, "live", args.scenario, "--window", "--record", replay,
                                 "--hash-log", hashes],
                                stderr=subprocess.PIPE, text=True)
        try:
            assert "window" in live.stderr.readline()
            window = xdotool("search", "--sync", "--name", "formflight live").split()[0]
            time.sleep(1.0)
            xdotool("mousemove", "--window", window, xa, y)
            time.sleep(0.3)
            xdotool("mousedown", "1")
            time.sleep(0.3)
            for i in range(1, 11):
                xdotool("mousemove", "--window", window, round(xa + (xb - xa) * i / 10), y)
                time.sleep(0.05)
            time.sleep(0.3)
            xdotool("mouseup", "1")
            time.sleep(1.0)
        finally:
            live.send_signal(signal.SIGINT)
            rc = live.wait(30)
        assert rc == 0, live.stderr.read()
        text = open(replay).read()
        assert "mouse press left" in text and "mouse release left" in text, text
        m = re.search(r"^applied thrust\.epsilon ([0-9.e+-]+)$", text, re.M)
        assert m, text
        epsilon, expected = float(m.group(1)), 10 ** (-9 + 0.75 * 6)
        print("window: epsilon -> %g (expected about %g)" % (epsilon, expected))
        assert abs(epsilon / expected - 1) < 0.1
        replay_and_compare(args, replay, open(hashes).read().splitlines(), os.path.join(out, "replay"))
    print("live window test: passed")


if __name__ == "__main__":
    sys.exit(main())
