#!/usr/bin/python3
"""check_reload.py: SIGHUP reloads the config file of a running `panolight run` (headless, fixed
clock, mock input named by the config). Cases:
  live      a new [knob] step, a new mock script and a new trace file take effect at once; a
            changed display.width is logged as needing a restart and the frame size stays
  bad       a config with a NaN on reload: the file:line:key error and "keeping the last good
            config" are logged, the old settings (and input) go on
  device    the reloaded config names a missing evdev device: the error names the config file,
            line and key, and the player opens its last good input again
Usage: check_reload.py PANOLIGHT CASE"""
import json
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
SCENE = os.path.join(ROOT, "content", "brick_room", "scene.toml")


def fail(msg):
    print("FAIL: " + msg)
    sys.exit(1)


def angle_diff(a, b):
    return (a - b + 180.0) % 360.0 - 180.0


def config_text(script, trace, degrees, width=64, extra=""):
    return ("[display]\nbackend = \"headless\"\nwidth = %d\nheight = 48\n"
            "[input]\nbackend = \"mock\"\n[input.mock]\nfile = \"%s\"\n"
            "[knob]\ndegrees_per_detent = %s\n[demo]\nidle_timeout_s = 0\n"
            "[log]\ntrace = \"%s\"\n%s" % (width, script, degrees, trace, extra))


def write_atomic(path, text):
    with open(path + ".new", "w") as f:
        f.write(text)
    os.rename(path + ".new", path)


def lines(path):
    if not os.path.exists(path):
        return []
    with open(path, encoding="utf-8") as f:
        text = f.read()
    return [json.loads(l) for l in text.splitlines() if l.strip()] if text.endswith("\n") or not text else \
        [json.loads(l) for l in text.splitlines()[:-1]]


def wait_rows(path, n, proc, timeout=60.0):
    end = time.time() + timeout
    while time.time() < end:
        if proc.poll() is not None:
            fail("player exited early with %d: %s" % (proc.returncode, proc.stderr.read()))
        rows = lines(path)
        if len(rows) >= n:
            return rows
        time.sleep(0.05)
    fail("no %d trace lines in %s after %g s" % (n, path, timeout))


def start(panolight, tmp, text):
    cfg = os.path.join(tmp, "panolight.toml")
    write_atomic(cfg, text)
    # The mock scripts: a.txt turns 3 detents at 0.5 s; b.txt (for after the reload) 1 at 0.5 s.
    with open(os.path.join(tmp, "a.txt"), "w") as f:
        f.write("0.5 turn 3\n")
    with open(os.path.join(tmp, "b.txt"), "w") as f:
        f.write("0.5 turn 1\n")
    env = dict(os.environ)
    env.pop("JOURNAL_STREAM", None)
    p = subprocess.Popen([panolight, "run", "--config", cfg, "--scene", SCENE, "--clock", "fixed:30",
                          ], stderr=subprocess.PIPE, text=True, env=env)
    return cfg, p


def stop(p):
    p.send_signal(signal.SIGTERM)
    try:
        _, err = p.communicate(timeout=60)
    except subprocess.TimeoutExpired:
        p.kill()
        fail("player did not stop after SIGTERM")
    if p.returncode != 0:
        fail("exit %d, expected 0: %s" % (p.returncode, err))
    return err


def case_live(panolight, tmp):
    t1, t2 = os.path.join(tmp, "t1.jsonl"), os.path.join(tmp, "t2.jsonl")
    cfg, p = start(panolight, tmp, config_text("a.txt", "t1.jsonl", 2.0))
    rows1 = wait_rows(t1, 60, p)  # 2 s: the 3 detents of a.txt are in and eased
    before = rows1[-1]
    if before["detents"] != 3:
        fail("a.txt's turn 3 did not count before the reload: %r" % before)
    # Ten degrees a detent, script b.txt, a new trace file, and a display change (needs a restart).
    write_atomic(cfg, config_text("b.txt", "t2.jsonl", 10.0, width=80))
    p.send_signal(signal.SIGHUP)
    rows2 = wait_rows(t2, 60, p)
    n1 = len(lines(t1))
    time.sleep(0.5)
    if len(lines(t1)) != n1:
        fail("the old trace file still grows after the reload")
    err = stop(p)
    rows2 = lines(t2)
    if rows2[0]["frame"] <= rows1[-1]["frame"]:
        fail("frames do not count on in the new trace: %d after %d" % (rows2[0]["frame"], rows1[-1]["frame"]))
    last = rows2[-1]
    if last["detents"] != 4:
        fail("b.txt's turn 1 after the reload: detents %r, expected 3 + 1 = 4" % last["detents"])
    moved = angle_diff(last["sun_azimuth_deg"], rows2[0]["sun_azimuth_deg"])
    if abs(abs(moved) - 10.0) > 0.5:
        fail("one detent after the reload moved the sun %.3f deg, expected 10 (the reloaded step)" % moved)
    if "%s:3: key 'display.width': changed, needs a restart" % cfg not in err:
        fail("no restart-needed line for display.width naming the file and line: %s" % err)
    if "reloaded %s" % cfg not in err or "reloaded %s" % SCENE not in err:
        fail("the config and the scene were not both reloaded: %s" % err)
    if err.count("warning:") != len([l for l in err.splitlines() if "warning:" in l]):
        fail("'warning:' twice in a line: %s" % err)


def case_bad(panolight, tmp):
    t1 = os.path.join(tmp, "t1.jsonl")
    cfg, p = start(panolight, tmp, config_text("a.txt", "t1.jsonl", 2.0))
    wait_rows(t1, 30, p)
    write_atomic(cfg, config_text("b.txt", "t2.jsonl", "nan"))
    p.send_signal(signal.SIGHUP)
    n = len(lines(t1))
    rows = wait_rows(t1, n + 60, p)  # the same trace goes on: the old config is kept
    err = stop(p)
    if "%s:10: key 'knob.degrees_per_detent': must be a finite number, not nan" % cfg not in err:
        fail("the bad config's error (file:line: key) is not in the log: %s" % err)
    if "reload failed: %s: keeping the last good config" % cfg not in err:
        fail("no 'keeping the last good config' line: %s" % err)
    if os.path.exists(os.path.join(tmp, "t2.jsonl")):
        fail("the bad config's trace file was opened")
    if lines(t1)[-1]["detents"] != 3:
        fail("the old input (a.txt) did not go on: %r" % lines(t1)[-1])
    # The scene is still reloaded with the last good config.
    if "reloaded %s" % SCENE not in err:
        fail("the scene was not reloaded: %s" % err)
    del rows


def case_device(panolight, tmp):
    t1 = os.path.join(tmp, "t1.jsonl")
    cfg, p = start(panolight, tmp, config_text("a.txt", "t1.jsonl", 2.0))
    wait_rows(t1, 30, p)
    text = config_text("a.txt", "t1.jsonl", 2.0).replace(
        "backend = \"mock\"", "backend = \"evdev\"") + \
        "[input.evdev]\ndevice = \"/dev/input/by-id/panolight-missing-reload-event\"\n"
    write_atomic(cfg, text)
    p.send_signal(signal.SIGHUP)
    n = len(lines(t1))
    wait_rows(t1, n + 60, p)
    err = stop(p)
    want = "%s:16: key 'input.evdev.device': evdev: /dev/input/by-id/panolight-missing-reload-event" % cfg
    if want not in err:
        fail("the missing device is not named with the config file, line and key: %s" % err)
    if "input: keeping mock:" not in err:
        fail("the last good input was not kept: %s" % err)
    # The kept input is opened again, so the mock script starts over at the reload: 3 + 3.
    if lines(t1)[-1]["detents"] != 6:
        fail("the kept input did not work on after the reload: %r" % lines(t1)[-1])


CASES = {"live": case_live, "bad": case_bad, "device": case_device}

if __name__ == "__main__":
    if len(sys.argv) != 3 or sys.argv[2] not in CASES:
        sys.exit("usage: check_reload.py PANOLIGHT %s" % "|".join(CASES))
    with tempfile.TemporaryDirectory() as d:
        CASES[sys.argv[2]](os.path.abspath(sys.argv[1]), d)
    print(sys.argv[2] + ": ok")
