#!/usr/bin/python3
"""check_csv.py: checks that pl_benchsuite's CSV files are there and well formed: the expected
header, the expected number of rows, and finite numbers in every numeric column. It judges
no timing (CI runs it on a shared machine).
    check_csv.py [--quick] DIR
Exit 0 when all are well formed; 1 with one line per problem, naming file, line and column."""
import csv
import math
import sys

# file: (header, numeric columns, rows in --quick, rows in the full run)
FILES = {
    "accuracy.csv": (
        ["scene", "truth", "width", "height", "series", "method", "setting", "quads", "status", "iou",
         "error", "max_distance_px", "wrong_px", "truth_lit", "cpu_us", "lightmap_ms", "frame_ms"],
        ["width", "height", "setting", "quads", "iou", "error", "max_distance_px", "wrong_px",
         "truth_lit", "cpu_us", "lightmap_ms", "frame_ms"], 2 * 6, 11 * 17),
    "stability.csv": (
        ["sweep", "x", "projection", "width", "height", "method", "quads", "status", "class", "iou",
         "error", "max_distance_px", "truth_lit", "predicted_lit"],
        ["x", "width", "height", "quads", "iou", "error", "max_distance_px", "truth_lit",
         "predicted_lit"], 8 * 4, 61 * 4),
    "precision.csv": (
        ["sweep", "x", "width", "height", "method", "precision", "iou", "error", "max_distance_px",
         "wrong_px", "truth_lit"],
        ["x", "width", "height", "iou", "error", "max_distance_px", "wrong_px", "truth_lit"],
        8 * 8, 61 * 8 + 9 * 8),
    "frame.csv": (
        ["width", "height", "mode", "frame_ms", "ratio_to_blit", "frames"],
        ["width", "height", "frame_ms", "ratio_to_blit", "frames"], 2 * 5, 5 * 5),
}


def check(path, header, numeric, rows_expected):
    problems = []
    try:
        with open(path, newline="") as f:
            rows = list(csv.reader(f))
    except OSError as e:
        return [f"{path}: cannot read: {e.strerror}"]
    if not rows or rows[0] != header:
        return [f"{path}:1: header {rows[0] if rows else 'missing'} != {header}"]
    if len(rows) - 1 != rows_expected:
        problems.append(f"{path}: {len(rows) - 1} rows, expected {rows_expected}")
    index = {name: i for i, name in enumerate(header)}
    for n, row in enumerate(rows[1:], start=2):
        if len(row) != len(header):
            problems.append(f"{path}:{n}: {len(row)} fields, expected {len(header)}")
            continue
        for name in numeric:
            v = row[index[name]]
            try:
                ok = math.isfinite(float(v))
            except ValueError:
                ok = False
            if not ok:
                problems.append(f"{path}:{n}: column '{name}' = '{v}' is not a finite number")
    return problems


def main():
    args = sys.argv[1:]
    quick = "--quick" in args
    args = [a for a in args if a != "--quick"]
    if len(args) != 1:
        print("usage: check_csv.py [--quick] DIR", file=sys.stderr)
        return 2
    problems = []
    for name, (header, numeric, quick_rows, full_rows) in FILES.items():
        problems += check(f"{args[0]}/{name}", header, numeric, quick_rows if quick else full_rows)
    for p in problems:
        print(p, file=sys.stderr)
    if not problems:
        print(f"check_csv.py: {len(FILES)} CSV files well formed in {args[0]}")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
