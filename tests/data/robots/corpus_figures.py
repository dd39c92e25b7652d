#!/usr/bin/env python3
"""Link, shape, triangle and surface-area figures of the corpus robots, computed without cellmap.

Usage: python3 tests/data/robots/corpus_figures.py [ROBOT_DIR ...]   (from the repository root)

The URDF is read with xml.etree; binary and ASCII STL and OBJ are read here (an OBJ polygon counts as a fan of
n-2 triangles); COLLADA is converted to binary STL by Debian's `assimp export` (assimp-utils) and read back.
Primitive areas: box 2(xy+yz+zx), cylinder 2 pi r l + 2 pi r^2, sphere 4 pi r^2. Mesh `scale` is applied.
The robot model test (plugins/robot/test/corpus_test.cpp) holds the figures this prints.
"""
import math
import os
import struct
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET

HERE = os.path.dirname(os.path.abspath(__file__))

# robot folder -> (URDF path, {package: folder}) relative to the robot folder
ROBOTS = {
    "kuka-kr5-dart": ("kr5_sixx_r650.urdf", {}),
    "kuka-iiwa-bullet": ("model.urdf", {}),
    "kuka-lwr-bullet": ("kuka.urdf", {}),
    "xarm6-pybullet": ("xarm6_robot.urdf", {"xarm_description": "xarm_description"}),
    "abb-irb2400": ("abb_irb2400_support/urdf/irb2400.urdf", {"abb_irb2400_support": "abb_irb2400_support"}),
    "kuka-kr16-2": ("kuka_kr16_support/urdf/kr16_2.urdf", {"kuka_kr16_support": "kuka_kr16_support"}),
    "motoman-mh5": ("motoman_mh5_support/urdf/mh5.urdf", {"motoman_mh5_support": "motoman_mh5_support"}),
    "fanuc-lrmate200ic": ("fanuc_lrmate200ic_support/urdf/lrmate200ic.urdf",
                          {"fanuc_lrmate200ic_support": "fanuc_lrmate200ic_support"}),
}


def tri_area(a, b, c):
    u = [b[i] - a[i] for i in range(3)]
    v = [c[i] - a[i] for i in range(3)]
    x = (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0])
    return 0.5 * math.sqrt(x[0] ** 2 + x[1] ** 2 + x[2] ** 2)


def stl_triangles(path):
    data = open(path, "rb").read()
    if len(data) >= 84:
        n = struct.unpack_from("<I", data, 80)[0]
        if 84 + 50 * n == len(data):
            return [[struct.unpack_from("<3f", data, 84 + 50 * i + 12 + 12 * k) for k in range(3)] for i in range(n)]
    tris, cur = [], []
    for line in data.decode("ascii", "replace").splitlines():
        w = line.split()
        if w[:1] == ["vertex"]:
            cur.append(tuple(float(t) for t in w[1:4]))
            if len(cur) == 3:
                tris.append(cur)
                cur = []
    return tris


def obj_triangles(path):
    verts, tris = [], []
    for line in open(path, encoding="ascii", errors="replace"):
        w = line.split()
        if not w:
            continue
        if w[0] == "v":
            verts.append(tuple(float(t) for t in w[1:4]))
        elif w[0] == "f":
            idx = [int(t.split("/")[0]) for t in w[1:]]
            idx = [i - 1 if i > 0 else len(verts) + i for i in idx]
            for k in range(1, len(idx) - 1):
                tris.append([verts[idx[0]], verts[idx[k]], verts[idx[k + 1]]])
    return tris


def dae_triangles(path):
    with tempfile.TemporaryDirectory() as d:
        out = os.path.join(d, "m.stl")
        subprocess.run(["assimp", "export", path, out, "-fstlb"], check=True, capture_output=True)
        return stl_triangles(out)


def mesh_figures(path, scale):
    ext = path.lower().rsplit(".", 1)[-1]
    tris = {"stl": stl_triangles, "obj": obj_triangles, "dae": dae_triangles}[ext](path)
    area = sum(tri_area(*[[p[i] * scale[i] for i in range(3)] for p in t]) for t in tris)
    return len(tris), area


def resolve(uri, urdf_dir, packages, robot_dir):
    if uri.startswith("package://"):
        pkg, rest = uri[len("package://"):].split("/", 1)
        return os.path.join(robot_dir, packages[pkg], rest)
    return os.path.join(urdf_dir, uri)


def figures(name):
    urdf, packages = ROBOTS[name]
    robot_dir = os.path.join(HERE, name)
    path = os.path.join(robot_dir, urdf)
    root = ET.parse(path).getroot()
    links = root.findall("link")
    out = {"links": len(links), "movable_joints": sum(j.get("type") != "fixed" for j in root.findall("joint"))}
    for kind in ("collision", "visual"):
        shapes = triangles = 0
        area = 0.0
        for link in links:
            for g in link.findall(kind):
                geo = g.find("geometry")
                if geo is None or len(geo) == 0:
                    continue
                shapes += 1
                e = geo[0]
                if e.tag == "mesh":
                    scale = [float(s) for s in e.get("scale", "1 1 1").split()]
                    n, a = mesh_figures(resolve(e.get("filename"), os.path.dirname(path), packages, robot_dir), scale)
                    triangles += n
                    area += a
                elif e.tag == "box":
                    x, y, z = (float(s) for s in e.get("size").split())
                    area += 2 * (x * y + y * z + z * x)
                elif e.tag == "cylinder":
                    r, l = float(e.get("radius")), float(e.get("length"))
                    area += 2 * math.pi * r * l + 2 * math.pi * r * r
                elif e.tag == "sphere":
                    area += 4 * math.pi * float(e.get("radius")) ** 2
        out[kind] = (shapes, triangles, area)
    return out


if __name__ == "__main__":
    for name in sys.argv[1:] or ROBOTS:
        f = figures(name)
        print(f"{name}: links {f['links']}, movable joints {f['movable_joints']}")
        for kind in ("collision", "visual"):
            s, t, a = f[kind]
            print(f"  {kind}: shapes {s}, triangles {t}, area {a:.6f} m2")
