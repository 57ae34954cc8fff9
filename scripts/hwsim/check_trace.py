#!/usr/bin/env python3
"""check_trace.py: asserts on a `panolight run --trace` file (JSON lines, docs/trace.md) for the
hwsim lane (docs/hwsim.md). Prints one line per finding; exits 1 on the first failed check.

  check_trace.py TRACE [--plateaus 0,10:az,3:az,27:az,-3:az,2:el] [--min-plateau-s 0.3]
                 [--deg-per-detent 2] [--el-limits -5,85] [--disconnects N]
                 [--max-disconnect-s S] [--present] [--refresh-hz HZ] [--unpaced-hz HZ]
                 [--min-frames N]

Checks:
- every line is JSON with the contract keys; frames count up by one; t never goes back;
- the `detents` plateaus (values held for at least --min-plateau-s of trace time) are exactly the
  given sequence: every detent counted, in the right direction, nothing invented or lost;
- between two plateaus `detents` moves monotonically (bounce decoded, no overshoot);
- axis: at the end of plateau i+1 the named axis (az or el) moved by the detents difference
  times --deg-per-detent (elevation clamped to --el-limits) and the other axis did not move:
  a press that switches the axis shows here;
- hot-plug: the number of stretches with input_connected false equals --disconnects, and none
  lasts longer than --max-disconnect-s;
- --present (a real-clock run): every frame has a present_t (the last may be null), they rise
  strictly (each frame its own flip), and at most one flip is ever in flight: frame N began
  (its `t`) only after frame N-1 was on screen, and reached the screen after it began;
- --refresh-hz HZ: frames begin 1/HZ apart (median within 5%), and over the frames whose
  render_ms is under 80% of the refresh period the median present interval is within 15% of 1/HZ
  (single intervals vary by the render time's jitter where the driver has no vblank interrupt).
- --unpaced-hz HZ (a `--clock unpaced` run on a mode of HZ whose driver completes flips at once,
  bochs: no vblank interrupt): the frames do not wait for the refresh: each begins right after the
  previous frame's flip event (median gap under 10% of 1/HZ) and they begin under half of 1/HZ
  apart (median); the real clock would begin them 1/HZ apart.
"""
import argparse
import json
import sys

KEYS = ("frame", "t", "mode", "sun_azimuth_deg", "sun_elevation_deg", "detents", "events",
        "recompute_us", "render_ms", "latency_ms")


def fail(message):
    print(f"check_trace: FAIL: {message}")
    sys.exit(1)


def load(path):
    records = []
    with open(path, encoding="utf-8") as f:
        for number, line in enumerate(f, 1):
            line = line.strip()
            if not line:
                continue
            try:
                r = json.loads(line)
            except json.JSONDecodeError as e:
                fail(f"{path}:{number}: not JSON ({e})")
            missing = [k for k in KEYS if k not in r]
            if missing:
                fail(f"{path}:{number}: missing keys {missing}")
            if records:
                if r["frame"] != records[-1]["frame"] + 1:
                    fail(f"{path}:{number}: frame {r['frame']} after {records[-1]['frame']}")
                if r["t"] < records[-1]["t"]:
                    fail(f"{path}:{number}: t went back ({r['t']} < {records[-1]['t']})")
            records.append(r)
    if not records:
        fail(f"{path}: empty trace")
    return records


def plateaus(records, min_s):
    """[(value, first_index, last_index)] for runs of equal detents lasting >= min_s."""
    runs = []
    start = 0
    for i in range(1, len(records) + 1):
        if i == len(records) or records[i]["detents"] != records[start]["detents"]:
            runs.append((records[start]["detents"], start, i - 1))
            start = i
    # The last run counts even if short only when the trace ends on it after min_s.
    return [r for r in runs if records[r[2]]["t"] - records[r[1]]["t"] >= min_s]


def check_present(records, refresh_hz):
    shown = [r.get("present_t") for r in records]
    if any(p is None for p in shown[:-1]):
        fail(f"present_t null on frame {shown.index(None)} of {len(shown)} (only the last may be)")
    if shown[-1] is None:
        records, shown = records[:-1], shown[:-1]
    for i in range(1, len(records)):
        if shown[i] <= shown[i - 1]:
            fail(f"frame {records[i]['frame']}: present_t {shown[i]:.6f} not after {shown[i - 1]:.6f}")
        if records[i]["t"] < shown[i - 1]:
            fail(f"frame {records[i]['frame']} began at t={records[i]['t']:.6f}, before frame "
                 f"{records[i - 1]['frame']} was on screen ({shown[i - 1]:.6f}): two flips in flight")
        if shown[i] < records[i]["t"]:
            fail(f"frame {records[i]['frame']}: present_t {shown[i]:.6f} before it began ({records[i]['t']:.6f})")
    print(f"check_trace: ok: present_t on {len(shown)} frames, rising, one flip in flight at most")
    if not refresh_hz:
        return
    period = 1.0 / refresh_hz
    fast = [shown[i] - shown[i - 1] for i in range(2, len(records))
            if records[i]["render_ms"] < 800 * period and records[i - 1]["render_ms"] < 800 * period]
    if len(fast) < 4:
        fail(f"only {len(fast)} present intervals with render_ms under {800 * period:.1f} ms (need 4): "
             f"the render is slower than the refresh (a loaded host under TCG?), nothing to judge")
    fast.sort()
    median = fast[len(fast) // 2]
    starts = sorted(records[i]["t"] - records[i - 1]["t"] for i in range(1, len(records)))
    start_median = starts[len(starts) // 2]
    print(f"check_trace: frame start interval median {start_median * 1e3:.2f} ms")
    if abs(start_median - period) > 0.05 * period:
        fail(f"frames begin {start_median * 1e3:.2f} ms apart (median), the mode's refresh is {period * 1e3:.2f} ms")
    print(f"check_trace: present interval over {len(fast)} fast frames: median {median * 1e3:.2f} ms, "
          f"p10 {fast[len(fast) // 10] * 1e3:.2f}, p90 {fast[len(fast) * 9 // 10] * 1e3:.2f}, "
          f"min {fast[0] * 1e3:.2f} ms (refresh {refresh_hz:.2f} Hz: {period * 1e3:.2f} ms)")
    if abs(median - period) > 0.15 * period:
        fail(f"median present interval {median * 1e3:.2f} ms, the mode's refresh is {period * 1e3:.2f} ms")
    print("check_trace: ok: the present interval follows the refresh")


def check_unpaced(records, hz):
    period = 1.0 / hz
    shown = [r.get("present_t") for r in records]
    gaps = sorted(records[i]["t"] - shown[i - 1] for i in range(1, len(records)) if shown[i - 1] is not None)
    starts = sorted(records[i]["t"] - records[i - 1]["t"] for i in range(1, len(records)))
    if len(gaps) < 4:
        fail(f"only {len(gaps)} frames after a presented one (need 4)")
    gap, start = gaps[len(gaps) // 2], starts[len(starts) // 2]
    print(f"check_trace: unpaced: a frame begins {gap * 1e3:.2f} ms after the previous flip's event "
          f"(median), frames {start * 1e3:.2f} ms apart (median); the mode's refresh is {period * 1e3:.2f} ms")
    if gap > 0.1 * period:
        fail(f"frames begin {gap * 1e3:.2f} ms after the previous flip (median): the unpaced clock waited")
    if start > 0.5 * period:
        fail(f"frames begin {start * 1e3:.2f} ms apart (median), paced like the {period * 1e3:.2f} ms refresh")
    print("check_trace: ok: unpaced, each frame right after the previous flip")


def angle_diff(a, b):
    return (a - b + 180.0) % 360.0 - 180.0


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("trace")
    ap.add_argument("--plateaus")
    ap.add_argument("--min-plateau-s", type=float, default=0.3)
    ap.add_argument("--deg-per-detent", type=float, default=2.0)
    ap.add_argument("--el-limits", default="-5,85")
    ap.add_argument("--disconnects", type=int, default=0)
    ap.add_argument("--max-disconnect-s", type=float, default=1.0)
    ap.add_argument("--tolerance-deg", type=float, default=0.1)
    ap.add_argument("--present", action="store_true")
    ap.add_argument("--refresh-hz", type=float)
    ap.add_argument("--unpaced-hz", type=float)
    ap.add_argument("--min-frames", type=int, default=1)
    args = ap.parse_args()

    records = load(args.trace)
    if len(records) < args.min_frames:
        fail(f"{len(records)} frames, expected at least {args.min_frames}")
    if args.present or args.refresh_hz:
        check_present(records, args.refresh_hz)
    if args.unpaced_hz:
        check_unpaced(records, args.unpaced_hz)
    want = []
    for i, item in enumerate((args.plateaus or "").split(",") if args.plateaus else []):
        value, _, axis = item.partition(":")
        if i > 0 and axis not in ("az", "el"):
            fail(f"--plateaus item '{item}': needs :az or :el")
        want.append((int(value), axis))
    el_min, el_max = (float(x) for x in args.el_limits.split(","))

    got = plateaus(records, args.min_plateau_s) if want else []
    got_values = [p[0] for p in got]
    if want and got_values != [w[0] for w in want]:
        fail(f"detents plateaus {got_values}, expected {[w[0] for w in want]}")
    if want:
        print(f"check_trace: ok: detents plateaus {got_values} over {len(records)} frames "
              f"({records[-1]['t'] - records[0]['t']:.1f} s)")

    for (v0, _, end0), (v1, start1, end1), (_, axis) in zip(got, got[1:], want[1:]):
        path = [r["detents"] for r in records[end0:start1 + 1]]
        step = 1 if v1 > v0 else -1
        if any((b - a) * step < 0 for a, b in zip(path, path[1:])):
            fail(f"detents {v0} -> {v1} not monotonic: {path}")
        a0, e0 = records[end0]["sun_azimuth_deg"], records[end0]["sun_elevation_deg"]
        a1, e1 = records[end1]["sun_azimuth_deg"], records[end1]["sun_elevation_deg"]
        delta = (v1 - v0) * args.deg_per_detent
        if axis == "az":
            want_a, want_e = a0 + delta, e0
        else:
            want_a, want_e = a0, min(max(e0 + delta, el_min), el_max)
        if abs(angle_diff(a1, want_a)) > args.tolerance_deg or abs(e1 - want_e) > args.tolerance_deg:
            fail(f"detents {v0} -> {v1} ({axis}): sun went from az {a0:.2f} el {e0:.2f} to az "
                 f"{a1:.2f} el {e1:.2f}, expected az {want_a:.2f} el {want_e:.2f}")
        print(f"check_trace: ok: {v0} -> {v1} moved {axis}: az {a0:.2f} -> {a1:.2f}, "
              f"el {e0:.2f} -> {e1:.2f}")

    stretches = []
    lost_at = None
    for r in records:
        connected = r.get("input_connected", True)
        if not connected and lost_at is None:
            lost_at = r["t"]
        elif connected and lost_at is not None:
            stretches.append(r["t"] - lost_at)
            lost_at = None
    if lost_at is not None:
        fail(f"the input was still disconnected at the end of the trace (since t={lost_at:.2f})")
    if len(stretches) != args.disconnects:
        fail(f"{len(stretches)} disconnected stretches, expected {args.disconnects}")
    if stretches and max(stretches) > args.max_disconnect_s:
        fail(f"a disconnect lasted {max(stretches):.2f} s (limit {args.max_disconnect_s} s)")
    if stretches:
        print(f"check_trace: ok: {len(stretches)} disconnect(s), longest {max(stretches):.2f} s")

    latencies = sorted(r["latency_ms"] for r in records if r["latency_ms"] is not None)
    render = sorted(r["render_ms"] for r in records if r["render_ms"] is not None)
    if latencies:
        print(f"check_trace: latency_ms p50 {latencies[len(latencies) // 2]:.1f} "
              f"max {latencies[-1]:.1f}; render_ms p50 {render[len(render) // 2]:.1f} "
              f"(TCG, not a benchmark)")
    print("check_trace: PASS")


if __name__ == "__main__":
    main()
