#!/usr/bin/env python3
"""Writes the 128x128 8-bit grey PNGs that sem2mesh must not trust (tests/cli/sem2mesh.cases):
sem_noise.png (uniform noise, seed 22), sem_ramp.png (grey rising left to right),
sem_checker.png (16 px checkerboard, greys 60 and 190), sem_upside_down.png (sem_good.png turned
upside down: the bond coat at the top). Standard library only.
Usage: scripts/make_sem_untrusted_inputs.py tests/cli/inputs"""
import random
import struct
import sys
import zlib
from pathlib import Path


def write_png(path, rows):
    h, w = len(rows), len(rows[0])
    raw = b"".join(b"\x00" + bytes(r) for r in rows)

    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)

    png = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 0, 0, 0, 0))
    png += chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b"")
    Path(path).write_bytes(png)


def read_grey_png(path):
    """Rows of an 8-bit grey, non-interlaced PNG (filters 0-4)."""
    data = Path(path).read_bytes()
    pos, idat, w, h = 8, b"", 0, 0
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        if kind == b"IHDR":
            w, h, depth, colour = struct.unpack(">IIBB", body[:10])
            assert depth == 8 and colour == 0, "expected an 8-bit grey PNG"
        elif kind == b"IDAT":
            idat += body
        pos += 12 + n
    raw, rows, prev = zlib.decompress(idat), [], [0] * w
    for y in range(h):
        f, line = raw[y * (w + 1)], list(raw[y * (w + 1) + 1:(y + 1) * (w + 1)])
        for x in range(w):
            a = line[x - 1] if x else 0
            b, c = prev[x], prev[x - 1] if x else 0
            if f == 1: line[x] = (line[x] + a) & 255
            elif f == 2: line[x] = (line[x] + b) & 255
            elif f == 3: line[x] = (line[x] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[x] = (line[x] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(line)
        prev = line
    return rows


def main():
    out = Path(sys.argv[1] if len(sys.argv) > 1 else ".")
    n = 128
    rng = random.Random(22)
    write_png(out / "sem_noise.png", [[rng.randrange(256) for _ in range(n)] for _ in range(n)])
    write_png(out / "sem_ramp.png", [[(x * 255) // (n - 1) for x in range(n)] for _ in range(n)])
    write_png(out / "sem_upside_down.png", read_grey_png(out / "sem_good.png")[::-1])
    write_png(out / "sem_checker.png", [[190 if ((x // 16) + (y // 16)) % 2 else 60 for x in range(n)] for y in range(n)])


if __name__ == "__main__":
    main()
