#!/usr/bin/env python3
"""Link, shape, triangle and surface-area figures of the corpus robots, computed without cellmap.

Usage: python3 tests/data/robots/corpus_figures.py [ROBOT_DIR ...]   (from the repository root)

The URDF is read with xml.etree; binary and ASCII STL, OBJ and glTF 2.0 are read here (an OBJ polygon counts as a
fan of n-2 triangles; a glTF file's triangle primitives under its scene's nodes, their transforms applied);
COLLADA is converted to binary STL by Debian's `assimp export` (assimp-utils) and read back.
Primitive areas: box 2(xy+yz+zx), cylinder 2 pi r l + 2 pi r^2, sphere 4 pi r^2. Mesh `scale` is applied.
The robot model test (plugins/robot/test/corpus_test.cpp) holds the figures this prints.
"""
import base64
import json
import math
import os
import struct
import subprocess
import sys
import tempfile
import urllib.parse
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
    "example-robot-data": ("robots/kinova_description/robots/kinova.urdf", {"example-robot-data": "."}),
    "drake-ur3e": ("drake_models/ur_description/urdf/ur3e_cylinders_collision.urdf", {"drake_models": "drake_models"}),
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


def gltf_triangles(path):
    """Triangles (mode 4) of every mesh the default scene's nodes place, in the file's own frame."""
    raw = open(path, "rb").read()
    chunks = []
    if raw[:4] == b"glTF":  # .glb: a JSON chunk, then an optional binary one
        at = 12
        while at < len(raw):
            length = struct.unpack_from("<I", raw, at)[0]
            chunks.append(raw[at + 8:at + 8 + length])
            at += 8 + length
        doc = json.loads(chunks[0])
    else:
        doc = json.loads(raw)

    def buffer(i):
        uri = doc["buffers"][i].get("uri")
        if uri is None:
            return chunks[1]
        if uri.startswith("data:"):
            return base64.b64decode(uri.split(",", 1)[1])
        return open(os.path.join(os.path.dirname(path), urllib.parse.unquote(uri)), "rb").read()

    def accessor(i):
        a = doc["accessors"][i]
        view = doc["bufferViews"][a["bufferView"]]
        data = buffer(view["buffer"])
        fmt, size = {5121: ("B", 1), 5123: ("H", 2), 5125: ("I", 4), 5126: ("f", 4)}[a["componentType"]]
        width = {"SCALAR": 1, "VEC3": 3}[a["type"]]
        stride = view.get("byteStride", size * width)
        base = view.get("byteOffset", 0) + a.get("byteOffset", 0)
        return [struct.unpack_from("<%d%s" % (width, fmt), data, base + stride * k) for k in range(a["count"])]

    def matrix(node):  # column-major 4x4 as glTF stores it, as rows here
        if "matrix" in node:
            m = node["matrix"]
            return [[m[c * 4 + r] for c in range(4)] for r in range(4)]
        x, y, z, w = node.get("rotation", [0, 0, 0, 1])
        sx, sy, sz = node.get("scale", [1, 1, 1])
        t = node.get("translation", [0, 0, 0])
        r = [[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
             [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
             [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]]
        return [[r[i][0] * sx, r[i][1] * sy, r[i][2] * sz, t[i]] for i in range(3)] + [[0, 0, 0, 1]]

    def times(a, b):
        return [[sum(a[i][k] * b[k][j] for k in range(4)) for j in range(4)] for i in range(4)]

    tris = []

    def visit(i, parent):
        node = doc["nodes"][i]
        m = times(parent, matrix(node))
        for prim in doc["meshes"][node["mesh"]]["primitives"] if "mesh" in node else []:
            if prim.get("mode", 4) != 4:
                continue
            pos = [tuple(sum(m[r][c] * p[c] for c in range(3)) + m[r][3] for r in range(3))
                   for p in accessor(prim["attributes"]["POSITION"])]
            idx = [t[0] for t in accessor(prim["indices"])] if "indices" in prim else list(range(len(pos)))
            tris.extend([pos[idx[k]], pos[idx[k + 1]], pos[idx[k + 2]]] for k in range(0, len(idx) - 2, 3))
        for child in node.get("children", []):
            visit(child, m)

    # Without scenes, every node no other node holds is a root.
    held = {c for n in doc.get("nodes", []) for c in n.get("children", [])}
    roots = (doc["scenes"][doc.get("scene", 0)]["nodes"] if doc.get("scenes")
             else [i for i in range(len(doc.get("nodes", []))) if i not in held])
    for i in roots:
        visit(i, [[float(r == c) for c in range(4)] for r in range(4)])
    return tris


def dae_triangles(path):
    with tempfile.TemporaryDirectory() as d:
        out = os.path.join(d, "m.stl")
        subprocess.run(["assimp", "export", path, out, "-fstlb"], check=True, capture_output=True)
        return stl_triangles(out)


def mesh_figures(path, scale):
    ext = path.lower().rsplit(".", 1)[-1]
    tris = {"stl": stl_triangles, "obj": obj_triangles, "dae": dae_triangles, "gltf": gltf_triangles,
            "glb": gltf_triangles}[ext](path)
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
