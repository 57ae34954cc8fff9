#!/usr/bin/python3
"""fit_accuracy_chart.py: runs the fit_accuracy tool (tests/geometry/fit_accuracy.cpp) and draws
`panolight fit`'s error against the noise on the marked pixels as an SVG chart (no third-party
modules: the machine that runs it needs only python3), and prints the CSV it drew.
    fit_accuracy_chart.py [--tool build/tests/geometry/fit_accuracy] [--rooms 200]
                          [--out docs/img/fit_accuracy.svg] [--csv docs/img/fit_accuracy.csv]
Three panels: floor corners (error / distance from the camera, %; rooms with all four marked, and
the worst of those with three), ceiling (mm; rooms whose ceiling corners were marked), window
corners (mm); median, 95th percentile and worst over the rooms; the issue's bounds at 0.3 px
dashed."""
import argparse
import csv
import io
import re
import shutil
import subprocess
import sys

PANELS = [
    ("floor_rel", 100.0, "floor corner error, % of its distance", 0.5),  # 4 corners marked (+ worst with 3)
    ("ceiling_m", 1000.0, "ceiling error, mm", 10.0),
    ("window_m", 1000.0, "window corner error, mm", 30.0),
]
SERIES = [("median", "#1f77b4", ""), ("p95", "#ff7f0e", ""), ("max", "#d62728", "")]
W, H = 330, 260  # one panel
ML, MR, MT, MB = 58, 12, 34, 44


def nice_step(raw):
    """1, 2 or 5 times a power of ten, at least `raw`."""
    p = 10 ** int(f"{raw:e}".split("e")[1])
    for m in (1, 2, 5, 10):
        if m * p >= raw:
            return m * p
    return 10 * p


def panel_svg(rows, x0, key, scale, title, bound):
    xs = [float(r["noise_px"]) for r in rows]
    ys = {s: [float(r[f"{key}_{s}"]) * scale for r in rows] for s, _, _ in SERIES}
    if key == "floor_rel":
        ys["max3"] = [float(r["floor3_rel_max"]) * scale for r in rows]
    xmax = max(xs)
    ymax = max(max(v) for v in ys.values()) * 1.08
    pw, ph = W - ML - MR, H - MT - MB

    def px(x):
        return x0 + ML + pw * x / xmax

    def py(y):
        return MT + ph * (1 - y / ymax)

    out = [f'<text x="{x0 + ML + pw / 2:.1f}" y="20" text-anchor="middle" font-size="13">{title}</text>',
           f'<rect x="{x0 + ML}" y="{MT}" width="{pw}" height="{ph}" fill="none" stroke="#444"/>']
    step = nice_step(ymax / 5)
    ymax = step * (int(ymax / step) + 1)
    for i in range(int(round(ymax / step)) + 1):  # grid and ticks
        y = step * i
        out.append(f'<line x1="{x0 + ML}" y1="{py(y):.1f}" x2="{x0 + ML + pw}" y2="{py(y):.1f}" stroke="#ddd"/>')
        out.append(f'<text x="{x0 + ML - 5}" y="{py(y) + 4:.1f}" text-anchor="end" font-size="10">{y:g}</text>')
    for x in [v for v in xs if v in (0, 0.3, 0.5, 1, 1.5, 2, 3)]:
        out.append(f'<text x="{px(x):.1f}" y="{MT + ph + 14}" text-anchor="middle" font-size="9">{x:g}</text>')
    out.append(f'<text x="{x0 + ML + pw / 2:.1f}" y="{H - 8}" text-anchor="middle" font-size="11">'
               'noise on each marked coordinate, px (sigma)</text>')
    # The bound the issue sets at 0.3 px.
    if bound <= ymax:
        out.append(f'<line x1="{x0 + ML}" y1="{py(bound):.1f}" x2="{x0 + ML + pw}" y2="{py(bound):.1f}" '
                   'stroke="#2ca02c" stroke-dasharray="5,4"/>')
        out.append(f'<text x="{x0 + ML + 4}" y="{py(bound) - 4:.1f}" font-size="10" fill="#2ca02c">'
                   f'bound at 0.3 px: {bound:g}</text>')
    out.append(f'<line x1="{px(0.3):.1f}" y1="{MT}" x2="{px(0.3):.1f}" y2="{MT + ph}" stroke="#2ca02c" '
               'stroke-dasharray="2,3"/>')
    if "max3" in ys:
        pts = " ".join(f"{px(x):.1f},{py(y):.1f}" for x, y in zip(xs, ys["max3"]))
        out.append(f'<polyline points="{pts}" fill="none" stroke="#9467bd" stroke-width="1.5" stroke-dasharray="4,3"/>')
    for s, colour, _ in SERIES:
        pts = " ".join(f"{px(x):.1f},{py(y):.1f}" for x, y in zip(xs, ys[s]))
        out.append(f'<polyline points="{pts}" fill="none" stroke="{colour}" stroke-width="1.8"/>')
        for x, y in zip(xs, ys[s]):
            out.append(f'<circle cx="{px(x):.1f}" cy="{py(y):.1f}" r="2.2" fill="{colour}"/>')
    return out


FONT = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf"


def svg_to_mvg(svg, width, height):
    """The few SVG elements this script writes, as ImageMagick MVG (to render a PNG without an SVG
    library: ImageMagick draws MVG itself)."""
    out = [f"viewbox 0 0 {width} {height}", "fill white", f"rectangle 0,0 {width},{height}"]
    for el in svg:
        a = dict(re.findall(r'([\w-]+)="([^"]*)"', el))
        dash = f"stroke-dasharray {a['stroke-dasharray'].replace(',', ' ')}" if "stroke-dasharray" in a else "stroke-dasharray none"
        style = [f"stroke '{a.get('stroke', 'none')}'", f"fill '{a.get('fill', 'none')}'",
                 f"stroke-width {a.get('stroke-width', '1')}", dash]
        if el.startswith("<line"):
            out += style + [f"line {a['x1']},{a['y1']} {a['x2']},{a['y2']}"]
        elif el.startswith("<polyline"):
            out += style + ["polyline " + a["points"]]
        elif el.startswith("<circle"):
            cx, cy, r = float(a["cx"]), float(a["cy"]), float(a["r"])
            out += style + [f"circle {cx},{cy} {cx + r},{cy}"]
        elif el.startswith("<rect") and "x" in a:
            x, y = float(a["x"]), float(a["y"])
            out += style + [f"rectangle {x},{y} {x + float(a['width'])},{y + float(a['height'])}"]
        elif el.startswith("<text"):
            body = re.search(r">(.*)</text>", el).group(1).replace("'", "\\'")
            anchor = {"middle": "middle", "end": "end"}.get(a.get("text-anchor"), "start")
            out += ["stroke none", "stroke-dasharray none", f"fill '{a.get('fill', 'black')}'", f"font '{FONT}'",
                    f"font-size {a.get('font-size', '11')}", f"text-anchor {anchor}",
                    f"text {a['x']},{a['y']} '{body}'"]
    return "\n".join(out) + "\n"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--tool", default="build/tests/geometry/fit_accuracy")
    ap.add_argument("--rooms", default="200")
    ap.add_argument("--out", default="docs/img/fit_accuracy.svg")
    ap.add_argument("--csv", default="docs/img/fit_accuracy.csv")
    ap.add_argument("--png", default="docs/img/fit_accuracy.png", help="also a PNG, where ImageMagick is installed")
    a = ap.parse_args()
    text = subprocess.run([a.tool, a.rooms], check=True, capture_output=True, text=True).stdout
    rows = list(csv.DictReader(io.StringIO(text)))
    if not rows:
        sys.exit("fit_accuracy_chart: the tool printed no rows")
    total = 3 * W
    svg = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{total}" height="{H + 44}" '
           f'font-family="DejaVu Sans, sans-serif"><rect width="{total}" height="{H + 44}" fill="white"/>']
    for i, (key, scale, title, bound) in enumerate(PANELS):
        svg += panel_svg(rows, i * W, key, scale, title, bound)
    lx = 20
    for s, colour, _ in SERIES:  # legend
        label = {"median": "median", "p95": "95th percentile", "max": "worst"}[s]
        svg.append(f'<line x1="{lx}" y1="{H + 12}" x2="{lx + 22}" y2="{H + 12}" stroke="{colour}" stroke-width="2"/>')
        svg.append(f'<text x="{lx + 27}" y="{H + 16}" font-size="11">{label}</text>')
        lx += 130
    svg.append(f'<line x1="{lx}" y1="{H + 12}" x2="{lx + 22}" y2="{H + 12}" stroke="#9467bd" stroke-width="1.5" '
               'stroke-dasharray="4,3"/>')
    svg.append(f'<text x="{lx + 27}" y="{H + 16}" font-size="11">worst, 3 floor corners marked</text>')
    lx += 210
    svg.append(f'<text x="20" y="{H + 36}" font-size="11">{rows[0]["rooms"]} generated rooms per noise level '
               '(3.2-8 m, camera 1.2-1.8 m high, 4096 wide, both projections), Gaussian noise on both '
               'coordinates of every mark</text>')
    svg.append("</svg>")
    with open(a.out, "w") as f:
        f.write("\n".join(svg) + "\n")
    with open(a.csv, "w") as f:
        f.write(text)
    if a.png and shutil.which("convert"):
        mvg = a.png + ".mvg"
        with open(mvg, "w") as f:
            f.write(svg_to_mvg(svg[1:-1], total, H + 44))
        subprocess.run(["convert", "mvg:" + mvg, a.png], check=True)
        subprocess.run(["rm", "-f", mvg], check=True)
    sys.stdout.write(text)


if __name__ == "__main__":
    main()
