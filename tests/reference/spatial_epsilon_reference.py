#!/usr/bin/python3
"""Independent 6-D L1 epsilon (Ferrari-Canny) values for tests/unit/contacts/epsilon_spatial_test.cpp.

numpy builds the wrench points from the contacts (its own code, from the convention documented in
core/mechanics/include/graspkit/mechanics/epsilon_spatial.hpp) and scipy.spatial.ConvexHull gives
the facets; epsilon is the smallest distance from the origin to a facet plane, 0 when the origin
is not strictly inside (or the points span less than 6 dimensions). scipy wraps qhull too, but
through its own default options (with merging, 'Qt' triangulated output) and its own hyperplane
arithmetic, and every wrench is built independently here.

Contact frame: t1 = normalize(z x n) (e_x - n_x n when n is parallel to z), t2 = n x t1.
Edges: f_k = n + mu (cos a_k t1 + sin a_k t2), a_k = 2 pi k / edges; soft torsion adds the points
(n, p x n +- mu e n); unit_force divides every point's force and couple by sqrt(1 + mu^2).
Wrench: (f, (p x f + couple) / rho).

    /usr/bin/python3 tests/reference/spatial_epsilon_reference.py
"""
import math

import numpy as np
from scipy.spatial import ConvexHull


def frame(n):
    t1 = np.cross([0.0, 0.0, 1.0], n)
    if np.linalg.norm(t1) <= 1e-9:
        t1 = np.array([1.0, 0.0, 0.0]) - n[0] * n
    t1 = t1 / np.linalg.norm(t1)
    return t1, np.cross(n, t1)


def wrenches(points, normals, levers, mu, edges, rho, unit_force):
    s = 1.0 / math.sqrt(1.0 + mu * mu) if unit_force else 1.0
    out = []
    for i, (p, n) in enumerate(zip(points, normals)):
        p = np.asarray(p, float)
        n = np.asarray(n, float)
        n = n / np.linalg.norm(n)
        t1, t2 = frame(n)
        for k in range(edges):
            a = 2.0 * math.pi * k / edges
            f = s * (n + mu * (math.cos(a) * t1 + math.sin(a) * t2))
            out.append(np.concatenate([f, np.cross(p, f) / rho]))
        e = levers[i] if levers else 0.0
        if e > 0.0 and mu > 0.0:
            for sign in (1.0, -1.0):
                f = s * n
                out.append(np.concatenate([f, (np.cross(p, f) + sign * s * mu * e * n) / rho]))
    return np.array(out)


def epsilon(points, normals, levers, mu, edges, rho, unit_force):
    w = wrenches(points, normals, levers, mu, edges, rho, unit_force)
    if np.linalg.matrix_rank(w, tol=1e-10 * np.linalg.norm(w, 2)) < 6:
        return 0.0  # the points span less than R^6: no ball
    d = w[1:] - w[0]
    if np.linalg.matrix_rank(d, tol=1e-10 * np.linalg.norm(d, 2)) < 6:
        return 0.0  # on a hyperplane that misses the origin: no ball
    hull = ConvexHull(w)
    # equations: [normal | offset], normal . x + offset <= 0 inside, unit normals.
    dist = -hull.equations[:, -1]
    best = float(dist.min())
    return best if best > 1e-12 else 0.0


# Three contacts around a cylinder of radius 0.03 m, at different heights, normals horizontal.
R = 0.03
ANGLES = [0.0, 2.0 * math.pi / 3.0, 4.0 * math.pi / 3.0]
TRI_P = [(R * math.cos(a), R * math.sin(a), z) for a, z in zip(ANGLES, (0.01, 0.03, 0.02))]
TRI_N = [(-math.cos(a), -math.sin(a), 0.0) for a in ANGLES]
# Four contacts on a sphere of radius 0.04 m, tetrahedron directions, normals to the centre.
TET = [(1, 1, 1), (1, -1, -1), (-1, 1, -1), (-1, -1, 1)]
TET_P = [tuple(0.04 * c / math.sqrt(3.0) for c in d) for d in TET]
TET_N = [tuple(-c / math.sqrt(3.0) for c in d) for d in TET]
# Two antipodal soft contacts on a box face pair (x = +-0.02), off the centre in y and z.
PAIR_P = [(0.02, 0.005, 0.01), (-0.02, 0.005, 0.01)]
PAIR_N = [(-1.0, 0.0, 0.0), (1.0, 0.0, 0.0)]
# Three contacts all pushing towards +x: no force closure.
ONE_SIDE_P = [(-0.02, 0.0, 0.0), (-0.02, 0.01, 0.01), (-0.02, -0.01, 0.02)]
ONE_SIDE_N = [(1.0, 0.0, 0.0), (1.0, 0.0, 0.0), (1.0, 0.0, 0.0)]

CASES = [
    # name, points, normals, levers (m, [] = no torsion), mu, edges, rho, unit_force
    ("tri_mu05_e8_unit_force", TRI_P, TRI_N, [], 0.5, 8, 0.04, True),
    ("tri_mu05_e8_unit_normal", TRI_P, TRI_N, [], 0.5, 8, 0.04, False),
    ("tri_soft_mu05_e8_unit_force", TRI_P, TRI_N, [0.004, 0.005, 0.006], 0.5, 8, 0.04, True),
    ("tri_soft_mu05_e8_unit_normal", TRI_P, TRI_N, [0.004, 0.005, 0.006], 0.5, 8, 0.04, False),
    ("tet_mu03_e6_unit_force", TET_P, TET_N, [], 0.3, 6, 0.05, True),
    ("tet_mu03_e6_unit_normal", TET_P, TET_N, [], 0.3, 6, 0.05, False),
    ("pair_soft_mu06_e8_unit_force", PAIR_P, PAIR_N, [0.005, 0.005], 0.6, 8, 0.03, True),
    ("pair_soft_mu06_e8_unit_normal", PAIR_P, PAIR_N, [0.005, 0.005], 0.6, 8, 0.03, False),
    ("pair_hard_mu06_e8_unit_force", PAIR_P, PAIR_N, [], 0.6, 8, 0.03, True),
    ("one_side_mu05_e8_unit_force", ONE_SIDE_P, ONE_SIDE_N, [], 0.5, 8, 0.03, True),
]

if __name__ == "__main__":
    for name, p, n, e, mu, edges, rho, uf in CASES:
        print(f"{name}: epsilon = {epsilon(p, n, e, mu, edges, rho, uf):.12g}")
