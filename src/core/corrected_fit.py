#!/usr/bin/env python3
"""Fit the corrected model's factors to the design-space map.

Reads grid.csv (the canopies the factors are fitted to) and holdout.csv
(canopies drawn at random inside the box, never fitted), both written by
pfam-sweep, and writes:

- src/core/corrected_table.h, the function corrected.c calls for the factors;
- corrected.csv, the corrected model's error on every canopy: fitted (the
  fit's residual), left out (leave-one-out: the canopy's own row removed
  from the fit) and, for the held-out canopies, the fit's error there;
- fit.md, the table of worst errors that docs/accuracy.md quotes.

Model (terms.h, pfam_corrected_terms): with B the arched-wing terms of
Barrows (2002), Eqs. 43-55 with the paper's constants (k_A = 0.85, k_B = 1,
h* = Theta/4),
x = (AR - 4)/2, y = (t/c - 0.165)/0.085, z = (Theta / 60 deg)^2, the
features w = 1 - B.a_rc/B.a_pc (Eq. 50's share of the roll inertia in the
side mass) and k = s(Theta) / (AR^2 (t/c)^2), s = (1 - sin(2 Theta)/(2
Theta))/2 (the inclined sections' chordwise rotation against Eq. 55's
t^2 b^3), and q_d the monomials of x, y, z of total degree <= d:
  factor = q_d0 . C0 + w q_d1 . C1 + k q_d2 . C2
  term = B factor                      for the six masses and inertias,
  a_pc = B.a_pc + R (z q_d0 . C0 + w q_d1 . C1 + k q_d2 . C2),
  a_rc = a_pc (1 - w factor).
Each term has its own degrees (d0, d1, d2), a block left out when absent:
the smallest set of coefficients whose leave-one-out error stays within
LOO_TARGET (ties to the smaller error), chosen from the grid alone. The
masses' coefficients minimise the sum of squared relative errors, the
centres' the squared errors in units of R.

usage: python3 src/core/corrected_fit.py [--check]
  --check  write nothing; exit 1 if src/core/corrected_table.h is not what the
           committed CSV gives (degrees equal, coefficients within 1e-9).
Needs numpy.
"""
import csv
import itertools
import os
import re
import sys

import numpy as np

MAX_DEGREE = 3
TERMS = ["m11", "m22", "m33", "I11", "I22", "I33", "a_pc", "a_rc"]
LOO_TARGET = [1.0] * 6 + [0.2, 0.2]  # percent of the term; percent of R
HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
SWEEP = os.path.join(ROOT, "docs", "sweep")  # the map it fits, and the reports it writes
TABLE = os.path.join(HERE, "corrected_table.h")


def read(name):
    with open(os.path.join(SWEEP, name), newline="") as f:
        rows = [r for r in csv.DictReader(f) if r["section"] == "ellipse"]
    if not rows:
        sys.exit("fit.py: no elliptic-section rows in " + name)
    return rows


def graded(degree):
    """(i, j, k), exponents of x, y, z, of total degree <= degree, in
    graded order: 1; x, y, z; x^2, xy, xz, y^2, yz, z^2; x^3, ... (so the
    monomials of a lower degree are a prefix; corrected.c forms them so)."""
    return [(i, j, d - i - j) for d in range(degree + 1)
            for i in range(d, -1, -1) for j in range(d - i, -1, -1)]


def column(rows, group, term):
    return np.array([float(r[group + "_" + term]) for r in rows])


def geometry(rows):
    ar = np.array([float(r["ar"]) for r in rows])
    tc = np.array([float(r["tc"]) for r in rows])
    th = np.radians([float(r["theta_deg"]) for r in rows])
    R = np.array([float(r["arc_radius"]) for r in rows])
    return ar, tc, th, R


def s_of(th):
    """(1 - sin(2 th)/(2 th))/2, the mean of sin^2 over the arc [-th, th]:
    a series below 0.1 rad, where the difference cancels (as corrected.c)."""
    th = np.asarray(th, dtype=float)
    t2 = th * th
    series = t2 * (1.0 / 3.0 - t2 * (1.0 / 15.0 - t2 * (2.0 / 315.0 - t2 / 2835.0)))
    big = np.where(th < 0.1, 1.0, th)
    return np.where(th < 0.1, series, (2.0 * big - np.sin(2.0 * big)) / (4.0 * big))


def variables(rows):
    """x, y, z, w, k of the docstring."""
    ar, tc, th, _ = geometry(rows)
    apc = column(rows, "barrows_q", "a_pc")
    arc = column(rows, "barrows_q", "a_rc")
    w = np.where(th > 0.0, 1.0 - arc / apc, 0.0)
    k = s_of(th) / (ar * ar * tc * tc)
    return (ar - 4.0) / 2.0, (tc - 0.165) / 0.085, (th / np.radians(60.0)) ** 2, w, k


def basis(rows, degs, first=None):
    """(f q_d0, w q_d1, k q_d2), a degree below 0 leaving its block out."""
    x, y, z, w, k = variables(rows)
    f = np.ones(len(rows)) if first is None else first
    cols = []
    for d, g in zip(degs, (f, w, k)):
        if d >= 0:
            cols += [g * x ** i * y ** j * z ** l for i, j, l in graded(d)]
    return np.column_stack(cols)


def system(rows, t, degs, apc_fit=None):
    """The least-squares system A c ~ b of term t; A c - b is the error.
    apc_fit: (degrees, coefficients) of a_pc, which a_rc's factor needs."""
    P = column(rows, "panel", TERMS[t])
    B = column(rows, "barrows_q", TERMS[t])
    R = geometry(rows)[3]
    if t < 6:  # relative error of B factor
        return basis(rows, degs) * (B / P)[:, None], np.ones(len(rows))
    z, w = variables(rows)[2:4]
    if t == 6:  # error of B + R factor', in units of R
        return basis(rows, degs, z), (P - B) / R
    d6, c6 = apc_fit  # a_rc = a_pc (1 - w factor): error in units of R
    apc = column(rows, "barrows_q", "a_pc") + R * (basis(rows, d6, z) @ c6)
    return basis(rows, degs) * (-apc * w / R)[:, None], (P - apc) / R


def solve(A, b):
    c, *_ = np.linalg.lstsq(A, b, rcond=None)
    e = A @ c - b
    Q, _ = np.linalg.qr(A)
    h = np.sum(Q * Q, axis=1)
    return c, e, e / (1.0 - h)  # leave-one-out residuals: e_i / (1 - h_ii)


def fit(grid):
    """Per term: the degrees chosen, coefficients, fitted and left-out errors."""
    out = []
    apc_fit = None
    for t in range(8):
        best = None
        for degs in itertools.product(range(1, MAX_DEGREE + 1), range(-1, MAX_DEGREE + 1),
                                      range(-1, MAX_DEGREE + 1)):
            A, b = system(grid, t, degs, apc_fit)
            c, e, loo = solve(A, b)
            worst = 100.0 * np.max(np.abs(loo))
            key = (worst > LOO_TARGET[t], len(c) if worst <= LOO_TARGET[t] else 0, worst)
            if best is None or key < best[0]:
                best = (key, degs, c, e, loo)
        _, degs, c, e, loo = best
        out.append((degs, c, e, loo))
        if t == 6:
            apc_fit = (degs, c)
    return out


def held_out(hold, fits):
    apc_fit = (fits[6][0], fits[6][1])
    errs = []
    for t, (degs, c, _, _) in enumerate(fits):
        A, b = system(hold, t, degs, apc_fit)
        errs.append(A @ c - b)
    return np.array(errs)


def c_sum(coefs, offset, n):
    """A C expression: coefs . q[offset:offset+n]."""
    return " + ".join("%.17g * q[%d]" % (coefs[i], i) for i in range(n))


def table_text(fits):
    lines = [
        "/*",
        " * corrected_table.h: the corrected model's factors (corrected.c), as",
        " * fitted by src/core/corrected_fit.py to docs/sweep/grid.csv; regenerate, do not",
        " * edit. q: the 20 monomials of x, y, z of degree <= 3 in graded order",
        " * (1; x, y, z; x^2, xy, xz, y^2, yz, z^2; x^3, x^2 y, x^2 z, x y^2, xyz,",
        " * x z^2, y^3, y^2 z, y z^2, z^3). f[t] = first . C0 + w q . C1 + k q . C2",
        " * with first = q (a_pc: z q); degrees per term in the comments.",
        " */",
        "#ifndef PFAMI_CORRECTED_TABLE_H",
        "#define PFAMI_CORRECTED_TABLE_H",
        "",
        "static void corr_factors(const double q[20], double z, double w, double k, double f[8])",
        "{",
    ]
    for t, (degs, c, _, _) in enumerate(fits):
        parts, off = [], 0
        for b, d in enumerate(degs):
            if d < 0:
                continue
            n = len(graded(d))
            s = "(" + c_sum(c[off:off + n], 0, n) + ")"
            mult = ("z * " if t == 6 else "") if b == 0 else ("w * " if b == 1 else "k * ")
            parts.append(mult + s)
            off += n
        lines.append("  /* %s: degrees %s */" % (TERMS[t], ", ".join(
            "-" if d < 0 else str(d) for d in degs)))
        lines.append("  f[%d] = %s;" % (t, " +\n         ".join(parts)))
    lines += ["}", "", "#endif /* PFAMI_CORRECTED_TABLE_H */", ""]
    return "\n".join(lines)


def committed(fits):
    """True when the committed table has these degrees and coefficients."""
    with open(TABLE) as f:
        text = f.read()
    degs = re.findall(r"/\* (\S+): degrees ([-0-9, ]+) \*/", text)
    nums = [float(v) for v in re.findall(r"([-+0-9.eE]+) \* q\[", text)]
    want_degs = [(TERMS[t], ", ".join("-" if d < 0 else str(d) for d in fits[t][0]))
                 for t in range(8)]
    want = np.concatenate([c for _, c, _, _ in fits])
    return (degs == want_degs and len(nums) == len(want) and
            np.allclose(nums, want, rtol=1e-9, atol=1e-12))


def report(grid, hold, fits, held):
    lines = ["| term | degrees (q, w q, k q) | coefficients | fitted | left out (each of %d) "
             "| held out (%d) | unit |" % (len(grid), len(hold)),
             "|---|---|---|---|---|---|---|"]
    for t, (degs, c, e, loo) in enumerate(fits):
        unit = "% of the term" if t < 6 else "% of R"
        lines.append("| %s | %s | %d | %.2f | %.2f | %.2f | %s |" % (
            TERMS[t], ", ".join("-" if d < 0 else str(d) for d in degs), len(c),
            100 * np.max(np.abs(e)), 100 * np.max(np.abs(loo)), 100 * np.max(np.abs(held[t])),
            unit))
    total = sum(len(c) for _, c, _, _ in fits)
    return "\n".join(lines) + "\n\n%d coefficients in all.\n" % total


def main():
    args = sys.argv[1:]
    if any(a != "--check" for a in args):
        sys.exit("usage: python3 src/core/corrected_fit.py [--check]")
    check = "--check" in args
    grid, hold = read("grid.csv"), read("holdout.csv")
    fits = fit(grid)
    held = held_out(hold, fits)
    if check:
        if not committed(fits):
            sys.exit("fit.py: src/core/corrected_table.h is not the fit of docs/sweep/grid.csv")
        print("fit.py: src/core/corrected_table.h is the fit of docs/sweep/grid.csv")
        return
    with open(TABLE, "w") as f:
        f.write(table_text(fits))
    with open(os.path.join(SWEEP, "corrected.csv"), "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(["set", "ar", "tc", "theta_deg"] +
                   ["%s_%s" % (kind, t) for kind in ("fitted", "left_out") for t in TERMS])
        for i, r in enumerate(grid):
            w.writerow(["grid", r["ar"], r["tc"], r["theta_deg"]] +
                       ["%.9f" % fits[t][2][i] for t in range(8)] +
                       ["%.9f" % fits[t][3][i] for t in range(8)])
        for i, r in enumerate(hold):
            w.writerow(["holdout", r["ar"], r["tc"], r["theta_deg"]] +
                       ["%.9f" % held[t][i] for t in range(8)] * 2)
    text = report(grid, hold, fits, held)
    with open(os.path.join(SWEEP, "fit.md"), "w") as f:
        f.write(text)
    sys.stdout.write(text)


if __name__ == "__main__":
    main()
