#!/usr/bin/python3
"""check_sim.py: the simulated-input runs. Each scenario runs `panolight run` headless on the
fixed clock with a mock script, then asserts on the trace (JSON lines) and on screenshots.
Usage: check_sim.py PANOLIGHT SCENARIO OUTDIR    (scenario names: see SCENARIOS)"""
import json
import math
import os
import subprocess
import sys

import numpy as np
from PIL import Image

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
SCENE = os.path.join(ROOT, "content", "brick_room", "scene.toml")
HZ = 30
SIZE = (320, 180)
VIEW = (0.0, -15.0, 70.0)  # yaw, pitch, fov: the patch of the bundled room's default sun is in view


def fail(msg):
    print("FAIL: " + msg)
    sys.exit(1)


def angle_diff(a, b):
    return (a - b + 180.0) % 360.0 - 180.0


def run(panolight, out, name, script, config, seconds, extra=(), screenshots=(), view=VIEW):
    trace = os.path.join(out, name + ".jsonl")
    cmd = [panolight, "run", "--config", os.path.join(HERE, config), "--scene", SCENE,
           "--display", "headless", "--size", "%dx%d" % SIZE, "--clock", "fixed:%d" % HZ,
           "--frames", str(int(seconds * HZ)), "--input", "mock:" + os.path.join(HERE, "scripts", script),
           "--trace", trace, "--yaw", str(view[0]), "--pitch", str(view[1]), "--fov", str(view[2])]
    cmd += list(extra)
    for frame, path in screenshots:
        cmd += ["--screenshot", "%d:%s" % (frame, path)]
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
    if p.returncode != 0:
        fail("%s exited %d: %s" % (" ".join(cmd), p.returncode, p.stderr[-2000:]))
    rows = [json.loads(line) for line in open(trace)]
    if len(rows) != int(seconds * HZ):
        fail("expected %d trace lines, got %d" % (int(seconds * HZ), len(rows)))
    for key in ("frame", "t", "mode", "sun_azimuth_deg", "sun_elevation_deg", "detents", "events",
                "recompute_us", "render_ms", "latency_ms"):
        if key not in rows[0]:
            fail("trace lacks key '%s'" % key)
    return rows


def at(rows, t):
    """The first row at or after simulated time t."""
    for r in rows:
        if r["t"] >= t - 1e-9:
            return r
    return rows[-1]


def max_step(rows, key):
    return max(abs(angle_diff(b[key], a[key])) for a, b in zip(rows, rows[1:]))


def lit_mask(with_sun, without_sun):
    a = np.asarray(Image.open(with_sun).convert("RGB"), dtype=np.int32)
    b = np.asarray(Image.open(without_sun).convert("RGB"), dtype=np.int32)
    return (a - b).max(axis=2) > 12


def check_patch(panolight, out, shot, row, view=VIEW):
    """The run's screenshot shows the patch where `panolight render` puts it for the traced sun,
    and the patch is really there (lit pixels against the photo alone)."""
    sun = "%.6f,%.6f" % (row["sun_azimuth_deg"], row["sun_elevation_deg"])
    view = "%.6f,%.6f,%.6f" % (row["view_yaw_deg"], row["view_pitch_deg"], row["view_fov_deg"])
    ref = os.path.join(out, os.path.basename(shot) + ".ref.png")
    bare = os.path.join(out, os.path.basename(shot) + ".bare.png")
    common = [panolight, "render", "--scene", SCENE, "--view", view, "--size", "%dx%d" % SIZE]
    for extra, path in ((["--sun", sun], ref), (["--no-light"], bare)):
        p = subprocess.run(common + extra + ["--out", path], capture_output=True, text=True, timeout=300)
        if p.returncode != 0:
            fail("render failed: " + p.stderr)
    run_lit, ref_lit = lit_mask(shot, bare), lit_mask(ref, bare)
    if ref_lit.sum() < 50:
        fail("the reference shows no sun patch for sun %s (view %s)" % (sun, view))
    inter, union = (run_lit & ref_lit).sum(), (run_lit | ref_lit).sum()
    iou = inter / union
    print("patch %s: %d lit px in the run, %d in the reference, IoU %.4f" % (shot, run_lit.sum(), ref_lit.sum(), iou))
    if iou < 0.97:
        fail("screenshot patch differs from the geometry's (IoU %.4f)" % iou)


def scenario_turn_both_ways(pl, out):
    shot = os.path.join(out, "turn_both_ways.png")
    rows = run(pl, out, "turn_both_ways", "turn_both_ways.txt", "sim.toml", 3.0, screenshots=[(89, shot)])
    az0 = rows[0]["sun_azimuth_deg"]
    if rows[-1]["detents"] != 6:
        fail("detents %d, expected 6" % rows[-1]["detents"])
    if abs(angle_diff(at(rows, 0.9)["sun_azimuth_deg"], az0 + 20.0)) > 0.5:
        fail("0.3 s after the 10th detent the sun is at %.3f, expected %.3f" % (at(rows, 0.9)["sun_azimuth_deg"], az0 + 20))
    if abs(angle_diff(rows[-1]["sun_azimuth_deg"], az0 + 12.0)) > 0.05:
        fail("final azimuth %.3f, expected %.3f" % (rows[-1]["sun_azimuth_deg"], az0 + 12))
    if max_step(rows, "sun_azimuth_deg") > 4.0:
        fail("the sun jumps %.2f deg in one frame" % max_step(rows, "sun_azimuth_deg"))
    if any(r["mode"] != "interactive" for r in rows):
        fail("left interactive mode")
    moving = [r for r in rows if r["recompute_us"] > 0]
    still = [r for r in rows[int(2.5 * HZ):]]
    if any(r["recompute_us"] > 0 for r in still):
        fail("the highlight was recomputed while the sun stood still")
    lat = [r["latency_ms"] for r in rows if r["latency_ms"] is not None]
    if len(lat) != 7:
        fail("expected 7 frames that consumed events, got %d" % len(lat))
    print("recomputes %d, latency ms %s" % (len(moving), lat))
    check_patch(pl, out, shot, rows[89])


def scenario_press_axis(pl, out):
    rows = run(pl, out, "press_axis", "press_axis.txt", "sim.toml", 2.0)
    az0, el0 = rows[0]["sun_azimuth_deg"], rows[0]["sun_elevation_deg"]
    last = rows[-1]
    if abs(angle_diff(last["sun_azimuth_deg"], az0 + 4.0)) > 0.05:
        fail("azimuth %.3f, expected %.3f (2 detents before the press)" % (last["sun_azimuth_deg"], az0 + 4))
    if abs(last["sun_elevation_deg"] - (el0 + 10.0)) > 0.05:
        fail("elevation %.3f, expected %.3f (5 detents after the press)" % (last["sun_elevation_deg"], el0 + 10))
    if last["detents"] != 7:
        fail("detents %d, expected 7" % last["detents"])


def scenario_idle_demo(pl, out):
    rows = run(pl, out, "idle_demo", "idle_demo.txt", "sim.toml", 4.0)
    # Last activity at 0.1 s, idle timeout 2 s: demo from 2.1 s on.
    if any(r["mode"] != "interactive" for r in rows if r["t"] < 2.05):
        fail("demo mode before the idle timeout")
    if at(rows, 2.2)["mode"] != "demo" or rows[-1]["mode"] != "demo":
        fail("no demo mode after the idle timeout")
    demo = [r for r in rows if r["mode"] == "demo"]
    if abs(angle_diff(demo[-1]["view_yaw_deg"], demo[0]["view_yaw_deg"])) < 0.5:
        fail("the view does not pan in demo mode")
    if max_step(rows, "sun_azimuth_deg") > 3.0 or max_step(rows, "sun_elevation_deg") > 3.0:
        fail("the sun jumps on entering demo")


def scenario_takeover(pl, out):
    shot = os.path.join(out, "takeover.png")
    # The demo's June noon sun stands high: its patch lies on the floor by the window, behind
    # the default view, so this run looks that way.
    view = (180.0, -50.0, 70.0)
    rows = run(pl, out, "takeover", "takeover.txt", "sim.toml", 2.5, extra=["--demo"], screenshots=[(74, shot)],
               view=view)
    if rows[0]["mode"] != "demo":
        fail("--demo did not start in demo mode")
    if at(rows, 0.95)["mode"] != "demo" or at(rows, 1.0)["mode"] != "interactive":
        fail("the first detent at 1.0 s did not take over")
    for key in ("sun_azimuth_deg", "sun_elevation_deg", "view_yaw_deg"):
        if max_step(rows, key) > 3.0:
            fail("%s jumps %.2f deg in one frame at takeover" % (key, max_step(rows, key)))
    check_patch(pl, out, shot, rows[74], view)


def scenario_lost_regained(pl, out):
    rows = run(pl, out, "lost_regained", "lost_regained.txt", "sim.toml", 2.0)
    if rows[-1]["detents"] != 2:
        fail("detents %d, expected 2 (3 clockwise - 1 back; the half turn across the unplug is no step)"
             % rows[-1]["detents"])
    if at(rows, 0.35)["detents"] != 2:
        fail("before the unplug: %d detents, expected 2" % at(rows, 0.35)["detents"])
    if at(rows, 0.7).get("input_connected", True):
        fail("the trace does not show the knob lost at 0.7 s")
    if not at(rows, 1.1).get("input_connected", False):
        fail("the knob did not come back at 1.0 s")
    if at(rows, 1.1)["detents"] != 2:
        fail("spurious steps on replug: %d" % at(rows, 1.1)["detents"])


def scenario_time_of_day(pl, out):
    rows = run(pl, out, "time_of_day", "time_of_day.txt", "sim_tod.toml", 2.0)
    els = [r["sun_elevation_deg"] for r in rows]
    if not (els[0] < 0.0):
        fail("at 03:00 the sun should be below the horizon (%.2f)" % els[0])
    peak = max(els)
    if not (60.0 < peak < 67.0):
        fail("peak elevation %.2f, expected about 65 (48.1 N at the June solstice)" % peak)
    # The hours without a patch (night, the sun behind the south window's wall) are skipped:
    # once the knob has turned, the sun only stands where it lights the room.
    after = [r for r in rows if r["t"] >= 0.3]
    if any(r["sun_elevation_deg"] <= 0.0 for r in after):
        fail("the time axis showed a sun below the horizon after the first detents (night not skipped)")
    if any(abs(r["sun_azimuth_deg"]) < 90.0 for r in after):
        fail("the time axis showed a sun behind the window wall (|azimuth| < 90)")
    if rows[-1]["detents"] != 80:
        fail("detents %d, expected 80" % rows[-1]["detents"])


SCENARIOS = {n[len("scenario_"):]: f for n, f in globals().items() if n.startswith("scenario_")}

if __name__ == "__main__":
    if len(sys.argv) != 4 or sys.argv[2] not in SCENARIOS:
        print("usage: check_sim.py PANOLIGHT {%s} OUTDIR" % "|".join(SCENARIOS))
        sys.exit(2)
    os.makedirs(sys.argv[3], exist_ok=True)
    SCENARIOS[sys.argv[2]](sys.argv[1], sys.argv[3])
    print("ok: " + sys.argv[2])
