#!/usr/bin/python3
"""showcase_figures.py: the README's contact sheet of the 60 s demo (docs/img/showcase_demo.png)
and docs/control.md's picture of the demo's sun (docs/img/demo_sun.png), from real runs:
`panolight run --demo --clock fixed:30` with no config, a frame a second, headless.
Usage: scripts/showcase_figures.py [PANOLIGHT] [OUTDIR]   (defaults: build/firmware_app/panolight,
build/showcase-figures; runs already there are reused)"""
import json
import os
import subprocess
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from PIL import Image, ImageDraw  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "tests", "sim"))
import showcase_rooms  # noqa: E402

HZ = 30
SIZE = "480x270"


def demo_run(pl, out, room):
    d = os.path.join(out, room)
    trace = os.path.join(d, "trace.jsonl")
    if not os.path.exists(trace):
        os.makedirs(d, exist_ok=True)
        empty = os.path.join(d, "empty.toml")
        open(empty, "w").close()
        scene = showcase_rooms.scene_path(room, os.path.join(out, "rooms"))
        p = subprocess.run([pl, "run", "--config", empty, "--scene", scene, "--display", "headless", "--size", SIZE,
                            "--demo", "--input", "none", "--clock", "fixed:%d" % HZ, "--frames", str(60 * HZ),
                            "--trace", trace + ".tmp", "--headless-out", os.path.join(d, "frames")],
                           capture_output=True, text=True)
        if p.returncode != 0:
            sys.exit("panolight run failed: " + p.stderr[-2000:])
        with open(os.path.join(d, "log.txt"), "w") as f:
            f.write(p.stderr)
        os.replace(trace + ".tmp", trace)
    rows = [json.loads(l) for l in open(trace)]
    choice = [l for l in open(os.path.join(d, "log.txt")) if "demo sun:" in l]
    return d, rows, (choice[0].split("info: ", 1)[-1].strip() if choice else "")


def contact_sheet(d, rows, path, every=5, cols=4, thumb=(320, 180)):
    secs = list(range(0, 60, every))
    rows_n = (len(secs) + cols - 1) // cols
    sheet = Image.new("RGB", (cols * thumb[0], rows_n * (thumb[1] + 16)), (20, 20, 20))
    draw = ImageDraw.Draw(sheet)
    for k, s in enumerate(secs):
        r = rows[s * HZ]
        img = Image.open(os.path.join(d, "frames", "frame_%06d.png" % r["frame"])).convert("RGB").resize(thumb)
        x, y = (k % cols) * thumb[0], (k // cols) * (thumb[1] + 16)
        sheet.paste(img, (x, y + 16))
        draw.text((x + 4, y + 2), "t=%d s   sun az %.0f el %.0f   view %.0f/%.0f   lit %.1f%%" %
                  (s, r["sun_azimuth_deg"], r["sun_elevation_deg"], r["view_yaw_deg"], r["view_pitch_deg"],
                   100 * r["lit_screen_fraction"]), fill=(235, 235, 235))
    sheet.save(path)


def sun_chart(runs, path):
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2), gridspec_kw={"width_ratios": [1.4, 1]})
    ax, bx = axes
    for (label, rows, choice), marker in zip(runs, ("o", "s")):
        az = [r["sun_azimuth_deg"] for r in rows[::10]]
        el = [r["sun_elevation_deg"] for r in rows[::10]]
        lit = [100 * r["lit_screen_fraction"] for r in rows[::10]]
        sc = ax.scatter(az, el, c=lit, cmap="inferno", vmin=0, vmax=12, s=10, marker=marker,
                        label="%s: %s" % (label, choice.split(" (")[0]))
        t = [r["t"] for r in rows]
        bx.plot(t, [100 * r["lit_screen_fraction"] for r in rows], label=label)
    ax.set_xlabel("sun azimuth, scene phi (deg)   [0 = north wall ahead, 180 = south, behind]")
    ax.set_ylabel("sun elevation (deg)")
    ax.set_xlim(-180, 180)
    ax.set_ylim(-6, 70)
    ax.legend(loc="upper left", fontsize=8)
    fig.colorbar(sc, ax=ax, label="lit share of the screen (%)")
    ax.set_title("The demo's sun over 60 s (a dot every 1/3 s)")
    bx.axhline(0.5, color="grey", ls="--", lw=0.8)
    bx.text(1, 0.7, "0.5% = on screen", fontsize=8, color="grey")
    bx.set_xlabel("demo time (s)")
    bx.set_ylabel("lit_screen_fraction (%)")
    bx.set_title("Light on screen (the camera follows it)")
    bx.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=90)


def main():
    pl = sys.argv[1] if len(sys.argv) > 1 else os.path.join(ROOT, "build", "firmware_app", "panolight")
    out = sys.argv[2] if len(sys.argv) > 2 else os.path.join(ROOT, "build", "showcase-figures")
    img = os.path.join(ROOT, "docs", "img")
    d, rows, choice = demo_run(pl, out, "bundled_cyl")
    contact_sheet(d, rows, os.path.join(img, "showcase_demo.png"))
    runs = [("bundled room (south window)", rows, choice)]
    _, north, north_choice = demo_run(pl, out, "north_cyl")
    runs.append(("generated room, north window", north, north_choice))
    sun_chart(runs, os.path.join(img, "demo_sun.png"))
    for label, r, c in runs:
        print("%s: %s" % (label, c))
    print("wrote docs/img/showcase_demo.png and docs/img/demo_sun.png")


if __name__ == "__main__":
    main()
