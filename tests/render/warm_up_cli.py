#!/usr/bin/env python3
"""warm_up_cli.py: the shader warm-up compiles every program and shader variant a later frame needs.

Usage: warm_up_cli.py PROBE CONTENT_DIR WORK

Mesa writes one file into its shader cache for each program it links and each shader variant it
compiles (llvmpipe: lp_disk_cache_insert_shader for fragment variants, the draw module's for
vertex ones); with an empty MESA_SHADER_CACHE_DIR nothing is read from it, so the files after a run
name everything that run compiled. warm_up_probe (warm_up_probe.cpp) draws the first frame and,
with `exercise`, a few hundred more that use every combination of program, filter, light map and
caps. For each bundled scene, with the warm-up after the first frame (where the player does it):
  - the exercise's run ends with exactly the files of the run that stopped after the warm-up:
    nothing compiled after it (the test);
  - without the warm-up the exercise's frames do add files (the control: the check can fail);
  - the warm-up left the first frame's picture (drawn again after it) and the light map as they
    were, to the bit;
  - the exercise used what it should (trilinear and bilinear cells, lit and unlit, the caps of the
    equirectangular scene, the light map's texture with each side a power of two and not).
The process's own form (GLES 3, MESA_GLES_VERSION_OVERRIDE=2.0, PANOLIGHT_GL_DISABLE) comes from
the environment CTest gives it. Deterministic: the same run writes the same file names.

Not asserted, measured (docs/hwsim.md, Known issues): a warm-up before any frame leaves one
light-map variant to a later redraw, and after a first frame whose sun lights nothing three are
left to the first lit frame; the keys of those variants depend on some earlier GL state that the
warm-up's own draws do not reproduce (not found); with the `exact` method on the cylindrical room
one is left. The first frame here is the scene's own sun, which shines in, and the method is the
default `quads`, as in the player's default start.
"""
import os
import re
import shutil
import subprocess
import sys

probe, content, work = sys.argv[1:4]
SIZE = "160x120"
SHAPES = {"pot,pot", "pot,npot", "npot,pot", "npot,npot"}
failures = []


def run(scene, warm, part):
    tag = f"{os.path.splitext(scene)[0]}-{warm}-{part}"
    cache = os.path.join(work, tag)
    shutil.rmtree(cache, ignore_errors=True)
    os.makedirs(cache)
    env = dict(os.environ, MESA_SHADER_CACHE_DIR=cache)
    env.pop("MESA_SHADER_CACHE_DISABLE", None)
    p = subprocess.run([probe, os.path.join(content, scene), SIZE, warm, part], env=env, capture_output=True,
                       text=True, timeout=300)
    if p.returncode != 0:
        sys.exit(f"FAIL: {tag}: warm_up_probe exited {p.returncode}: {p.stderr.strip()}")
    files = set()
    for root, _, names in os.walk(cache):
        for n in names:
            files.add(os.path.relpath(os.path.join(root, n), cache))
    if not files:
        sys.exit(f"FAIL: {tag}: Mesa wrote no shader cache file into {cache} (cache disabled?)")
    line = p.stdout.strip().splitlines()[-1]
    print(f"{tag}: {len(files)} cache files; {line}")
    return files, line


def usage(line):
    counts = {k: int(v) for k, v in re.findall(r"(trilinear|bilinear|lit|unlit|caps) (\d+)", line)}
    shapes = set(line.split("light-map shapes")[1].split()) if "light-map shapes" in line else set()
    sampling = re.search(r"sampling (\w+)", line).group(1)
    return counts, shapes, sampling


for scene in ("scene.toml", "scene_equirect.toml"):
    for warm in ("after",):
        first, _ = run(scene, warm, "first")
        after, line = run(scene, warm, "exercise")
        new = after - first
        if new:
            failures.append(f"{scene}, warm-up {warm} the first frame: the frames after it compiled {len(new)} more "
                            f"(cache files {sorted(new)[:4]}...)")
        if "unchanged yes" not in line:
            failures.append(f"{scene}: the warm-up changed the picture or the light map ({line})")
        counts, shapes, sampling = usage(line)
        want = ["lit", "unlit", "bilinear"] + (["trilinear"] if sampling != "bilinear" else [])
        want += ["caps"] if "equirect" in scene else []
        for k in want:
            if counts.get(k, 0) == 0:
                failures.append(f"{scene}: the exercise drew no frame with {k} (it cannot show those compile)")
        if shapes != SHAPES:
            failures.append(f"{scene}: the exercise's light map took only the shapes {sorted(shapes)}")
    # The control: the same frames without the warm-up compile something after the first frame.
    first, _ = run(scene, "none", "first")
    after, _ = run(scene, "none", "exercise")
    if not after - first:
        failures.append(f"{scene}: without the warm-up the exercise compiled nothing after the first frame either: "
                        "this test cannot see a missing warm-up")
    else:
        print(f"{scene}: without the warm-up the exercise's frames compiled {len(after - first)} "
              f"(cache files after the first frame)")

if failures:
    for f in failures:
        print("FAIL:", f)
    sys.exit(1)
print("warm_up_cli: PASS")
