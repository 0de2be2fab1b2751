"""Tests of the Python package parafoil_am (src/python), run by ctest and CI.

The package is installed into a venv (tests/python/run.sh does it as the
README says) and imported from outside the repository. Reference numbers:
- the C library itself: the program named by PFAM_REFERENCE
  (tests/python/pfam_reference.c) prints, for fixed inputs, the outputs of
  every core function, and the package must give exactly the same doubles;
- the paper's Table 2 (approximation column, half a unit of the last digit);
- closed forms derived here (Pappus's volume, the span rule);
- pfam-panel (PFAM_PANEL) for the panel solve, to 1e-12.
Batches are compared with scalar calls bit for bit. Bad input must raise
PfamError with the library's status and text and, for a canopy, the member at
fault, and in a batch the index of the first bad element; wrong shapes and
types raise ValueError or TypeError.
"""

import json
import math
import os
import subprocess
import tempfile
import unittest

import numpy as np

import parafoil_am as pfam

CANOPY = pfam.Canopy(3.0, 1.0, 0.15, 2.5, 0.611, hstar="arc")
O, D, ZERO = (0.1, -0.2, 0.3), (0.5, 0.25, -1.5), (0.0, 0.0, 0.0)
R_CG, V, W = (0.05, 0.0, 0.4), (9.0, 1.2, 2.5), (0.3, -0.2, 0.5)
WIND, F, G = (1.0, -2.0, 0.5), (5.0, -3.0, 110.0), (1.5, -8.0, 0.7)
J = [[12.0, 0.0, 0.3], [0.0, 11.0, 0.0], [0.3, 0.0, 3.0]]


def program(var):
    path = os.environ.get(var)
    if not path or not os.path.exists(path):
        raise unittest.SkipTest(f"{var} does not name the C program (set by ctest and .ci/run)")
    return path


def reference():
    return json.loads(subprocess.run([program("PFAM_REFERENCE")], check=True,
                                     capture_output=True, text=True).stdout)


def flat8(t):
    return list(t.m) + list(t.I) + [t.a_pc, t.a_rc]


class SameNumbersAsC(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.ref = reference()

    def test_version(self):
        self.assertEqual(pfam.version(), self.ref["version"])
        self.assertEqual(pfam.__version__, self.ref["version"])

    def test_terms(self):
        self.assertEqual(flat8(pfam.arched_terms(CANOPY)), self.ref["arched"])
        self.assertEqual(flat8(pfam.flat_terms(CANOPY)), self.ref["flat"])
        self.assertEqual(flat8(pfam.lissaman_brown_terms(CANOPY)), self.ref["lissaman_brown"])
        self.assertEqual(flat8(pfam.corrected_terms(CANOPY)), self.ref["corrected"])
        flat = pfam.Canopy(3.0, 1.0, 0.15, 2.5, 0.0, hstar="arc")
        self.assertEqual(flat8(pfam.corrected_terms(flat)), self.ref["corrected_flat"])
        corner = pfam.Canopy.from_span_angle(7.0, 1.25, 0.3, 0.995)
        self.assertEqual([corner.arc_radius, corner.arc_half_angle],
                         self.ref["corrected_corner_canopy"])
        self.assertEqual(flat8(pfam.corrected_terms(corner)), self.ref["corrected_corner"])

    def test_matrix_translate_centres(self):
        t = pfam.arched_terms(CANOPY)
        A = pfam.matrix(t, 1.225, O)
        self.assertIsInstance(A, np.ndarray)
        self.assertEqual(A.shape, (6, 6))
        self.assertEqual(A.tolist(), self.ref["matrix"])
        self.assertEqual(pfam.translate(A, D).tolist(), self.ref["translate"])
        self.assertEqual(list(pfam.centres(pfam.matrix(t, 1.225, ZERO))), self.ref["centres"])
        # the same from numpy inputs and lists of lists
        self.assertEqual(pfam.matrix(t, 1.225, np.array(O)).tolist(), self.ref["matrix"])
        self.assertEqual(pfam.translate(A.tolist(), list(D)).tolist(), self.ref["translate"])

    def test_dynamics(self):
        A = pfam.matrix(pfam.arched_terms(CANOPY), 1.225, O)
        R = pfam.rigid_matrix(12.0, R_CG, J)
        self.assertEqual(R.tolist(), self.ref["rigid"])
        p, h = pfam.momentum(A, V, W)
        self.assertEqual([p.tolist(), h.tolist()], [self.ref["p"], self.ref["h"]])
        f, g = pfam.nonlinear(A, V, W)
        self.assertEqual([f.tolist(), g.tolist()], [self.ref["f"], self.ref["g"]])
        f, g = pfam.nonlinear(A, V, W, omit_munk=True)
        self.assertEqual([f.tolist(), g.tolist()], [self.ref["f_omit"], self.ref["g_omit"]])
        dv, dw = pfam.accelerations(R, A, V, W, WIND, F, G, omit_munk=True)
        self.assertEqual([dv.tolist(), dw.tolist()], [self.ref["dv"], self.ref["dw"]])

    def test_ellipsoid(self):
        self.assertEqual(pfam.ellipsoid_matrix((3.0, 2.0, 1.0), 1.225).tolist(),
                         self.ref["ellipsoid"])


class DocumentedValues(unittest.TestCase):
    def test_table2(self):
        # Barrows (2002) Table 2, approximation column, to half a unit of the
        # last printed digit (tests/support/ref_barrows2002.h); m11 and m22 are the
        # paper's known exceptions (docs/equations.md) and are left out
        t = pfam.arched_terms(pfam.Canopy(3.0, 1.0, 0.15, 2.5, 0.611))
        self.assertAlmostEqual(t.m[2], 1.77, delta=0.005)
        self.assertAlmostEqual(t.I[0], 0.100, delta=0.0005)
        self.assertAlmostEqual(t.I[1], 0.0693, delta=0.00005)
        self.assertAlmostEqual(t.a_pc, 2.35, delta=0.005)

    def test_span_rule_constructors(self):
        # canopy.h: R = (b - t) / (2 sin Theta) and Theta = asin((b - t) / (2 R))
        c = pfam.Canopy.from_span_angle(3.0, 1.0, 0.15, 0.611)
        self.assertAlmostEqual(c.arc_radius, 2.85 / (2 * math.sin(0.611)), delta=1e-15)
        self.assertEqual((c.k_A, c.k_B, c.hstar), (0.85, 1.0, "quarter-theta"))
        c = pfam.canopy_from_span_radius(3.0, 1.0, 0.15, 2.5)
        self.assertAlmostEqual(c.arc_half_angle, math.asin(2.85 / 5.0), delta=1e-15)
        # a batch of constructors gives a batch canopy
        c = pfam.Canopy.from_span_angle(np.array([2.5, 3.0, 3.5]), 1.0, 0.15, 0.611)
        self.assertEqual(c.arc_radius.shape, (3,))
        self.assertEqual(pfam.arched_terms(c).m.shape, (3, 3))

    def test_enclosed_air_pappus(self):
        # air.h: V = (pi a h) 2 R_m Theta + (4/3) pi a h^2, a = c/2, h = t/2,
        # R_m = (b - t) / (2 sin Theta): Pappus's theorem, derived here
        b, c, t, th = 3.0, 1.0, 0.15, 0.611
        a, h, Rm = c / 2, t / 2, (b - t) / (2 * math.sin(th))
        volume = math.pi * a * h * 2 * Rm * th + 4 / 3 * math.pi * a * h * h
        A = pfam.enclosed_air_matrix(pfam.Canopy(b, c, t, 2.5, th), 1.225)
        self.assertAlmostEqual(A[0, 0] / 1.225, volume, delta=1e-13 * volume)
        self.assertEqual(A.tolist(), A.T.tolist())  # exactly symmetric


def box_canopies(rng, n):
    """n random canopies inside the corrected model's fitted box: b/c in
    [2, 6], t/c in [0.08, 0.25], Theta in (0, 60 deg], other k_A"""
    chord = rng.uniform(0.8, 1.2, n)
    c = pfam.Canopy.from_span_angle(rng.uniform(2.0, 6.0, n) * chord, chord,
                                    rng.uniform(0.08, 0.25, n) * chord,
                                    rng.uniform(1e-3, math.pi / 3, n))
    c.k_A = rng.uniform(0.8, 0.9, n)
    return c


def random_batch(rng, n):
    """n random, valid inputs of every core function"""
    c = pfam.Canopy.from_span_angle(rng.uniform(2.0, 4.0, n), rng.uniform(0.8, 1.2, n),
                                    rng.uniform(0.1, 0.2, n), rng.uniform(0.3, 1.0, n))
    c.k_A = rng.uniform(0.8, 0.9, n)
    t = pfam.arched_terms(c)
    rho = rng.uniform(1.0, 1.3, n)
    o = rng.normal(size=(n, 3))
    A = pfam.matrix(t, rho, o)
    mass = rng.uniform(5, 15, n)
    r = rng.normal(size=(n, 3)) * 0.1
    Jd = rng.uniform(1, 10, (n, 3))
    Jcg = np.zeros((n, 3, 3))
    for k in range(3):
        Jcg[:, k, k] = Jd[:, k]
    Jcg[:, 0, 2] = Jcg[:, 2, 0] = 0.1
    vec = [rng.normal(size=(n, 3)) for _ in range(5)]
    return c, t, rho, o, A, mass, r, Jcg, vec


class Broadcasting(unittest.TestCase):
    def test_shapes(self):
        span = np.linspace(2.9, 3.1, 4)
        c = pfam.Canopy(span, 1.0, 0.15, 2.5, 0.611)
        t = pfam.arched_terms(c)
        self.assertEqual((t.m.shape, t.I.shape, t.a_pc.shape, t.a_rc.shape),
                         ((4, 3), (4, 3), (4,), (4,)))
        self.assertIsInstance(pfam.arched_terms(CANOPY).a_pc, float)
        tc = pfam.corrected_terms(pfam.Canopy(span, np.ones((2, 1)), 0.15, 2.5, 0.611))
        self.assertEqual((tc.m.shape, tc.I.shape, tc.a_pc.shape, tc.a_rc.shape),
                         ((2, 4, 3), (2, 4, 3), (2, 4), (2, 4)))
        self.assertIsInstance(pfam.corrected_terms(CANOPY).a_rc, float)
        # (5, 1, 3) points against (4,) canopies: (5, 4, 6, 6)
        A = pfam.matrix(t, 1.225, np.zeros((5, 1, 3)))
        self.assertEqual(A.shape, (5, 4, 6, 6))
        self.assertEqual(pfam.translate(A, (0.0, 0.0, 1.0)).shape, (5, 4, 6, 6))
        self.assertEqual(pfam.translate(A[0, 0], np.zeros((7, 3))).shape, (7, 6, 6))
        a_pc, a_rc = pfam.centres(pfam.matrix(t, 1.0, ZERO))
        self.assertEqual((a_pc.shape, a_rc.shape), ((4,), (4,)))
        R = pfam.rigid_matrix(np.full((2, 1), 12.0), R_CG, J)
        self.assertEqual(R.shape, (2, 1, 6, 6))
        p, h = pfam.momentum(A, V, np.zeros((4, 3)))
        self.assertEqual((p.shape, h.shape), ((5, 4, 3), (5, 4, 3)))
        f, g = pfam.nonlinear(A[0], V, W)
        self.assertEqual((f.shape, g.shape), ((4, 3), (4, 3)))
        Rr = pfam.rigid_matrix(12.0, R_CG, J)
        dv, dw = pfam.accelerations(Rr, A, np.tile(V, (4, 1)), W, WIND, F, G)
        self.assertEqual((dv.shape, dw.shape), ((5, 4, 3), (5, 4, 3)))
        self.assertEqual(pfam.ellipsoid_matrix(np.ones((3, 3)), [1.0, 2.0, 3.0]).shape,
                         (3, 6, 6))
        self.assertEqual(pfam.enclosed_air_matrix(c, 1.225, np.zeros((2, 1, 3))).shape,
                         (2, 4, 6, 6))
        # an empty batch
        self.assertEqual(pfam.matrix(pfam.arched_terms(CANOPY), 1.0, np.zeros((0, 3))).shape,
                         (0, 6, 6))

    def test_shapes_that_do_not_broadcast(self):
        t = pfam.arched_terms(pfam.Canopy(np.ones(4) * 3.0, 1.0, 0.15, 2.5, 0.611))
        with self.assertRaises(ValueError) as cm:
            pfam.matrix(t, 1.225, np.zeros((3, 3)))
        self.assertIn("o (3,)", str(cm.exception))
        with self.assertRaises(ValueError):
            pfam.arched_terms(pfam.Canopy(np.ones(4) * 3, np.ones(3), 0.15, 2.5, 0.611))

    def check_batch_equals_scalars(self, n):
        rng = np.random.default_rng(20021)
        c, t, rho, o, A, mass, r, Jcg, (v, w, wind, f, g) = random_batch(rng, n)
        R = pfam.rigid_matrix(mass, r, Jcg)
        batch = {
            "arched": pfam.arched_terms(c), "flat": pfam.flat_terms(c),
            "lb": pfam.lissaman_brown_terms(c),
            "translate": pfam.translate(A, o), "centres": pfam.centres(A),
            "momentum": pfam.momentum(A, v, w), "nonlinear": pfam.nonlinear(A, v, w, True),
            "accel": pfam.accelerations(R, A, v, w, wind, f, g),
            "accel_omit": pfam.accelerations(R, A, v, w, wind, f, g, omit_munk=True),
            "ellipsoid": pfam.ellipsoid_matrix(np.abs(o) + 0.5, rho),
            "air": pfam.enclosed_air_matrix(c, rho, o),
        }
        cb = box_canopies(rng, n)
        batch["corrected"] = pfam.corrected_terms(cb)
        step = max(1, n // 60)  # every element of a small batch, 60 of a large one
        for i in range(0, n, step):
            cbi = pfam.Canopy(cb.span[i], cb.chord[i], cb.thickness[i], cb.arc_radius[i],
                              cb.arc_half_angle[i], cb.k_A[i])
            self.assertEqual(flat8(pfam.corrected_terms(cbi)),
                             flat8(pfam.Terms(*(x[i] for x in batch["corrected"]))))
            ci = pfam.Canopy(c.span[i], c.chord[i], c.thickness[i], c.arc_radius[i],
                             c.arc_half_angle[i], c.k_A[i])
            ti = pfam.arched_terms(ci)
            self.assertEqual(flat8(ti), flat8(pfam.Terms(*(x[i] for x in batch["arched"]))))
            self.assertEqual(flat8(pfam.flat_terms(ci)),
                             flat8(pfam.Terms(*(x[i] for x in batch["flat"]))))
            self.assertEqual(flat8(pfam.lissaman_brown_terms(ci)),
                             flat8(pfam.Terms(*(x[i] for x in batch["lb"]))))
            Ai = pfam.matrix(ti, rho[i], o[i])
            self.assertTrue(np.array_equal(Ai, A[i]))
            self.assertTrue(np.array_equal(pfam.translate(A[i], o[i]), batch["translate"][i]))
            self.assertEqual(pfam.centres(A[i]),
                             (batch["centres"][0][i], batch["centres"][1][i]))
            Ri = pfam.rigid_matrix(mass[i], r[i], Jcg[i])
            self.assertTrue(np.array_equal(Ri, R[i]))
            for key, got in (("momentum", pfam.momentum(A[i], v[i], w[i])),
                             ("nonlinear", pfam.nonlinear(A[i], v[i], w[i], True)),
                             ("accel", pfam.accelerations(Ri, Ai, v[i], w[i], wind[i], f[i],
                                                          g[i])),
                             ("accel_omit", pfam.accelerations(Ri, Ai, v[i], w[i], wind[i],
                                                               f[i], g[i], omit_munk=True))):
                self.assertTrue(np.array_equal(got[0], batch[key][0][i]), key)
                self.assertTrue(np.array_equal(got[1], batch[key][1][i]), key)
            self.assertTrue(np.array_equal(pfam.ellipsoid_matrix(np.abs(o[i]) + 0.5, rho[i]),
                                           batch["ellipsoid"][i]))
            self.assertTrue(np.array_equal(pfam.enclosed_air_matrix(ci, rho[i], o[i]),
                                           batch["air"][i]))

    def test_batch_equals_scalar_calls(self):
        self.check_batch_equals_scalars(37)

    def test_large_batch_without_the_gil(self):
        # from PFAM_PY_NOGIL elements on the loop runs without the GIL
        self.check_batch_equals_scalars(pfam._core.PFAM_PY_NOGIL + 300)

    def test_threads(self):
        # batches in two threads at once give the single-threaded numbers
        import threading
        rng = np.random.default_rng(7)
        _, _, _, _, A, mass, r, Jcg, (v, w, wind, f, g) = random_batch(rng, 20000)
        R = pfam.rigid_matrix(mass, r, Jcg)
        want = pfam.accelerations(R, A, v, w, wind, f, g)
        got = [None, None]

        def run(k):
            got[k] = pfam.accelerations(R, A, v, w, wind, f, g)
        threads = [threading.Thread(target=run, args=(k,)) for k in range(2)]
        for th in threads:
            th.start()
        for th in threads:
            th.join()
        for k in range(2):
            self.assertTrue(np.array_equal(got[k][0], want[0]))
            self.assertTrue(np.array_equal(got[k][1], want[1]))

    def test_non_contiguous_and_other_dtypes(self):
        rng = np.random.default_rng(3)
        _, t, rho, o, A, *_ = random_batch(rng, 10)
        big = np.zeros((10, 2, 3))
        big[:, 1, :] = o
        view = big[:, 1, :]  # strided
        self.assertFalse(view.flags.c_contiguous)
        self.assertTrue(np.array_equal(pfam.matrix(t, rho, view), A))
        At = np.ascontiguousarray(np.swapaxes(A, 1, 2)).swapaxes(1, 2)  # Fortran-ordered cores
        self.assertTrue(np.array_equal(pfam.translate(At, o), pfam.translate(A, o)))
        self.assertTrue(np.array_equal(pfam.matrix(t, rho, o[::-1][::-1]), A))
        # big-endian doubles and integers are converted; float32 too
        self.assertTrue(np.array_equal(pfam.matrix(t, rho, o.astype(">f8")), A))
        self.assertEqual(pfam.matrix(pfam.arched_terms(CANOPY), 1, np.array([0, 0, 1])).tolist(),
                         pfam.matrix(pfam.arched_terms(CANOPY), 1.0, (0.0, 0.0, 1.0)).tolist())


class Errors(unittest.TestCase):
    def assertStatus(self, status, fn, *args, field=None, index=None, **kw):
        """fn(*args) raises PfamError with this status, the library's text, this
        field (the diag's: None when it names none) and index; returns the
        exception."""
        with self.assertRaises(pfam.PfamError) as cm:
            fn(*args, **kw)
        e = cm.exception
        self.assertEqual(e.status, status)
        self.assertIn(e.message, str(e))
        self.assertEqual(e.field, field)
        self.assertEqual(e.index, index)
        name = {pfam.PFAM_EINVAL: "PFAM_EINVAL", pfam.PFAM_ENONFINITE: "PFAM_ENONFINITE",
                pfam.PFAM_EDOM: "PFAM_EDOM", pfam.PFAM_ENOTSPD: "PFAM_ENOTSPD",
                pfam.PFAM_EMESH: "PFAM_EMESH", pfam.PFAM_EIO: "PFAM_EIO"}[status]
        self.assertEqual(e.name, name)
        if field is None and e.detail is None:
            self.assertIn(f": {name}: {e.message}", str(e))
        elif field is not None:  # the CLI's order: the status, then the field, then why
            self.assertIn(f": {name}: {field}: ", str(e))
        if index is not None:
            self.assertTrue(str(e).endswith(f", at index {index}"), str(e))
        return e

    def test_bad_canopy(self):
        e = self.assertStatus(pfam.PFAM_EDOM, pfam.arched_terms,
                              pfam.Canopy(-3, 1, 0.15, 2.5, 0.6), field="span")
        self.assertIn("span: span = -3 is not > 0", str(e))
        e = self.assertStatus(pfam.PFAM_ENONFINITE, pfam.flat_terms,
                              pfam.Canopy(3, math.nan, 0.15, 2.5, 0.6), field="chord")
        self.assertIn("chord: chord = nan", str(e))
        e = self.assertStatus(pfam.PFAM_EINVAL, pfam.arched_terms,
                              pfam.Canopy(3, 1, 0.15, 2.5, 0.6, hstar="exact"), field="hstar")
        # an unknown name is passed on as the value after the last, in the library's words
        self.assertIn("hstar: hstar = 2 is not PFAM_HSTAR_QUARTER_THETA (0) or PFAM_HSTAR_ARC (1)",
                      str(e))

    def test_span_that_does_not_fit_its_arc(self):
        # canopy.h: an arched wing needs |b - (2 R sin(Theta) + t)| <= 5% of b;
        # the paper's R = 2.5, Theta = 0.611 and t = 0.15 give 3.018
        arc = 2.0 * 2.5 * math.sin(0.611) + 0.15
        self.assertEqual(f"{arc:.4g}", "3.018")
        for fn in (pfam.arched_terms, pfam.flat_terms, pfam.lissaman_brown_terms):
            e = self.assertStatus(pfam.PFAM_EDOM, fn, pfam.Canopy(9, 1, 0.15, 2.5, 0.611),
                                  field="span")
            self.assertIn(f"PFAM_EDOM: span: b = 9 does not fit 2 R sin(Theta) + t = 3.018 "
                          f"within 5% ({e.message})", str(e))
        # the edges of the 5%, from both sides
        pfam.arched_terms(pfam.Canopy(arc / 1.05 * (1 + 1e-9), 1, 0.15, 2.5, 0.611))
        pfam.arched_terms(pfam.Canopy(arc / 0.95 * (1 - 1e-9), 1, 0.15, 2.5, 0.611))
        self.assertStatus(pfam.PFAM_EDOM, pfam.arched_terms,
                          pfam.Canopy(arc / 1.05 * (1 - 1e-9), 1, 0.15, 2.5, 0.611), field="span")
        self.assertStatus(pfam.PFAM_EDOM, pfam.arched_terms,
                          pfam.Canopy(arc / 0.95 * (1 + 1e-9), 1, 0.15, 2.5, 0.611), field="span")
        # a flat wing has no arc to fit: any R
        pfam.flat_terms(pfam.Canopy(9, 1, 0.15, 2.5, 0.0))

    def test_every_canopy_field(self):
        # canopy.h's domain, member by member; the first bad one is named, after
        # the status precedence (EINVAL, then ENONFINITE, then EDOM)
        good = dict(span=3.0, chord=1.0, thickness=0.15, arc_radius=2.5, arc_half_angle=0.611)
        cases = [
            (dict(span=0.0), pfam.PFAM_EDOM, "span", "span = 0 is not > 0"),
            (dict(span=math.inf), pfam.PFAM_ENONFINITE, "span", "span = inf"),
            (dict(chord=-1.0), pfam.PFAM_EDOM, "chord", "chord = -1 is not > 0"),
            (dict(thickness=0.0), pfam.PFAM_EDOM, "thickness", "thickness = 0 is not > 0"),
            (dict(thickness=1.5), pfam.PFAM_EDOM, "thickness",
             "thickness = 1.5 is more than the chord, 1"),
            (dict(arc_radius=0.0), pfam.PFAM_EDOM, "arc_radius", "arc_radius = 0 is not > 0"),
            (dict(arc_radius=-1.0, arc_half_angle=0.0), pfam.PFAM_EDOM, "arc_radius",
             "arc_radius = -1 is not >= 0 for a flat wing"),
            (dict(arc_radius=math.nan), pfam.PFAM_ENONFINITE, "arc_radius", "arc_radius = nan"),
            (dict(arc_half_angle=-0.1), pfam.PFAM_EDOM, "arc_half_angle",
             "arc_half_angle = -0.1 is not in [0, pi/2]"),
            (dict(arc_half_angle=1.6), pfam.PFAM_EDOM, "arc_half_angle",
             "arc_half_angle = 1.6 is not in [0, pi/2]"),
            (dict(k_A=0.0), pfam.PFAM_EDOM, "k_A", "k_A = 0 is not > 0"),
            (dict(k_B=-2.0), pfam.PFAM_EDOM, "k_B", "k_B = -2 is not > 0"),
            (dict(k_B=-math.inf), pfam.PFAM_ENONFINITE, "k_B", "k_B = -inf"),
            # a NaN comes before a value out of range, whatever the members' order
            (dict(span=-3.0, k_A=math.nan), pfam.PFAM_ENONFINITE, "k_A", "k_A = nan"),
        ]
        for change, status, field, why in cases:
            with self.subTest(change=change):
                e = self.assertStatus(status, pfam.arched_terms,
                                      pfam.Canopy(**{**good, **change}), field=field)
                self.assertEqual(e.detail, why)
                self.assertIn(f"{field}: {why} ({e.message})", str(e))
                self.assertEqual(e.function, "pfam_arched_terms")
                # the same member refused inside a batch: its index and field
                batch = {k: np.full((3, 4), v)
                         for k, v in {**good, "k_A": 0.85, "k_B": 1.0}.items()}
                for k, v in change.items():
                    batch[k][2, 1] = v
                    batch[k][2, 3] = v
                e = self.assertStatus(status, pfam.arched_terms, pfam.Canopy(**batch),
                                      field=field, index=(2, 1))
                self.assertEqual(e.detail, why)

    def test_corrected_outside_its_box(self):
        # terms.h: outside b/c in [2, 6], t/c in [0.08, 0.25], Theta in [0, 60 deg]
        # pfam_corrected_terms returns PFAM_EDOM and pfam_corrected_check names
        # "span" (b/c), "thickness" (t/c) or "arc_half_angle"; the detail says
        # the box and the quantity outside it
        box = ("is outside the corrected model's fitted box, b/c in [2, 6], t/c in "
               "[0.08, 0.25] and Theta in [0, 60 deg]")
        cases = [
            (pfam.Canopy.from_span_angle(7.2, 1.0, 0.15, 0.611), "span", "b/c = 7.2"),
            (pfam.Canopy.from_span_angle(3.0, 2.0, 0.3, 0.611), "span", "b/c = 1.5"),
            (pfam.Canopy.from_span_angle(3.0, 1.0, 0.3, 0.611), "thickness", "t/c = 0.3"),
            (pfam.Canopy.from_span_angle(3.0, 1.0, 0.05, 0.611), "thickness", "t/c = 0.05"),
            (pfam.Canopy.from_span_angle(3.0, 1.0, 0.15, 1.2), "arc_half_angle",
             "Theta = 1.2 rad (68.7549354157 deg)"),
            # b/c and t/c both outside: b/c is named, as pfam_corrected_check does
            (pfam.Canopy.from_span_angle(8.0, 1.0, 0.01, 0.611), "span", "b/c = 8"),
        ]
        for c, field, has in cases:
            with self.subTest(field=field, has=has):
                e = self.assertStatus(pfam.PFAM_EDOM, pfam.corrected_terms, c, field=field)
                self.assertEqual(e.function, "pfam_corrected_terms")
                self.assertEqual(e.detail, f"{has} {box}")
                self.assertIn(f"PFAM_EDOM: {field}: {has} {box} ({e.message})", str(e))
                pfam.arched_terms(c)  # Barrows' own model takes it
        # within a relative 1e-9 of a bound is inside; beyond it is not
        pfam.corrected_terms(pfam.Canopy.from_span_angle(6.0 * (1 + 5e-10), 1.0, 0.15, 0.6))
        pfam.corrected_terms(pfam.Canopy.from_span_angle(3.0, 1.0, 0.25, math.pi / 3))
        pfam.corrected_terms(pfam.Canopy(3.0, 1.0, 0.15, 0.0, 0.0))  # flat, R = 0
        self.assertStatus(pfam.PFAM_EDOM, pfam.corrected_terms,
                          pfam.Canopy.from_span_angle(6.0 * (1 + 2e-9), 1.0, 0.15, 0.6),
                          field="span")
        # in a batch: the first element outside, by index, with its member
        theta = np.full((2, 3), 0.611)
        theta[1, 1] = theta[1, 2] = 1.1
        e = self.assertStatus(pfam.PFAM_EDOM, pfam.corrected_terms,
                              pfam.Canopy.from_span_angle(3.0, 1.0, 0.15, theta),
                              field="arc_half_angle", index=(1, 1))
        self.assertTrue(e.detail.startswith("Theta = 1.1 rad ("), e.detail)
        # the canopy's own domain comes first, said as for the other models: a
        # span that does not fit its arc, a negative span, NaN and infinite
        # members, an unknown hstar (NaN before a value out of range or the box)
        own = [
            (pfam.Canopy(9, 1, 0.15, 2.5, 0.611), pfam.PFAM_EDOM, "span",
             "b = 9 does not fit 2 R sin(Theta) + t = 3.018 within 5%"),
            (pfam.Canopy(-3, 1, 0.15, 2.5, 0.611), pfam.PFAM_EDOM, "span", "span = -3 is not > 0"),
            (pfam.Canopy(3, math.nan, 0.15, 2.5, 0.611), pfam.PFAM_ENONFINITE, "chord",
             "chord = nan"),
            (pfam.Canopy(30, 1, 0.15, 2.5, 0.611, k_B=math.inf), pfam.PFAM_ENONFINITE, "k_B",
             "k_B = inf"),
            (pfam.Canopy(3, 1, 0.15, math.nan, 1.3), pfam.PFAM_ENONFINITE, "arc_radius",
             "arc_radius = nan"),
            (pfam.Canopy(3, 1, 0.15, 2.5, 0.611, k_A=0.0), pfam.PFAM_EDOM, "k_A",
             "k_A = 0 is not > 0"),
        ]
        for c, status, field, why in own:
            with self.subTest(field=field, why=why):
                e = self.assertStatus(status, pfam.corrected_terms, c, field=field)
                self.assertEqual(e.detail, why)
                self.assertEqual(
                    str(e), str(self.assertStatus(status, pfam.arched_terms, c, field=field))
                    .replace("pfam_arched_terms", "pfam_corrected_terms"))
        self.assertStatus(pfam.PFAM_EINVAL, pfam.corrected_terms,
                          pfam.Canopy(3, 1, 0.15, 2.5, 0.6, hstar="exact"), field="hstar")
        # a NaN in a batch: its index and member, as arched_terms says it
        chord = np.ones(5)
        chord[3] = math.nan
        e = self.assertStatus(pfam.PFAM_ENONFINITE, pfam.corrected_terms,
                              pfam.Canopy(3.0, chord, 0.15, 2.5, 0.611), field="chord",
                              index=(3,))
        self.assertEqual(e.detail, "chord = nan")
        with self.assertRaises(TypeError):
            pfam.corrected_terms("not a canopy")
        with self.assertRaises(TypeError):
            pfam.corrected_terms(CANOPY, CANOPY)

    def test_batch_errors_name_the_first_element(self):
        t = pfam.arched_terms(CANOPY)
        o = np.zeros((4, 5, 3))
        o[3, 0, 1] = math.nan
        o[1, 2, 2] = math.inf
        e = self.assertStatus(pfam.PFAM_ENONFINITE, pfam.matrix, t, 1.0, o, field="o",
                              index=(1, 2))
        self.assertEqual(e.function, "pfam_matrix")
        self.assertEqual(e.detail, "o[2] = inf")
        rho = np.ones(6)
        rho[4] = -1.0
        self.assertStatus(pfam.PFAM_EDOM, pfam.matrix, t, rho, ZERO, field="rho", index=(4,))
        A = pfam.matrix(t, 1.0, ZERO)
        As = np.stack([A, A, np.zeros((6, 6))])
        self.assertStatus(pfam.PFAM_ENOTSPD, pfam.accelerations, As, As, V, W, WIND, F, G,
                          index=(2,))
        # a broadcast operand: the index is that of the broadcast result
        self.assertStatus(pfam.PFAM_ENOTSPD, pfam.accelerations, np.zeros((6, 6)),
                          np.zeros((6, 6)), np.zeros((2, 3)), W, WIND, F, G, index=(0,))
        spans = np.array([3.0, 3.0, 9.0])
        self.assertStatus(pfam.PFAM_EDOM, pfam.Canopy.from_span_radius, spans, 1.0, 0.15, 2.5,
                          field="span", index=(2,))
        self.assertStatus(pfam.PFAM_EDOM, pfam.Canopy.from_span_angle, 3.0, 1.0, 0.15,
                          np.array([0.6, 0.0]), field="arc_half_angle", index=(1,))
        self.assertStatus(pfam.PFAM_ENONFINITE, pfam.Canopy.from_span_angle, 3.0, math.nan,
                          0.15, 0.6, field="chord")

    def test_bad_values(self):
        # not a canopy: the argument the diag names (the C name), and the message is the
        # library's
        t = pfam.arched_terms(CANOPY)
        e = self.assertStatus(pfam.PFAM_EDOM, pfam.matrix, t, -1.0, ZERO, field="rho")
        self.assertEqual(str(e), f"pfam_matrix: PFAM_EDOM: rho: rho = -1 is not > 0 ({e.message})")
        self.assertStatus(pfam.PFAM_EDOM, pfam.matrix, t, 0.0, ZERO, field="rho")
        self.assertStatus(pfam.PFAM_ENONFINITE, pfam.matrix, t, 1.0, (0, math.inf, 0), field="o")
        A = pfam.matrix(t, 1.0, ZERO)
        self.assertStatus(pfam.PFAM_EDOM, pfam.rigid_matrix, -1.0, R_CG, J, field="mass")
        self.assertStatus(pfam.PFAM_ENOTSPD, pfam.rigid_matrix, 1.0, R_CG,
                          [[1, 0, 0], [0, 1, 0], [0, 0, -1]], field="J_cg")
        singular = [[0.0] * 6 for _ in range(6)]
        self.assertStatus(pfam.PFAM_ENOTSPD, pfam.accelerations, singular, singular, V, W,
                          ZERO, ZERO, ZERO)
        self.assertStatus(pfam.PFAM_EDOM, pfam.centres, singular, field="A_c")
        self.assertStatus(pfam.PFAM_EDOM, pfam.ellipsoid_matrix, (1, 0, 1), 1.0,
                          field="semi_axes")
        bad = A.copy()
        bad[2][3] = math.nan
        self.assertStatus(pfam.PFAM_ENONFINITE, pfam.translate, bad, D, field="A_o")
        self.assertStatus(pfam.PFAM_ENONFINITE, pfam.nonlinear, A, (math.nan, 0, 0), W,
                          field="v")
        self.assertStatus(pfam.PFAM_EDOM, pfam.enclosed_air_matrix, CANOPY, 0.0, field="rho")
        e = self.assertStatus(pfam.PFAM_EDOM, pfam.enclosed_air_matrix,
                              pfam.Canopy(9, 1, 0.15, 2.5, 0.611), 1.0, field="span")
        self.assertEqual(e.function, "pfam_enclosed_air_matrix")

    def test_bad_shapes_and_types(self):
        t = pfam.arched_terms(CANOPY)
        A = pfam.matrix(t, 1.0, ZERO)
        with self.assertRaises(ValueError):
            pfam.translate([[0.0] * 5] * 6, D)
        with self.assertRaises(ValueError) as cm:
            pfam.matrix(t, 1.0, (0.0, 0.0))
        self.assertIn("o must have shape (..., 3), not (2,)", str(cm.exception))
        with self.assertRaises(ValueError):
            pfam.accelerations(A, A, V, W, WIND, F, np.zeros((2, 4)))
        with self.assertRaises(ValueError):
            pfam.rigid_matrix(1.0, R_CG, np.eye(4))
        for bad in ("abc", None, [1j, 0, 0], np.array([1j, 0, 0]), {"x": 1}, object(),
                    np.array(["a", "b", "c"]), [1, "a", 2]):
            with self.subTest(bad=bad):
                with self.assertRaises((TypeError, ValueError)):
                    pfam.matrix(t, 1.0, bad)
        with self.assertRaises(TypeError):
            pfam.matrix(t, "1.0", ZERO)
        with self.assertRaises(TypeError):
            pfam.arched_terms("not a canopy")
        with self.assertRaises(TypeError):
            pfam.matrix((1, 2), 1.0, ZERO)
        with self.assertRaises(TypeError):
            pfam.matrix(t, 1.0)
        with self.assertRaises(TypeError):
            pfam.matrix(t, 1.0, ZERO, 4)
        with self.assertRaises(TypeError):
            pfam.matrix(t, 1.0, ZERO, colour=4)
        with self.assertRaises(TypeError):
            pfam.arched_terms(pfam.Canopy("3", 1, 0.15, 2.5, 0.6))
        # keywords work as the signatures say
        self.assertTrue(np.array_equal(pfam.matrix(terms=t, rho=1.0, o=ZERO), A))
        self.assertTrue(np.array_equal(pfam.matrix(t, o=ZERO, rho=1.0), A))


class SameWordsAsC(unittest.TestCase):
    """For each kind of refusal, PfamError says what C's pfam_diag says, in the
    same words: its text is pfam_diag_format's line (printed by the
    reference program for the same call), .field and .detail are the diag's.
    The words are those pinned in tests/core/test_canopy.c (test_messages),
    tests/core/test_corrected.c (test_box_messages) and test_matrix.c;
    tests/matlab/test_pfam.m checks the same lines in Octave."""

    @classmethod
    def setUpClass(cls):
        cls.lines = reference()["messages"]

    def check(self, key, fn, args, field, detail, index=None):
        with self.assertRaises(pfam.PfamError) as cm:
            fn(*args)
        e = cm.exception
        self.assertEqual((e.field, e.detail), (field, detail))
        want = self.lines[key] + ("" if index is None else f", at index {index}")
        self.assertEqual(str(e), want)
        return e

    def test_a_canopy_member(self):
        self.check("member", pfam.arched_terms, (pfam.Canopy(-1.0, 1.0, 0.15, 2.5, 0.611),),
                   "span", "span = -1 is not > 0")
        # and in a batch: the same line, with the element's index
        spans = np.array([3.0, -1.0])
        self.check("member", pfam.arched_terms, (pfam.Canopy(spans, 1.0, 0.15, 2.5, 0.611),),
                   "span", "span = -1 is not > 0", index=(1,))

    def test_the_span_rule(self):
        self.check("span_rule", pfam.arched_terms, (pfam.Canopy(0.1, 1.0, 0.15, 2.5, 0.611),),
                   "span", "b = 0.1 does not fit 2 R sin(Theta) + t = 3.018 within 5%")

    def test_the_corrected_models_box(self):
        self.check("box", pfam.corrected_terms, (pfam.Canopy(7.2, 1.0, 0.15, 2.5, 0.0),),
                   "span", "b/c = 7.2 is outside the corrected model's fitted box, b/c in "
                   "[2, 6], t/c in [0.08, 0.25] and Theta in [0, 60 deg]")

    def test_a_nan_argument(self):
        t = pfam.arched_terms(pfam.Canopy(3.0, 1.0, 0.15, 2.5, 0.611))
        self.check("nan", pfam.matrix, (t, 1.225, (0.0, math.nan, 0.0)), "o", "o[1] = nan")

    def test_a_bad_mesh(self):
        # faces numbered from 0, as the arrays index them (index_base 0)
        if not hasattr(pfam, "check_mesh") or "mesh" not in self.lines:
            self.skipTest("the package or the reference program has no panel module")
        v, f = cube()
        f[3, 1] = 99
        e = self.check("mesh", pfam.check_mesh, (v, f), "mesh",
                       "face 3 refers to vertex 99, but there are 8")
        self.assertEqual(e.status, pfam.PFAM_EMESH)

    def test_a_constructor(self):
        self.check("constructor", pfam.Canopy.from_span_radius, (6.15, 1.0, 0.15, 2.5), "span",
                   "b - t = 6 is more than 2 R = 5 (beyond the semicircle)")


def cube(size=1.0, at=(0.0, 0.0, 0.0)):
    """A cube as 12 outward-wound triangles"""
    v = np.array([[x, y, z] for x in (0, 1) for y in (0, 1) for z in (0, 1)], float) * size
    v += np.asarray(at)
    f = np.array([[0, 1, 3], [0, 3, 2], [4, 6, 7], [4, 7, 5], [0, 4, 5], [0, 5, 1],
                  [2, 3, 7], [2, 7, 6], [0, 2, 6], [0, 6, 4], [1, 5, 7], [1, 7, 3]])
    return v, f


class Panel(unittest.TestCase):
    def pfam_panel(self, *args):
        out = subprocess.run([program("PFAM_PANEL"), "--format", "json", *args], check=True,
                             capture_output=True, text=True).stdout
        return json.loads(out)

    def assertClose(self, A, B, rtol=1e-12):
        A, B = np.asarray(A), np.asarray(B)
        scale = np.abs(B).max()
        self.assertLessEqual(np.abs(A - B).max(), rtol * scale, f"\n{A}\n{B}")

    def test_canopy_against_pfam_panel(self):
        for extra in ([], ["--symmetry"], ["--solver", "lu", "--ref", "0.1,0.2,-1",
                                             "--density", "1.225"]):
            with self.subTest(extra=extra):
                ref = self.pfam_panel("--canopy", "--panels", "300", *extra)
                c = pfam.Canopy(**ref["canopy"])
                v, f = pfam.canopy_mesh(c, panels=300)
                self.assertEqual(len(f), ref["panels"])
                r = pfam.panel_solve(v, f, ref=ref["reference_point"], density=ref["density"],
                                     symmetry="--symmetry" in extra,
                                     solver="lu" if "lu" in extra else "gmres")
                self.assertClose(r.A, ref["A"])
                self.assertEqual((r.panels, r.unknowns, r.iterations, r.bytes),
                                 (ref["panels"], ref["unknowns"], ref["iterations"],
                                  ref["bytes"]))
                self.assertAlmostEqual(r.asymmetry, ref["asymmetry"], delta=1e-12)
                self.assertEqual(r.size_ratio, ref["size_ratio"])
                self.assertGreater(r.seconds, 0.0)
                self.assertEqual(r.A.shape, (6, 6))

    def test_canopy_mesh_sections(self):
        # section= as pfam-panel --section, camber= and camber_position= as
        # --camber and --camber-position; t is the canopy's
        c = pfam.Canopy.from_span_angle(3.0, 1.0, 0.15, 0.611)
        v0, f0 = pfam.canopy_mesh(c, panels=240)
        v1, f1 = pfam.canopy_mesh(c, panels=240, section="ellipse", camber=0.0)
        self.assertTrue(np.array_equal(v0, v1) and np.array_equal(f0, f1))
        for spec, kw, extra in (("naca4:2415", {}, []),
                                ("clarky", {}, []),
                                ("clarky", {"camber": 0.0}, ["--camber", "0"]),
                                ("ellipse", {"camber": 0.03, "camber_position": 0.3},
                                 ["--camber", "0.03", "--camber-position", "0.3"])):
            with self.subTest(section=spec, **kw):
                ref = self.pfam_panel("--canopy", "--panels", "240", "--symmetry", "--thickness",
                                      "0.15", "--section", spec, *extra)
                self.assertEqual(ref["section"]["kind"], spec.split(":")[0])
                v, f = pfam.canopy_mesh(pfam.Canopy(**ref["canopy"]), panels=240, section=spec,
                                        **kw)
                self.assertEqual(len(f), ref["panels"])
                r = pfam.panel_solve(v, f, symmetry=True)
                self.assertClose(r.A, ref["A"])
                self.assertFalse(np.array_equal(v, v0))
        def status(fn, *args, **kw):
            with self.assertRaises(pfam.PfamError) as cm:
                fn(*args, **kw)
            return cm.exception
        e = status(pfam.canopy_mesh, c, panels=240, section="naca4:241")
        self.assertEqual((e.status, e.field), (pfam.PFAM_EINVAL, "section"))
        e = status(pfam.canopy_mesh, c, panels=240, section="naca4:2015")
        self.assertEqual((e.status, e.field), (pfam.PFAM_EDOM, "section"))
        e = status(pfam.canopy_mesh, c, panels=240, camber=0.5)
        self.assertEqual((e.status, e.field), (pfam.PFAM_EDOM, "section.camber"))
        self.assertEqual(e.detail, "camber = 0.5 is not in [0, 0.2]")
        e = status(pfam.canopy_mesh, c, panels=240, camber=0.02, camber_position=float("nan"))
        self.assertEqual((e.status, e.field), (pfam.PFAM_ENONFINITE, "section.camber_position"))
        with self.assertRaisesRegex(ValueError, r"is 12% thick, but the canopy's t/c is 15%"):
            pfam.canopy_mesh(c, panels=240, section="naca4:2412")
        with self.assertRaises(ValueError):  # the Clark Y's mean line is its own
            pfam.canopy_mesh(c, panels=240, section="clarky", camber_position=0.3)
        for bad in ({"section": 3}, {"camber": "0.02"}, {"camber": True},
                    {"camber_position": 1j}):
            with self.assertRaises(TypeError):
                pfam.canopy_mesh(c, panels=240, **bad)

    def test_mesh_from_a_path(self):
        c = pfam.Canopy.from_span_angle(3.0, 1.0, 0.15, 0.611)
        v, f = pfam.canopy_mesh(c, panels=240)
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "canopy.obj")
            pfam.write_mesh(path, v, f)
            v2, f2 = pfam.read_mesh(path)
            self.assertTrue(np.array_equal(v, v2))  # 17 digits: the same doubles
            self.assertTrue(np.array_equal(f, f2))
            from pathlib import Path
            r1 = pfam.panel_solve(v, f, symmetry=True)
            r2 = pfam.panel_solve(path, symmetry=True)
            r3 = pfam.panel_solve(Path(path), symmetry=True)
            self.assertTrue(np.array_equal(r1.A, r2.A))
            self.assertTrue(np.array_equal(r1.A, r3.A))
            ref = self.pfam_panel("--mesh", path, "--symmetry")
            self.assertClose(r2.A, ref["A"])
            air = pfam.mesh_air_matrix(path, rho=1.0)
            self.assertClose(air, pfam.mesh_air_matrix(v, f))
            self.assertAlmostEqual(air[0, 0], ref["enclosed_air"]["volume"], delta=1e-13)
        with self.assertRaises(pfam.PfamError) as cm:
            pfam.read_mesh("/nonexistent/mesh.obj")
        self.assertEqual(cm.exception.status, pfam.PFAM_EIO)

    def test_mesh_from_an_stl_path(self):
        # the canopy's quadrilaterals split into triangles, written as binary
        # STL (float32) and as ASCII STL (17 digits) with struct and format
        # here: read_mesh() welds the repeated vertices back into the mesh
        import struct
        from pathlib import Path
        c = pfam.Canopy.from_span_angle(3.0, 1.0, 0.15, 0.611)
        v, f = pfam.canopy_mesh(c, panels=240)
        tris = []
        for q in f:
            tris.append(q[:3])
            if q[3] >= 0:
                tris.append([q[0], q[2], q[3]])
        tris = np.array(tris)
        v32 = v.astype(np.float32).astype(np.float64)  # what the binary file holds
        binary = b"solid canopy".ljust(80) + struct.pack("<I", len(tris))
        for t in tris:
            binary += struct.pack("<12fH", 0, 0, 0, *v[t].ravel(), 0)
        ascii = "solid canopy\n" + "".join(
            "facet normal 0 0 0\nouter loop\n" +
            "".join("vertex %.17g %.17g %.17g\n" % tuple(v[k]) for k in t) +
            "endloop\nendfacet\n" for t in tris) + "endsolid\n"
        with tempfile.TemporaryDirectory() as d:
            pb, pa = os.path.join(d, "canopy-binary.stl"), os.path.join(d, "canopy.obj")
            with open(pb, "wb") as out:
                out.write(binary)
            with open(pa, "w") as out:  # named .obj: the content decides
                out.write(ascii)
            for path, want in ((pb, v32), (Path(pa), v)):
                with self.subTest(path=str(path)):
                    v2, f2 = pfam.read_mesh(path)
                    self.assertEqual(f2.shape, (len(tris), 3))  # triangles only
                    # the same points, bit for bit, in the order the triangles use them
                    self.assertTrue(np.array_equal(np.sort(v2, axis=0), np.sort(want, axis=0)))
                    self.assertTrue(np.array_equal(v2[f2], want[tris]))
                    r = pfam.panel_solve(path)  # one diagonal each: not mirror-symmetric
                    r0 = pfam.panel_solve(want, tris)
                    self.assertTrue(np.array_equal(r.A, r0.A))
                    ref = self.pfam_panel("--mesh", str(path))
                    self.assertClose(r.A, ref["A"])
                    self.assertClose(pfam.mesh_air_matrix(path), pfam.mesh_air_matrix(want, tris))
            # float32 moves each vertex by 2^-24 of itself at most: the matrix
            # moves by about that, far within 1e-6
            self.assertClose(pfam.panel_solve(pb).A, pfam.panel_solve(v, tris).A, 1e-6)
            with open(pb, "wb") as out:  # a triangle missing, and the count to fit
                out.write(binary[:80] + struct.pack("<I", len(tris) - 1) + binary[134:])
            with self.assertRaises(pfam.PfamError) as cm:
                pfam.read_mesh(pb)
            self.assertEqual(cm.exception.status, pfam.PFAM_EMESH)
            self.assertIn("not watertight", cm.exception.detail)
            self.assertIn("(3 open edges in all)", cm.exception.detail)
            with open(pb, "wb") as out:  # cut short
                out.write(binary[:-1])
            with self.assertRaises(pfam.PfamError) as cm:
                pfam.check_mesh(pb)
            self.assertIn("truncated", cm.exception.detail)
            self.assertEqual(cm.exception.function, "pfam_mesh_check")

    def test_ellipsoid_against_the_exact_matrix(self):
        # Lamb's exact ellipsoid: the panel method's error falls as about 8/N
        ax = (1.0, 0.6, 0.3)
        v, f = pfam.ellipsoid_mesh(ax, 0, 32, 16)
        r = pfam.panel_solve(v, f)
        exact = pfam.ellipsoid_matrix(ax, 1.0)
        for k in range(6):
            self.assertLess(abs(r.A[k, k] / exact[k, k] - 1), 8 * 8 / r.panels)

    def test_fast_method(self):
        # the fast method against the dense one on the same mesh: within its
        # far-field tolerance of the largest entry (panel.h)
        ax = (3.0, 2.0, 1.0)
        v, f = pfam.ellipsoid_mesh(ax, 0, 40, 20)
        d = pfam.panel_solve(v, f, method="dense", exact_diameters=7.0)
        self.assertEqual(d.method, "dense")
        for tol in (1e-3, 1e-6):
            r = pfam.panel_solve(v, f, method="fast", exact_diameters=7.0, far_tolerance=tol,
                                 threads=2)
            self.assertEqual(r.method, "fast")
            self.assertLessEqual(np.max(np.abs(r.A - d.A)) / np.max(np.abs(d.A)), tol)
        one = pfam.panel_solve(v, f, method="fast", exact_diameters=7.0, threads=1)
        two = pfam.panel_solve(v, f, method="fast", exact_diameters=7.0, threads=2)
        self.assertTrue(np.array_equal(one.A, two.A))  # the same on any number of threads
        self.assertEqual(pfam.panel_solve(v, f).method, "dense")  # auto: 800 panels
        with self.assertRaises(ValueError):
            pfam.panel_solve(v, f, method="treecode")
        with self.assertRaises(ValueError):
            pfam.panel_solve(v, f, method="fast", threads=-1)
        with self.assertRaises(pfam.PfamError) as cm:
            pfam.panel_solve(v, f, method="fast", solver="lu")
        self.assertEqual(cm.exception.status, pfam.PFAM_EINVAL)
        with self.assertRaises(pfam.PfamError) as cm:
            pfam.panel_solve(v, f, method="fast", far_tolerance=1.0)
        self.assertEqual(cm.exception.status, pfam.PFAM_EDOM)

    def test_mesh_air_of_a_cube(self):
        # the unit cube: volume 1, centroid (1/2, 1/2, 1/2), J_G = (1/6) I
        v, f = cube()
        A = pfam.mesh_air_matrix(v, f, rho=2.0)
        self.assertAlmostEqual(A[0, 0], 2.0, delta=1e-14)
        G = np.array([A[1, 5], -A[0, 5], A[0, 4]]) / A[0, 0]
        self.assertClose(G, [0.5, 0.5, 0.5], 1e-14)

    def test_bad_meshes(self):
        v, f = cube()
        def status(fn, *args, **kw):
            with self.assertRaises(pfam.PfamError) as cm:
                fn(*args, **kw)
            return cm.exception
        e = status(pfam.panel_solve, v, f[:-1])  # open
        self.assertEqual(e.status, pfam.PFAM_EMESH)
        self.assertTrue(e.detail)
        self.assertIn(e.detail, str(e))
        e = status(pfam.check_mesh, v, f[:, ::-1])  # wound inward
        self.assertEqual(e.status, pfam.PFAM_EMESH)
        self.assertIn("inward", e.detail)
        big = f.copy()
        big[3, 1] = 99  # out of range
        e = status(pfam.panel_solve, v, big)
        self.assertEqual(e.status, pfam.PFAM_EMESH)
        vn = v.copy()
        vn[2, 1] = math.nan
        self.assertEqual(status(pfam.panel_solve, vn, f).status, pfam.PFAM_ENONFINITE)
        self.assertEqual(status(pfam.panel_solve, v, f, density=-1.0).status, pfam.PFAM_EDOM)
        # two cubes one inside the other
        v2, f2 = cube(0.5, (0.25, 0.25, 0.25))
        e = status(pfam.check_mesh, np.vstack([v, v2]), np.vstack([f, f2 + 8]))
        self.assertEqual(e.status, pfam.PFAM_EMESH)
        neg = f.copy()
        neg[0, 0] = -1
        with self.assertRaises(ValueError):
            pfam.panel_solve(v, neg)
        with self.assertRaises(TypeError):
            pfam.panel_solve(v, f.astype(float))
        with self.assertRaises(ValueError):
            pfam.panel_solve(v, f[:, :2])
        with self.assertRaises(ValueError):
            pfam.panel_solve(v[:, :2], f)
        with self.assertRaises(TypeError):
            pfam.panel_solve(v)
        with self.assertRaises(ValueError):
            pfam.panel_solve(v, f, solver="qr")
        with self.assertRaises(ValueError):
            pfam.canopy_mesh(pfam.Canopy(np.ones(2), 1.0, 0.15, 2.5, 0.0))
        with self.assertRaises(ValueError):
            pfam.canopy_mesh(CANOPY, panels=3)
        self.assertEqual(status(pfam.canopy_mesh, pfam.Canopy(-3, 1, 0.15, 2.5, 0.6)).field,
                         "span")
        # strided and other integer types
        r = pfam.panel_solve(v, f)
        self.assertTrue(np.array_equal(pfam.panel_solve(np.asfortranarray(v),
                                                        f.astype(np.int32)).A, r.A))
        quads = np.hstack([f, -np.ones((12, 1), int)])
        self.assertTrue(np.array_equal(pfam.panel_solve(v, quads).A, r.A))

    def test_progress(self):
        v, f = cube()
        seen = []
        pfam.panel_solve(v, f, progress=lambda stage, x: seen.append((stage, x)))
        self.assertTrue(seen)
        self.assertTrue(all(0.0 <= x <= 1.0 for _, x in seen))

        def boom(stage, x):
            raise KeyError("stop")
        with self.assertRaises(KeyError):
            pfam.panel_solve(v, f, progress=boom)


class Docs(unittest.TestCase):
    def test_help_names_units_and_frames(self):
        import inspect
        self.assertIn("body axes", pfam.matrix.__doc__)
        self.assertIn("[length]", pfam.matrix.__doc__)
        self.assertEqual(str(inspect.signature(pfam.matrix)), "(terms, rho, o)")
        self.assertEqual(list(inspect.signature(pfam.accelerations).parameters)[-1], "omit_munk")
        self.assertEqual(str(inspect.signature(pfam.corrected_terms)), "(canopy)")
        self.assertIn("b/c in [2, 6], t/c in [0.08, 0.25] and Theta in [0, 60 deg]",
                      pfam.corrected_terms.__doc__)
        for name in pfam.__all__:
            obj = getattr(pfam, name)
            if callable(obj):
                self.assertTrue(obj.__doc__, name)

    def test_stubs_name_every_export(self):
        stub = os.path.join(os.path.dirname(pfam.__file__), "__init__.pyi")
        with open(stub) as f:
            text = f.read()
        for name in pfam.__all__:
            self.assertRegex(text, rf"\b{name}\b", name)


if __name__ == "__main__":
    unittest.main()
