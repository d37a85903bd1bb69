#!/usr/bin/env python3
"""Independent L1 epsilon quality (Ferrari-Canny) values for tests/unit/contacts/epsilon_test.cpp.

Pure Python (no numpy, no scipy, no cddlib): the hull's facets are found by brute force, every
triple of wrench points spans a plane, which is a facet plane when all points lie on one side;
epsilon is the smallest distance from the origin to such a plane (0 when the origin is not
strictly inside). A different algorithm from cddlib's double description, so agreement checks
both the wrench construction and the hull.

Wrench of a unit force f at p: (f_x, f_y, (p_x f_y - p_y f_x) / rho). Each friction cone is
`edges` unit forces at angles -atan(mu) .. +atan(mu) (evenly) from the inward normal n, towards
t = n rotated +90 deg.

    /usr/bin/python3 tests/reference/epsilon_reference.py
"""
import itertools
import math


def wrenches(points, normals, mu, edges, rho):
    out = []
    half = math.atan(mu)
    for (px, py), (nx, ny) in zip(points, normals):
        norm = math.hypot(nx, ny)
        nx, ny = nx / norm, ny / norm
        tx, ty = -ny, nx
        for k in range(edges):
            a = -half + 2 * half * k / (edges - 1)
            fx = math.cos(a) * nx + math.sin(a) * tx
            fy = math.cos(a) * ny + math.sin(a) * ty
            out.append((fx, fy, (px * fy - py * fx) / rho))
    return out


def sub(a, b):
    return tuple(x - y for x, y in zip(a, b))


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def dot(a, b):
    return sum(x * y for x, y in zip(a, b))


def epsilon(points, normals, mu, edges, rho):
    w = wrenches(points, normals, mu, edges, rho)
    best = math.inf
    facets = 0
    for a, b, c in itertools.combinations(w, 3):
        nrm = cross(sub(b, a), sub(c, a))
        length = math.sqrt(dot(nrm, nrm))
        if length < 1e-12:
            continue
        nrm = tuple(x / length for x in nrm)
        side = [dot(nrm, sub(q, a)) for q in w]
        if all(s <= 1e-12 for s in side):
            pass
        elif all(s >= -1e-12 for s in side):
            nrm = tuple(-x for x in nrm)
        else:
            continue
        facets += 1
        # Outward normal nrm: the origin's signed distance inside is nrm . a.
        best = min(best, dot(nrm, a))
    return max(0.0, best) if facets else 0.0


PAPER_P = [(0.0120, -0.0180), (-0.0137, -0.00130), (0.00172, 0.0193)]
PAPER_N = [(-0.663, 0.749), (1.0, 0.0), (0.0, -1.0)]
S = 0.02
SQUARE_P = [(S, 0), (0, S), (-S, 0), (0, -S)]
SQUARE_N = [(-1, 0), (0, -1), (1, 0), (0, 1)]
R3 = 0.015
TRI_P = [(R3 * math.cos(a), R3 * math.sin(a)) for a in (0.0, 2 * math.pi / 3, 4 * math.pi / 3)]
TRI_N = [(-math.cos(a), -math.sin(a)) for a in (0.0, 2 * math.pi / 3, 4 * math.pi / 3)]

CASES = [
    ("square_mu05_e2", SQUARE_P, SQUARE_N, 0.5, 2, 0.025),
    ("triangle_mu03_e4", TRI_P, TRI_N, 0.3, 4, 0.02),
    ("paper_mu05_e2", PAPER_P, PAPER_N, 0.5, 2, 0.03),
    ("paper_mu05_e8", PAPER_P, PAPER_N, 0.5, 8, 0.03),
]

if __name__ == "__main__":
    for name, p, n, mu, e, rho in CASES:
        print(f"{name}: epsilon = {epsilon(p, n, mu, e, rho):.12g}")
