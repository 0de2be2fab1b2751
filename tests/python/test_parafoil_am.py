"""Tests of the Python wrapper (examples/python/parafoil_am.py), run by ctest.

The reference numbers come from the C library itself: the program named by
PFAM_REFERENCE prints, for the same fixed inputs, the outputs of every
function, and the wrapper must give exactly the same doubles. Bad input must
raise PfamError with the library's status and text and, for a canopy, the
member at fault as include/parafoil_am/canopy.h names it.
"""

import json
import math
import os
import subprocess
import unittest

import parafoil_am as pfam

CANOPY = pfam.Canopy(3.0, 1.0, 0.15, 2.5, 0.611, hstar="arc")
O, D, ZERO = (0.1, -0.2, 0.3), (0.5, 0.25, -1.5), (0.0, 0.0, 0.0)
R_CG, V, W = (0.05, 0.0, 0.4), (9.0, 1.2, 2.5), (0.3, -0.2, 0.5)
WIND, F, G = (1.0, -2.0, 0.5), (5.0, -3.0, 110.0), (1.5, -8.0, 0.7)
J = [[12.0, 0.0, 0.3], [0.0, 11.0, 0.0], [0.3, 0.0, 3.0]]


def reference():
    return json.loads(subprocess.run([os.environ["PFAM_REFERENCE"]], check=True,
                                     capture_output=True, text=True).stdout)


def flat8(t):
    return list(t.m) + list(t.I) + [t.a_pc, t.a_rc]


class SameNumbersAsC(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.ref = reference()

    def test_version(self):
        self.assertEqual(pfam.version(), self.ref["version"])

    def test_terms(self):
        self.assertEqual(flat8(pfam.arched_terms(CANOPY)), self.ref["arched"])
        self.assertEqual(flat8(pfam.flat_terms(CANOPY)), self.ref["flat"])
        self.assertEqual(flat8(pfam.lissaman_brown_terms(CANOPY)), self.ref["lissaman_brown"])

    def test_matrix_translate_centres(self):
        t = pfam.arched_terms(CANOPY)
        A = pfam.matrix(t, 1.225, O)
        self.assertEqual(A, self.ref["matrix"])
        self.assertEqual(pfam.translate(A, D), self.ref["translate"])
        self.assertEqual(list(pfam.centres(pfam.matrix(t, 1.225, ZERO))), self.ref["centres"])

    def test_dynamics(self):
        A = pfam.matrix(pfam.arched_terms(CANOPY), 1.225, O)
        R = pfam.rigid_matrix(12.0, R_CG, J)
        self.assertEqual(R, self.ref["rigid"])
        p, h = pfam.momentum(A, V, W)
        self.assertEqual([list(p), list(h)], [self.ref["p"], self.ref["h"]])
        f, g = pfam.nonlinear(A, V, W)
        self.assertEqual([list(f), list(g)], [self.ref["f"], self.ref["g"]])
        f, g = pfam.nonlinear(A, V, W, omit_munk=True)
        self.assertEqual([list(f), list(g)], [self.ref["f_omit"], self.ref["g_omit"]])
        dv, dw = pfam.accelerations(R, A, V, W, WIND, F, G, omit_munk=True)
        self.assertEqual([list(dv), list(dw)], [self.ref["dv"], self.ref["dw"]])

    def test_ellipsoid(self):
        self.assertEqual(pfam.ellipsoid_matrix((3.0, 2.0, 1.0), 1.225), self.ref["ellipsoid"])

    def test_numpy_in_numpy_out(self):
        try:
            import numpy as np
        except ImportError:
            self.skipTest("numpy is not installed")
        A = pfam.matrix(pfam.arched_terms(CANOPY), 1.225, np.array(O))
        self.assertIsInstance(A, np.ndarray)
        self.assertEqual(A.tolist(), self.ref["matrix"])
        self.assertEqual(pfam.translate(A, D).tolist(), self.ref["translate"])


class Errors(unittest.TestCase):
    def assertStatus(self, status, fn, *args, field=None, **kw):
        """fn(*args) raises PfamError with this status, the library's text, and
        this field (None: not a canopy member); returns the exception."""
        with self.assertRaises(pfam.PfamError) as cm:
            fn(*args, **kw)
        e = cm.exception
        self.assertEqual(e.status, status)
        self.assertIn(e.message, str(e))
        self.assertEqual(e.field, field)
        name = {pfam.PFAM_EINVAL: "PFAM_EINVAL", pfam.PFAM_ENONFINITE: "PFAM_ENONFINITE",
                pfam.PFAM_EDOM: "PFAM_EDOM", pfam.PFAM_ENOTSPD: "PFAM_ENOTSPD"}[status]
        self.assertEqual(e.name, name)
        if field is None:
            self.assertIn(f": {name}: {e.message}", str(e))
        else:  # the CLI's order: the status, then the field, then why
            self.assertIn(f": {name}: {field}: ", str(e))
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
        self.assertIn("'exact'", str(e))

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

    def test_bad_values(self):
        # not a canopy: no field, and the message is the library's
        t = pfam.arched_terms(CANOPY)
        e = self.assertStatus(pfam.PFAM_EDOM, pfam.matrix, t, -1.0, ZERO)
        self.assertEqual(str(e), f"pfam_matrix: PFAM_EDOM: {e.message}")
        self.assertStatus(pfam.PFAM_EDOM, pfam.matrix, t, 0.0, ZERO)
        self.assertStatus(pfam.PFAM_ENONFINITE, pfam.matrix, t, 1.0, (0, math.inf, 0))
        A = pfam.matrix(t, 1.0, ZERO)
        self.assertStatus(pfam.PFAM_EDOM, pfam.rigid_matrix, -1.0, R_CG, J)
        self.assertStatus(pfam.PFAM_ENOTSPD, pfam.rigid_matrix, 1.0, R_CG,
                          [[1, 0, 0], [0, 1, 0], [0, 0, -1]])
        singular = [[0.0] * 6 for _ in range(6)]
        self.assertStatus(pfam.PFAM_ENOTSPD, pfam.accelerations, singular, singular, V, W,
                          ZERO, ZERO, ZERO)
        self.assertStatus(pfam.PFAM_EDOM, pfam.centres, singular)
        self.assertStatus(pfam.PFAM_EDOM, pfam.ellipsoid_matrix, (1, 0, 1), 1.0)
        bad = [row[:] for row in A]
        bad[2][3] = math.nan
        self.assertStatus(pfam.PFAM_ENONFINITE, pfam.translate, bad, D)

    def test_bad_shapes(self):
        with self.assertRaises(ValueError):
            pfam.translate([[0.0] * 5] * 6, D)
        with self.assertRaises(ValueError):
            pfam.matrix(pfam.arched_terms(CANOPY), 1.0, (0.0, 0.0))


if __name__ == "__main__":
    unittest.main()
