"""Tests of examples/python/guidance_demo.py, the heading controller, run by
ctest and CI beside test_monte_carlo.py. The demo runs as a program, with
this Python (the venv with the package). Its summary is a property, not a
reference number: headings are the same modulo 360 degrees, so a target of
270 flies the flight of -90 (the short way round) and must be reported
reached as -90 is, where it compared the flown -90 with 270 and said
"reached within 5 deg at t = nan s".
"""

import os
import re
import subprocess
import sys
import unittest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))
SCRIPT = os.path.join(ROOT, "examples", "python", "guidance_demo.py")
SUMMARY = re.compile(r"target heading (\S+) deg: reached within 5 deg at t = (\S+) s; "
                     r"at t = 60 s heading (\S+) deg, bank (\S+) deg, brake (\S+)\n")


def demo(*args, stdout=subprocess.PIPE):
    return subprocess.run([sys.executable, SCRIPT, *args], stdout=stdout,
                          stderr=subprocess.PIPE, text=True)


class TestGuidanceDemo(unittest.TestCase):
    def summary(self, heading):
        p = demo(heading)
        self.assertEqual(p.returncode, 0, p.stderr)
        m = SUMMARY.search(p.stdout)
        self.assertIsNotNone(m, p.stdout)
        return m.groups()

    def test_modulo_360(self):
        west = self.summary("-90")
        also_west = self.summary("270")
        self.assertEqual(also_west[0], "270")
        self.assertEqual(also_west[1], west[1])  # the same time to within 5 deg
        self.assertAlmostEqual(float(also_west[2]), float(west[2]) + 360.0, places=6)
        self.assertEqual(also_west[3:], west[3:])  # bank and brake
        self.assertLess(abs(float(also_west[2]) - 270.0), 5.0)

    def test_refused(self):
        for arg in ("nan", "abc", "361", "-1e308"):
            p = demo(arg)
            self.assertEqual(p.returncode, 2, arg)
            self.assertEqual(p.stdout, "", arg)
            self.assertEqual(p.stderr, "guidance_demo: the target heading wants degrees from "
                             f"-360 to 360, got '{arg}'\n")
        p = demo("90", "10")
        self.assertEqual((p.returncode, p.stderr),
                         (2, "guidance_demo: one target heading, got 2 arguments\n"))

    @unittest.skipUnless(os.path.exists("/dev/full"), "no /dev/full")
    def test_full_disk(self):
        with open("/dev/full", "w") as full:
            p = demo("90", stdout=full)
        self.assertEqual(p.returncode, 1)
        self.assertEqual(p.stderr, "guidance_demo: error writing standard output: No space left "
                                   "on device\n")


if __name__ == "__main__":
    unittest.main()
