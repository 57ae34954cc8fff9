#!/usr/bin/python3
"""check_showcase.py: the booth's targets (issue 11), judged from screenshots. With no config
file, `panolight run` on the fixed clock at 30 Hz for 60 s, a frame a second; each frame is
compared with `panolight render --no-light` of the view the trace names. A second counts as
"on screen" when at least 0.5% of the pixels are visibly brighter (by more than 12/255 in some
channel) than the unlit view.
  demo:  --demo, no input: at least 90% of the seconds
  sweep: a mock knob, one detent every 0.25 s for 60 s in the default axis: at least 80%
  takeover: --demo, then the knob from 10 s on: the first detent takes over without a jump of
            the view or the sun (trace only, 20 s)
Also checked on each judged frame: the trace's lit_screen_fraction against the measured one, and
on two frames that `render --view YAW,PITCH,FOV --sun AZ,EL` of the traced numbers is the run's
frame, byte for byte.
Usage: check_showcase.py PANOLIGHT ROOM demo|sweep OUTDIR [--size WxH] [--seconds N]"""
import argparse
import json
import os
import subprocess
import sys

import numpy as np
from PIL import Image

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import showcase_rooms  # noqa: E402

HZ = 30
TARGET = {"demo": 0.90, "sweep": 0.80, "takeover": 0.0}
VISIBLE = 12        # a pixel is lit when some channel is this much brighter than the unlit view
ON_SCREEN = 0.005   # a second counts when this fraction of the pixels is lit


def fail(msg):
    print("FAIL: " + msg)
    sys.exit(1)


def sh(cmd):
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=900)
    if p.returncode != 0:
        fail("%s exited %d: %s" % (" ".join(cmd), p.returncode, p.stderr[-2000:]))
    return p


def sweep_script(path, seconds, start=0.25):
    with open(path, "w") as f:
        f.write("# one detent every 0.25 s\n")
        t = start
        while t <= seconds + 1e-9:
            f.write("%.2f turn 1\n" % t)
            t += 0.25


def angle_step(rows, key):
    return max(abs((b[key] - a[key] + 180) % 360 - 180) for a, b in zip(rows, rows[1:]))


def check_takeover(rows):
    first = next(i for i, r in enumerate(rows) if r["mode"] == "interactive")
    if any(r["mode"] != "demo" for r in rows[:first]) or abs(rows[first]["t"] - 10.0) > 0.05:
        fail("the demo did not run until the first detent at 10 s (takeover at %.3f s)" % rows[first]["t"])
    around = rows[first - 30:first + 60]
    for key, limit in (("view_yaw_deg", 45.0 / HZ + 0.01), ("view_pitch_deg", 45.0 / HZ + 0.01),
                       ("sun_azimuth_deg", 3.0), ("sun_elevation_deg", 3.0)):
        step = angle_step(around, key)
        print("takeover: largest %s step %.3f (limit %.3f)" % (key, step, limit))
        if step > limit:
            fail("%s jumps %.3f deg in one frame around the takeover" % (key, step))
    lit = sum(1 for r in around if r["lit_screen_fraction"] >= 0.005)
    if lit < len(around) * 0.9:
        fail("the light left the screen around the takeover (%d of %d frames lit)" % (lit, len(around)))
    print("ok")


def load(path):
    return np.asarray(Image.open(path).convert("RGB"), dtype=np.int32)


def lit_fraction(shot, bare):
    return float(((load(shot) - load(bare)).max(axis=2) > VISIBLE).mean())


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("panolight")
    ap.add_argument("room", choices=showcase_rooms.ROOMS)
    ap.add_argument("mode", choices=sorted(TARGET))
    ap.add_argument("outdir")
    ap.add_argument("--size", default="480x270")
    ap.add_argument("--seconds", type=int, default=60)
    a = ap.parse_args()
    pl = a.panolight
    out = os.path.join(a.outdir, "%s_%s" % (a.room, a.mode))
    os.makedirs(out, exist_ok=True)
    scene = showcase_rooms.scene_path(a.room, os.path.join(a.outdir, "rooms"))
    trace = os.path.join(out, "trace.jsonl")
    frames_dir = os.path.join(out, "frames")
    # No --config and no /etc file is read when --config names an empty file: all defaults.
    empty = os.path.join(out, "empty.toml")
    open(empty, "w").close()
    cmd = [pl, "run", "--config", empty, "--scene", scene, "--display", "headless", "--size", a.size,
           "--clock", "fixed:%d" % HZ, "--frames", str(a.seconds * HZ), "--trace", trace, "--headless-out", frames_dir]
    if a.mode == "demo":
        cmd += ["--demo", "--input", "none"]
    elif a.mode == "takeover":
        script = os.path.join(out, "takeover.txt")
        sweep_script(script, a.seconds, start=10.0)
        cmd += ["--demo", "--input", "mock:" + script]
    else:
        script = os.path.join(out, "sweep.txt")
        sweep_script(script, a.seconds)
        cmd += ["--input", "mock:" + script]
    run = sh(cmd)
    for line in run.stderr.splitlines():
        if "demo sun" in line or "knob:" in line or "survey" in line:
            print(line)
    rows = [json.loads(l) for l in open(trace)]
    if len(rows) != a.seconds * HZ:
        fail("expected %d trace lines, got %d" % (a.seconds * HZ, len(rows)))
    if a.mode == "takeover":
        return check_takeover(rows)
    judged = [rows[s * HZ] for s in range(a.seconds)]
    w, h = a.size.split("x")

    # The unlit views of the judged frames, all in one start (`render --views`).
    bares, lines = [], []
    for r in judged:
        bares.append(os.path.join(out, "bare_%06d.png" % r["frame"]))
        lines.append("%.6f,%.6f,%.6f %s" % (r["view_yaw_deg"], r["view_pitch_deg"], r["view_fov_deg"], bares[-1]))
    views = os.path.join(out, "bare_views.txt")
    with open(views, "w") as f:
        f.write("\n".join(lines) + "\n")
    sh([pl, "render", "--scene", scene, "--size", a.size, "--no-light", "--views", views])
    on, report, far = 0, [], []
    for r, b in zip(judged, bares):
        shot = os.path.join(frames_dir, "frame_%06d.png" % r["frame"])
        m = lit_fraction(shot, b)
        c = r["lit_screen_fraction"]
        on += m >= ON_SCREEN
        report.append("%d:%.3f/%.3f" % (r["frame"] // HZ, m, c))
        if abs(m - c) > 0.25 * c + 0.005:
            far.append((r["frame"], m, c))
    share = on / len(judged)
    print("seconds (measured/traced lit fraction): " + " ".join(report))
    print("%s %s: patch on screen in %d of %d seconds (%.1f%%), target %.0f%%" %
          (a.room, a.mode, on, len(judged), 100 * share, 100 * TARGET[a.mode]))
    if len(far) > len(judged) // 10:
        fail("lit_screen_fraction disagrees with the screenshots in %d seconds: %s" % (len(far), far[:8]))
    # The trace's view and sun redraw the run's frame exactly.
    lit = [r for r in judged if r["lit_screen_fraction"] > 0.01]
    for r in (lit[:1] + lit[len(lit) // 2:len(lit) // 2 + 1]):
        ref = os.path.join(out, "ref_%06d.png" % r["frame"])
        sh([pl, "render", "--scene", scene, "--size", a.size, "--out", ref,
            "--view", "%.6f,%.6f,%.6f" % (r["view_yaw_deg"], r["view_pitch_deg"], r["view_fov_deg"]),
            "--sun", "%.6f,%.6f" % (r["sun_azimuth_deg"], r["sun_elevation_deg"])])
        diff = int(np.abs(load(ref) - load(os.path.join(frames_dir, "frame_%06d.png" % r["frame"]))).max())
        if diff != 0:
            fail("frame %d: render --view/--sun of the traced numbers differs by %d/255" % (r["frame"], diff))
    # No jumps of the view: the follower's speed cap (45 deg/s, 90 toward light still to come).
    steps = [abs((b["view_yaw_deg"] - q["view_yaw_deg"] + 180) % 360 - 180) for q, b in zip(rows, rows[1:])]
    if max(steps) > 90.0 / HZ + 0.01:
        fail("the view jumps %.2f deg in one frame" % max(steps))
    if share < TARGET[a.mode]:
        fail("the patch is on screen in %.1f%% of the seconds, below %.0f%%" % (100 * share, 100 * TARGET[a.mode]))
    print("ok")


if __name__ == "__main__":
    main()
