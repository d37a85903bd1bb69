#!/usr/bin/python3
"""Writes a synthetic `graspkit compare` results folder, for trying and testing
`scripts/plot compare` without the C++ side. The numbers are made up (plausible magnitudes only:
Psi around 1.5e-3 m rad, dr_i around 3 mm, kept rates 0.5..1); they are no reference values.

    /usr/bin/python3 tests/reference/make_fake_compare_results.py OUTDIR [--seed N]
        [--problems N] [--omit FILE ...] [--interrupted]

The same arguments write the same bytes (Python's random.Random(seed), no numpy). The folder has
the files of the format `graspkit compare` writes: summary.json (with `cells` empty), psi.csv,
kept.csv, epsilon.csv, sim_hold_rate.csv, time_total.csv, time_<stage>.csv for each timed stage,
kept_vs_error.csv (4 error levels) and curves.csv (one problem, `curves_problem`). Three variants
(eq15, eq16, ipopt), a few values missing (infeasible plans): ipopt fails on two problems, eq15 on
one, and the Monte Carlo measures miss one more value. --omit FILE leaves a file out (repeatable,
e.g. --omit sim_hold_rate.csv); --interrupted marks the run interrupted and blanks the last
problems' cells as if they had not been computed.
"""

import argparse
import json
import math
import os
import random
import sys

VARIANTS = [
    ("eq15", ["stages.forces.with.maximize_psi=false"]),
    ("eq16", []),
    ("ipopt", ["stages.forces.plugin=ipopt_psi"]),
]
STAGES = ["contacts", "forces", "targets", "index"]
# (max_translation_m, phi_rad) of the kept_vs_error levels.
LEVELS = [(0.001, 0.25), (0.002, 0.25), (0.004, 0.25), (0.008, 0.25)]
KEPT_LEVEL = 2          # kept.csv holds the kept rate at LEVELS[2] (4 mm, 0.25 rad)
PHI = 0.25


def num(x):
    return "" if x is None else format(x, ".17g")


def write_wide(path, problems, values):
    """values[variant][problem] -> float or None."""
    with open(path, "w") as fh:
        fh.write(",".join(["problem"] + [v for v, _ in VARIANTS]) + "\n")
        for p in problems:
            fh.write(",".join([p] + [num(values[v][p]) for v, _ in VARIANTS]) + "\n")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("outdir")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--problems", type=int, default=20, help="number of problems (>= 4)")
    ap.add_argument("--omit", action="append", default=[], metavar="FILE")
    ap.add_argument("--interrupted", action="store_true")
    a = ap.parse_args()
    if a.problems < 4:
        ap.error("--problems must be at least 4")
    rng = random.Random(a.seed)
    os.makedirs(a.outdir, exist_ok=True)

    problems = [("paper_pentagon", "config"), ("pentagon_auto", "config"),
                ("rounded_box_auto", "config")]
    problems += [(f"random_planar_{k:03d}", "random_planar") for k in range(a.problems - 3)]
    names = [p for p, _ in problems]
    variants = [v for v, _ in VARIANTS]

    # Per problem a "difficulty" that moves every variant's Psi; eq16 and ipopt maximize Psi
    # (ipopt a little better, sometimes), eq15 does not.
    base = {p: rng.uniform(0.6e-3, 2.2e-3) for p in names}
    psi = {v: {} for v in variants}
    for p in names:
        psi["eq15"][p] = base[p] * rng.uniform(0.70, 0.92)
        psi["eq16"][p] = base[p]
        psi["ipopt"][p] = base[p] * rng.uniform(0.99, 1.06)
    psi["eq15"]["paper_pentagon"] = 0.0015361730978815844     # the documented values
    psi["eq16"]["paper_pentagon"] = 0.0018406860095823748
    psi["ipopt"]["paper_pentagon"] = 0.0018406860095823748
    # Infeasible plans: no value in any measure of that cell.
    infeasible = {("ipopt", names[5]), ("ipopt", names[11 % len(names)]), ("eq15", names[8 % len(names)])}
    if a.interrupted:
        for p in names[-3:]:
            for v in variants:
                infeasible.add((v, p))
    for v, p in infeasible:
        psi[v][p] = None

    def kept_at(v, p, level):
        if psi[v][p] is None:
            return None
        t, _ = LEVELS[level]
        # Larger Psi, larger margin: the contact survives larger translations.
        margin = psi[v][p] / PHI                               # m, a typical dr_i
        x = (margin - t) / (0.35 * margin)
        k = 1.0 / (1.0 + math.exp(-3.0 * x)) + rng.gauss(0.0, 0.02)
        return min(1.0, max(0.0, k))

    kept_levels = {v: {p: [kept_at(v, p, i) for i in range(len(LEVELS))] for p in names}
                   for v in variants}
    kept = {v: {p: kept_levels[v][p][KEPT_LEVEL] for p in names} for v in variants}
    kept["eq16"][names[3]] = None                              # a Monte Carlo value missing
    epsilon = {v: {p: (None if psi[v][p] is None else rng.uniform(0.15, 0.25)) for p in names}
               for v in variants}
    hold = {v: {p: (None if psi[v][p] is None
                    else min(1.0, max(0.0, kept[v][p] + rng.gauss(0.0, 0.05)) if kept[v][p] is not None
                              else rng.uniform(0.6, 1.0)))
                for p in names} for v in variants}

    scale = {"contacts": 2e-3, "forces": {"eq15": 1.5e-4, "eq16": 4e-3, "ipopt": 6e-2},
             "targets": 2e-5, "index": 1.5e-2}
    times = {s: {v: {} for v in variants} for s in STAGES + ["total"]}
    for v in variants:
        for p in names:
            done = not (a.interrupted and p in names[-3:])
            tot = 0.0
            for s in STAGES:
                sc = scale[s][v] if isinstance(scale[s], dict) else scale[s]
                # An infeasible plan stops after the forces stage (no targets, no index).
                ran = done and not (psi[v][p] is None and s in ("targets", "index"))
                t = sc * math.exp(rng.gauss(0.0, 0.5)) if ran else None
                times[s][v][p] = t
                tot += t or 0.0
            times["total"][v][p] = tot * 1.02 + 1e-5 if done else None

    files = {
        "psi.csv": lambda f: write_wide(f, names, psi),
        "kept.csv": lambda f: write_wide(f, names, kept),
        "epsilon.csv": lambda f: write_wide(f, names, epsilon),
        "sim_hold_rate.csv": lambda f: write_wide(f, names, hold),
        "time_total.csv": lambda f: write_wide(f, names, times["total"]),
    }
    for s in STAGES:
        files[f"time_{s}.csv"] = (lambda s: lambda f: write_wide(f, names, times[s]))(s)

    def write_kept_vs_error(f):
        with open(f, "w") as fh:
            fh.write("variant,max_translation_m,phi_rad,problem,kept_fraction\n")
            for v in variants:
                for i, (t, phi) in enumerate(LEVELS):
                    for p in names:
                        k = kept_levels[v][p][i]
                        if k is not None:
                            fh.write(f"{v},{num(t)},{num(phi)},{p},{num(k)}\n")
    files["kept_vs_error.csv"] = write_kept_vs_error

    curves_problem = "paper_pentagon"

    def write_curves(f):
        # dr_i(theta) = a_i + b_i theta - c_i theta^2 (m): positive near theta = 0, some fingers
        # losing contact towards +-phi; the Psi-maximizing variants a little deeper.
        with open(f, "w") as fh:
            fh.write("problem,variant,finger,theta_rad,dr_m\n")
            for v in variants:
                if psi[v][curves_problem] is None:
                    continue
                gain = psi[v][curves_problem] / 0.0018406860095823748
                for i in range(3):
                    a0 = (2.6e-3 + 0.5e-3 * i) * gain
                    b = (-1) ** i * (4e-3 + 2e-3 * i)
                    c = 0.045 + 0.01 * i
                    for k in range(101):
                        th = -PHI + 2 * PHI * k / 100
                        fh.write(f"{curves_problem},{v},{i + 1},{num(th)},{num(a0 + b * th - c * th * th)}\n")
    files["curves.csv"] = write_curves

    for name in a.omit:
        if name not in files and name != "summary.json":
            ap.error(f"--omit {name}: not one of the files written "
                     f"({', '.join(sorted(files))}, summary.json)")
    for name, write in files.items():
        if name not in a.omit:
            write(os.path.join(a.outdir, name))

    total = len(names) * len(variants)
    done = total - (3 * len(variants) if a.interrupted else 0)
    summary = {
        "graspkit_version": "0.0.0-fake",
        "config": "fake_compare.yaml",
        "complete": not a.interrupted,
        "interrupted": a.interrupted,
        "cells_done": done,
        "cells_total": total,
        "threads": 2,
        "elapsed_s": sum(t for v in variants for t in times["total"][v].values() if t) / 2,
        "curves_problem": curves_problem,
        "variants": [{"name": v, "overrides": o} for v, o in VARIANTS],
        "problems": [{"name": p, "kind": k} for p, k in problems],
        "measures": [
            {"name": "psi", "plugin": "contact_margin", "primary": "psi", "file": "psi.csv"},
            {"name": "kept", "plugin": "monte_carlo_contact", "primary": "kept_fraction", "file": "kept.csv"},
            {"name": "epsilon", "plugin": "ferrari_canny", "primary": "epsilon_l1", "file": "epsilon.csv"},
        ],
        "psi_measure": "psi",
        "kept_measure": "kept",
        "timed_stages": STAGES,
        "cells": [],
    }
    if "summary.json" not in a.omit:
        with open(os.path.join(a.outdir, "summary.json"), "w") as fh:
            json.dump(summary, fh, indent=2)
            fh.write("\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
