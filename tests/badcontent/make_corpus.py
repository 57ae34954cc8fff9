#!/usr/bin/env python3
# make_corpus.py: writes the binary files of the bad-content corpus into tests/badcontent/files/
# (the text files there are written by hand). Deterministic: the committed outputs are what this
# writes. Needs ImageMagick (convert) and oiiotool for the valid images it then damages.
import os, struct, subprocess, tempfile, zlib

HERE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "files")

def chunk(kind, data):
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xffffffff)

def png(width, height, idat=b""):
    ihdr = struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)  # 8-bit RGB
    return b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ihdr) + chunk(b"IDAT", idat) + chunk(b"IEND", b"")

def write(name, data):
    with open(os.path.join(HERE, name), "wb") as f:
        f.write(data)

def main():
    os.makedirs(HERE, exist_ok=True)
    # A valid 8x4 RGB panorama that the bad scenes point at (so only the scene is wrong).
    rows = b"".join(b"\x00" + bytes([x * 30, 80, 255 - x * 30]) * 8 for x in range(4))
    write("tiny.png", png(8, 4, zlib.compress(rows, 9)))
    # A PNG whose header declares 100000 x 100000 pixels (correct CRCs, no pixel data to speak of).
    write("huge_100000.png", png(100000, 100000, zlib.compress(b"\x00" * 64)))
    write("empty.png", b"")
    write("not_an_image.png", b"this is a text file with a .png name\n")
    with tempfile.TemporaryDirectory() as tmp:
        def made(name, *cmd):
            path = os.path.join(tmp, name)
            subprocess.run(list(cmd) + [path], check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
            return open(path, "rb").read()
        jpg = made("a.jpg", "convert", "-size", "64x32", "plasma:fractal", "-seed", "1", "-quality", "90")
        write("truncated.jpg", jpg[: len(jpg) // 3])
        big = made("b.png", "convert", "-size", "64x32", "gradient:red-blue", "-define", "png:compression-level=0")
        write("truncated.png", big[: len(big) // 2])
        exr = made("c.exr", "oiiotool", "--pattern", "checker", "32x16", "3", "-d", "half", "--compression", "zip", "-o")
        write("truncated.exr", exr[: len(exr) // 2])

if __name__ == "__main__":
    main()
