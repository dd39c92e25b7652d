#!/usr/bin/env python3
"""Writes the tiny StreamRecorder recordings of the bad-input fixtures (8x6 pixels, two frames each).

good_frames: what a valid recording holds; eight_bit: frame 1001 is an 8-bit PGM (maxval 255);
nan_ray: the ray of pixel (3, 2) is NaN; long_ray: the ray of pixel (5, 1) has length 2.

And the same 8x6 frames as hl2ss folders (calibration/, frames/ as 16-bit PNGs, poses.txt) and as a Redwood depth
folder (depth/, trajectory.log), for issue 28's hostile inputs: hl2ss_good as it should be; hl2ss_nan_uv2xy, every
uv2xy entry NaN; hl2ss_scale_one, scale.bin 1 (metres) instead of 1000 (millimetres); hl2ss_huge_png and
folder_huge_png, frame 1001's header claiming 30000 x 30000 pixels over a few bytes (a frame of the wrong size
must be refused before it is decoded); folder_huge_first, the first frame's header claiming 100000 x 100000.
Run from this folder: python3 make_recordings.py
"""
import math
import os
import struct
import zlib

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


def png_chunk(kind, data):
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)


def png16(w, h, samples, claim=None):
    """A 16-bit greyscale PNG of w x h samples; `claim` = (W, H) forges the header's size over those bytes."""
    rows = b"".join(b"\0" + b"".join(struct.pack(">H", samples[v * w + u]) for u in range(w)) for v in range(h))
    cw, ch = claim or (w, h)
    return (b"\x89PNG\r\n\x1a\n" + png_chunk(b"IHDR", struct.pack(">IIBBBBB", cw, ch, 16, 0, 0, 0, 0)) +
            png_chunk(b"IDAT", zlib.compress(rows)) + png_chunk(b"IEND", b""))


def put(path, data):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "wb") as f:
        f.write(data if isinstance(data, bytes) else data.encode())


DEPTH = [1500 + i for i in range(W * H)]  # 1.5 m and a little more: inside the fuser's 1-3.3 m


def hl2ss(name, uv2xy_value=None, scale=1000.0, claim=None):
    xy = b""
    for v in range(H):
        for u in range(W):
            x, y = ((u - 3.5) / 6.0, (v - 2.5) / 6.0) if uv2xy_value is None else (uv2xy_value, uv2xy_value)
            xy += struct.pack("<2f", x, y)
    put(name + "/calibration/uv2xy.bin", xy)
    put(name + "/calibration/scale.bin", struct.pack("<f", scale))
    put(name + "/calibration/extrinsics.bin", struct.pack("<16f", *[1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]))
    put(name + "/poses.txt", "".join("%d %s\n" % (t, IDENT.replace(",", " ")) for t in (1000, 1001)))
    for t in (1000, 1001):
        put("%s/frames/%d.png" % (name, t), png16(W, H, DEPTH, claim if t == 1001 else None))


def depth_folder(name, claims):
    log = ""
    for i, claim in enumerate(claims):
        put("%s/depth/%05d.png" % (name, i), png16(W, H, DEPTH, claim))
        log += "%d %d %d\n1 0 0 0\n0 1 0 0\n0 0 1 0\n0 0 0 1\n" % (i, i, len(claims))
    put(name + "/trajectory.log", log)


hl2ss("hl2ss_good")
hl2ss("hl2ss_nan_uv2xy", uv2xy_value=float("nan"))
hl2ss("hl2ss_scale_one", scale=1.0)
hl2ss("hl2ss_huge_png", claim=(30000, 30000))
depth_folder("folder_huge_png", [None, (30000, 30000)])
depth_folder("folder_huge_first", [(100000, 100000), None])
