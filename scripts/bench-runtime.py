#!/usr/bin/python3
"""bench-runtime.py: the kiosk runtime's benchmarks (issue 5), each a `panolight run` headless:
  latency   input-to-present latency p50/p99 with the mock knob on the real clock
  moving    frame time while the sun moves every frame, against the same run with the sun still
  soak      N frames on the fixed clock with the sun moving: resident memory and GL names flat
  startup   time from exec to the first presented frame with the bundled room (median of runs)
Writes out/bench-runtime/runtime.csv and prints a table. Timings are medians; the machine is
shared, so compare the ratios, which come from runs made back to back.
Usage: bench-runtime.py [--panolight PATH] [--out DIR] [--soak-frames N] [--quick]"""
import argparse
import json
import os
import re
import statistics
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def run(pl, args, trace):
    cmd = [pl, "run", "--display", "headless", "--trace", trace, "--config", os.devnull] + args
    p = subprocess.run(cmd, capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit("bench-runtime: %s failed: %s" % (" ".join(cmd), p.stderr[-1500:]))
    rows = [json.loads(l) for l in open(trace)]
    m = re.search(r"first frame presented ([0-9.]+) ms", p.stderr)
    return rows, float(m.group(1)) if m else float("nan")


def pct(values, q):
    v = sorted(values)
    return v[min(len(v) - 1, int(round(q / 100.0 * (len(v) - 1))))]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--panolight", default=os.path.join(ROOT, "build", "firmware_app", "panolight"))
    ap.add_argument("--out", default=os.path.join(ROOT, "out", "bench-runtime"))
    ap.add_argument("--soak-frames", type=int, default=100000)
    ap.add_argument("--size", default="1280x720")
    ap.add_argument("--quick", action="store_true")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    pl, out = a.panolight, a.out
    results = []

    # Latency: a detent every 50 ms for 6 s (2 s in --quick), real clock, 60 Hz frames.
    secs = 2 if a.quick else 6
    script = os.path.join(out, "latency.txt")
    with open(script, "w") as f:
        for i in range(1, secs * 20):
            f.write("%.3f turn %d\n" % (i * 0.05, 1 if (i // 20) % 2 == 0 else -1))
    rows, _ = run(pl, ["--size", a.size, "--clock", "real", "--duration", str(secs), "--input", "mock:" + script],
                  os.path.join(out, "latency.jsonl"))
    lat = [r["latency_ms"] for r in rows if r["latency_ms"] is not None]
    render = [r["render_ms"] for r in rows]
    results += [("latency_p50_ms", statistics.median(lat)), ("latency_p99_ms", pct(lat, 99)),
                ("latency_events", len(lat)), ("render_ms_median_latency_run", statistics.median(render)),
                ("frame_interval_ms", 1000.0 / 60.0)]

    # Moving against still: the same number of frames, fixed clock, back to back.
    frames = "60" if a.quick else "300"
    moving, _ = run(pl, ["--size", a.size, "--clock", "fixed:60", "--frames", frames, "--demo", "--input", "none"],
                    os.path.join(out, "moving.jsonl"))
    still, _ = run(pl, ["--size", a.size, "--clock", "fixed:60", "--frames", frames, "--input", "none"],
                   os.path.join(out, "still.jsonl"))
    mv = statistics.median(r["render_ms"] for r in moving[5:])
    st = statistics.median(r["render_ms"] for r in still[5:])
    rc = statistics.median(r["recompute_us"] for r in moving[5:] if r["recompute_us"] > 0)
    results += [("frame_ms_sun_moving", mv), ("frame_ms_sun_still", st), ("moving_over_still", mv / st),
                ("recompute_us_median_moving", rc)]

    # Soak: small frames so that the loop, not the fill rate, dominates.
    n = 3000 if a.quick else a.soak_frames
    soak, _ = run(pl, ["--size", "64x36", "--clock", "fixed:60", "--frames", str(n), "--demo", "--input", "none"],
                  os.path.join(out, "soak.jsonl"))
    warm = soak[min(len(soak) - 1, 600)]
    last = soak[-1]
    results += [("soak_frames", len(soak)), ("soak_rss_kb_after_warmup", warm["rss_kb"]),
                ("soak_rss_kb_end", last["rss_kb"]), ("soak_rss_growth_kb", last["rss_kb"] - warm["rss_kb"]),
                ("soak_gl_live_objects_warm", warm["gl_live_objects"]), ("soak_gl_live_objects_end", last["gl_live_objects"])]

    # Startup: exec to first present, bundled room, median of 3 (1 in --quick).
    starts = []
    for i in range(1 if a.quick else 3):
        _, first = run(pl, ["--size", a.size, "--clock", "fixed:60", "--frames", "1", "--input", "none"],
                       os.path.join(out, "startup.jsonl"))
        starts.append(first)
    results += [("startup_first_frame_ms_median", statistics.median(starts))]

    with open(os.path.join(out, "runtime.csv"), "w") as f:
        f.write("metric,value\n")
        for k, v in results:
            f.write("%s,%s\n" % (k, ("%.4f" % v) if isinstance(v, float) else v))
    for k, v in results:
        print("%-32s %s" % (k, ("%.3f" % v) if isinstance(v, float) else v))
    print("wrote " + os.path.join(out, "runtime.csv"))


if __name__ == "__main__":
    main()
