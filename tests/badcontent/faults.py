#!/usr/bin/env python3
# faults.py: faults the player must survive, each run against the real panolight binary
# (headless display, simulated clock):
#   sigterm          SIGTERM mid-run: exit 0, every trace line whole JSON (the last one too)
#   sighup_bad       SIGHUP after the scene file was replaced by a bad one: keeps running, logs
#                    the scene error and that it keeps the last good content; a good file again
#                    and SIGHUP: reloaded
#   trace_full       --trace /dev/full: one error line, the player goes on, exit 0
#   screenshot_full  a screenshot onto a full disk (a .png link to /dev/full): one error naming
#                    the file and ENOSPC, the player goes on, exit 0
#   input_lost       mock `4.0 unplug` / `5.0 plug`: the trace shows the device gone and back,
#                    and turns after the replug still move the sun
#   faults.py --panolight BIN --case NAME
import argparse, json, os, shutil, signal, subprocess, sys, tempfile, time

HERE = os.path.dirname(os.path.abspath(__file__))

def fail(msg):
    print("FAIL: " + msg, file=sys.stderr)
    sys.exit(1)

def read_trace(path):
    with open(path, encoding="utf-8") as f:
        text = f.read()
    if text and not text.endswith("\n"):
        fail(f"trace's last line is cut: {text.splitlines()[-1]!r}")
    rows = []
    for n, line in enumerate(text.splitlines(), 1):
        try:
            rows.append(json.loads(line))
        except json.JSONDecodeError as e:
            fail(f"trace line {n} is not JSON ({e}): {line!r}")
    return rows

def setup_scene(tmp):
    shutil.copy(os.path.join(HERE, "files", "tiny.png"), os.path.join(tmp, "tiny.png"))
    scene = os.path.join(tmp, "scene.toml")
    shutil.copy(os.path.join(HERE, "good_scene.toml"), scene)
    return scene

def base_args(panolight, tmp):
    return [panolight, "run", "--config", os.path.join(HERE, "good_config.toml"), "--scene", setup_scene(tmp),
            "--display", "headless", "--size", "64x48"]

def wait_for_lines(path, n, proc, timeout=60.0):
    end = time.time() + timeout
    while time.time() < end:
        if proc.poll() is not None:
            fail(f"player exited early with {proc.returncode}: {proc.stderr.read()}")
        if os.path.exists(path):
            with open(path, encoding="utf-8") as f:
                if f.read().count("\n") >= n:
                    return
        time.sleep(0.05)
    fail(f"no {n} trace lines after {timeout} s")

def finish(proc, timeout=60):
    try:
        _, err = proc.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        proc.kill()
        fail("player did not stop after SIGTERM")
    return proc.returncode, err

def case_sigterm(panolight, tmp):
    trace = os.path.join(tmp, "trace.jsonl")
    p = subprocess.Popen(base_args(panolight, tmp) + ["--input", "none", "--clock", "fixed:60", "--trace", trace],
                         stderr=subprocess.PIPE, text=True)
    wait_for_lines(trace, 20, p)
    p.send_signal(signal.SIGTERM)
    rc, err = finish(p)
    if rc != 0:
        fail(f"exit {rc} after SIGTERM, expected 0: {err}")
    rows = read_trace(trace)
    if len(rows) < 20 or [r["frame"] for r in rows] != list(range(len(rows))):
        fail("trace frames are not 0..N-1")
    if "stopping" not in err:
        fail(f"no 'stopping' line in the log: {err}")

def case_sighup_bad(panolight, tmp):
    trace = os.path.join(tmp, "trace.jsonl")
    p = subprocess.Popen(base_args(panolight, tmp) + ["--input", "none", "--clock", "fixed:60", "--trace", trace],
                         stderr=subprocess.PIPE, text=True)
    scene = os.path.join(tmp, "scene.toml")
    wait_for_lines(trace, 10, p)
    # Replace the scene atomically (as an editor or a deploy would) with one holding a NaN.
    with open(scene + ".new", "w") as f:
        f.write(open(os.path.join(HERE, "files", "scene_nan_room.toml")).read())
    os.rename(scene + ".new", scene)
    p.send_signal(signal.SIGHUP)
    with open(trace) as f:
        n = f.read().count("\n")
    wait_for_lines(trace, n + 30, p) # still drawing frames
    shutil.copy(os.path.join(HERE, "good_scene.toml"), scene)
    p.send_signal(signal.SIGHUP)
    with open(trace) as f:
        n = f.read().count("\n")
    wait_for_lines(trace, n + 30, p)
    p.send_signal(signal.SIGTERM)
    rc, err = finish(p)
    if rc != 0:
        fail(f"exit {rc}, expected 0: {err}")
    if f"{scene}:8: key 'room.min[1]'" not in err:
        fail(f"the bad scene's error (file:line: key) is not in the log: {err}")
    if "keeping the last good content" not in err:
        fail(f"no 'keeping the last good content' in the log: {err}")
    if f"reloaded {scene}" not in err:
        fail(f"the good scene was not reloaded: {err}")
    read_trace(trace)

def case_trace_full(panolight, tmp):
    p = subprocess.run(base_args(panolight, tmp) + ["--input", "none", "--clock", "fixed:60", "--frames", "10",
                                                    "--trace", "/dev/full"], capture_output=True, text=True, timeout=120)
    lines = [l for l in p.stderr.splitlines() if "/dev/full" in l]
    if p.returncode != 0:
        fail(f"exit {p.returncode}, expected 0: {p.stderr}")
    if len(lines) != 1 or "trace write failed" not in lines[0]:
        fail(f"expected one 'trace write failed' line naming /dev/full: {p.stderr}")
    if "ran 10 frames" not in p.stderr:
        fail(f"the player did not go on to frame 10: {p.stderr}")

def case_screenshot_full(panolight, tmp):
    shot = os.path.join(tmp, "shot.png")
    os.symlink("/dev/full", shot)
    trace = os.path.join(tmp, "trace.jsonl")
    p = subprocess.run(base_args(panolight, tmp) + ["--input", "none", "--clock", "fixed:60", "--frames", "10",
                                                    "--screenshot", f"2:{shot}", "--trace", trace],
                       capture_output=True, text=True, timeout=120)
    if p.returncode != 0:
        fail(f"exit {p.returncode}, expected 0: {p.stderr}")
    errs = [l for l in p.stderr.splitlines() if l.startswith("panolight: error: ")]
    # save_png encodes in memory and checks every write, so the lost screenshot is one error
    # that names the file and the reason, logged once; the frames go on.
    if len(errs) != 1 or f"{shot}: cannot write: No space left on device" not in errs[0]:
        fail(f"expected one screenshot error naming {shot} and ENOSPC: {p.stderr}")
    if not os.path.islink(shot):
        fail("the link to /dev/full was replaced")
    if len(read_trace(trace)) != 10:
        fail("the player did not draw all 10 frames after the failed screenshot")

def case_input_lost(panolight, tmp):
    script = os.path.join(tmp, "knob.txt")
    with open(script, "w") as f:
        f.write("# knob turned, cable pulled at 4 s, back at 5 s, turned again\n"
                "0.5 turn 3\n4.0 unplug\n5.0 plug\n5.5 turn 2\n")
    trace = os.path.join(tmp, "trace.jsonl")
    p = subprocess.run(base_args(panolight, tmp) + ["--input", f"mock:{script}", "--clock", "fixed:30",
                                                    "--frames", "210", "--trace", trace],
                       capture_output=True, text=True, timeout=300)
    if p.returncode != 0:
        fail(f"exit {p.returncode}, expected 0: {p.stderr}")
    rows = read_trace(trace)
    if len(rows) != 210:
        fail(f"{len(rows)} frames, expected 210")
    def at(t):
        return min(rows, key=lambda r: abs(r["t"] - t))
    if not at(3.0)["input_connected"] or at(4.5)["input_connected"] or not at(6.0)["input_connected"]:
        fail("input_connected does not read true, false, true at 3, 4.5 and 6 s")
    if at(1.0)["detents"] == at(0.1)["detents"]:
        fail("the turn at 0.5 s did not count")
    if at(6.5)["detents"] == at(5.2)["detents"]:
        fail("the turn after the replug did not count")
    if abs(at(6.5)["sun_azimuth_deg"] - at(5.2)["sun_azimuth_deg"]) < 1e-6:
        fail("the sun did not move after the replug")

CASES = {n[5:]: f for n, f in globals().items() if n.startswith("case_")}

def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--panolight", required=True)
    ap.add_argument("--case", required=True, choices=sorted(CASES))
    a = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        CASES[a.case](os.path.abspath(a.panolight), tmp)
    print(f"{a.case}: ok")

if __name__ == "__main__":
    main()
