#!/usr/bin/env python3
"""Reads a MoveIt .scene file by the rules of moveit_core's own parser, written apart from cellmap's reader.

The rules, from PlanningScene::loadGeometryFromStream and readPoseFromText (moveit_core/planning_scene/src/
planning_scene.cpp, MoveIt 1 noetic) and shapes::constructShapeFromText (geometric_shapes):
- the first line is the scene's name;
- the line after the first line that starts with '*' decides the format: with a space in it (an object pose) it
  is the new format, which also has subframes;
- then tokens separated by white space: '*' starts an object whose id is the rest of that line (trimmed); in the
  new format its pose follows (x y z, then qx qy qz qw, read as Quaterniond(w, x, y, z) and not normalised); then
  the shape count; each shape is its type and dimensions (box x y z, sphere r, cylinder r l, cone r l,
  plane a b c d), its pose and its colour r g b a; in the new format a subframe count follows, each subframe a name
  and a pose;
- '.' ends the scene; any other marker, or the end of the file before '.', makes MoveIt refuse the file.
What MoveIt accepts but a planner cannot use is refused here too: a quaternion that is not of unit length (the
parser does not normalise it, so the pose would not be rigid), a dimension that is not positive or not finite.

Usage: moveit_scene_rules.py FILE.scene [NAME ...]: exit 0 and one line "objects: a b c" when the file follows the
rules (and holds an object of each NAME given), else exit 1 with "FILE: line N: what is wrong".
"""
import math
import sys

DIMENSIONS = {"box": 3, "sphere": 1, "cylinder": 2, "cone": 2, "plane": 4}


class SceneError(Exception):
    pass


class Tokens:
    """White-space separated tokens with their line numbers, as `in >> x` reads them."""

    def __init__(self, text):
        self.lines = text.split("\n")
        self.items = [(n + 1, tok) for n, line in enumerate(self.lines) for tok in line.split()]
        self.pos = 0

    def last_line(self):
        return self.items[self.pos - 1][0] if self.pos else 1

    def line_no(self):
        return self.items[min(self.pos, len(self.items) - 1)][0] if self.items else 1

    def next(self, what):
        if self.pos >= len(self.items):
            raise SceneError(f"line {self.line_no()}: the file ends where {what} should be (no closing '.')")
        self.pos += 1
        return self.items[self.pos - 1]

    def number(self, what):
        n, tok = self.next(what)
        try:
            v = float(tok)
        except ValueError:
            raise SceneError(f"line {n}: {what} must be a number, got '{tok}'")
        if not math.isfinite(v):
            raise SceneError(f"line {n}: {what} is not finite ('{tok}')")
        return v

    def count(self, what):
        n, tok = self.next(what)
        if not tok.isdigit():
            raise SceneError(f"line {n}: {what} must be a whole number, got '{tok}'")
        return int(tok)

    def rest_of_line(self):
        # getline after `in >> marker`: the remainder of the marker's line is the object id.
        n, _ = self.items[self.pos - 1]
        line = self.lines[n - 1]
        rest = line[line.index("*") + 1:].strip()
        while self.pos < len(self.items) and self.items[self.pos][0] == n:
            self.pos += 1
        return n, rest


def pose(t, what):
    xyz = [t.number(f"{what} translation") for _ in range(3)]
    q = [t.number(f"{what} rotation") for _ in range(4)]
    norm = math.sqrt(sum(c * c for c in q))
    if abs(norm - 1) > 1e-6:
        raise SceneError(f"line {t.last_line()}: {what} quaternion has length {norm:.9g}, not 1 (MoveIt does not normalise it)")
    return xyz, q


def parse(text):
    lines = text.split("\n")
    if not lines or not lines[0].strip():
        raise SceneError("line 1: the scene has no name")
    star = next((i for i, l in enumerate(lines[1:], 1) if l.startswith("*")), None)
    new_format = star is not None and star + 1 < len(lines) and " " in lines[star + 1].strip()
    t = Tokens("\n".join(lines))
    t.pos = len(lines[0].split())  # the name line is read whole
    objects = []
    while True:
        n, marker = t.next("a marker ('*' or '.')")
        if marker == ".":
            return objects
        if marker != "*":
            raise SceneError(f"line {n}: unknown marker '{marker}' (MoveIt: 'Unknown marker in scene geometry file')")
        n, name = t.rest_of_line()
        if not name:
            raise SceneError(f"line {n}: an object without an id")
        if new_format:
            pose(t, f"object '{name}'")
        shapes = t.count(f"the shape count of '{name}'")
        for _ in range(shapes):
            n, kind = t.next(f"a shape of '{name}'")
            if kind not in DIMENSIONS:
                raise SceneError(f"line {n}: shape type '{kind}' is none of {', '.join(DIMENSIONS)}")
            dims = [t.number(f"a {kind} dimension") for _ in range(DIMENSIONS[kind])]
            if kind != "plane" and any(d <= 0 for d in dims):
                raise SceneError(f"line {n}: {kind} of '{name}' has a dimension that is not positive: {dims}")
            pose(t, f"a {kind} of '{name}'")
            rgba = [t.number("a colour component") for _ in range(4)]
            if any(c < 0 or c > 1 for c in rgba):
                raise SceneError(f"line {t.last_line()}: colour {rgba} of '{name}' is outside [0, 1]")
        if new_format:
            for _ in range(t.count(f"the subframe count of '{name}'")):
                t.next("a subframe name")
                pose(t, f"a subframe of '{name}'")
        objects.append(name)


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    path = sys.argv[1]
    try:
        with open(path, encoding="utf-8") as f:
            objects = parse(f.read())
        missing = [n for n in sys.argv[2:] if n not in objects]
        if missing:
            raise SceneError(f"no object named {', '.join(missing)} (objects: {' '.join(objects)})")
    except (SceneError, OSError, UnicodeDecodeError) as e:
        print(f"{path}: {e}")
        sys.exit(1)
    print("objects: " + " ".join(objects))


if __name__ == "__main__":
    main()
