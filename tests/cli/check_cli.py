#!/usr/bin/env python3
"""check_cli.py PANOLIGHT WORKDIR SECTION [COMPARE_PNG]: the command line as a user types it.

Sections:
  flags          -v, -q and --help before and after the command (and among its options)
  unknown        an unknown command: exit 2, one line naming it and the registered commands
  contradictions every pair of contradicting options: exit 2, one line naming both; and the
                 same line without either one is not called a contradiction; and the rows here
                 are exactly the pairs the program lists (PANOLIGHT_LIST_CONTRADICTIONS=1)
  view_clamp     render --view on a cylindrical scene below its extent logs the pitch used,
                 and that pitch draws the same picture without a clamp (argument 4: compare_png)
  views          render --views: many views in one start, each the bytes of its own render

The sections that draw use the bundled room at 512 columns (small_room): what they check, the
options and the log lines, the clamp from the scene's top/bottom, batch against single, does not
depend on the image's size, and each start of a sanitizer build spent most of its time on the
4096-wide image's buffers (docs/ci.md).
"""
import concurrent.futures
import os
import re
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
SCENE = os.path.join(HERE, "..", "..", "content", "brick_room", "scene.toml")
MISSING = "/nonexistent/panolight-cli-test"
failures = []


def small_room(work):
    """The bundled room's scene with its panorama scaled to 512 columns (same projection, top,
    bottom, room and windows), written once into WORK/small_room; returns its scene.toml."""
    from PIL import Image
    room = os.path.join(work, "small_room")
    scene = os.path.join(room, "scene.toml")
    os.makedirs(room, exist_ok=True)
    src = os.path.dirname(SCENE)
    with open(SCENE) as f:
        text = f.read()
    image = re.search(r'^image = "([^"]+)"', text, re.M).group(1)
    big = Image.open(os.path.join(src, image))
    big.convert("RGB").resize((512, round(512 * big.height / big.width)), Image.LANCZOS).save(
        os.path.join(room, image), quality=92)
    with open(scene + ".tmp", "w") as f:
        f.write(text)
    os.replace(scene + ".tmp", scene)
    return scene


def run(args, timeout=120):
    p = subprocess.run([PANOLIGHT] + args, capture_output=True, text=True, timeout=timeout)
    return p.returncode, p.stdout, p.stderr


def check(ok, what, detail=""):
    print(("ok   " if ok else "FAIL ") + what + ("" if ok else "\n     " + detail.replace("\n", "\n     ")))
    if not ok:
        failures.append(what)


def lines(text):
    return [l for l in text.splitlines() if l.strip()]


def registered_commands():
    """The commands `panolight --help` lists (CLI11's SUBCOMMANDS section)."""
    rc, out, _ = run(["--help"])
    assert rc == 0, "panolight --help failed"
    names, inside = [], False
    for l in out.splitlines():
        if l.startswith("Subcommands:") or l.startswith("SUBCOMMANDS:"):
            inside = True
        elif inside and l.strip():
            names.append(l.split()[0])
        elif inside:
            inside = False
    return sorted(names)


def section_flags(work):
    out_png = os.path.join(work, "flags.png")
    scene = small_room(work)
    render = ["render", "--scene", scene, "--view", "0,0,60", "--size", "16x12", "--out", out_png]
    # -v: debug lines; -q: not even the info line "render: wrote ...". Before the command, right
    # after it, and at the end of its options.
    for flag, want, unwanted in (("-v", "panolight: debug:", None), ("-q", None, "panolight: info:"),
                                 ("--verbose", "panolight: debug:", None), ("--quiet", None, "panolight: info:")):
        for where, argv in (("before", [flag] + render), ("after", render[:1] + [flag] + render[1:]),
                            ("at the end", render + [flag])):
            rc, _, err = run(argv)
            good = rc == 0 and (want is None or want in err) and (unwanted is None or unwanted not in err)
            if flag in ("-q", "--quiet"):
                good = good and "panolight: debug:" not in err
            check(good, "%s %s the command: %s" % (flag, where, " ".join(argv[:2])), "exit %d, stderr:\n%s" % (rc, err))
    # The case: `panolight run -v ...` as well as `panolight -v run ...`.
    run_args = ["run", "--display", "headless", "--size", "32x24", "--input", "none", "--frames", "1",
                "--scene", scene]
    for argv in (["-v"] + run_args, run_args[:1] + ["-v"] + run_args[1:], run_args + ["-v"]):
        rc, _, err = run(argv)
        check(rc == 0 and "panolight: debug:" in err, "run with -v at %d" % argv.index("-v"), "exit %d:\n%s" % (rc, err))
    # --help before and after: the command's own help, exit 0, nothing on stderr.
    for name in registered_commands():
        for argv in (["--help", name], [name, "--help"], ["-v", name, "-h"]):
            rc, out, err = run(argv)
            check(rc == 0 and re.search(r"Usage: \S+ %s\b" % re.escape(name), out) is not None and not err,
                  "panolight %s: the %s help" % (" ".join(argv), name), "exit %d, stdout:\n%s\nstderr:\n%s" % (rc, out[:400], err))


def section_unknown(work):
    commands = registered_commands()
    check(len(commands) >= 6 and "run" in commands and "render" in commands, "--help lists the commands: %s" % commands)
    listing = "(commands: %s)" % ", ".join(commands)
    for argv in (["frobnicate"], ["frobnicate", "x.toml"], ["frobnicate", "--help"], ["--help", "frobnicate"],
                 ["-v", "frobnicate", "-q"], ["frobnicate", "run"]):
        rc, out, err = run(argv)
        want = "panolight: error: unknown command 'frobnicate' " + listing
        check(rc == 2 and lines(err) == [want] and out == "", "panolight %s: exit 2, unknown command" % " ".join(argv),
              "exit %d, stdout:\n%s\nstderr:\n%s" % (rc, out[:300], err))
    for argv in ([], ["-v"], ["-q", "--verbose"]):
        rc, out, err = run(argv)
        check(rc == 2 and len(lines(err)) == 1 and "no command given " + listing[:-1] in err and out == "",
              "panolight %s: exit 2, no command" % " ".join(argv), "exit %d, stdout:\n%s\nstderr:\n%s" % (rc, out[:300], err))
    # A bad option of a known command: still one line, naming the command.
    rc, out, err = run(["render", "--frobnicate"])
    check(rc == 2 and len(lines(err)) == 1 and err.startswith("panolight: error: render: "),
          "render --frobnicate: exit 2, one line naming render", "exit %d, stderr:\n%s" % (rc, err))
    # bench render --view: a bad view is refused before any display opens, in one line naming it.
    for bad in ("1,2", "0,0,0", "a,b,c"):
        rc, out, err = run(["bench", "render", "--view", bad])
        check(rc == 2 and len(lines(err)) == 1 and ("--view '%s'" % bad) in err,
              "bench render --view %s: exit 2, one line naming --view" % bad, "exit %d, stderr:\n%s" % (rc, err))


def contradiction_rows(work):
    """(line, a, b, names, controls): `line` contradicts itself through the tokens `a` and `b`; the
    error names both of `names`. `controls` (default: line without a, line without b) must not
    be called contradictions."""
    out = os.path.join(work, "never.png")
    r = ["render", "--view", "0,0,60", "--size", "8x8", "--out", out]
    rs = r + ["--scene", MISSING + ".toml"]
    ri = r + ["--image", MISSING + ".png", "--projection", "cylindrical"]
    lm = ["lightmap", "--scene", MISSING + ".toml", "--size", "8x8", "--out", out]
    qd = ["quads", "--scene", MISSING + ".toml"]
    rn = ["run", "--config", MISSING + ".toml"]
    rows = [
        (["-v"] + rn + ["-q"], ["-v"], ["-q"], ("--verbose", "--quiet"), None),
        (rn[:1] + ["--quiet"] + rn[1:] + ["--verbose"], ["--quiet"], ["--verbose"], ("--verbose", "--quiet"), None),
        (r + ["--scene", MISSING, "--image", MISSING], ["--scene", MISSING], ["--image", MISSING],
         ("--scene", "--image"), None),
        (rs + ["--projection", "cylindrical"], [], ["--projection", "cylindrical"], ("--scene", "--projection"), []),
        (rs + ["--top", "1"], [], ["--top", "1"], ("--scene", "--top"), []),
        (rs + ["--bottom", "-1"], [], ["--bottom", "-1"], ("--scene", "--bottom"), []),
        (r + ["--image", MISSING, "--projection", "equirectangular", "--top", "1"], ["--top", "1"], [],
         ("--top", "--projection equirectangular"), [r + ["--image", MISSING, "--projection", "cylindrical", "--top", "1"]]),
        (r + ["--image", MISSING, "--projection", "equirectangular", "--bottom", "-1"], ["--bottom", "-1"], [],
         ("--bottom", "--projection equirectangular"),
         [r + ["--image", MISSING, "--projection", "cylindrical", "--bottom", "-1"]]),
        (rs + ["--sun", "180,30", "--point", "1,1,1"], ["--sun", "180,30"], ["--point", "1,1,1"], ("--sun", "--point"), None),
        (rs + ["--sun", "180,30", "--no-light"], ["--sun", "180,30"], ["--no-light"], ("--sun", "--no-light"), None),
        (rs + ["--point", "1,1,1", "--no-light"], ["--point", "1,1,1"], ["--no-light"], ("--point", "--no-light"), None),
        (ri + ["--sun", "180,30"], ["--sun", "180,30"], [], ("--sun", "--image"), [rs + ["--sun", "180,30"]]),
        (ri + ["--point", "1,1,1"], ["--point", "1,1,1"], [], ("--point", "--image"), [rs + ["--point", "1,1,1"]]),
        (rs + ["--point", "1,1,1", "--sun-disc", "--method", "exact"], ["--point", "1,1,1"], [],
         ("--sun-disc", "--point"), None),
        (rs + ["--sun-disc"], [], [], ("--sun-disc", "--method quads"), [rs + ["--sun-disc", "--method", "exact"]]),
        (rs + ["--sun-disc", "--method", "paper"], [], [], ("--sun-disc", "--method paper"),
         [rs + ["--sun-disc", "--method", "exact"]]),
    ]
    rv = ["render", "--size", "8x8", "--scene", MISSING + ".toml", "--views", MISSING + ".txt"]
    rows += [
        (rv + ["--view", "0,0,60"], rv[-2:], ["--view", "0,0,60"], ("--views", "--view"), None),
        (rv + ["--out", out], rv[-2:], ["--out", out], ("--views", "--out"), None),
    ]
    shaping = (["--method", "exact"], ["--window-alpha", "soft"], ["--sun-disc"], ["--composite", "alpha"],
               ["--light-gain", "3"], ["--lightmap-size", "64x16"])
    for opt in shaping:
        ok = [rs + opt + ["--method", "exact"]] if opt == ["--sun-disc"] else [rs + opt]
        rows.append((rs + opt + ["--no-light"], opt, ["--no-light"], (opt[0], "--no-light"), ok))
        rows.append((ri + opt, opt, [], (opt[0], "--image"), ok))
    rows += [
        (lm + ["--method", "quads", "--sun", "180,30", "--point", "1,1,1"], ["--sun", "180,30"], ["--point", "1,1,1"],
         ("--sun", "--point"), None),
        (lm + ["--method", "exact", "--point", "1,1,1", "--sun-disc"], ["--point", "1,1,1"], ["--sun-disc"],
         ("--sun-disc", "--point"), None),
        (lm + ["--method", "quads", "--sun-disc"], [], [], ("--sun-disc", "--method quads"),
         [lm + ["--method", "exact", "--sun-disc"]]),
        (lm + ["--method", "paper", "--tess", "4"], [], [], ("--tess", "--method paper"),
         [lm + ["--method", "quads", "--tess", "4"]]),
        (lm + ["--method", "exact", "--tess", "4"], [], [], ("--tess", "--method exact"),
         [lm + ["--method", "quads", "--tess", "4"]]),
        (qd + ["--sun", "180,30", "--point", "1,1,1"], ["--sun", "180,30"], ["--point", "1,1,1"], ("--sun", "--point"), None),
        (qd + ["--tess", "4", "--max-error", "0.5"], ["--tess", "4"], ["--max-error", "0.5"], ("--max-error", "--tess 4"),
         [qd + ["--tess", "0", "--max-error", "0.5"]]),
        (qd + ["--method", "paper", "--tess", "4"], [], ["--tess", "4"], ("--tess", "--method paper"),
         [qd + ["--method", "quads", "--tess", "4"]]),
        (qd + ["--method", "exact", "--max-error", "0.5"], [], ["--max-error", "0.5"], ("--max-error", "--method exact"),
         [qd + ["--method", "quads", "--max-error", "0.5"]]),
        (rn + ["--display", "headless", "--fullscreen"], [], [], ("--fullscreen", "--display headless"),
         [rn + ["--display", "x11", "--fullscreen"], rn + ["--display", "auto", "--fullscreen"],
          rn + ["--display", "kms", "--fullscreen"]]),
        (rn + ["--display", "x11", "--headless-out", work], [], [], ("--headless-out", "--display x11"),
         [rn + ["--display", "headless", "--headless-out", work], rn + ["--display", "auto", "--headless-out", work]]),
        (rn + ["--display", "kms", "--headless-out", work], [], [], ("--headless-out", "--display kms"), []),
        (rn + ["--clock", "unpaced", "--headless-out", work], [], [], ("--headless-out", "--clock unpaced"),
         [rn + ["--clock", "real", "--headless-out", work], rn + ["--clock", "fixed:30", "--headless-out", work]]),
        (rn + ["--input", "none", "--stop-when-script-done"], [], [], ("--stop-when-script-done", "--input none"),
         [rn + ["--input", "mock:" + MISSING, "--stop-when-script-done"]]),
        (rn + ["--input", "keyboard", "--stop-when-script-done"], [], [], ("--stop-when-script-done", "--input keyboard"),
         []),
    ]
    return rows


def without(line, toks):
    if not toks:
        return None
    for i in range(len(line) - len(toks) + 1):
        if line[i:i + len(toks)] == toks:
            return line[:i] + line[i + len(toks):]
    raise AssertionError("%s not in %s" % (toks, line))


def section_contradictions(work):
    rows = contradiction_rows(work)
    # Each line is its own short process; run them four at a time (they exit before a display
    # opens, so they only wait for the loader), check them in order.
    jobs = []
    for line, a, b, names, controls in rows:
        if controls is None:
            controls = [c for c in (without(line, a), without(line, b)) if c is not None]
        jobs.append((line, names, controls))
    with concurrent.futures.ThreadPoolExecutor(4) as pool:
        results = [(pool.submit(run, line), [(c, pool.submit(run, c)) for c in controls])
                   for line, _, controls in jobs]
    pairs = set()
    for (line, (na, nb), _), (res, control_results) in zip(jobs, results):
        rc, out, err = res.result()
        got = lines(err)
        one = len(got) == 1 and got[0].startswith("panolight: error: ") and "contradict each other" in got[0]
        # Both named, as whole options ("--sun" must not match "--sun-disc").
        named = one and all(re.search(re.escape(n) + r"(?![\w-])", got[0]) for n in (na, nb))
        check(rc == 2 and named and out == "", "%s: %s x %s" % (line[0], na, nb),
              "exit %d, stderr:\n%s\nline: %s" % (rc, err, " ".join(line)))
        pairs.add(("panolight" if na == "--verbose" else line[0], na.split()[0], nb.split()[0]))
        for c, cres in control_results:
            rc, _, err = cres.result()
            check("contradict" not in err, "  control: %s" % " ".join(c[1:]), "exit %d, stderr:\n%s" % (rc, err))
    print("%d contradicting pairs checked" % len(pairs))
    # Every pair the program knows (its own list) has a row here, and every row is one it knows.
    p = subprocess.run([PANOLIGHT, "--help"], capture_output=True, text=True,
                       env=dict(os.environ, PANOLIGHT_LIST_CONTRADICTIONS="1"))
    known = {tuple(l.split()) for l in lines(p.stdout)}
    check(p.returncode == 0 and len(known) >= 30, "the program lists %d contradicting pairs" % len(known), p.stdout)
    check(known - pairs == set(), "every listed pair has a row here", "untested: %s" % sorted(known - pairs))
    check(pairs - known == set(), "every row is a listed pair", "not listed: %s" % sorted(pairs - known))


def section_view_clamp(work):
    asked = os.path.join(work, "asked.png")
    base = ["render", "--scene", small_room(work), "--size", "64x48", "--no-light"]
    rc, _, err = run(base + ["--view", "10,-35,80", "--out", asked])
    said = [l for l in lines(err) if "clamped" in l]
    m = re.fullmatch(r"panolight: info: render: --view clamped to the panorama's vertical extent: "
                     r"pitch -35 -> (-?[0-9]+\.[0-9]{2})", said[0]) if len(said) == 1 else None
    check(rc == 0 and m is not None, "render --view 10,-35,80 (cylindrical): one line with the pitch used", err)
    if not m:
        return
    used = float(m.group(1))
    check(-35 < used < 0, "the pitch used (%.2f) lies above the one asked" % used)
    # The pitch the line names (0.01 inside, for its rounding) is drawn as asked, with nothing
    # said, and gives the clamped picture; 5 degrees higher gives another (the comparison bites).
    for delta, alike in ((0.01, True), (5.0, False)):
        again = os.path.join(work, "pitch%+g.png" % delta)
        rc, _, err2 = run(base + ["--view", "10,%.2f,80" % (used + delta), "--out", again])
        check(rc == 0 and "clamped" not in err2, "--view 10,%.2f,80 is drawn as asked" % (used + delta), err2)
        p = subprocess.run([COMPARE_PNG, asked, again, "3"], capture_output=True, text=True)
        check((p.returncode == 0) == alike, "pitch %.2f %s the clamped view: %s" % (
            used + delta, "gives" if alike else "differs from", (p.stdout + p.stderr).strip()))
    # A view inside the extent: no line.
    rc, _, err3 = run(base + ["--view", "10,0,40", "--out", again])
    check(rc == 0 and "clamped" not in err3, "--view 10,0,40 needs no clamp and says nothing about one", err3)


def section_views(work):
    """render --views: one start draws every view of the list, each the same bytes as its own
    render; a bad line is refused with the file and line named."""
    base = ["render", "--scene", small_room(work), "--size", "64x48"]
    views = [("10,-5,70", "a.png"), ("200.5,-30,90", "b.png"), ("359,20,50", "c.png")]
    listing = os.path.join(work, "views.txt")
    with open(listing, "w") as f:
        f.write("# yaw,pitch,fov out\n\n" + "".join("%s %s\n" % (v, os.path.join(work, "batch_" + o)) for v, o in views))
    rc, _, err = run(base + ["--views", listing])
    check(rc == 0, "render --views with 3 views: exit 0", err)
    for v, o in views:
        rc, _, err = run(base + ["--view", v, "--out", os.path.join(work, "single_" + o)])
        same = rc == 0 and open(os.path.join(work, "batch_" + o), "rb").read() == \
            open(os.path.join(work, "single_" + o), "rb").read()
        check(same, "view %s: the batch's PNG is the single render's, byte for byte" % v, err)
    # Each broken line stops the batch before a display opens, naming FILE:LINE.
    for n, line in enumerate(("10,-5 x.png", "10,-5,70", "10,-5,70 x.png extra", "a,b,c x.png"), 1):
        bad = os.path.join(work, "bad%d.txt" % n)
        with open(bad, "w") as f:
            f.write("0,0,60 %s\n%s\n" % (os.path.join(work, "never.png"), line))
        rc, out, err = run(base + ["--views", bad])
        check(rc == 2 and lines(err) == ["panolight: error: %s:2: expected YAW,PITCH,FOV OUT.png, got '%s'" % (bad, line)]
              and not os.path.exists(os.path.join(work, "never.png")), "bad line '%s': exit 2, FILE:2 named" % line,
              "exit %d, stderr:\n%s" % (rc, err))
    rc, _, err = run(base + ["--views", os.path.join(work, "missing.txt")])
    check(rc == 2 and "missing.txt: cannot read the view list" in err, "a missing list: exit 2, named", err)


if __name__ == "__main__":
    PANOLIGHT, work, section = sys.argv[1], sys.argv[2], sys.argv[3]
    COMPARE_PNG = sys.argv[4] if len(sys.argv) > 4 else None
    os.makedirs(work, exist_ok=True)
    globals()["section_" + section](work)
    if failures:
        print("%d failure(s)" % len(failures))
        sys.exit(1)
