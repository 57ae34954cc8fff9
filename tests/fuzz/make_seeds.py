#!/usr/bin/env python3
# make_seeds.py: writes the committed seed corpora under tests/fuzz/corpus/<target>/ from the
# bundled content plus small hand-made inputs; images are tiny valid PNG/JPEG/EXR files made
# with ImageMagick and oiiotool. Run from anywhere: python3 tests/fuzz/make_seeds.py
import os, shutil, struct, subprocess, sys, tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
CORPUS = os.path.join(ROOT, "tests", "fuzz", "corpus")

def put(target, name, data):
    d = os.path.join(CORPUS, target)
    os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, name), "wb") as f:
        f.write(data if isinstance(data, bytes) else data.encode())

def hexb(s):
    return bytes(int(t, 16) for t in s.split())

# scene
for f in ("scene.toml", "scene_equirect.toml"):
    put("fuzz_scene", f, open(os.path.join(ROOT, "content", "brick_room", f), "rb").read())
put("fuzz_scene", "point_light.toml", """[panorama]
image = "x.jpg"
projection = "equirectangular"
[room]
min = [-3.0, -1.2, -2.5]
max = [1.5, 1.8, 4.0]
[[window]]
corners = [[-3.0, 0.0, 0.0], [-3.0, 0.0, 1.0], [-3.0, 1.0, 1.0]]
[[window]]
corners = [[0.0, 1.8, 0.0], [1.0, 1.8, 0.0], [1.0, 1.8, 1.0], [0.0, 1.8, 1.0]]
[light]
type = "point"
position = [0.5, 3.0, 1.0]
""")

# config
put("fuzz_config", "panolight.toml", open(os.path.join(ROOT, "content", "panolight.toml"), "rb").read())
put("fuzz_config", "gpio.toml", """scene = "room/scene.toml"
[display]
backend = "kms"
drm_mode = "1920x1080@60"
[input]
backend = "gpio"
[input.gpio]
chip = "gpiochip0"
a = 17
b = "GPIO27"
sw = 22
steps = 2
rest = "00"
debounce_us = 1000
reverse = true
[knob]
mode = "time_of_day"
azimuth_wrap = false
azimuth_min_deg = -90.0
azimuth_max_deg = 90.0
[location]
date = "today"
[log]
level = "debug"
trace = "/tmp/trace.jsonl"
""")
put("fuzz_config", "hid.toml", """[input]
backend = "hid"
[input.hid]
vid = 0x0b33
pid = 0x0020
per_detent = 2
[demo]
idle_timeout_s = 0.0
""")
put("fuzz_config", "spec.toml", 'scene = ""\n[input]\nspec = "mock:demo.txt"\nlong_press_ms = 500\n')

# mock scripts
put("fuzz_mock_script", "encoder.txt", """device encoder steps=4 rest=11 debounce_us=2000
0.50 turn 3
1.000 gpio B 0
1.0002 gpio B 1
1.0004 gpio B 0
1.010 gpio A 0
1.020 gpio B 1
1.030 gpio A 1
2.00 press
2.30 release
3.0 unplug
3.5 gpio A 0
4.0 plug
4.5 turn -2
5 press
""")
put("fuzz_mock_script", "radial.txt", """device hid radial
0.1 hid 01 00 0a 00 00 00 00 00 00
0.2 hid 01 01 00 00 00 00 00 00 00
0.3 hid 01 00 9c ff 00 00 00 00 00
1.0 unplug
1.5 plug
""")
put("fuzz_mock_script", "consumer.txt", "device hid consumer per_detent=1\n0.1 hid 02 01\n0.2 hid 02 00\n0.3 hid 02 04\n0.9 hid 02 00\n")
put("fuzz_mock_script", "shuttle.txt", "device hid shuttle\n0.1 hid 00 05 00 00 00\n0.2 hid 00 07 00 10 00\n0.3 hid 00 fe 00 00 00\n")
put("fuzz_mock_script", "descriptor.txt", "hid-descriptor 05 0C 09 01 A1 01 85 02 15 00 25 01 75 01 95 04\nhid-descriptor 09 E9 09 EA 09 E2 09 CD 81 02 95 04 81 03 C0\ndevice hid consumer\n0.5 hid 02 02\n0.6 hid 02 00\n")
put("fuzz_mock_script", "evdev.txt", """device evdev abs_x=0..255
0.1 evdev REL_DIAL 1
0.1 evdev SYN_REPORT
0.2 evdev ABS_X 10
0.2 evdev SYN_REPORT
0.3 evdev KEY_MUTE 1
0.3 evdev SYN_REPORT
1.5 evdev KEY_MUTE 0
1.5 evdev SYN_DROPPED
1.6 evdev SYN_REPORT
""")

# HID: [descriptor length][kind | per_detent << 2][descriptor][len report]...
RADIAL = hexb("05 01 09 0E A1 01 85 01 05 0D 09 21 A1 02 15 00 25 01 75 01 95 01 A1 00 05 09 09 01 81 02 05 0D "
              "09 33 81 02 95 06 81 03 A1 02 05 01 09 37 16 01 80 26 FF 7F 75 10 95 01 81 06 35 00 46 10 0E 15 "
              "00 26 10 0E 09 48 B1 02 45 00 C0 55 0E 65 11 46 00 00 26 00 00 09 30 81 42 09 31 46 00 00 26 00 "
              "00 81 42 05 0D 09 48 15 3A 25 3A 75 08 55 0F 35 3A 45 3A 81 03 55 00 65 00 35 00 45 00 05 0E 09 "
              "01 A1 02 15 00 26 FF 00 09 24 B1 42 09 24 91 42 15 01 25 07 09 20 B1 42 09 21 91 42 25 0A 09 28 "
              "B1 42 75 10 26 D0 07 09 25 B1 42 09 25 91 42 85 02 75 20 17 37 00 01 00 27 37 00 01 00 09 22 B1 "
              "02 09 11 A1 02 05 0A 95 03 09 03 09 04 09 05 75 08 15 00 25 FF B1 02 C0 05 0E 09 10 A1 02 05 0A "
              "95 01 15 03 25 03 36 03 10 46 03 10 09 03 B1 02 15 04 25 04 36 04 10 46 04 10 09 04 B1 02 15 05 "
              "25 05 36 04 10 46 04 10 09 05 B1 02 35 00 45 00 C0 C0 C0 C0 C0")
CONSUMER = hexb("05 0C 09 01 A1 01 85 02 15 00 25 01 75 01 95 04 09 E9 09 EA 09 E2 09 CD 81 02 95 04 81 03 C0")
SHUTTLE = hexb("05 0C 09 01 A1 01 05 01 09 38 15 F9 25 07 75 08 95 01 81 06 09 37 15 00 26 FF 00 81 06 "
               "95 01 81 03 05 09 19 01 29 0D 15 00 25 01 75 01 95 0D 81 02 95 03 81 03 C0")
def hid_seed(desc, kind, reports, per_detent=0):
    desc = desc[:255]
    out = bytes([len(desc), kind | per_detent << 2]) + desc
    for r in reports:
        out += bytes([len(r)]) + r
    return out
put("fuzz_hid", "radial_head.bin", hid_seed(RADIAL, 1, [hexb("01 00 0a 00 00 00 00 00 00"), hexb("01 01 9c ff 00 00 00 00 00")]))
put("fuzz_hid", "consumer.bin", hid_seed(CONSUMER, 2, [hexb("02 01"), hexb("02 00"), hexb("02 04"), hexb("03 00")]))
put("fuzz_hid", "shuttle.bin", hid_seed(SHUTTLE, 3, [hexb("00 05 00 00 00"), hexb("00 07 00 10 00"), hexb("fe 00")]))
put("fuzz_hid", "auto_consumer.bin", hid_seed(CONSUMER, 0, [hexb("02 03")], per_detent=1))

# quadrature: [config][debounce] then (line | level << 2 | dt_hi << 3, dt_lo) pairs
def edges(pairs):
    return bytes(b for (line, level, dt) in pairs for b in (line | level << 2 | (dt >> 8) << 3, dt & 0xff))
cw = [(0, 0, 100), (1, 0, 100), (0, 1, 100), (1, 1, 100)]     # from rest 11: A falls first = ... one cycle
ccw = [(1, 0, 100), (0, 0, 100), (1, 1, 100), (0, 1, 100)]
bounce = [(1, 0, 5), (1, 1, 5), (1, 0, 5), (0, 0, 50), (0, 1, 2), (0, 0, 2), (1, 1, 50), (0, 1, 50)]
button = [(2, 0, 10), (2, 1, 1), (2, 0, 1), (3, 0, 2000), (2, 1, 4000), (3, 0, 4000)]
put("fuzz_quadrature", "cw_steps4.bin", bytes([0x20, 20]) + edges(cw * 3))
put("fuzz_quadrature", "ccw_steps2_rest00.bin", bytes([0x21 | 0x04, 10]) + edges(ccw * 2))
put("fuzz_quadrature", "bounce_reverse.bin", bytes([0x28, 50]) + edges(bounce + cw))
put("fuzz_quadrature", "button.bin", bytes([0x30, 50]) + edges(button + cw + button))
put("fuzz_quadrature", "quarter.bin", bytes([0x22, 0]) + edges(cw + ccw + [(0, 0, 1), (1, 0, 0)]))

# images: tiny valid files
with tempfile.TemporaryDirectory() as tmp:
    def run(*cmd):
        subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    made = []
    run("convert", "-size", "8x4", "gradient:red-blue", os.path.join(tmp, "rgb.png")); made.append("rgb.png")
    run("convert", "-size", "5x3", "xc:gray50", "-depth", "16", os.path.join(tmp, "gray16.png")); made.append("gray16.png")
    run("convert", "-size", "4x4", "xc:#80808080", "-define", "png:color-type=6", os.path.join(tmp, "rgba.png")); made.append("rgba.png")
    run("convert", "-size", "8x8", "gradient:white-black", "-quality", "60", os.path.join(tmp, "small.jpg")); made.append("small.jpg")
    run("convert", "-size", "8x8", "gradient:white-black", "-interlace", "JPEG", os.path.join(tmp, "progressive.jpg")); made.append("progressive.jpg")
    run("oiiotool", "--pattern", "fill:top=0.1,0.2,0.3:bottom=2,1,0.5", "4x4", "3", "-d", "half",
        "--compression", "none", "-o", os.path.join(tmp, "half_none.exr")); made.append("half_none.exr")
    run("oiiotool", "--pattern", "checker", "4x4", "3", "-d", "float", "--compression", "zip",
        "-o", os.path.join(tmp, "float_zip.exr")); made.append("float_zip.exr")
    run("oiiotool", "--pattern", "constant:color=0.5,0.25,1", "4x2", "3", "-d", "half", "--compression", "piz",
        "-o", os.path.join(tmp, "half_piz.exr")); made.append("half_piz.exr")
    for name in made:
        put("fuzz_image", name, open(os.path.join(tmp, name), "rb").read())
print("seeds written under", CORPUS)
