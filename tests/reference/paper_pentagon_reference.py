#!/usr/bin/python3
"""Independent reference calculation for the worked example of Baba et al. (Sec. 6).

Written from the paper (K. Baba et al., "Robust Grasping Based on Joint Angle Control by a
Multi-Fingered Hand"; a copy is ../shared/paper/ beside the project root; restated in
method.md), not from any graspkit C++ code. Needs numpy only (Debian: /usr/bin/python3, numpy 1.24).

    paper_pentagon_reference.py                      print everything (both modes), digit tables
    paper_pentagon_reference.py --pentagon           also enumerate every edge assignment
    paper_pentagon_reference.py --alternatives       try the alternative readings of the inputs
    paper_pentagon_reference.py --mode eq15 --write-json eq15.json
                                                     write a plan document in the C++ tool's format
    paper_pentagon_reference.py --mode eq16 --check PLAN.json
                                                     compare a C++ plan (graspkit plan ... --json)

Conventions (paper Sec. 4.2): n_hat points from the fingertip into the object, t_hat = n_hat
rotated by +pi/2, 2-D cross a x b = a_x b_y - a_y b_x, f_all = [n1 t1 n2 t2 n3 t3].
"""

import argparse
import itertools
import json
import math
import os
import sys
import tempfile

import numpy as np

# --------------------------------------------------------------------------------------------
# Printed inputs (Sec. 3, 4, 6 of the paper)
# --------------------------------------------------------------------------------------------
R_TIP = 0.012          # fingertip radius [m]                       Sec. 3 ("12 mm")
K_E = 4.20e5           # stiffness [N/m^2]                          Sec. 3 (k_e ~ 4.20e5)
MU = 0.5               # static friction mu_0                       Sec. 6.1
F_MAX = 5.0            # largest normal force [N]                   Sec. 6.1
PHI = 0.25             # evaluated rotation range [rad]             Sec. 6.1
Z_CONTACT = 0.028      # contact height above the base [m]          Sec. 6.2 ("0.0280")
SAMPLES = 101          # theta samples for the Fig. 5 curves (configs/paper_pentagon.yaml)
P_PRINTED = np.array([[0.0120, -0.0180], [-0.0137, -0.00130], [0.00172, 0.0193]])
N_PRINTED = np.array([[-0.663, 0.749], [1.0, 0.0], [0.0, -1.0]])   # |n1| = 1.000285
LENGTHS = {"AB": 0.0450, "BC": 0.0160, "DE": 0.0220, "EA": 0.0420}   # CD not printed

# Printed fingertip targets, as strings so that the digit comparison keeps the printed digits.
EQ15 = [["0.0172", "-0.0239"], ["-0.0229", "-0.00130"], ["0.00172", "0.0283"]]
EQ16 = [["0.0173", "-0.0239"], ["-0.0223", "-0.00130"], ["0.00172", "0.0279"]]
PRINTED = {"eq15": EQ15, "eq16": EQ16}

RTOL = 1e-9            # --check tolerance (relative to the largest magnitude under the same key)


def cross2(a, b):
    return a[0] * b[1] - a[1] * b[0]


def unit(v):
    v = np.asarray(v, dtype=float)
    return v / np.linalg.norm(v)


# --------------------------------------------------------------------------------------------
# Forces (Eqs. 2-8 and 14)
# --------------------------------------------------------------------------------------------
def equilibrium_matrix(P, N):
    """Eq. (3): A = [a_n1 a_t1 a_n2 a_t2 a_n3 a_t3], a_ni = [n; p x n], a_ti = [t; p x t]."""
    A = np.zeros((3, 6))
    for i in range(3):
        n = N[i]
        t = np.array([-n[1], n[0]])            # n rotated by +pi/2
        A[:, 2 * i] = [n[0], n[1], cross2(P[i], n)]
        A[:, 2 * i + 1] = [t[0], t[1], cross2(P[i], t)]
    return A


def basis_E(A):
    """Eq. (5): a_ek with n_k = 1 and the minimum-norm rest, f = -A_k^T (A_k A_k^T)^-1 a_nk."""
    E = np.zeros((6, 3))
    for k in range(3):
        cols = [c for c in range(6) if c != 2 * k]
        Ak = A[:, cols]
        f = -Ak.T @ np.linalg.solve(Ak @ Ak.T, A[:, 2 * k])
        E[2 * k, k] = 1.0
        E[cols, k] = f
    return E


def inequalities(E, mu):
    """Eqs. (7)-(8) as rows g with g . a_e >= 0: n_i >= 0, mu n_i - t_i >= 0, mu n_i + t_i >= 0."""
    rows, names = [], []
    for i in range(3):
        rows += [E[2 * i], mu * E[2 * i] - E[2 * i + 1], mu * E[2 * i] + E[2 * i + 1]]
        names += [f"n{i+1}>=0", f"mu*n{i+1}-t{i+1}>=0", f"mu*n{i+1}+t{i+1}>=0"]
    return rows, names


def eq14_rows(E, P, N, phi, f_max, k_e, printed_square=False):
    """Eq. (14): (1-c_i)^2 <= n_i/n_alpha <= 1 for the two fingers other than alpha.

    alpha = finger with the smallest second term of Eq. (11), i.e. the largest p_i . n_i.
    The paper prints (c_i - 1)^2; where c_i >= 1 the lower bound is vacuous, so max(0, 1-c_i)^2
    is used unless printed_square is set."""
    pn = np.array([P[i] @ N[i] for i in range(3)])
    alpha = int(np.argmax(pn))
    dr_max = math.sqrt(f_max / k_e)
    k = (phi - math.sin(phi)) / (dr_max * math.sin(phi))
    rows, names, info = [], [], {"alpha": alpha, "dr_max": dr_max, "c": {}, "lower": {}}
    for i in range(3):
        if i == alpha:
            continue
        c = k * (pn[alpha] - pn[i])
        lb = (c - 1.0) ** 2 if printed_square else max(0.0, 1.0 - c) ** 2
        info["c"][i] = c
        info["lower"][i] = lb
        rows += [E[2 * i] - lb * E[2 * alpha], E[2 * alpha] - E[2 * i]]
        names += [f"n{i+1}-{lb:.6g}*n{alpha+1}>=0", f"n{alpha+1}-n{i+1}>=0"]
    return rows, names, info


def extreme_rays(G, tol=1e-12):
    """Brute force: every pair of planes, their cross product, keep the feasible directions."""
    G = np.array([g / np.linalg.norm(g) for g in G])
    rays = []
    for a, b in itertools.combinations(range(len(G)), 2):
        v = np.cross(G[a], G[b])
        nv = np.linalg.norm(v)
        if nv < 1e-12:
            continue
        v = v / nv
        for s in (v, -v):
            if np.all(G @ s >= -tol) and not any(np.linalg.norm(s - q) < 1e-9 for q in rays):
                rays.append(s)
    return rays


def solve(P=P_PRINTED, N=N_PRINTED, mode="eq15", mu=MU, f_max=F_MAX, phi=PHI, r=R_TIP, k_e=K_E,
          normalize=True, printed_square=False, f_max_on="n", dr_max_round=None, origin=None):
    """The whole Sec. 4-5 pipeline for one reading of the inputs. Returns a dict of everything.

    Alternative readings (only used by --alternatives): normalize=False uses the printed n1 as is;
    f_max_on="norm" scales so that max |(n_i, t_i)| = f_max; dr_max_round rounds dr_max (Eq. 14)
    to that many significant digits; origin moves O_obj (the targets are moved back to the
    printed frame afterwards)."""
    P = np.array(P, dtype=float)
    N = np.array(N, dtype=float)
    if normalize:
        N = np.array([unit(n) for n in N])
    shift = np.zeros(2) if origin is None else np.asarray(origin, dtype=float)
    P = P - shift
    A = equilibrium_matrix(P, N)
    E = basis_E(A)
    rows, names = inequalities(E, mu)
    info14 = None
    if mode == "eq16":
        r14, n14, info14 = eq14_rows(E, P, N, phi, f_max, k_e, printed_square)
        rows += r14
        names += n14
    rays = extreme_rays(rows)
    out = {"A": A, "E": E, "G": np.array(rows), "G_names": names, "rays": rays, "eq14": info14,
           "N": N, "P": P + shift, "mode": mode}
    if not rays:
        out["feasible"] = False
        return out
    s = np.sum(rays, axis=0)
    f_unit = E @ s
    if f_max_on == "n":
        f_norm = f_max / np.max(f_unit[0::2])
    else:
        f_norm = f_max / np.max(np.hypot(f_unit[0::2], f_unit[1::2]))
    f = f_norm * f_unit
    n, t = f[0::2], f[1::2]
    dr = np.sqrt(n / k_e)
    if dr_max_round is not None and mode == "eq16" and info14 is not None:
        a = info14["alpha"]
        dr[a] = float(f"{dr[a]:.{dr_max_round}g}")
    targets = P - (r - dr)[:, None] * N                      # Eq. (9)
    pn = np.array([P[i] @ N[i] for i in range(3)])
    pxn = np.array([cross2(P[i], N[i]) for i in range(3)])
    Phi = 2 * math.sin(phi) * dr + 2 * (phi - math.sin(phi)) * (r - pn)   # Eq. (11)
    out.update(feasible=True, s=s, a_e=f_norm * s, f_norm=f_norm, f_all=f, n=n, t=t, dr=dr,
               targets=targets + shift, pn=pn, pxn=pxn, Phi=Phi, Psi=float(np.min(Phi)),
               residual=A @ f)
    return out


def curves(res, phi=PHI, r=R_TIP, samples=SAMPLES, theta=None):
    """Eq. (10): dr_i(theta) = r - d_i, d_i = p.n + (r - dr_i - p.n) cos th + (p x n) sin th."""
    th = np.linspace(-phi, phi, samples) if theta is None else np.asarray(theta, dtype=float)
    dr = [r - (res["pn"][i] + (r - res["dr"][i] - res["pn"][i]) * np.cos(th)
               + res["pxn"][i] * np.sin(th)) for i in range(3)]
    return th, np.array(dr)


# --------------------------------------------------------------------------------------------
# Pentagon (Sec. 6, Fig. 3 not in the text)
# --------------------------------------------------------------------------------------------
EDGES = ["AB", "BC", "CD", "DE", "EA"]


def contact_lines(P=P_PRINTED, N=N_PRINTED):
    """Edge line of contact i: outward normal u_i = -n_hat_i, u_i . x = u_i . p_i."""
    U = np.array([-unit(n) for n in N])
    return [(U[i], float(U[i] @ P[i])) for i in range(3)]


def _meet(l1, l2):
    return np.linalg.solve(np.array([l1[0], l2[0]]), [l1[1], l2[1]])


def polygon_from_lines(lines):
    """Edge k joins vertex k and k+1 (A=0 .. E=4); vertex k = line[k-1] meets line[k]."""
    return np.array([_meet(lines[k - 1], lines[k]) for k in range(5)])


def pentagon_report(V, P=P_PRINTED, N=N_PRINTED, assign=(1, None, 0, None, 2)):
    """Residuals: printed lengths, contact-to-edge distances and positions along the edge,
    convexity (every turn left) and the CD length."""
    rep = {"lengths": {}, "contacts": {}, "turns": []}
    for k, nm in enumerate(EDGES):
        L = np.linalg.norm(V[(k + 1) % 5] - V[k])
        rep["lengths"][nm] = (L, LENGTHS.get(nm))
    for k, i in enumerate(assign):
        if i is None:
            continue
        a, b = V[k], V[(k + 1) % 5]
        d = b - a
        u = np.array([d[1], -d[0]]) / np.linalg.norm(d)       # outward normal of a CCW edge
        off = float(u @ (P[i] - a))                             # > 0: contact outside the object
        along = float((P[i] - a) @ d / (d @ d))
        ang = math.degrees(math.atan2(cross2(u, -unit(N[i])), u @ -unit(N[i])))
        rep["contacts"][i] = (EDGES[k], off, along, ang)
    for k in range(5):
        a, b, c = V[k], V[(k + 1) % 5], V[(k + 2) % 5]
        rep["turns"].append(cross2(b - a, c - b))
    return rep


def pentagon_exact(P=P_PRINTED, N=N_PRINTED):
    """Closed form for the assignment AB <- P2, CD <- P1, EA <- P3 (the only one that puts all
    three contacts inside their edges, see enumerate_assignments):
    A = AB line meets EA line; B = A + 0.045 along AB; E = A + 0.042 along EA (backwards);
    C = the CD line meets the circle (B, 0.016); D = the CD line meets the circle (E, 0.022).
    Two intersections each: return all convex combinations."""
    l1, l2, l3 = contact_lines(P, N)
    A = _meet(l2, l3)
    dAB = np.array([-l2[0][1], l2[0][0]])      # CCW edge direction = outward normal rotated +90
    dEA = np.array([-l3[0][1], l3[0][0]])
    B = A + LENGTHS["AB"] * dAB
    E = A - LENGTHS["EA"] * dEA
    u, c = l1
    d = np.array([-u[1], u[0]])
    sols = []

    def on_circle(Q, rad):
        foot = Q - (u @ Q - c) * u
        h2 = rad ** 2 - (u @ Q - c) ** 2
        if h2 < 0:
            return []
        return [foot - math.sqrt(h2) * d, foot + math.sqrt(h2) * d]

    for C in on_circle(B, LENGTHS["BC"]):
        for D in on_circle(E, LENGTHS["DE"]):
            V = np.array([A, B, C, D, E])
            rep = pentagon_report(V, P, N)
            if min(rep["turns"]) > 0 and (D - C) @ d > 0:
                sols.append(V)
    return sols


def pentagon_rectilinear(P=P_PRINTED):
    """AB vertical, BC and EA horizontal, DE vertical (a 0.042 x 0.045 rectangle with corner C-D
    cut off), A at (p2x, p3y). CD's direction then follows from the four printed lengths."""
    A = np.array([P[1][0], P[2][1]])
    B = A + [0.0, -LENGTHS["AB"]]
    C = B + [LENGTHS["BC"], 0.0]
    E = A + [LENGTHS["EA"], 0.0]
    D = E + [0.0, -LENGTHS["DE"]]
    return np.array([A, B, C, D, E])


def enumerate_assignments(P=P_PRINTED, N=N_PRINTED, seeds=60):
    """Every way to put the three contact edges among AB..EA in CCW order (outward normal
    angles: contact 1 at -48.5 deg, contact 3 at 90 deg, contact 2 at 180 deg), the two other
    edges free (angle, offset): solve the 4 printed lengths by Gauss-Newton from random starts."""
    lines_c = contact_lines(P, N)
    rng = np.random.default_rng(7)
    found = []
    for pos in itertools.combinations(range(5), 3):
        for rot in range(3):
            order = [0, 2, 1]
            assign = [None] * 5
            for q, k in enumerate(pos):
                assign[k] = order[(q + rot) % 3]

            def build(x):
                lines, j = [], 0
                for k in range(5):
                    if assign[k] is None:
                        lines.append((np.array([math.cos(x[2 * j]), math.sin(x[2 * j])]), x[2 * j + 1]))
                        j += 1
                    else:
                        lines.append(lines_c[assign[k]])
                return lines

            def resid(x):
                V = polygon_from_lines(build(x))
                return np.array([np.linalg.norm(V[(k + 1) % 5] - V[k]) - LENGTHS[nm]
                                 for k, nm in enumerate(EDGES) if nm in LENGTHS]), V

            sols = []
            for _ in range(seeds):
                x = np.array([rng.uniform(-math.pi, math.pi), rng.uniform(0, 0.04),
                              rng.uniform(-math.pi, math.pi), rng.uniform(0, 0.04)])
                try:
                    for _it in range(60):
                        rr, _ = resid(x)
                        J = np.zeros((4, 4))
                        for a in range(4):
                            xp = x.copy()
                            xp[a] += 1e-8
                            J[:, a] = (resid(xp)[0] - rr) / 1e-8
                        dx = np.linalg.lstsq(J, -rr, rcond=None)[0]
                        x = x + dx
                        if np.linalg.norm(dx) < 1e-15:
                            break
                    rr, V = resid(x)
                except np.linalg.LinAlgError:
                    continue
                if np.max(np.abs(rr)) > 1e-12 or not np.all(np.isfinite(V)):
                    continue
                rep = pentagon_report(V, P, N, assign)
                if min(rep["turns"]) <= 0:
                    continue
                if any(np.allclose(V, W, atol=1e-9) for W in sols):
                    continue
                sols.append(V)
                inside = all(0 <= c[2] <= 1 for c in rep["contacts"].values())
                found.append((tuple(assign), V, rep, inside))
    return found


# --------------------------------------------------------------------------------------------
# Digit comparison with Eq. (15) / (16)
# --------------------------------------------------------------------------------------------
def sig_digits(s):
    """Significant digits of a printed decimal string ('-0.00130' -> 3)."""
    digits = s.lstrip("-").replace(".", "").lstrip("0")
    return len(digits)


def round_like(value, printed):
    """Round value to the printed string's last decimal place; return (string, boundary gap)."""
    decimals = len(printed.split(".")[1])
    q = 10.0 ** (-decimals)
    rounded = f"{value:.{decimals}f}"
    frac = abs(value) / q - math.floor(abs(value) / q)
    gap = abs(frac - 0.5) * q                      # distance to the nearest rounding boundary
    return rounded, gap


def compare_digits(targets, printed):
    rows = []
    for i in range(3):
        for j, axis in enumerate("xy"):
            s = printed[i][j]
            ours, gap = round_like(targets[i][j], s)
            q = 10.0 ** (-len(s.split(".")[1]))
            # A value on a rounding boundary (to 1e-12 m) rounds either way: call it a tie and
            # accept either neighbour (decimal half-up would pick the larger magnitude).
            tie = gap < 1e-12
            match = float(ours) == float(s) or (tie and abs(targets[i][j] - float(s)) < 0.51 * q)
            rows.append({"finger": i + 1, "axis": axis, "printed": s, "ours": targets[i][j],
                         "rounded": ours + ("(tie)" if tie else ""), "match": match,
                         "diff": targets[i][j] - float(s), "gap": gap})
    return rows


# --------------------------------------------------------------------------------------------
# Plan JSON (the C++ tool's format) and --check
# --------------------------------------------------------------------------------------------
def plan_document(res, samples=SAMPLES, z=Z_CONTACT):
    th, dr = curves(res, samples=samples)
    pts = [[float(p[0]), float(p[1]), z] for p in res["P"]]
    nrm = [[float(n[0]), float(n[1]), 0.0] for n in res["N"]]
    return {
        "feasible": True,
        "reason": "",
        "method_used": "reference:" + ("pinv_polygon+eq14" if res["mode"] == "eq16" else "pinv_polygon"),
        "contacts": {"points": pts, "normals": nrm},
        "forces": {"normal": res["n"].tolist(), "tangential": res["t"].tolist()},
        "deformation": res["dr"].tolist(),
        "fingertip_targets": [[float(p[0]), float(p[1]), z] for p in res["targets"]],
        "index": {"psi": res["Psi"], "phi": res["Phi"].tolist(),
                  "curves": {"theta_rad": th.tolist(), "dr_m": dr.tolist()}},
        "timing_s": {},
        "reference": {"script": "tests/reference/paper_pentagon_reference.py", "mode": res["mode"],
                      "f_norm": res["f_norm"], "a_e": res["a_e"].tolist(),
                      "rays": [r.tolist() for r in res["rays"]]},
    }


def write_json_atomic(path, doc):
    d = os.path.dirname(os.path.abspath(path))
    fd, tmp = tempfile.mkstemp(prefix=".tmp-", suffix=".json", dir=d)
    umask = os.umask(0)
    os.umask(umask)
    os.fchmod(fd, 0o666 & ~umask)
    try:
        with os.fdopen(fd, "w") as fh:
            json.dump(doc, fh, indent=1)
            fh.write("\n")
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def _get(doc, key):
    cur = doc
    for part in key.split("."):
        if not isinstance(cur, dict) or part not in cur:
            raise KeyError(key)
        cur = cur[part]
    return cur


def check_plan(path, mode, rtol=RTOL, res=None):
    """Exit status 0 if every number in the plan agrees with ours, else 1 (2 for bad input)."""
    try:
        with open(path) as fh:
            doc = json.load(fh)
    except OSError as e:
        print(f"error: cannot read {path}: {e.strerror}", file=sys.stderr)
        return 2
    except json.JSONDecodeError as e:
        print(f"error: {path} is not JSON: {e}", file=sys.stderr)
        return 2
    res = res or solve(mode=mode)
    try:
        feasible = _get(doc, "feasible")
        theta = np.asarray(_get(doc, "index.curves.theta_rad"), dtype=float)
    except KeyError as e:
        print(f"MISSING {e.args[0]} in {path}", file=sys.stderr)
        return 1
    except (TypeError, ValueError):
        print(f"MISMATCH index.curves.theta_rad: not a list of numbers in {path}", file=sys.stderr)
        return 1
    if feasible is not True:
        print(f"MISMATCH feasible: plan says {feasible!r} (reason: {doc.get('reason')!r}), "
              f"reference says true", file=sys.stderr)
        return 1
    th_ref = np.linspace(-PHI, PHI, SAMPLES)
    _, dr_curves = curves(res, theta=theta)
    ref = plan_document(res)
    expected = {
        "contacts.points": ref["contacts"]["points"],
        "contacts.normals": ref["contacts"]["normals"],
        "forces.normal": ref["forces"]["normal"],
        "forces.tangential": ref["forces"]["tangential"],
        "deformation": ref["deformation"],
        "fingertip_targets": ref["fingertip_targets"],
        "index.psi": ref["index"]["psi"],
        "index.phi": ref["index"]["phi"],
        "index.curves.theta_rad": th_ref.tolist(),
        "index.curves.dr_m": dr_curves.tolist(),       # Eq. (10) at the plan's own theta values
    }
    failures = 0
    for key, want in expected.items():
        try:
            got = np.asarray(_get(doc, key), dtype=float)
        except KeyError:
            print(f"MISSING {key}", file=sys.stderr)
            failures += 1
            continue
        except (TypeError, ValueError):
            print(f"MISMATCH {key}: not a numeric array", file=sys.stderr)
            failures += 1
            continue
        want = np.asarray(want, dtype=float)
        if got.shape != want.shape:
            print(f"MISMATCH {key}: shape {got.shape}, expected {want.shape}", file=sys.stderr)
            failures += 1
            continue
        scale = max(float(np.max(np.abs(want))), 1e-300)
        err = np.abs(got - want) / scale
        worst = float(np.max(err))
        if worst > rtol:
            idx = np.unravel_index(int(np.argmax(err)), err.shape) if err.ndim else ()
            print(f"MISMATCH {key}{list(idx) if idx else ''}: plan {got[idx]!r} reference "
                  f"{want[idx]!r} (relative {worst:.3e} > {rtol:g})", file=sys.stderr)
            failures += 1
        else:
            print(f"match    {key}: max relative difference {worst:.2e}")
    print(f"method_used: {doc.get('method_used')!r}")
    if failures:
        print(f"{failures} key(s) differ from the reference ({mode}, rtol {rtol:g})", file=sys.stderr)
        return 1
    print(f"all {len(expected)} keys match the reference ({mode}, rtol {rtol:g}, relative to the "
          f"largest magnitude under each key)")
    return 0


# --------------------------------------------------------------------------------------------
# Printing
# --------------------------------------------------------------------------------------------
def fmt(v):
    return np.array2string(np.asarray(v), precision=17, max_line_width=200,
                           formatter={"float_kind": lambda x: repr(float(x))})


def print_solution(res):
    mode = res["mode"]
    print(f"\n================ {mode}: {'Eqs. 7-8' if mode == 'eq15' else 'Eqs. 7-8 + 14'} ================")
    print("unit normals n_hat      ", fmt(res["N"]))
    print("A (Eq. 3)\n", fmt(res["A"]))
    print("E = [a_e1 a_e2 a_e3] (Eq. 5), rows n1 t1 n2 t2 n3 t3\n", fmt(res["E"]))
    print("A @ E (should be 0)     ", float(np.max(np.abs(res["A"] @ res["E"]))))
    if res["eq14"]:
        i14 = res["eq14"]
        print(f"alpha = finger {i14['alpha']+1}, dr_max = {i14['dr_max']!r}")
        for i in i14["c"]:
            print(f"  c_{i+1} = {i14['c'][i]!r}, lower bound (1-c)^2 = {i14['lower'][i]!r}")
    print(f"inequalities ({len(res['G'])}): " + ", ".join(res["G_names"]))
    print(f"extreme rays ({len(res['rays'])}), unit, in Sigma_a:")
    for r in res["rays"]:
        print("   ", fmt(r), " active:", [res["G_names"][k] for k in range(len(res["G"]))
                                         if abs(res["G"][k] @ r) < 1e-12 * np.linalg.norm(res["G"][k])])
    print("s                       ", fmt(res["s"]))
    print("f_norm                  ", repr(res["f_norm"]))
    print("a_e = f_norm * s        ", fmt(res["a_e"]))
    print("n_i [N]                 ", fmt(res["n"]))
    print("t_i [N]                 ", fmt(res["t"]))
    print("|t_i|/n_i               ", fmt(np.abs(res["t"]) / res["n"]))
    print("equilibrium residual    ", fmt(res["residual"]))
    print("dr_i = sqrt(n_i/k_e) [m]", fmt(res["dr"]))
    print("p_i . n_i [m]           ", fmt(res["pn"]))
    print("p_i x n_i [m]           ", fmt(res["pxn"]))
    print("targets p_ri (Eq. 9) [m]\n", fmt(res["targets"]))
    print("Phi(i) (Eq. 11) [m rad] ", fmt(res["Phi"]))
    print("Psi = min Phi           ", repr(res["Psi"]))


def print_digits(res, label=""):
    mode = res["mode"]
    rows = compare_digits(res["targets"], PRINTED[mode])
    ok = sum(r["match"] for r in rows)
    print(f"\n{mode.upper()} digit comparison {label}: {ok}/6 printed entries reproduced")
    print("  finger axis  printed      reference              rounded   diff [m]      to boundary [m]")
    for r in rows:
        print(f"  {r['finger']}      {r['axis']}   {r['printed']:>9}  {r['ours']!r:>22}  {r['rounded']:>9}  "
              f"{r['diff']:+.3e}   {r['gap']:.2e}  {'ok' if r['match'] else 'MISMATCH'}")
    return ok


def score(res):
    return sum(r["match"] for r in compare_digits(res["targets"], PRINTED[res["mode"]]))


def print_pentagon(full=False):
    print("\n================ pentagon ================")
    sols = pentagon_exact()
    print("exact solutions (contacts exactly on AB, CD, EA; four printed lengths exact):")
    for k, V in enumerate(sols):
        rep = pentagon_report(V)
        print(f" T{k+1}: vertices A..E =\n", fmt(V))
        for nm, (L, Lp) in rep["lengths"].items():
            print(f"    {nm} = {L!r}" + (f"  printed {Lp}, residual {L-Lp:+.3e}" if Lp else "  (not printed)"))
        for i, (e, off, along, ang) in rep["contacts"].items():
            print(f"    P{i+1} on {e}: distance {off:+.3e} m, at {along:.4f} of the edge, "
                  f"normal angle error {ang:+.2e} deg")
    V = pentagon_rectilinear()
    rep = pentagon_report(V)
    print(" R (rectilinear: AB, DE vertical; BC, EA horizontal): vertices A..E =\n", fmt(V))
    for nm, (L, Lp) in rep["lengths"].items():
        print(f"    {nm} = {L!r}" + (f"  printed {Lp}, residual {L-Lp:+.3e}" if Lp else "  (not printed)"))
    for i, (e, off, along, ang) in rep["contacts"].items():
        print(f"    P{i+1} on {e}: distance {off:+.3e} m (+ = outside), at {along:.4f} of the edge, "
              f"angle between printed n{i+1} and the edge normal {ang:+.3f} deg")
    d = V[3] - V[2]
    u = unit([d[1], -d[0]])
    print(f"    CD inward normal {fmt(-u)} (printed n1 = {N_PRINTED[0].tolist()})")
    foot = P_PRINTED[0] - (u @ (P_PRINTED[0] - V[2])) * u
    print(f"    P1 projected onto CD: {fmt(foot)}")
    print("    centroid of the printed contacts:", fmt(P_PRINTED.mean(axis=0)))
    if full:
        print("\nall CCW assignments with a convex exact solution (Gauss-Newton, random starts):")
        for assign, V, rep, inside in enumerate_assignments():
            a = {EDGES[k]: f"P{i+1}" for k, i in enumerate(assign) if i is not None}
            pos = {f"P{i+1}": round(c[2], 3) for i, c in rep["contacts"].items()}
            print(f"  {a}  positions along edges {pos}  CD = {rep['lengths']['CD'][0]:.5f}"
                  f"  {'all contacts inside their edges' if inside else 'a contact outside its edge'}")


def p1_on_face():
    V = pentagon_rectilinear()
    d = V[3] - V[2]
    u = unit([d[1], -d[0]])
    P = P_PRINTED.copy()
    P[0] = P[0] - (u @ (P[0] - V[2])) * u
    return P


def print_alternatives():
    print("\n================ alternative readings (entries of Eq. 15 / Eq. 16 reproduced, of 6 each) ================")
    V = pentagon_exact()[0]
    area_c = polygon_centroid(V)
    Pf = p1_on_face()
    cases = [
        ("baseline: printed inputs, n1 normalized", {}),
        ("n1 used unnormalized (|n1| = 1.000285)", {"normalize": False}),
        ("f_max bounds |(n_i,t_i)| instead of n_i", {"f_max_on": "norm"}),
        ("Eq. 14 with the printed (c-1)^2 (same: all c_i < 1)", {"printed_square": True}),
        ("dr_max rounded to 0.00345 in the Eq. 16 targets", {"dr_max_round": 3}),
        ("k_e = 4.195e5 (low end of 4.20e5)", {"k_e": 4.195e5}),
        ("k_e = 4.205e5 (high end of 4.20e5)", {"k_e": 4.205e5}),
        ("p2x = -0.01372 (inside the rounding interval of -0.0137)", {"P": P_PRINTED + [[0, 0], [-0.00002, 0], [0, 0]]}),
        ("O_obj = area centroid of pentagon T1", {"origin": area_c}),
        ("O_obj = area centroid of pentagon R", {"origin": polygon_centroid(pentagon_rectilinear())}),
        ("mu = 0.3", {"mu": 0.3}),
        ("mu = 0.4", {"mu": 0.4}),
        ("mu = 1.0", {"mu": 1.0}),
        ("P1 moved onto face CD of pentagon R (0.660 mm inward)", {"P": Pf}),
        ("P1 on face CD of R, n1 = CD's exact normal (-23, 26)/sqrt(1205)",
         {"P": Pf, "N": np.array([[-23, 26] / np.sqrt(1205), [1, 0], [0, -1]])}),
        ("P1 on face CD of R, p2x = -0.01372", {"P": Pf + [[0, 0], [-0.00002, 0], [0, 0]]}),
    ]
    for label, kw in cases:
        r15 = solve(mode="eq15", **kw)
        r16 = solve(mode="eq16", **kw)
        sc = [f"{score(r)}/6" if r["feasible"] else "empty" for r in (r15, r16)]
        print(f"  {sc[0]:>5}  {sc[1]:>5}   {label}")
        for m, r in (("eq15", r15), ("eq16", r16)):
            if r["feasible"]:
                print(f"        {m} targets {np.array2string(r['targets'].ravel(), precision=6)}"
                      f"  n {np.array2string(r['n'], precision=5)}")
            else:
                print(f"        {m}: the cone is empty (no grasp)")
    # Finger 1 with the printed p1: what |p1 - p_r1| do the printed digits demand?
    print("\n  finger 1, printed p1: |p_r1 - p1| implied by the printed targets vs r - dr_1:")
    for mode in ("eq15", "eq16"):
        pr = np.array([float(s) for s in PRINTED[mode][0]])
        res = solve(mode=mode)
        dist = np.linalg.norm(pr - P_PRINTED[0])
        along_n = float((P_PRINTED[0] - pr) @ res["N"][0])
        dr_needed = R_TIP - along_n
        print(f"    {mode}: |p_r1-p1| = {dist:.6f}, along n1 {along_n:.6f} m (+-7e-5 from rounding) "
              f"-> dr_1 = {dr_needed:.6f} m, n_1 = k_e dr^2 = {K_E*dr_needed**2:.3f} N "
              f"(reference: r - dr_1 = {R_TIP - res['dr'][0]:.6f}, n_1 = {res['n'][0]:.4f} N, f_max = {F_MAX})")
    # Monte Carlo over the rounding intervals of the printed inputs: is there any input inside
    # them that reproduces every printed digit? (A fraction > 0 means yes; its size only says
    # how much of the rounding box is left, since 3-digit outputs are as tight as 3-digit inputs.)
    rng = np.random.default_rng(2013)
    M = 2000
    for label, on_face in (("printed p1", False), ("p1 projected onto face CD of R", True)):
        hits15 = hits16 = both = 0
        for _ in range(M):
            P = P_PRINTED + rng.uniform(-1, 1, (3, 2)) * np.array([[5e-5, 5e-5], [5e-5, 5e-6], [5e-6, 5e-5]])
            N = N_PRINTED + [[rng.uniform(-5e-4, 5e-4), rng.uniform(-5e-4, 5e-4)], [0, 0], [0, 0]]
            ke = rng.uniform(4.195e5, 4.205e5)
            if on_face:                        # rebuild R from the drawn p2x, p3y, project p1
                V = pentagon_rectilinear(P)
                d = V[3] - V[2]
                u = unit([d[1], -d[0]])
                P[0] = P[0] - (u @ (P[0] - V[2])) * u
            a = score(solve(P, N, "eq15", k_e=ke)) == 6
            b = score(solve(P, N, "eq16", k_e=ke)) == 6
            hits15 += a
            hits16 += b
            both += a and b
        print(f"\n  Monte Carlo, {label}; p, n1, k_e uniform in their rounding intervals ({M} draws): "
              f"all 6 entries reproduced: Eq. 15 {hits15/M:.1%}, Eq. 16 {hits16/M:.1%}, both {both/M:.1%}")
    # p2x: the only input of p_r2x. Which p2x reproduce -0.0229 (Eq. 15) and -0.0223 (Eq. 16)?
    r15, r16 = solve(mode="eq15"), solve(mode="eq16")
    l15, l16 = R_TIP - r15["dr"][1], R_TIP - r16["dr"][1]
    lo = max(-0.01375, -0.02295 + l15, -0.02235 + l16)
    hi = min(-0.01365, -0.02285 + l15, -0.02225 + l16)
    print(f"\n  p_r2x = p2x - (r - dr_2): -0.0229 (Eq. 15) and -0.0223 (Eq. 16) both need p2x in "
          f"({lo:.7f}, {hi:.7f}); the printed -0.0137 stands for [-0.01375, -0.01365]")
    print("\n  O_obj does not change the forces of Eq. 15 (moving the origin is a row operation on A, so"
          " the min-norm solutions of Eq. 5 stay the same):")
    r0 = solve(mode="eq15")
    r1 = solve(mode="eq15", origin=area_c)
    print(f"    max |n - n(origin moved)| = {np.max(np.abs(r0['n'] - r1['n'])):.2e} N")


def polygon_centroid(V):
    x, y = V[:, 0], V[:, 1]
    x1, y1 = np.roll(x, -1), np.roll(y, -1)
    a = x * y1 - x1 * y
    A = a.sum() / 2
    return np.array([((x + x1) * a).sum() / (6 * A), ((y + y1) * a).sum() / (6 * A)])


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[1],
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--mode", choices=["eq15", "eq16"], help="which plan (default: print both)")
    ap.add_argument("--check", metavar="PLAN.json", help="compare a plan document with the reference")
    ap.add_argument("--write-json", metavar="FILE", help="write the reference plan document")
    ap.add_argument("--rtol", type=float, default=RTOL, help=f"--check tolerance (default {RTOL:g})")
    ap.add_argument("--pentagon", action="store_true", help="enumerate all edge assignments")
    ap.add_argument("--alternatives", action="store_true", help="try alternative readings")
    ap.add_argument("--p1-on-face", action="store_true",
                    help="use P1 projected onto face CD of the rectilinear pentagon (not the paper's printed p1)")
    a = ap.parse_args(argv)
    np.set_printoptions(precision=17)
    P = p1_on_face() if a.p1_on_face else P_PRINTED
    if (a.check or a.write_json) and not a.mode:
        ap.error("--check and --write-json need --mode eq15|eq16")
    if a.check:
        return check_plan(a.check, a.mode, a.rtol, res=solve(P, mode=a.mode))
    if a.write_json:
        res = solve(P, mode=a.mode)
        try:
            write_json_atomic(a.write_json, plan_document(res))
        except OSError as e:
            print(f"error: cannot write {a.write_json}: {e.strerror}", file=sys.stderr)
            return 2
        print(f"wrote {a.write_json} ({a.mode}{', P1 on face CD' if a.p1_on_face else ''})")
        return 0
    modes = [a.mode] if a.mode else ["eq15", "eq16"]
    print("inputs: r", R_TIP, "k_e", K_E, "mu", MU, "f_max", F_MAX, "phi", PHI)
    print("p_i (used) [m]   ", fmt(P), " (P1 projected onto face CD of R)" if a.p1_on_face else " (as printed)")
    print("n_i (printed)    ", fmt(N_PRINTED), " |n_i| =", fmt(np.linalg.norm(N_PRINTED, axis=1)))
    for mode in modes:
        res = solve(P, mode=mode)
        if not res["feasible"]:
            print(f"{mode}: empty cone: no grasp")
            continue
        print_solution(res)
        print_digits(res)
    print_pentagon(full=a.pentagon)
    if a.alternatives:
        print_alternatives()
    return 0


if __name__ == "__main__":
    sys.exit(main())
