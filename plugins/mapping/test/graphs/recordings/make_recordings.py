#!/usr/bin/env python3
"""Writes the tiny StreamRecorder recordings of the bad-input fixtures (8x6 pixels, two frames each).

good_frames: what a valid recording holds; eight_bit: frame 1001 is an 8-bit PGM (maxval 255);
nan_ray: the ray of pixel (3, 2) is NaN; long_ray: the ray of pixel (5, 1) has length 2.
Run from this folder: python3 make_recordings.py
"""
import math
import os
import struct

W, H = 8, 6
IDENT = ",".join(str(v) for v in [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1])


def rays():
    out = []
    for v in range(H):
        for u in range(W):
            x, y, z = (u - 3.5) / 6.0, (v - 2.5) / 6.0, 1.0
            n = math.sqrt(x * x + y * y + z * z)
            out.append([x / n, y / n, z / n])
    return out


def pgm(maxval):
    body = bytes()
    for i in range(W * H):
        body += struct.pack(">H", 1500 + i) if maxval > 255 else bytes([100 + i])
    return b"P5\n%d %d\n%d\n" % (W, H, maxval) + body


def recording(name, lut, frame_maxval):
    d = os.path.join(name, "Depth Long Throw")
    os.makedirs(d, exist_ok=True)
    with open(name + "/Depth Long Throw_lut.bin", "wb") as f:
        for r in lut:
            f.write(struct.pack("<3f", *r))
    with open(name + "/Depth Long Throw_extrinsics.txt", "w") as f:
        f.write(IDENT + "\n")
    with open(name + "/Depth Long Throw_rig2world.txt", "w") as f:
        for t in (1000, 1001):
            f.write("%d,%s\n" % (t, IDENT))
    for t, maxval in zip((1000, 1001), frame_maxval):
        with open(os.path.join(d, "%d.pgm" % t), "wb") as f:
            f.write(pgm(maxval))


recording("good_frames", rays(), (65535, 65535))
recording("eight_bit", rays(), (65535, 255))
lut = rays()
lut[2 * W + 3] = [float("nan"), 0.0, 1.0]
recording("nan_ray", lut, (65535, 65535))
lut = rays()
lut[1 * W + 5] = [0.0, 0.0, 2.0]
recording("long_ray", lut, (65535, 65535))
