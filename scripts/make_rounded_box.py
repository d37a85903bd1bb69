#!/usr/bin/python3
"""Writes configs/objects/rounded_box.stl: a closed ASCII STL of a box with rounded vertical edges.

    /usr/bin/python3 scripts/make_rounded_box.py [OUT.stl]

44 x 32 mm footprint, 80 mm tall, vertical edges rounded with radius 5 mm (6 segments per
quarter circle), base at z = 0, centred on the z axis; units metres. Outward normals,
counter-clockwise seen from outside. Pure Python, so the file is reproducible byte for byte.
"""
import math
import sys

LX, LY, H, R, SEG = 0.044, 0.032, 0.080, 0.005, 6


def outline():
    pts = []
    cx, cy = LX / 2 - R, LY / 2 - R
    for qx, qy, start in ((cx, cy, 0.0), (-cx, cy, 90.0), (-cx, -cy, 180.0), (cx, -cy, 270.0)):
        for k in range(SEG + 1):
            a = math.radians(start + 90.0 * k / SEG)
            pts.append((qx + R * math.cos(a), qy + R * math.sin(a)))
    return pts  # counter-clockwise


def facet(out, a, b, c):
    u = [b[i] - a[i] for i in range(3)]
    v = [c[i] - a[i] for i in range(3)]
    n = (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0])
    ln = math.sqrt(sum(x * x for x in n))
    n = tuple(x / ln for x in n)
    out.append(f"  facet normal {n[0]:.9e} {n[1]:.9e} {n[2]:.9e}\n    outer loop\n")
    for p in (a, b, c):
        out.append(f"      vertex {p[0]:.9e} {p[1]:.9e} {p[2]:.9e}\n")
    out.append("    endloop\n  endfacet\n")


def main():
    path = sys.argv[1] if len(sys.argv) > 1 else "configs/objects/rounded_box.stl"
    pts = outline()
    out = ["solid rounded_box\n"]
    n = len(pts)
    for i in range(n):
        (x0, y0), (x1, y1) = pts[i], pts[(i + 1) % n]
        a, b, c, d = (x0, y0, 0.0), (x1, y1, 0.0), (x1, y1, H), (x0, y0, H)
        facet(out, a, b, c)
        facet(out, a, c, d)
        facet(out, (0.0, 0.0, H), (x0, y0, H), (x1, y1, H))  # top, seen from +z: CCW
        facet(out, (0.0, 0.0, 0.0), (x1, y1, 0.0), (x0, y0, 0.0))  # bottom, seen from -z
    out.append("endsolid rounded_box\n")
    with open(path, "w") as fh:
        fh.write("".join(out))


if __name__ == "__main__":
    main()
