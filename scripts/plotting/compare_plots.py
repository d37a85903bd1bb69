"""Plots of a `graspkit compare` results folder (`scripts/plot compare DIR`).

The folder (written by `graspkit compare`; tests/reference/make_fake_compare_results.py writes a
synthetic one) holds summary.json, one wide CSV per measure (`problem,<variant>,...`, one row per
problem, an empty field where there is no value), time_total.csv and time_<stage>.csv for each
of summary.json's timed_stages, and optionally kept_vs_error.csv, curves.csv (long) and
sim_hold_rate.csv (wide). run() writes, into OUTDIR:

  psi_per_problem   Psi of every problem for every variant, problems sorted by the first
                    variant's Psi; cells without a value as crosses in a band below the axis
  kept_vs_error     contact-kept rate vs pose-error level, per variant the median over problems
                    and the inter-quartile band (kept_vs_error.csv)
  time_per_planner  box plot of time_total per variant (log) and the median time per stage
  fig5_<problem>    dr_i(theta) in mm for one problem, colour per finger, style per variant
                    (curves.csv)
  psi_vs_kept       Psi vs the kept measure, all variants and problems, Pearson and Spearman
                    correlation over all points (and per variant in the legend)
  hold_vs_psi       Psi vs the simulated hold rate, likewise (sim_hold_rate.csv)

A missing optional file (kept_vs_error.csv, curves.csv, sim_hold_rate.csv) skips its plot with
a line on stderr; so does a null psi_measure / kept_measure in summary.json. Files summary.json
promises (the measure CSVs it names, the time CSVs) must exist: a missing or malformed one raises
CompareError, before anything is written.
"""

import csv
import difflib
import math
import os
import re
import sys

MARKERS = ["o", "s", "^", "D", "v", "P", "X", "<", ">", "*"]
COLORS = ["tab:blue", "tab:orange", "tab:green", "tab:red", "tab:purple", "tab:brown",
          "tab:pink", "tab:gray", "tab:olive", "tab:cyan"]
LINESTYLES = ["-", "--", ":", "-.", (0, (5, 1, 1, 1, 1, 1)), (0, (1, 3)), (0, (8, 3))]
FINGER_COLORS = ["tab:blue", "tab:orange", "tab:green", "tab:red", "tab:purple", "tab:brown"]
NUMBER = re.compile(r"[+-]?(\d+(\.\d*)?|\.\d+)([eE][+-]?\d+)?\Z")


class CompareError(Exception):
    pass


class Missing(CompareError):
    """An input file that does not exist (an optional one skips its plot)."""


def style(k):
    return dict(color=COLORS[k % len(COLORS)], marker=MARKERS[k % len(MARKERS)])


# ---------------------------------------------------------------- reading

def read_rows(path):
    try:
        with open(path, newline="") as fh:
            rows = list(csv.reader(fh))
    except FileNotFoundError:
        raise Missing(f"{path}: no such file")
    except (OSError, UnicodeDecodeError) as e:
        raise CompareError(f"{path}: cannot read: {getattr(e, 'strerror', None) or e}")
    except csv.Error as e:
        raise CompareError(f"{path}: not a CSV file: {e}")
    # (line number, fields), blank lines dropped
    rows = [(k + 1, r) for k, r in enumerate(rows) if r and any(f.strip() for f in r)]
    if not rows:
        raise CompareError(f"{path}: empty file (no header)")
    return rows


def number(text, path, line, column):
    if not NUMBER.match(text):
        raise CompareError(f"{path}:{line}: {column}: '{text}' is not a finite number")
    return float(text)


def load_summary(folder):
    import json
    path = os.path.join(folder, "summary.json")
    try:
        with open(path) as fh:
            doc = json.load(fh)
    except FileNotFoundError:
        raise CompareError(f"{path}: no such file (not a graspkit compare results folder?)")
    except (OSError, UnicodeDecodeError) as e:
        raise CompareError(f"{path}: cannot read: {getattr(e, 'strerror', None) or e}")
    except json.JSONDecodeError as e:
        raise CompareError(f"{path}: not valid JSON (line {e.lineno}, column {e.colno}: {e.msg})")
    if not isinstance(doc, dict):
        raise CompareError(f"{path}: expected a JSON object")
    for key in ("variants", "problems", "measures", "psi_measure", "kept_measure", "timed_stages",
                "curves_problem"):
        if key not in doc:
            raise CompareError(f"{path}: missing key {key}")

    def names(key):
        items = doc[key]
        if not isinstance(items, list) or not all(isinstance(i, dict) and isinstance(i.get("name"), str)
                                                  for i in items):
            raise CompareError(f"{path}: {key} must be a list of objects with a name")
        out = [i["name"] for i in items]
        dup = sorted({n for n in out if out.count(n) > 1})
        if dup:
            raise CompareError(f"{path}: {key}: duplicate name {dup[0]}")
        return out

    doc["_variants"] = names("variants")
    doc["_problems"] = names("problems")
    names("measures")
    if not doc["_variants"]:
        raise CompareError(f"{path}: no variants")
    if not doc["_problems"]:
        raise CompareError(f"{path}: no problems")
    stages = doc["timed_stages"]
    if not isinstance(stages, list) or not all(isinstance(s, str) for s in stages):
        raise CompareError(f"{path}: timed_stages must be a list of stage names")
    for key in ("psi_measure", "kept_measure", "curves_problem"):
        if doc[key] is not None and not isinstance(doc[key], str):
            raise CompareError(f"{path}: {key} must be a string or null")
    doc["_path"] = path
    return doc


def measure_file(summary, key):
    """The CSV of the measure summary[key] names, or None when the key is null."""
    name = summary[key]
    if name is None:
        return None
    for m in summary["measures"]:
        if m["name"] == name:
            f = m.get("file")
            if not isinstance(f, str) or not f or os.path.basename(f) != f:
                raise CompareError(f"{summary['_path']}: measure {name}: file must be a file name")
            return f
    raise CompareError(f"{summary['_path']}: {key} '{name}' is not one of the measures "
                       f"({', '.join(m['name'] for m in summary['measures']) or 'none'})")


def load_wide(path, summary):
    """A wide CSV as an array [problem, variant] in summary order, NaN where there is no value."""
    import numpy as np
    rows = read_rows(path)
    line, header = rows[0]
    variants, problems = summary["_variants"], summary["_problems"]
    if header[0] != "problem":
        raise CompareError(f"{path}:{line}: the header must start with 'problem', got '{header[0]}'")
    cols = header[1:]
    missing = [v for v in variants if v not in cols]
    extra = [c for c in cols if c not in variants]
    if missing or extra or len(set(cols)) != len(cols):
        what = []
        if missing:
            what.append("no column for variant " + ", ".join(missing))
        if extra:
            what.append("column " + ", ".join(extra) + " is no variant in summary.json")
        if not what:
            what.append("duplicate column")
        raise CompareError(f"{path}:{line}: " + "; ".join(what))
    out = np.full((len(problems), len(variants)), np.nan)
    index = {p: k for k, p in enumerate(problems)}
    seen = set()
    for line, row in rows[1:]:
        if len(row) != len(header):
            raise CompareError(f"{path}:{line}: {len(row)} fields, the header has {len(header)}")
        p = row[0]
        if p not in index:
            raise CompareError(f"{path}:{line}: problem '{p}' is not in summary.json")
        if p in seen:
            raise CompareError(f"{path}:{line}: problem '{p}' appears twice")
        seen.add(p)
        for c, text in zip(cols, row[1:]):
            if text.strip():
                out[index[p], variants.index(c)] = number(text.strip(), path, line, c)
    return out


def load_long(path, columns, summary, ints=()):
    """A long CSV as a list of dicts; variant/problem checked against summary.json, the other
    columns numbers (ints: integers)."""
    rows = read_rows(path)
    line, header = rows[0]
    missing = [c for c in columns if c not in header]
    if missing:
        raise CompareError(f"{path}:{line}: no column {', '.join(missing)} "
                           f"(expected header {','.join(columns)})")
    at = {c: header.index(c) for c in columns}
    out = []
    for line, row in rows[1:]:
        if len(row) != len(header):
            raise CompareError(f"{path}:{line}: {len(row)} fields, the header has {len(header)}")
        rec = {}
        for c in columns:
            text = row[at[c]].strip()
            if c in ("variant", "problem"):
                known = summary["_variants"] if c == "variant" else summary["_problems"]
                if text not in known:
                    raise CompareError(f"{path}:{line}: {c} '{text}' is not in summary.json")
                rec[c] = text
            elif c in ints:
                if not re.match(r"\d+\Z", text):
                    raise CompareError(f"{path}:{line}: {c}: '{text}' is not a whole number")
                rec[c] = int(text)
            else:
                rec[c] = number(text, path, line, c)
        out.append(rec)
    return out


# ---------------------------------------------------------------- statistics

def ranks(a):
    """Ranks 1..n, ties get their average rank (as Spearman's rho needs)."""
    import numpy as np
    _, inverse, counts = np.unique(a, return_inverse=True, return_counts=True)
    start = np.cumsum(counts) - counts + 1
    return (start + (counts - 1) / 2.0)[inverse]


def pearson(x, y):
    import numpy as np
    x = np.asarray(x, float) - np.mean(x)
    y = np.asarray(y, float) - np.mean(y)
    den = math.sqrt(float(np.dot(x, x)) * float(np.dot(y, y)))
    return float(np.dot(x, y)) / den if den > 0 else float("nan")


def spearman(x, y):
    return pearson(ranks(x), ranks(y))


def correlations(x, y, short=False):
    """'n = .., Pearson r = .., Spearman rho = ..' (or why there is none) for the points (x, y);
    short: 'n = .., r = .., rho = ..'."""
    n = len(x)
    if n < 3:
        return f"n = {n}" + ("" if short else ": too few points for a correlation")
    r = pearson(x, y)
    if math.isnan(r):
        return f"n = {n}" + (", constant" if short else ": no correlation (one coordinate is constant)")
    rho = spearman(x, y)
    if short:
        return f"n = {n}, r = {r:.2f}, rho = {rho:.2f}"
    return f"n = {n}: Pearson r = {r:.3f}, Spearman rho = {rho:.3f}"


# ---------------------------------------------------------------- plots

def status_note(summary):
    """'' for a complete run, else a line saying how much of it the files hold."""
    if summary.get("complete", True) is True:
        return ""
    done, total = summary.get("cells_done"), summary.get("cells_total")
    cells = f"{done} of {total} cells" if done is not None and total is not None else "some cells"
    why = ", interrupted" if summary.get("interrupted") else ""
    return f"\n[incomplete run: {cells} done{why}]"


def plot_psi_per_problem(plt, summary, psi, psi_name):
    import numpy as np
    variants, problems = summary["_variants"], summary["_problems"]
    first = psi[:, 0]
    # Sorted by the first variant's Psi; problems it has no value for at the end, by name.
    order = sorted(range(len(problems)),
                   key=lambda k: (math.isnan(first[k]), 0.0 if math.isnan(first[k]) else first[k],
                                  problems[k]))
    data = psi[order]
    n = len(problems)
    fig, ax = plt.subplots(figsize=(max(7.0, min(16.0, 3.0 + 0.3 * n)), 5.0))
    x = np.arange(n)
    width = 0.5 / max(1, len(variants) - 1) if len(variants) > 1 else 0.0
    any_missing = bool(np.isnan(data).any())
    finite = data[np.isfinite(data)]
    lo = min(0.0, float(finite.min())) if finite.size else 0.0
    hi = float(finite.max()) if finite.size else 1.0
    span = (hi - lo) or 1.0
    # A band below the data for the cells without a value (rug of crosses, one row per variant).
    band = 0.06 * span * len(variants) if any_missing else 0.0
    bottom = lo - 0.04 * span - band
    for j, v in enumerate(variants):
        dx = (j - (len(variants) - 1) / 2.0) * width
        ok = np.isfinite(data[:, j])
        k = int((~ok).sum())
        label = v + (f" ({k} without a value)" if k else "")
        st = style(j)
        ax.plot(x[ok] + dx, data[ok, j], ls="none", ms=6, mfc="none" if j % 2 else st["color"],
                mew=1.3, label=label, **st)
        if k:
            yrug = bottom + band * (j + 0.5) / len(variants)
            ax.plot(x[~ok] + dx, np.full(k, yrug), ls="none", marker="x", ms=6, mew=1.5,
                    color=st["color"])
    if any_missing:
        ax.axhspan(bottom, bottom + band, color="0.93", lw=0, zorder=0)
        ax.text(0.005, bottom + band, " x: no value (plan infeasible or not computed)",
                transform=ax.get_yaxis_transform(), fontsize=7, va="bottom", color="0.35")
    ax.set_ylim(bottom, hi + 0.06 * span)
    if any_missing:                      # no Psi ticks in the band of crosses
        ax.set_yticks([t for t in ax.get_yticks() if lo - 1e-9 * span <= t <= hi + 0.06 * span])
    ax.set_xlim(-0.7, n - 0.3)
    if n <= 60:
        ax.set_xticks(x)
        ax.set_xticklabels([problems[k] for k in order], rotation=90, fontsize=7)
    else:
        ax.set_xticks([])
    ax.set_xlabel(f"problem ({n}), sorted by {variants[0]}'s Psi")
    ax.set_ylabel("Psi [m rad]" + ("" if psi_name == "psi" else f" (measure {psi_name})"))
    ax.ticklabel_format(axis="y", style="sci", scilimits=(-2, 3))
    ax.set_title(f"Psi per problem and variant (sorted by {variants[0]})" + status_note(summary),
                 fontsize=10)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, loc="upper left")
    fig.tight_layout()
    missing = int(np.isnan(psi).sum())
    return fig, (f"{n} problem{'s' * (n != 1)} x {len(variants)} variant{'s' * (len(variants) != 1)}, "
                 f"{missing} cell{'s' * (missing != 1)} without a value")


def plot_kept_vs_error(plt, summary, rows):
    import numpy as np
    variants = summary["_variants"]
    levels = sorted({(r["max_translation_m"], r["phi_rad"]) for r in rows})
    ts = sorted({t for t, _ in levels})
    phis = sorted({p for _, p in levels})
    # x is the translation (mm) when it varies; with several rotation levels too, one line per
    # (variant, rotation), told apart by line style, when each rotation has >= 2 translations;
    # x is the rotation when only it varies; otherwise the levels in order.
    groups = {p: [lv for lv in levels if lv[1] == p] for p in phis}
    ticks = None
    if len(ts) > 1 and (len(phis) == 1 or (len(phis) <= len(LINESTYLES) and
                                           all(len(g) >= 2 for g in groups.values()))):
        xof = lambda lv: lv[0] * 1e3
        series = [(p, groups[p]) for p in phis]
        xlabel = "largest translation error [mm]"
        if len(phis) == 1:
            xlabel += f" (rotation error up to {phis[0]:g} rad)"
    elif len(ts) == 1:
        xof = lambda lv: lv[1]
        series = [(None, levels)]
        xlabel = f"largest rotation error [rad] (translation error up to {ts[0] * 1e3:g} mm)"
    else:
        order = {lv: k for k, lv in enumerate(levels)}
        xof = lambda lv: order[lv]
        series = [(None, levels)]
        xlabel = "pose error level: largest translation / largest rotation"
        ticks = [f"{t * 1e3:g} mm\n{p:g} rad" for t, p in levels]
    xs = sorted({xof(lv) for lv in levels})
    fig, ax = plt.subplots(figsize=(7.0, 4.6))
    for j, v in enumerate(variants):
        st = style(j)
        per = {lv: [] for lv in levels}
        for r in rows:
            if r["variant"] == v:
                per[(r["max_translation_m"], r["phi_rad"])].append(r["kept_fraction"])
        if not any(per.values()):
            ax.plot([], [], color=st["color"], label=f"{v}: no values")
            continue
        for k, (phi, lvs) in enumerate(series):
            have = [lv for lv in lvs if per[lv]]
            if not have:
                continue
            x = np.array([xof(lv) for lv in have])
            q = np.array([np.percentile(per[lv], [25, 50, 75]) for lv in have])
            counts = [len(per[lv]) for lv in have]
            nlab = f"{min(counts)}" if min(counts) == max(counts) else f"{min(counts)}-{max(counts)}"
            label = v + ("" if len(series) == 1 else f", rotation up to {phi:g} rad")
            ax.plot(x, q[:, 1], lw=1.6, ms=5, ls=LINESTYLES[k % len(LINESTYLES)],
                    label=f"{label} (median of {nlab} problems)", **st)
            ax.fill_between(x, q[:, 0], q[:, 2], color=st["color"], alpha=0.18 / len(series) ** 0.5,
                            lw=0)
    ax.set_ylim(-0.02, 1.02)
    if ticks:
        ax.set_xticks(xs)
        ax.set_xticklabels(ticks, fontsize=8)
    elif min(xs) > 0 and max(xs) / min(xs) >= 4:
        # Levels that grow geometrically (1, 2, 4, 8 mm) spread evenly on a log axis.
        from matplotlib.ticker import NullFormatter
        ax.set_xscale("log")
        ax.set_xticks(xs)
        ax.set_xticklabels([f"{x:g}" for x in xs])
        ax.xaxis.set_minor_formatter(NullFormatter())
        xlabel += ", log scale"
    ax.set_xlabel(xlabel)
    ax.set_ylabel("contact kept rate (fraction of sampled pose errors)")
    ax.set_title("Contact kept rate vs pose error: median over problems, band: inter-quartile range"
                 + status_note(summary), fontsize=10)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8 if len(series) == 1 else 6.5, loc="lower left")
    fig.tight_layout()
    return fig, f"{len(levels)} error levels, {len(rows)} rows"


def positive(values):
    import numpy as np
    v = values[np.isfinite(values)]
    return v[v > 0], int((v <= 0).sum())


def plot_time(plt, summary, total, stages):
    import numpy as np
    variants = summary["_variants"]
    fig, (ax, bx) = plt.subplots(1, 2, figsize=(12.0, 4.8), gridspec_kw={"width_ratios": [1, 1.5]})
    data, pos, labels, dropped = [], [], [], 0
    for j, v in enumerate(variants):
        vals, zero = positive(total[:, j])
        dropped += zero
        labels.append(f"{v}\n(n = {vals.size})")
        if vals.size:
            data.append(vals)
            pos.append(j)
    if data:
        ax.boxplot(data, positions=pos, widths=0.5, showfliers=False,
                   medianprops=dict(color="k"))
        rng = np.random.default_rng(0)       # fixed jitter: the same picture every time
        for vals, j in zip(data, pos):
            ax.plot(j + rng.uniform(-0.15, 0.15, vals.size), vals, ls="none", ms=3.5, alpha=0.6,
                    **style(j))
        ax.set_yscale("log")
    ax.set_xticks(range(len(variants)))
    ax.set_xticklabels(labels, fontsize=8)
    ax.set_xlim(-0.6, len(variants) - 0.4)
    ax.set_ylabel("time_total per problem [s]")
    note = f"; {dropped} zero times not shown" if dropped else ""
    ax.set_title(f"planning time per problem (box: quartiles, whiskers: 1.5 IQR){note}", fontsize=9)
    ax.grid(alpha=0.3, axis="y", which="both")

    med = np.full((len(stages), len(variants)), np.nan)
    for s, (name, arr) in enumerate(stages):
        for j in range(len(variants)):
            vals = arr[:, j][np.isfinite(arr[:, j])]
            if vals.size:
                med[s, j] = float(np.median(vals))
    width = 0.8 / len(variants)
    pos_med = med[np.isfinite(med) & (med > 0)]
    use_log = pos_med.size > 0 and pos_med.max() / pos_med.min() > 20
    for j, v in enumerate(variants):
        x = np.arange(len(stages)) + (j - (len(variants) - 1) / 2.0) * width
        h = med[:, j]
        ok = np.isfinite(h) & ((h > 0) | (not use_log))
        bx.bar(x[ok], h[ok], width=width * 0.95, color=style(j)["color"], label=v)
        for xi in x[~np.isfinite(h)]:
            bx.text(xi, 0.0, "n/a", transform=bx.get_xaxis_transform(), ha="center", va="bottom",
                    fontsize=6, color="0.4", rotation=90)
    if use_log:
        bx.set_yscale("log")
    bx.set_xticks(range(len(stages)))
    bx.set_xticklabels([n for n, _ in stages] or [], fontsize=9, rotation=30, ha="right")
    if not stages:
        bx.text(0.5, 0.5, "no timed stages in summary.json", transform=bx.transAxes, ha="center")
    bx.set_xlabel("stage")
    bx.set_ylabel("median time per stage [s]" + (" (log)" if use_log else ""))
    bx.set_title("median time per stage over the problems with a value (n/a: no value)", fontsize=9)
    bx.grid(alpha=0.3, axis="y", which="both")
    if stages:
        bx.legend(fontsize=8)
    fig.suptitle("Planning time per variant" + status_note(summary).replace("\n", " "), fontsize=11)
    fig.tight_layout()
    medians = ", ".join(f"{v} {np.median(total[:, j][np.isfinite(total[:, j])]):.3g} s"
                        if np.isfinite(total[:, j]).any() else f"{v} no value"
                        for j, v in enumerate(variants))
    return fig, f"median time_total: {medians}"


def plot_fig5(plt, summary, rows, problem):
    import numpy as np
    from matplotlib.lines import Line2D
    variants = summary["_variants"]
    curves = {}
    for r in rows:
        if r["problem"] == problem:
            curves.setdefault((r["variant"], r["finger"]), []).append((r["theta_rad"], r["dr_m"]))
    fingers = sorted({f for _, f in curves})
    fig, ax = plt.subplots(figsize=(7.2, 4.6))
    mm = 1e3
    vhandles, shown, drawn = [], [], []
    for j, v in enumerate(variants):
        ls = LINESTYLES[j % len(LINESTYLES)]
        mine = {f: np.array(sorted(curves[(v, f)])) for f in fingers if (v, f) in curves}
        if not mine:
            vhandles.append(Line2D([], [], color="0.5", ls=ls, label=f"{v}: no curves"))
            continue
        shown.append(v)
        # Earlier variants drawn wider, so a later one with the same curves still shows on top.
        lw = max(0.9, 2.4 - 0.5 * j)
        for f, c in mine.items():
            ax.plot(c[:, 0], c[:, 1] * mm, color=FINGER_COLORS[(f - 1) % len(FINGER_COLORS)], ls=ls,
                    lw=lw)
        # On a common theta grid: where every finger keeps contact.
        grids = [c[:, 0] for c in mine.values()]
        label = v
        if len(mine) == len(fingers) and all(g.shape == grids[0].shape and np.array_equal(g, grids[0])
                                            for g in grids):
            env = np.min([c[:, 1] for c in mine.values()], axis=0)
            label += f": all dr_i > 0 at {np.mean(env > 0) * 100:.0f} % of theta, min {env.min() * mm:.2f} mm"
        same = [w for w, theirs in drawn if theirs.keys() == mine.keys()
                and all(np.array_equal(theirs[f], mine[f]) for f in mine)]
        if same:
            label += f" (the same curves as {same[0]})"
        drawn.append((v, mine))
        vhandles.append(Line2D([], [], color="k", ls=ls, lw=lw, label=label))
    lo, hi = ax.get_ylim()
    span = hi - lo
    lo = min(lo, -0.08 * span)
    hi = max(hi, 0.08 * span)
    ax.axhspan(lo, 0.0, color="tab:red", alpha=0.07, lw=0)
    ax.axhline(0.0, color="k", lw=0.9)
    ax.text(0.99, 0.0, "below 0: contact lost ", transform=ax.get_yaxis_transform(), fontsize=8,
            ha="right", va="top", color="tab:red",
            bbox=dict(fc="white", ec="none", alpha=0.7, pad=1.0))
    ax.set_ylim(lo, hi)
    fhandles = [Line2D([], [], color=FINGER_COLORS[(f - 1) % len(FINGER_COLORS)], lw=2,
                       label=f"finger {f}") for f in fingers]
    leg = ax.legend(handles=fhandles, fontsize=8, loc="upper right")
    ax.add_artist(leg)
    ax.legend(handles=vhandles, fontsize=7, loc="lower center")
    ax.set_xlabel(r"$\theta_{obj}$ [rad]")
    ax.set_ylabel(r"$\Delta r_i = r - d_i$ [mm]")
    ax.set_title(f"Fig. 5-style curves for {problem}: colour = finger, line style = variant"
                 + status_note(summary), fontsize=10)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    return fig, f"{len(fingers)} fingers, variants {', '.join(shown) or 'none'}"


def plot_scatter(plt, summary, psi, other, ylabel, title):
    import numpy as np
    variants = summary["_variants"]
    fig, ax = plt.subplots(figsize=(6.8, 5.0))
    xs, ys = [], []
    for j, v in enumerate(variants):
        ok = np.isfinite(psi[:, j]) & np.isfinite(other[:, j])
        x, y = psi[ok, j], other[ok, j]
        xs.append(x)
        ys.append(y)
        corr = correlations(x, y, short=True)
        st = style(j)
        ax.plot(x, y, ls="none", ms=6, alpha=0.8, mfc="none" if j % 2 else st["color"], mew=1.3,
                label=f"{v} ({corr})", **st)
    x, y = np.concatenate(xs), np.concatenate(ys)
    stats = correlations(x, y)
    if not x.size:
        ax.text(0.5, 0.5, "no problem has both values for any variant", transform=ax.transAxes,
                ha="center", color="0.4")
    if not y.size or (y.min() >= 0 and y.max() <= 1):
        ax.set_ylim(-0.03, 1.03)        # both y quantities are rates
    ax.set_xlabel("Psi [m rad]")
    ax.set_ylabel(ylabel)
    ax.ticklabel_format(axis="x", style="sci", scilimits=(-2, 3))
    ax.set_title(f"{title}, all variants and problems\n{stats}" + status_note(summary), fontsize=10)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, loc="best")
    fig.tight_layout()
    return fig, stats


# ---------------------------------------------------------------- driver

def run(folder, save, outdir=None, problem=None, fmt="png", prog="scripts/plot compare",
        out=None, err=None):
    """Writes the plots of the results folder `folder` into outdir (default folder/plots) with
    save(fig, path); returns the paths written. Prints one line per file to out, one per skipped
    plot to err."""
    out = out or sys.stdout
    err = err or sys.stderr
    if fmt not in ("png", "svg"):
        raise CompareError(f"--format {fmt}: must be png or svg")
    if not os.path.isdir(folder):
        raise CompareError(f"{folder}: no such folder")
    summary = load_summary(folder)
    problems = summary["_problems"]
    if problem is not None and problem not in problems:
        close = difflib.get_close_matches(problem, problems, n=1)
        hint = f" (did you mean '{close[0]}'?)" if close else ""
        raise CompareError(f"--problem {problem}: no such problem in {summary['_path']}{hint}")

    def path(name):
        return os.path.join(folder, name)

    def load_optional(name, loader):
        try:
            return loader(path(name))
        except Missing as e:
            return e

    # Everything summary.json promises is read (and checked) before anything is written.
    psi_file = measure_file(summary, "psi_measure")
    kept_file = measure_file(summary, "kept_measure")
    psi = load_wide(path(psi_file), summary) if psi_file else None
    kept = load_wide(path(kept_file), summary) if kept_file else None
    total = load_wide(path("time_total.csv"), summary)
    stages = [(s, load_wide(path(f"time_{s}.csv"), summary)) for s in summary["timed_stages"]]
    kve = load_optional("kept_vs_error.csv", lambda p: load_long(
        p, ["variant", "max_translation_m", "phi_rad", "problem", "kept_fraction"], summary))
    curves = load_optional("curves.csv", lambda p: load_long(
        p, ["problem", "variant", "finger", "theta_rad", "dr_m"], summary, ints=("finger",)))
    hold = load_optional("sim_hold_rate.csv", lambda p: load_wide(p, summary))
    if not isinstance(curves, Exception):
        if any(r["finger"] < 1 for r in curves):
            raise CompareError(f"{path('curves.csv')}: fingers are numbered from 1")
        curve_problems = sorted({r["problem"] for r in curves})
        if problem is not None and problem not in curve_problems:
            raise CompareError(f"{path('curves.csv')}: no curves for problem {problem} (it has "
                               f"{', '.join(curve_problems) or 'none'})")

    outdir = outdir or os.path.join(folder, "plots")
    if os.path.exists(outdir) and not os.path.isdir(outdir):
        raise CompareError(f"{outdir}: exists and is not a folder")
    try:
        os.makedirs(outdir, exist_ok=True)
    except OSError as e:
        raise CompareError(f"{outdir}: cannot create the folder: {e.strerror}")

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    written = []

    def emit(stem, made):
        fig, info = made
        target = os.path.join(outdir, f"{stem}.{fmt}")
        try:
            save(fig, target)
        finally:
            plt.close(fig)
        written.append(target)
        print(f"wrote {target}: {info}", file=out)

    def skip(stem, why):
        print(f"{prog}: skipped {stem}.{fmt}: {why}", file=err)

    if psi is not None:
        emit("psi_per_problem", plot_psi_per_problem(plt, summary, psi, summary["psi_measure"]))
    else:
        skip("psi_per_problem", f"psi_measure is null in {summary['_path']}")
    if isinstance(kve, Exception):
        skip("kept_vs_error", str(kve))
    elif not kve:
        skip("kept_vs_error", f"{path('kept_vs_error.csv')}: no rows")
    else:
        emit("kept_vs_error", plot_kept_vs_error(plt, summary, kve))
    emit("time_per_planner", plot_time(plt, summary, total, stages))

    chosen = problem if problem is not None else summary["curves_problem"]
    if isinstance(curves, Exception):
        skip(f"fig5_{chosen or 'PROBLEM'}", str(curves))
    elif chosen is None:
        skip("fig5_PROBLEM", f"curves_problem is null in {summary['_path']} (name one with --problem; "
                             f"curves.csv has {', '.join(curve_problems) or 'none'})")
    elif chosen not in curve_problems:
        skip(f"fig5_{chosen}", f"{path('curves.csv')}: no curves for curves_problem {chosen} (it has "
                               f"{', '.join(curve_problems) or 'none'})")
    else:
        emit(f"fig5_{chosen}", plot_fig5(plt, summary, curves, chosen))

    if psi is None:
        skip("psi_vs_kept", f"psi_measure is null in {summary['_path']}")
    elif kept is None:
        skip("psi_vs_kept", f"kept_measure is null in {summary['_path']}")
    else:
        m = summary["kept_measure"]
        emit("psi_vs_kept", plot_scatter(plt, summary, psi, kept,
                                         f"contact kept rate ({m}, from {kept_file})",
                                         "Psi vs contact kept rate"))
    if isinstance(hold, Exception):
        skip("hold_vs_psi", str(hold))
    elif psi is None:
        skip("hold_vs_psi", f"psi_measure is null in {summary['_path']}")
    else:
        emit("hold_vs_psi", plot_scatter(plt, summary, psi, hold,
                                         "simulated hold rate (sim_hold_rate.csv)",
                                         "Psi vs simulated hold rate"))
    return written
