#!/usr/bin/env python3
# run_badcontent.py: runs the real panolight binary on each bad file of expect.tsv and checks
# that it exits with the expected code and prints exactly ONE error line, which contains the
# expected text (the file name and the key or line). Runs from a scratch directory with absolute
# paths, so messages must not depend on the working directory. Every error line must start with
# "panolight: error: " and no line may carry its level word twice.
#   run_badcontent.py --panolight BIN [--only FILE [--command COMMAND]] [--show]
# --show prints what each command actually said (for writing expectations by hand).
import argparse, os, shlex, subprocess, sys, tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
FILES = os.path.join(HERE, "files")

# How each command column is run; {file} is the bad file's absolute path, {out} a scratch file.
COMMANDS = {
    "render": "render --scene {file} --view 0,0,70 --size 32x24 --out {out}",
    "render-image": "render --image {file} --projection cylindrical --view 0,0,70 --size 32x24 --out {out}",
    "check-config": "check-config {file}",
    "lightmap": "lightmap --scene {file} --method quads --size 64x32 --out {out}",
    "run-config": "run --config {file} --display headless --frames 1",
    "run-mock": "run --config {good_config} --input mock:{file} --display headless --clock fixed:60 --frames 2",
    "run-scene": "run --config {good_config} --scene {file} --input none --display headless --frames 1",
    "quads": "quads --scene {file}",
}

# Every command's error has the one shape `run` uses (pl_log's level prefix, so journald gets a
# priority for it), and a log line carries its level word once.
ERROR_PREFIX = "panolight: error: "

def read_table():
    rows = []
    with open(os.path.join(HERE, "expect.tsv"), encoding="utf-8") as f:
        for n, line in enumerate(f, 1):
            line = line.rstrip("\n")
            if not line or line.startswith("#"):
                continue
            cols = line.split("\t")
            if len(cols) != 4 or cols[1] not in COMMANDS:
                sys.exit(f"expect.tsv:{n}: expected FILE<TAB>COMMAND<TAB>EXIT<TAB>TEXT with COMMAND in {sorted(COMMANDS)}")
            rows.append((cols[0], cols[1], int(cols[2]), cols[3]))
    return rows

LOG_NOT_ERROR = ("panolight: info: ", "panolight: warning: ", "panolight: debug: ", "<4>", "<6>", "<7>")

def error_lines(stdout, stderr):
    # The message lines: everything the command printed except pl_log's info/warning/debug
    # lines ("panolight: info: ..." or "<6>..." under journald). check-config prints its
    # findings on stdout, the other commands on stderr.
    return [l for l in (stdout + stderr).splitlines() if l.strip() and not l.startswith(LOG_NOT_ERROR)]

def check(panolight, row, tmp, show):
    name, command, want_rc, want_text = row
    want_text = want_text.replace("{files}", FILES)
    path = os.path.join(FILES, name)
    args = COMMANDS[command].format(file=path, out=os.path.join(tmp, "out.png"),
                                    good_config=os.path.join(HERE, "good_config.toml"))
    env = dict(os.environ)
    env.pop("JOURNAL_STREAM", None)
    try:
        p = subprocess.run([panolight] + shlex.split(args), cwd=tmp, env=env, capture_output=True, text=True,
                           timeout=120, errors="replace")
    except subprocess.TimeoutExpired:
        return [f"{name}: '{command}' hung (killed after 120 s)"]
    errs = error_lines(p.stdout, p.stderr)
    if show:
        print(f"{name}\t{command}\trc={p.returncode}\t" + " | ".join(errs))
    problems = []
    if p.returncode != want_rc:
        problems.append(f"exit code {p.returncode}, expected {want_rc}")
    if len(errs) != 1:
        problems.append(f"{len(errs)} error lines, expected exactly one")
    if not any(want_text in e for e in errs):
        problems.append(f"no error line contains {want_text!r}")
    if any(not e.startswith(ERROR_PREFIX) for e in errs):
        problems.append(f"an error line does not start with {ERROR_PREFIX!r}")
    for l in (p.stdout + p.stderr).splitlines():
        # (not "error:": library texts such as "JPEG error: ..." may follow our prefix)
        for word in ("warning:", "info:"):
            if l.count(word) > 1:
                problems.append(f"{word!r} twice in one line: {l!r}")
    return [f"{name} ({command}): {x}\n  output: {(p.stdout + p.stderr).strip()}" for x in problems]

def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--panolight", required=True)
    ap.add_argument("--only", help="FILE: only the rows of this bad file")
    ap.add_argument("--command", help="with --only: only the row with this command")
    ap.add_argument("--show", action="store_true")
    a = ap.parse_args()
    rows = [r for r in read_table()
            if (a.only is None or r[0] == a.only) and (a.command is None or r[1] == a.command)]
    if not rows:
        sys.exit(f"no row for {a.only!r} in expect.tsv")
    failures = []
    with tempfile.TemporaryDirectory() as tmp:
        for row in rows:
            failures += check(os.path.abspath(a.panolight), row, tmp, a.show)
    for f in failures:
        print(f, file=sys.stderr)
    print(f"{len(rows) - len(set(f.split(' ')[0] for f in failures))}/{len(rows)} bad files give the expected message")
    return 1 if failures else 0

if __name__ == "__main__":
    sys.exit(main())
