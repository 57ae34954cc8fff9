#!/usr/bin/python3
"""charts.py: draws pl_benchsuite's CSV files as PNG charts into the same folder, and prints
the headline figures (medians over the scene set) that docs/performance.md quotes.
    charts.py DIR
Needs matplotlib (Debian: python3-matplotlib)."""
import collections
import csv
import statistics
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

FLOOR = 1e-5  # an error of exactly 0 is drawn here (log axes have no 0)
SERIES_STYLE = {
    "paper": ("tab:red", "s"),
    "quads_fixed": ("tab:blue", "o"),
    "quads_adaptive": ("tab:green", "^"),
    "exact_gl": ("black", "*"),
}
CLASS_STYLE = {
    "ok": ("tab:green", "o"),
    "iou<0.5": ("tab:red", "X"),
    "nothing": ("tab:orange", "v"),
    "nan": ("purple", "P"),
    "outside": ("saddlebrown", "D"),
}


def read(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def floor(v):
    return max(float(v), FLOOR)


def accuracy(d):
    rows = read(f"{d}/accuracy.csv")
    points = collections.OrderedDict()
    for r in rows:
        points.setdefault((r["series"], float(r["setting"])), []).append(r)
    fig, axes = plt.subplots(1, 3, figsize=(17, 5.5))
    panels = [("cpu_us", "CPU µs per recompute (median over scenes)", "error"),
              ("lightmap_ms", "ms per light-map update, GL + glFinish (llvmpipe)", "error"),
              ("frame_ms", "ms per frame, light moving, 1280x720 (llvmpipe)", "max_distance_px")]
    summary = []
    for key, pts in points.items():
        med = {c: statistics.median(float(r[c]) for r in pts)
               for c in ["cpu_us", "lightmap_ms", "frame_ms", "error", "max_distance_px", "quads"]}
        med["worst_error"] = max(float(r["error"]) for r in pts)
        med["worst_distance"] = max(float(r["max_distance_px"]) for r in pts)
        summary.append((key, med))
    for ax, (xc, xlabel, yc) in zip(axes, panels):
        for series, (colour, marker) in SERIES_STYLE.items():
            s = [(k, m) for k, m in summary if k[0] == series]
            if not s:
                continue
            xs = [max(m[xc], 1e-3) for _, m in s]
            ys = [floor(m[yc]) if yc == "error" else max(m[yc], 0.5) for _, m in s]
            ax.plot(xs, ys, marker=marker, color=colour, label=series, linestyle="-" if len(s) > 1 else "")
            for (k, m), x, y in zip(s, xs, ys):
                if series == "quads_fixed":
                    ax.annotate(f"L{k[1]:g}", (x, y), fontsize=7, xytext=(3, 3), textcoords="offset points")
                elif series == "quads_adaptive":
                    ax.annotate(f"{k[1]:g}px", (x, y), fontsize=7, xytext=(3, -9), textcoords="offset points")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel(xlabel)
        ax.grid(True, which="both", alpha=0.3)
    axes[0].set_ylabel(f"1 - IoU, median over scenes (0 drawn at {FLOOR:g})")
    axes[1].set_ylabel(f"1 - IoU, median over scenes (0 drawn at {FLOOR:g})")
    axes[2].set_ylabel("largest wrong-texel distance, px (median; 0 drawn at 0.5)")
    axes[0].legend()
    scenes = sorted({r["scene"] for r in rows})
    fig.suptitle(f"Accuracy against cost, {len(scenes)} scenes (bundled rooms vs oracle, POV-Ray truth cases)")
    fig.tight_layout()
    fig.savefig(f"{d}/accuracy_vs_cost.png", dpi=110)
    plt.close(fig)
    print("accuracy: series,setting,median quads,median 1-IoU,worst 1-IoU,median dist,worst dist,"
          "cpu_us,lightmap_ms,frame_ms")
    for (series, setting), m in summary:
        print(f"  {series},{setting:g},{m['quads']:g},{m['error']:.3g},{m['worst_error']:.3g},"
              f"{m['max_distance_px']:g},{m['worst_distance']:g},{m['cpu_us']:.3g},{m['lightmap_ms']:.3g},"
              f"{m['frame_ms']:.3g}")
    # Per scene: the default (adaptive 0.2 px), paper and exact.
    print("accuracy per scene: scene,paper 1-IoU,paper dist,default quads,default 1-IoU,default dist,exact 1-IoU")
    for sc in scenes:
        def get(series, setting, col):
            for r in rows:
                if r["scene"] == sc and r["series"] == series and float(r["setting"]) == setting:
                    return r[col]
            return "-"
        print(f"  {sc},{get('paper', 0, 'error')},{get('paper', 0, 'max_distance_px')},"
              f"{get('quads_adaptive', 0.2, 'quads')},{get('quads_adaptive', 0.2, 'error')},"
              f"{get('quads_adaptive', 0.2, 'max_distance_px')},{get('exact_gl', 0, 'error')}")


def stability(d):
    rows = read(f"{d}/stability.csv")
    sweeps = list(collections.OrderedDict.fromkeys(r["sweep"] for r in rows))
    methods = list(collections.OrderedDict.fromkeys(r["method"] for r in rows))
    titles = {"wall_angle": "angle between sun and window wall (deg), elevation 10",
              "point_distance": "point light's distance outside the window (m)",
              "elevation": "sun elevation (deg), azimuth 10, equirectangular",
              "azimuth": "sun azimuth (deg), elevation 20 (±90: along the window wall)"}
    fig, axes = plt.subplots(len(sweeps), 1, figsize=(14, 2.3 * len(sweeps) + 1))
    if len(sweeps) == 1:
        axes = [axes]
    seen = set()
    for ax, sw in zip(axes, sweeps):
        rs = [r for r in rows if r["sweep"] == sw]
        xs = list(collections.OrderedDict.fromkeys(r["x"] for r in rs))
        for r in rs:
            xi = xs.index(r["x"])
            yi = methods.index(r["method"])
            colour, marker = CLASS_STYLE.get(r["class"], ("grey", "."))
            cls = r["class"]
            empty = cls == "ok" and int(r["truth_lit"]) == 0
            if empty:
                cls = "ok (nothing lit, none drawn)"
            label = cls if cls not in seen else None
            seen.add(cls)
            if empty:
                ax.scatter([xi], [yi], facecolors="none", edgecolors=colour, marker=marker, s=90, label=label)
            else:
                ax.scatter([xi], [yi], c=colour, marker=marker, s=90, label=label)
            if r["class"] == "ok" and float(r["error"]) > 0.01:
                ax.annotate(f"{float(r['error']):.2f}", (xi, yi), fontsize=7, xytext=(5, 4),
                            textcoords="offset points")
        ax.set_xticks(range(len(xs)))
        ax.set_xticklabels(xs, fontsize=8)
        ax.set_yticks(range(len(methods)))
        ax.set_yticklabels(methods)
        ax.set_ylim(-0.6, len(methods) - 0.4)
        ax.set_title(titles.get(sw, sw), fontsize=10)
        ax.grid(True, alpha=0.3)
    fig.legend(loc="upper right", title="class (number: 1-IoU when > 0.01)")
    fig.suptitle("Stability: where each method fails as the light sweeps (1024 px across, vs the CPU oracle)")
    fig.tight_layout(rect=(0, 0, 0.9, 0.97))
    fig.savefig(f"{d}/stability.png", dpi=110)
    plt.close(fig)
    print("stability: method,points,ok,failures by class,worst 1-IoU among ok")
    for m in methods:
        rs = [r for r in rows if r["method"] == m]
        c = collections.Counter(r["class"] for r in rs)
        worst = max([float(r["error"]) for r in rs if r["class"] == "ok"] or [0])
        fails = {k: v for k, v in c.items() if k != "ok"}
        print(f"  {m},{len(rs)},{c['ok']},{fails},{worst:.3g}")


def precision(d):
    rows = read(f"{d}/precision.csv")
    widths = sorted({int(r["width"]) for r in rows})
    variants = list(collections.OrderedDict.fromkeys((r["method"], r["precision"]) for r in rows))
    fig, axes = plt.subplots(len(widths), 1, figsize=(14, 4.2 * len(widths)))
    if len(widths) == 1:
        axes = [axes]
    for ax, w in zip(axes, widths):
        rs = [r for r in rows if int(r["width"]) == w]
        pts = list(collections.OrderedDict.fromkeys((r["sweep"], r["x"]) for r in rs))
        for vi, (m, p) in enumerate(variants):
            xs, ys = [], []
            for r in rs:
                if (r["method"], r["precision"]) == (m, p):
                    xs.append(pts.index((r["sweep"], r["x"])) + (vi - len(variants) / 2) * 0.06)
                    ys.append(floor(r["error"]))
            ax.plot(xs, ys, marker="o", linestyle="", label=f"{m} {p}", markersize=5)
        ax.set_xticks(range(len(pts)))
        ax.set_xticklabels([f"{s}\n{x}" for s, x in pts], fontsize=6, rotation=90)
        ax.set_yscale("log")
        ax.set_ylabel(f"1 - IoU vs oracle (0 at {FLOOR:g})")
        ax.set_title(f"{w} px across")
        ax.grid(True, which="both", alpha=0.3)
    axes[0].legend(ncol=4, fontsize=8)
    fig.suptitle("Precision: geometry in double / float, `exact` at fp64 / fp32 (highp) / fp16 (mediump)")
    fig.tight_layout()
    fig.savefig(f"{d}/precision.png", dpi=110)
    plt.close(fig)
    print("precision: width,method,precision,points,median 1-IoU,worst 1-IoU,worst distance px")
    for w in widths:
        for m, p in variants:
            rs = [r for r in rows if int(r["width"]) == w and (r["method"], r["precision"]) == (m, p)]
            lit = [r for r in rs if int(r["truth_lit"]) > 0]
            if not rs:
                continue
            print(f"  {w},{m},{p},{len(rs)},{statistics.median(float(r['error']) for r in lit or rs):.3g},"
                  f"{max(float(r['error']) for r in rs):.3g},{max(int(r['max_distance_px']) for r in rs)}")


def frame(d):
    rows = read(f"{d}/frame.csv")
    modes = list(collections.OrderedDict.fromkeys(r["mode"] for r in rows))
    fig, axes = plt.subplots(1, 2, figsize=(13, 5))
    for m in modes:
        rs = [r for r in rows if r["mode"] == m]
        mp = [int(r["width"]) * int(r["height"]) / 1e6 for r in rs]
        axes[0].plot(mp, [float(r["frame_ms"]) for r in rs], marker="o", label=m)
        axes[1].plot(mp, [float(r["ratio_to_blit"]) for r in rs], marker="o", label=m)
    for ax in axes:
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("output megapixels (640x360 ... 3840x2160)")
        ax.grid(True, which="both", alpha=0.3)
    axes[0].set_ylabel("ms per frame to glFinish (median)")
    axes[1].set_ylabel("ratio to a bare textured blit of the same size, same run")
    axes[0].legend()
    fig.suptitle("Frame cost against output resolution, headless llvmpipe, brick room 4096x1956")
    fig.tight_layout()
    fig.savefig(f"{d}/frame.png", dpi=110)
    plt.close(fig)
    print("frame: width x height, mode: ms, ratio to blit")
    for r in rows:
        print(f"  {r['width']}x{r['height']},{r['mode']},{float(r['frame_ms']):.3g},{float(r['ratio_to_blit']):.3g}")


def main():
    if len(sys.argv) != 2:
        print("usage: charts.py DIR", file=sys.stderr)
        return 2
    for part in (accuracy, stability, precision, frame):
        part(sys.argv[1])
    return 0


if __name__ == "__main__":
    sys.exit(main())
