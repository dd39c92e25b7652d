#!/usr/bin/env python3
"""Writes the small hand-made seeds of the fuzz corpora (tests/fuzz/seeds/<target>/) for what tests/data has
only in large files or not at all: PCD binary and binary_compressed, PLY and STL in every encoding, 16- and
8-bit PGM and PNG, ray tables, calibration and pose files. .ci/fuzz adds the tests/data files it lists.
Run from this folder: python3 make_seeds.py"""
import os
import struct
import zlib

OUT = "seeds"


def put(target, name, data):
    os.makedirs(os.path.join(OUT, target), exist_ok=True)
    with open(os.path.join(OUT, target, name), "wb") as f:
        f.write(data if isinstance(data, bytes) else data.encode())


def pcd_head(fields, size, typ, count, points, data, width=None, height=1):
    return ("# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS %s\nSIZE %s\nTYPE %s\nCOUNT %s\n"
            "WIDTH %d\nHEIGHT %d\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS %d\nDATA %s\n" %
            (fields, size, typ, count, width if width is not None else points, height, points, data)).encode()


def lzf_literal(raw):
    out = b""
    for i in range(0, len(raw), 32):
        chunk = raw[i:i + 32]
        out += bytes([len(chunk) - 1]) + chunk
    return out


pts = [(0.0, 0.0, 0.0), (1.0, 0.5, -0.25), (0.125, 2.0, 3.0)]
put("pcd", "ascii.pcd", pcd_head("x y z", "4 4 4", "F F F", "1 1 1", 3, "ascii") +
    b"".join(b"%g %g %g\n" % p for p in pts))
put("pcd", "binary_rgb.pcd", pcd_head("x y z rgb", "4 4 4 4", "F F F U", "1 1 1 1", 3, "binary") +
    b"".join(struct.pack("<fffI", *p, 0xff8040) for p in pts))
cols = struct.pack("<3f", *[p[0] for p in pts]) + struct.pack("<3f", *[p[1] for p in pts]) + \
    struct.pack("<3f", *[p[2] for p in pts])
comp = lzf_literal(cols)
put("pcd", "compressed.pcd", pcd_head("x y z", "4 4 4", "F F F", "1 1 1", 3, "binary_compressed") +
    struct.pack("<II", len(comp), len(cols)) + comp)
put("pcd", "organized_nan.pcd", pcd_head("x y z normal_x normal_y normal_z", "4 4 4 4 4 4", "F F F F F F",
                                         "1 1 1 1 1 1", 4, "ascii", width=2, height=2) +
    b"nan nan nan 0 0 1\n1 2 3 0 0 1\nnan nan nan 0 0 1\n4 5 6 0 1 0\n")

verts = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)]
faces = [(0, 1, 2), (0, 1, 3), (0, 2, 3), (1, 2, 3)]
ply = "ply\nformat %s 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n" \
      "element face 4\nproperty list uchar int vertex_indices\nend_header\n"
put("ply", "ascii.ply", ply % "ascii" + "".join("%g %g %g\n" % v for v in verts) +
    "".join("3 %d %d %d\n" % f for f in faces))
for name, endian in (("binary_little_endian", "<"), ("binary_big_endian", ">")):
    body = b"".join(struct.pack(endian + "3f", *v) for v in verts) + \
        b"".join(struct.pack(endian + "B3i", 3, *f) for f in faces)
    put("ply", name + ".ply", (ply % name).encode() + body)

put("stl", "ascii.stl", "solid t\n" + "".join(
    "facet normal 0 0 1\nouter loop\n" + "".join("vertex %g %g %g\n" % verts[i] for i in f) +
    "endloop\nendfacet\n" for f in faces) + "endsolid t\n")
put("stl", "binary.stl", b"\0" * 80 + struct.pack("<I", len(faces)) + b"".join(
    struct.pack("<3f", 0, 0, 1) + b"".join(struct.pack("<3f", *verts[i]) for i in f) + b"\0\0" for f in faces))

put("obj", "groups.obj", "o a\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nvn 0 0 1\nvt 0 0\n"
    "f 1/1/1 2/1/1 3/1/1\ng b\nf -1 -2 -3 -4\nf 1//1 2//1 4//1\n")

W, H = 4, 3
put("pgm", "sixteen.pgm", b"P5\n# depth\n%d %d\n65535\n" % (W, H) + b"".join(struct.pack(">H", 1000 + i)
                                                                              for i in range(W * H)))
put("pgm", "eight.pgm", b"P5\n%d %d\n255\n" % (W, H) + bytes(range(W * H)))


def png(depth, rows):
    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xffffffff)
    raw = b"".join(b"\0" + r for r in rows)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", W, H, depth, 0, 0, 0, 0)) +
            chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b""))


put("png", "sixteen.png", png(16, [b"".join(struct.pack(">H", 500 * (r + 1) + c) for c in range(W)) for r in range(H)]))
put("png", "eight.png", png(8, [bytes(range(r * W, r * W + W)) for r in range(H)]))

rays = b"".join(struct.pack("<3f", 0, 0, 1) for _ in range(W * H))
put("lut", "unit_rays.bin", bytes([W - 1]) + rays)
put("lut", "zero_ray.bin", bytes([W - 1]) + struct.pack("<3f", 0, 0, 0) + rays[12:])
uv = b"".join(struct.pack("<2f", (c - 1.5) / 4, (r - 1) / 4) for r in range(H) for c in range(W))
ident = struct.pack("<16f", 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1)
put("hl2ss_calibration", "calibration.bin", uv + struct.pack("<f", 1000.0) + ident)

m = ",".join(["1", "0", "0", "0.5", "0", "1", "0", "0", "0", "0", "1", "0", "0", "0", "0", "1"])
put("pose_files", "extrinsics.txt", m + "\n")
put("pose_files", "rig2world.txt", "1000,%s\n1001,%s\n" % (m, m))
put("pose_files", "trajectory.log", "0 0 1\n1 0 0 0\n0 1 0 0\n0 0 1 0\n0 0 0 1\n1 1 2\n0 -1 0 1\n1 0 0 0\n0 0 1 0\n0 0 0 1\n")
put("pose_files", "groundtruth.txt", "# timestamp tx ty tz qx qy qz qw\n1.0 0 0 0 0 0 0 1\n1.5 1 2 3 0 0 0.7071068 0.7071068\n")
put("tum_list", "depth.txt", "# timestamp filename\n1.5 depth/1.5.png\n")
put("seed", "matrix.yaml", "pose:\n  matrix: [[1, 0, 0, 0.5], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]\n")
put("seed", "quaternion.json", '{"position": {"x": 1, "y": 2, "z": 0}, "orientation": {"x": 0, "y": 0, "z": 0, "w": 1}}\n')


# hl2ss_stream: the first byte picks the message. A long-throw payload: a 320x288 8-bit RGBA PNG (its bytes the
# depth and brightness words) and 8 bytes of sensor ticks; a calibration reply cut short (the whole one is 1.4 MB,
# past the fuzzer's max_len); a mesh header of one triangle: SNORM16 positions, 32-bit indices, SNORM8 normals.
def chunk(kind, data):
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xffffffff)


def rgba_png(w, h, rows):
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 6, 0, 0, 0)) +
            chunk(b"IDAT", zlib.compress(b"".join(b"\0" + r for r in rows))) + chunk(b"IEND", b""))


words = [struct.pack("<H", 1000 + (r % 7)) * 2 for r in range(288)]
put("hl2ss_stream", "payload.bin", b"\0" + rgba_png(320, 288, [w * 320 for w in words]) + struct.pack("<Q", 77))
put("hl2ss_stream", "calibration.bin", b"\1" + struct.pack("<64f", *([0.1] * 64)))
vertices = b"".join(struct.pack("<4h", x, y, z, 32767) for x, y, z in [(0, 0, 0), (32767, 0, 0), (0, 32767, 0)])
indices = struct.pack("<3I", 0, 1, 2)
normals = struct.pack("<12b", *([0, 0, 127, 0] * 3))
identity = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]
header = (struct.pack("<5I", 0, 0, len(vertices), len(indices), len(normals)) + struct.pack("<3f", 2, 2, 2) +
          struct.pack("<16f", *identity) + struct.pack("<10f", 0, 0, 0, 1, 1, 1, 0, 0, 0, 1))
put("hl2ss_stream", "mesh.bin", b"\2" + header + vertices + indices + normals)
