#!/usr/bin/python3
"""brick_room_tool.py: the numeric side of scripts/make_brick_room.sh.

Turns POV-Ray's PNG output into the committed JPEGs, derives the sun mask from a lit and an
unlit 16-bit linear render (the truth README's rule), checks that mask against an exact analytic
mask of the same room, and writes the scene files. Everything is in the product frame:
right-handed, +y up, eye at the origin, image centre column along -z, phi = atan2(x, -z), texel
(i, j) sampled at its centre. Only Debian's python3-numpy and python3-pil are needed.
"""
import argparse
import math
import sys

import numpy as np
from PIL import Image


def fail(msg):
    print(f"brick_room_tool: {msg}", file=sys.stderr)
    sys.exit(1)


def floats(text, n, what):
    try:
        v = [float(s) for s in text.split(",")]
    except ValueError:
        fail(f"{what}: '{text}' is not {n} comma-separated numbers")
    if len(v) != n or not all(math.isfinite(x) for x in v):
        fail(f"{what}: '{text}' is not {n} finite comma-separated numbers")
    return v


def size(text):
    try:
        w, h = (int(s) for s in text.lower().split("x"))
    except ValueError:
        fail(f"--size: '{text}' is not WxH")
    if w <= 0 or h <= 0:
        fail(f"--size: '{text}' must be positive")
    return w, h


# ---------------------------------------------------------------- geometry
def texel_directions(w, h, projection, top, bottom):
    """Unit-free ray directions through every texel centre, shape (h, w, 3)."""
    phi = ((np.arange(w) + 0.5) / w) * 2.0 * math.pi - math.pi
    v = (np.arange(h) + 0.5) / h
    phi, v = np.meshgrid(phi, v)
    if projection == "cylindrical":
        t = top + (bottom - top) * v
        return np.stack([np.sin(phi), t, -np.cos(phi)], axis=-1)
    el = math.pi / 2 - math.pi * v
    return np.stack([np.cos(el) * np.sin(phi), np.sin(el), -np.cos(el) * np.cos(phi)], axis=-1)


def to_sun(az_deg, el_deg):
    az, el = math.radians(az_deg), math.radians(el_deg)
    return np.array([math.cos(el) * math.sin(az), math.sin(el), -math.cos(el) * math.cos(az)])


def exit_param(p, d, lo, hi):
    """For rays p + s d starting inside the box [lo, hi]: the exit s and the axis it exits by."""
    with np.errstate(divide="ignore", invalid="ignore"):
        s = np.where(d > 0, (hi - p) / d, np.where(d < 0, (lo - p) / d, np.inf))
    axis = np.argmin(s, axis=-1)
    return np.take_along_axis(s, axis[..., None], axis=-1)[..., 0], axis


def in_window(q, win):
    x0, x1, y0, y1 = win
    return (q[..., 0] >= x0) & (q[..., 0] <= x1) & (q[..., 1] >= y0) & (q[..., 1] <= y1)


def looking_out(dirs, lo, hi, win):
    """Texels whose eye ray leaves the room through the window (on the face z = hi.z)."""
    s, axis = exit_param(np.zeros_like(dirs), dirs, lo, hi)
    q = dirs * s[..., None]
    return (axis == 2) & (dirs[..., 2] > 0) & in_window(q, win)


def analytic_mask(dirs, lo, hi, win, sun):
    """Texels whose room surface sees the sun through the window: the exact lit test."""
    s, _ = exit_param(np.zeros_like(dirs), dirs, lo, hi)
    p = dirs * s[..., None]
    d = np.broadcast_to(sun, p.shape)
    s2, axis = exit_param(p, d, lo, hi)
    q = p + d * s2[..., None]
    lit = (axis == 2) & (sun[2] > 0) & in_window(q, win) & (s2 > 1e-12)
    return lit & ~looking_out(dirs, lo, hi, win)


# ---------------------------------------------------------------- images
def read_ppm16(path):
    with open(path, "rb") as f:
        data = f.read()
    fields, pos = [], 0
    while len(fields) < 4:  # P6 W H MAXVAL, separated by whitespace, comments allowed
        while data[pos:pos + 1].isspace():
            pos += 1
        if data[pos:pos + 1] == b"#":
            pos = data.index(b"\n", pos) + 1
            continue
        end = pos
        while not data[end:end + 1].isspace():
            end += 1
        fields.append(data[pos:end])
        pos = end
    pos += 1
    if fields[0] != b"P6":
        fail(f"{path}: not a binary PPM (P6)")
    w, h, maxval = int(fields[1]), int(fields[2]), int(fields[3])
    dtype = ">u2" if maxval > 255 else "u1"
    count = w * h * 3
    px = np.frombuffer(data, dtype=dtype, count=count, offset=pos)
    if maxval <= 255:
        fail(f"{path}: expected a 16-bit PPM (+FP16), got maxval {maxval}")
    return px.reshape(h, w, 3).astype(np.int32)


def cmd_jpeg(a):
    if len(a.files) % 2:
        fail("jpeg: give INPUT OUTPUT pairs")
    for src, dst in zip(a.files[0::2], a.files[1::2]):
        Image.open(src).convert("RGB").save(dst, quality=a.quality, optimize=True)


def room_args(a):
    lo = np.array(floats(a.room_min, 3, "--room-min"))
    hi = np.array(floats(a.room_max, 3, "--room-max"))
    win = floats(a.window, 4, "--window")
    return lo, hi, win


def iou_report(name, truth, pred):
    inter = np.count_nonzero(truth & pred)
    union = np.count_nonzero(truth | pred)
    iou = inter / union if union else 1.0
    diff = np.count_nonzero(truth != pred)
    print(f"{name}: lit {np.count_nonzero(pred)} px, analytic {np.count_nonzero(truth)} px, "
          f"IoU {iou:.6f}, {diff} px different")
    return iou


def cmd_mask(a):
    lo, hi, win = room_args(a)
    lit, unlit = read_ppm16(a.lit), read_ppm16(a.unlit)
    if lit.shape != unlit.shape:
        fail(f"{a.lit} and {a.unlit} differ in size")
    h, w, _ = lit.shape
    top, bottom = floats(a.extent, 2, "--extent")
    dirs = texel_directions(w, h, a.projection, top, bottom)
    mask = np.any(lit - unlit > 2, axis=-1) & ~looking_out(dirs, lo, hi, win)
    Image.fromarray(np.where(mask, 255, 0).astype(np.uint8), mode="L").save(a.output)
    az, el = floats(a.sun, 2, "--sun")
    iou = iou_report(a.output, analytic_mask(dirs, lo, hi, win, to_sun(az, el)), mask)
    if iou < a.min_iou:
        fail(f"{a.output}: IoU {iou:.6f} against the analytic mask is below {a.min_iou}")


def cmd_check_size(a):
    for item in a.items:
        image, _, expected = item.rpartition(":")
        w, h = Image.open(image).size
        if (w, h) != size(expected):
            fail(f"{image}: is {w}x{h}, expected {expected}")


def fmt(v):
    return repr(float(v))


def cmd_scene(a):
    lo, hi, win = room_args(a)
    az, el = floats(a.sun, 2, "--sun")
    x0, x1, y0, y1 = win
    z = hi[2]
    # Corners in order around the opening (counter-clockwise seen from outside, +z).
    corners = [[x0, y0, z], [x1, y0, z], [x1, y1, z], [x0, y1, z]]
    w, h = size(a.size)
    lines = [f"# {a.title}"]
    lines += ["# " + c for c in a.comment]
    lines += [f"# Image size: {w}x{h}.", "", "[panorama]", f'image = "{a.image}"',
              f'projection = "{a.projection}"']
    if a.projection == "cylindrical":
        top, bottom = floats(a.extent, 2, "--extent")
        lines += [f"top = {fmt(top)}          # y/sqrt(x^2+z^2) at the image's top edge",
                  f"bottom = {fmt(bottom)}      # ... and at its bottom edge"]
    lines += ["", "[room]                  # the walls' inner faces; the eye is at the origin",
              f"min = [{', '.join(fmt(v) for v in lo)}]",
              f"max = [{', '.join(fmt(v) for v in hi)}]",
              "", f"[[window]]              # the opening in the wall z = {fmt(z)}, behind the default view",
              "corners = [" + ", ".join("[" + ", ".join(fmt(v) for v in c) + "]" for c in corners) + "]",
              "", "[light]                 # the default sun, behind the window",
              'type = "sun"', f"azimuth_deg = {fmt(az)}", f"elevation_deg = {fmt(el)}", ""]
    with open(a.output, "w") as f:
        f.write("\n".join(lines))


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = ap.add_subparsers(dest="cmd", required=True)

    p = sub.add_parser("jpeg", help="convert PNGs to JPEGs")
    p.add_argument("files", nargs="+", metavar="INPUT OUTPUT")
    p.add_argument("--quality", type=int, default=90)
    p.set_defaults(fn=cmd_jpeg)

    def room(p):
        p.add_argument("--room-min", required=True)
        p.add_argument("--room-max", required=True)
        p.add_argument("--window", required=True, help="x0,x1,y0,y1 on the face z = max.z")
        p.add_argument("--sun", required=True, help="AZ,EL in degrees (product frame)")
        p.add_argument("--projection", choices=["cylindrical", "equirectangular"],
                       default="cylindrical")
        p.add_argument("--extent", default="1.5,-1.5", help="TOP,BOTTOM (cylindrical)")

    p = sub.add_parser("mask", help="lit/unlit 16-bit PPMs -> mask PNG, checked analytically")
    room(p)
    p.add_argument("--lit", required=True); p.add_argument("--unlit", required=True)
    p.add_argument("--output", required=True)
    p.add_argument("--min-iou", type=float, default=0.999)
    p.set_defaults(fn=cmd_mask)

    p = sub.add_parser("check-size", help="fail unless every IMAGE is WxH")
    p.add_argument("items", nargs="+", metavar="IMAGE:WxH")
    p.set_defaults(fn=cmd_check_size)

    p = sub.add_parser("scene", help="write a scene TOML file")
    room(p)
    p.add_argument("--image", required=True); p.add_argument("--size", required=True)
    p.add_argument("--title", required=True); p.add_argument("--comment", action="append", default=[])
    p.add_argument("--output", required=True)
    p.set_defaults(fn=cmd_scene)

    a = ap.parse_args()
    a.fn(a)


if __name__ == "__main__":
    main()
