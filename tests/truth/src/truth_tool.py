#!/usr/bin/python3
"""truth_tool.py: renders the POV-Ray truth cases of tests/truth (scripts/make_truth.sh runs it).

For each case of tests/truth/cases.toml: writes the case's camera, light and window hole for
tests/truth/src/truth_room.pov, renders the room unlit and lit (16-bit linear PPM, one ray per
pixel centre, docs/content.md's mask convention), marks the texels where lit - unlit > 2/65535
in any channel (0 where the eye looks out through the window), checks that mask against an
exact analytic mask of the product-frame scene (it must be identical), and writes
<out>/<case>/{mask.png, scene.toml, unlit.jpg}. unlit.jpg is the photo: the unlit room 1024
texels wide (the same projection as the mask), antialiased, JPEG quality 90 (the tests need a
photo to draw, not a big one).

--check DIR compares the new masks and scene files with DIR's, pixel for pixel and byte for
byte, and fails naming each case that differs (the truth_reproduces test does this).
Only Debian's povray, python3-numpy and python3-pil are needed.
"""
import argparse
import math
import os
import shutil
import subprocess
import sys
import tempfile
import time
import tomllib

import numpy as np
from PIL import Image

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.normpath(os.path.join(HERE, "..", "..", ".."))
sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.join(REPO, "content", "brick_room", "src"))
from brick_room_tool import exit_param, read_ppm16, texel_directions  # noqa: E402  (one copy of each)

PHOTO_W = 1024  # the photo's width: enough to look at and to draw frames with, and small to commit
FACES = ["x_min", "x_max", "floor", "ceiling", "z_min", "z_max"]  # product frame, axis*2 + (d > 0)


def fail(msg):
    print(f"make_truth: {msg}", file=sys.stderr)
    sys.exit(1)


def pov_num(v):
    return repr(float(v))


def pov_vec(v):
    return "<" + ",".join(pov_num(x) for x in v) + ">"


# ---------------------------------------------------------------- one case, POV-Ray's frame
class Case:
    def __init__(self, name, c, room):
        self.name = name
        self.description = c["description"]
        self.w, self.h = c["size"]
        self.camera = c["camera"]
        if self.camera not in ("cylinder", "spherical"):
            fail(f"cases.toml: case.{name}.camera: '{self.camera}' is not cylinder or spherical")
        self.u = float(c.get("U", 0.0))
        if self.camera == "cylinder" and not self.u > 0:
            fail(f"cases.toml: case.{name}.U: a cylinder needs U > 0")
        if ("dir" in c) == ("point" in c):
            fail(f"cases.toml: case.{name}: give exactly one of dir and point")
        self.dir = np.array(c["dir"], float) if "dir" in c else None
        self.point = np.array(c["point"], float) if "point" in c else None
        self.r, self.h0, self.h1 = room["r"], room["h0"], room["h1"]
        self.win = room["window"]

    def camera_block(self):
        if self.camera == "cylinder":
            return (f"camera {{ cylinder 1 location <0,0,0> direction <0,0,1> right <1,0,0> "
                    f"up <0,{pov_num(self.u)},0> angle 360 }}")
        return "camera { spherical location <0,0,0> direction <0,0,1> right <1,0,0> up <0,1,0> angle 360 180 }"

    def light_block(self):
        if self.dir is not None:
            d = self.dir / np.linalg.norm(self.dir)
            return f"light_source {{ {pov_vec(-d * 1000 * self.r)} rgb 1 parallel point_at <0,0,0> }}"
        return f"light_source {{ {pov_vec(self.point)} rgb 1 }}"

    def hole_planes(self):
        """Four half-spaces through the window's edges (wall z = +r) along the light's rays."""
        x0, x1, y0, y1 = self.win
        z = self.r
        corners = [np.array(p, float) for p in ((x0, y0, z), (x1, y0, z), (x1, y1, z), (x0, y1, z))]
        centre = sum(corners) / 4
        planes = []
        for a, b in zip(corners, corners[1:] + corners[:1]):
            along = self.dir if self.dir is not None else self.point - a
            n = np.cross(b - a, along)
            n /= np.linalg.norm(n)
            if np.dot(n, centre - a) > 0:  # POV's inside is behind the normal
                n = -n
            planes.append(f"plane {{ {pov_vec(n)}, {pov_num(np.dot(n, a))} }}")
        return planes

    def include(self, lit):
        lines = [f"#declare TruthCamera = {self.camera_block()}"]
        if lit:
            lines.append(f"#declare TruthLight = {self.light_block()}")
        lines.append("#declare TruthHole = intersection { " + " ".join(self.hole_planes()) + " }")
        return "\n".join(lines) + "\n"

    # ------------------------------------------------------------ the product frame
    def product_light(self):
        if self.dir is not None:
            dx, dy, dz = self.dir
            return {"type": "sun", "azimuth_deg": math.degrees(math.atan2(-dx, -dz)),
                    "elevation_deg": math.degrees(math.atan2(-dy, math.hypot(dx, dz)))}
        x, y, z = self.point
        return {"type": "point", "position": [float(x), float(y), float(-z)]}

    def scene_toml(self):
        x0, x1, y0, y1 = self.win
        zw = -self.r
        out = [f'# panolight truth case "{self.name}": {self.description}',
               "# Ground truth: POV-Ray 3.7 render by scripts/make_truth.sh, see docs/truth.md.",
               "[panorama]", 'image = "unlit.jpg"']
        if self.camera == "cylinder":
            out += ['projection = "cylindrical"', f"top = {self.u / 2!r}", f"bottom = {-self.u / 2!r}"]
        else:
            out += ['projection = "equirectangular"']
        out += ["", "[room]", f"min = [{-self.r!r}, {-self.h0!r}, {-self.r!r}]",
                f"max = [{self.r!r}, {self.h1!r}, {self.r!r}]", "", "[[window]]",
                f"corners = [[{x0!r}, {y0!r}, {zw!r}], [{x1!r}, {y0!r}, {zw!r}], "
                f"[{x1!r}, {y1!r}, {zw!r}], [{x0!r}, {y1!r}, {zw!r}]]", "", "[light]"]
        light = self.product_light()
        out.append(f'type = "{light["type"]}"')
        if light["type"] == "sun":
            out += [f"azimuth_deg = {light['azimuth_deg']!r}", f"elevation_deg = {light['elevation_deg']!r}"]
        else:
            out.append("position = [" + ", ".join(repr(v) for v in light["position"]) + "]")
        return "\n".join(out) + "\n"

    def analytic(self):
        """(lit, looking_out, face) per texel: the exact model in the product frame."""
        if self.camera == "cylinder":
            dirs = texel_directions(self.w, self.h, "cylindrical", self.u / 2, -self.u / 2)
        else:
            dirs = texel_directions(self.w, self.h, "equirectangular", 0, 0)
        lo = np.array([-self.r, -self.h0, -self.r])
        hi = np.array([self.r, self.h1, self.r])
        x0, x1, y0, y1 = self.win

        def through_window(q, axis, d):
            return ((axis == 2) & (d[..., 2] < 0) & (q[..., 0] >= x0) & (q[..., 0] <= x1) &
                    (q[..., 1] >= y0) & (q[..., 1] <= y1))

        s, axis = exit_param(np.zeros_like(dirs), dirs, lo, hi)
        p = dirs * s[..., None]
        out = through_window(p, axis, dirs)
        face = axis * 2 + (np.take_along_axis(dirs, axis[..., None], axis=-1)[..., 0] > 0)
        if self.dir is not None:
            to_light = np.broadcast_to(-np.array([self.dir[0], self.dir[1], -self.dir[2]]), p.shape)
        else:
            to_light = np.array([self.point[0], self.point[1], -self.point[2]]) - p
        s2, axis2 = exit_param(p, to_light, lo, hi)
        lit = through_window(p + to_light * s2[..., None], axis2, to_light) & (s2 > 1e-12) & ~out
        return lit, out, face


# ---------------------------------------------------------------- rendering
def povray(case, tmp, tag, w, h, lit, options, threads):
    inc_dir = os.path.join(tmp, tag)
    os.makedirs(inc_dir, exist_ok=True)
    with open(os.path.join(inc_dir, "case.inc"), "w") as f:
        f.write(case.include(lit))
    ext = "ppm" if "+FP16" in options else "png"
    out = os.path.join(tmp, f"{tag}.{ext}")
    cmd = ["povray", f"+I{HERE}/truth_room.pov", f"+L{inc_dir}", f"+O{out}", f"+W{w}", f"+H{h}",
           "-D", "-V", "-GS", "-GR", "-P", f"+WT{threads}"] + options
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0 or not os.path.exists(out):
        fail(f"{case.name}: povray failed ({' '.join(cmd)}):\n{r.stderr[-2000:]}")
    return out


def make_case(case, out_dir, threads, tmp):
    t0 = time.monotonic()
    raw = ["+FP16", "File_Gamma=1.0", "-A"]
    unlit = read_ppm16(povray(case, tmp, f"{case.name}_unlit", case.w, case.h, False, raw, threads))
    lit = read_ppm16(povray(case, tmp, f"{case.name}_lit", case.w, case.h, True, raw, threads))
    photo = povray(case, tmp, f"{case.name}_photo", PHOTO_W, case.h * PHOTO_W // case.w, False,
                   ["+FN", "File_Gamma=2.2", "+A0.1"], threads)
    seconds = time.monotonic() - t0
    expect, looking_out, face = case.analytic()
    mask = ((lit - unlit) > 2).any(axis=-1) & ~looking_out
    darker = int(np.count_nonzero((lit < unlit).any(axis=-1)))
    differ = int(np.count_nonzero(mask != expect))
    by_face = {FACES[k]: int(np.count_nonzero(mask & (face == k))) for k in range(6)}
    by_face = ", ".join(f"{k} {v}" for k, v in by_face.items() if v)
    print(f"  {case.name:12s} {case.w}x{case.h}: {int(mask.sum())} lit px ({by_face}), "
          f"{int(looking_out.sum())} looking out, {differ} px unlike the analytic mask, {seconds:.1f} s")
    if differ or darker:
        fail(f"{case.name}: the POV-Ray mask differs from the analytic mask in {differ} px "
             f"({darker} px darker when lit): the scene and cases.toml disagree")
    d = os.path.join(out_dir, case.name)
    os.makedirs(d, exist_ok=True)
    Image.fromarray(np.where(mask, 255, 0).astype(np.uint8), mode="L").save(os.path.join(d, "mask.png"), optimize=True)
    Image.open(photo).convert("RGB").save(os.path.join(d, "unlit.jpg"), quality=90, optimize=True)
    with open(os.path.join(d, "scene.toml"), "w") as f:
        f.write(case.scene_toml())


def check(out_dir, ref_dir, names):
    bad = []
    for n in names:
        a = np.asarray(Image.open(os.path.join(out_dir, n, "mask.png")))
        try:
            b = np.asarray(Image.open(os.path.join(ref_dir, n, "mask.png")))
        except OSError as e:
            bad.append(f"{n}: {e}")
            continue
        if a.shape != b.shape:
            bad.append(f"{n}: mask {a.shape[1]}x{a.shape[0]}, committed {b.shape[1]}x{b.shape[0]}")
        elif (a != b).any():
            bad.append(f"{n}: {int(np.count_nonzero(a != b))} mask px differ from {ref_dir}/{n}/mask.png")
        with open(os.path.join(out_dir, n, "scene.toml")) as f1, open(os.path.join(ref_dir, n, "scene.toml")) as f2:
            if f1.read() != f2.read():
                bad.append(f"{n}: scene.toml differs from {ref_dir}/{n}/scene.toml")
    for b in bad:
        print(f"make_truth: {b}", file=sys.stderr)
    if bad:
        sys.exit(1)
    print(f"make_truth: {len(names)} masks and scene files identical to {ref_dir}")


def main():
    ap = argparse.ArgumentParser(prog="make_truth.sh", description=__doc__.split("\n")[0])
    ap.add_argument("--out", default=os.path.join(REPO, "tests", "truth"), help="write the cases there")
    ap.add_argument("--case", action="append", help="only this case (repeatable)")
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--check", metavar="DIR", help="compare the masks and scene files with DIR's")
    a = ap.parse_args()
    if shutil.which("povray") is None:
        fail("povray not found (apt-get install povray)")
    params_path = os.path.join(REPO, "tests", "truth", "cases.toml")
    with open(params_path, "rb") as f:
        params = tomllib.load(f)
    cases = {n: Case(n, c, params["room"]) for n, c in params["case"].items()}
    room = params["room"]
    if (room["r"], room["h0"], room["h1"], room["window"], room["wall"]) != (2.0, 1.5, 1.0, [-0.6, 0.6, -0.5, 0.6], 0.05):
        fail(f"{params_path}: [room] differs from the constants in truth_room.pov")
    names = a.case or list(cases)
    for n in names:
        if n not in cases:
            fail(f"--case: no case '{n}' in {params_path}")
    print(f"make_truth: rendering {len(names)} cases into {a.out}")
    with tempfile.TemporaryDirectory() as tmp:
        for n in names:
            make_case(cases[n], a.out, a.threads, tmp)
    if a.check:
        check(a.out, a.check, names)


if __name__ == "__main__":
    main()
