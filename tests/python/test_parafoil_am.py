"""Tests of the Python wrapper (examples/python/parafoil_am.py), run by ctest.

The reference numbers come from the C library itself: the program named by
PFAM_REFERENCE prints, for the same fixed inputs, the outputs of every
function, and the wrapper must give exactly the same doubles. Bad input must
raise PfamError with the library's status and text.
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
    def assertStatus(self, status, fn, *args, **kw):
        with self.assertRaises(pfam.PfamError) as cm:
            fn(*args, **kw)
        self.assertEqual(cm.exception.status, status)
        self.assertIn(cm.exception.message, str(cm.exception))

    def test_bad_canopy(self):
        self.assertStatus(pfam.PFAM_EDOM, pfam.arched_terms, pfam.Canopy(-3, 1, 0.15, 2.5, 0.6))
        self.assertStatus(pfam.PFAM_ENONFINITE, pfam.flat_terms,
                          pfam.Canopy(3, math.nan, 0.15, 2.5, 0.6))
        self.assertStatus(pfam.PFAM_EINVAL, pfam.arched_terms,
                          pfam.Canopy(3, 1, 0.15, 2.5, 0.6, hstar="exact"))

    def test_bad_values(self):
        t = pfam.arched_terms(CANOPY)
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
