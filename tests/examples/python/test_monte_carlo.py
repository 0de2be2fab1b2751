"""Tests of examples/python/monte_carlo.py, the dispersion study, run by ctest and CI
beside test_parafoil_am.py (the same discovery, test_*.py, from outside the
repository). The study runs as a program, with this Python (the venv with
the package). Reference numbers:
- pfam-sim (PFAM_SIM, else the pfam-sim beside PFAM_PANEL or PFAM_REFERENCE):
  with N = 1 and no dispersion the study is pfam-sim's Barrows run, whose CSV
  and whose summary's roll acceleration at the brake step print 6 significant
  digits; the study must agree to 1e-5 relative (half a unit of the 6th digit
  is 5e-6; the two sum in different orders), for a brake step on the grid of
  the steps and off it;
- the draws, derived here from their definition: trajectory i's inputs are
  mean + sigma z, z the first 9 standard normals of numpy's
  SeedSequence(seed, spawn_key=(i,)) through PCG64; R from the span rule;
- properties: the same bytes whatever --batch and with --dask, a run of the
  first ids alike in a longer study, the mirror image under the opposite brake,
  no drift east without an east wind or a brake.
"""

import csv
import io
import os
import stat
import subprocess
import sys
import tempfile
import unittest

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))
SCRIPT = os.path.join(ROOT, "examples", "python", "monte_carlo.py")

# the CSV's columns, as the study documents them
COLUMNS = [
    "id", "wind_n_mps", "wind_e_mps", "wind_d_mps", "payload_mass_kg", "canopy_mass_kg",
    "span_m", "chord_m", "thickness_m", "half_angle_rad", "arc_radius_m", "landed", "t_end_s",
    "north_m", "east_m", "altitude_m", "heading_deg", "bank_deg", "turn_rate_dps",
    "airspeed_mps", "sink_rate_mps", "pdot_brake_dps2",
]
# the defaults of the draws: means and sigmas, in the order of the draws
MEAN = [0.0, 0.0, 0.0, 8.0, 0.8, 3.0, 1.0, 0.15, 0.611]
SIGMA = [1.0, 1.0, 0.2, 0.5, 0.05, 0.05, 0.02, 0.005, 0.02]


def study(*args, check=True, cwd=None):
    """Runs the study with args; returns the CompletedProcess."""
    p = subprocess.run([sys.executable, SCRIPT, *args], capture_output=True, text=True,
                       cwd=cwd)
    if check and p.returncode != 0:
        raise AssertionError(f"monte_carlo {' '.join(args)}: exit {p.returncode}\n{p.stderr}")
    return p


def study_csv(tmp, name, *args):
    """The study's CSV for args: (header, rows as dicts of strings, the bytes)."""
    path = os.path.join(tmp, name)
    study("--csv", path, "--svg", "", *args)
    with open(path, "rb") as f:
        data = f.read()
    reader = csv.DictReader(io.StringIO(data.decode("ascii")))
    rows = list(reader)
    return reader.fieldnames, rows, data


def pfam_sim():
    path = os.environ.get("PFAM_SIM")
    for var in ("PFAM_PANEL", "PFAM_REFERENCE"):
        if not path and os.environ.get(var):
            path = os.path.join(os.path.dirname(os.environ[var]), "pfam-sim")
    if not path or not os.path.exists(path):
        raise unittest.SkipTest("no pfam-sim: set PFAM_SIM (ctest and .ci/run set PFAM_PANEL, "
                                "beside which it is built)")
    return path


def expected_draws(seed, ids, mean=MEAN, sigma=SIGMA):
    out = []
    for i in ids:
        ss = np.random.SeedSequence(seed, spawn_key=(i,))
        z = np.random.Generator(np.random.PCG64(ss)).standard_normal(9)
        out.append(np.asarray(mean) + np.asarray(sigma) * z)
    return np.array(out)


def sim_pdot_at_step(stdout):
    """The Barrows row's "p' at step" of pfam-sim's summary (6 digits)."""
    line = next(ln for ln in stdout.splitlines() if ln.strip().startswith("Barrows (2002) arched"))
    return line.split("arched", 1)[1].split()[0]


class AgainstPfamSim(unittest.TestCase):
    """N = 1, --nominal: pfam-sim's Barrows run (40 s, 5 ms, brake 0.5 at 15 s,
    from 1000 m)."""

    @classmethod
    def setUpClass(cls):
        cls.sim = sim = pfam_sim()
        cls.tmp = tempfile.TemporaryDirectory()
        p = subprocess.run([sim, "--csv", "sim.csv", "--svg", ""], cwd=cls.tmp.name,
                           capture_output=True, text=True, check=True)
        cls.sim_pdot = sim_pdot_at_step(p.stdout)
        with open(os.path.join(cls.tmp.name, "sim.csv")) as f:
            rows = [r for r in csv.DictReader(f) if r["model"] == "barrows"]
        cls.sim_end = rows[-1]
        cls.sim_step = next(r for r in rows if float(r["t_s"]) >= 15.0)
        _, got, _ = study_csv(cls.tmp.name, "mc.csv", "--n", "1", "--nominal", "--duration",
                              "40", "--altitude", "1000")
        cls.mc = got[0]

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def close(self, got, want, what):
        self.assertLessEqual(abs(float(got) - float(want)), 1e-5 * abs(float(want)),
                             f"{what}: study {got}, pfam-sim {want}")

    def test_end_of_the_run(self):
        self.assertEqual(float(self.sim_end["t_s"]), 40.0)
        self.assertEqual(self.mc["landed"], "0")
        self.assertEqual(float(self.mc["t_end_s"]), 40.0)
        self.close(self.mc["turn_rate_dps"], self.sim_end["turn_rate_dps"], "turn rate at 40 s")
        self.close(self.mc["bank_deg"], self.sim_end["phi_deg"], "bank at 40 s")
        self.close(self.mc["heading_deg"], self.sim_end["psi_deg"], "heading at 40 s")
        self.close(self.mc["airspeed_mps"], self.sim_end["airspeed_mps"], "airspeed at 40 s")
        self.close(self.mc["altitude_m"], self.sim_end["altitude_m"], "altitude at 40 s")

    def test_roll_acceleration_at_the_brake_step(self):
        self.close(self.mc["pdot_brake_dps2"], self.sim_pdot,
                   "roll acceleration at the brake step")
        # on the grid, the CSV's record at the step is the same response
        self.assertEqual(float(self.sim_step["t_s"]), 15.0)
        self.assertEqual(self.sim_step["pdot_dps2"], self.sim_pdot)

    def test_a_brake_step_off_the_grid(self):
        # 2.0013 s: inside a 5 ms step and between pfam-sim's 20 ms records;
        # both take the response at the step itself, from the state there
        p = subprocess.run([self.sim, "--duration", "3", "--brake-time", "2.0013", "--csv", "",
                            "--svg", ""], capture_output=True, text=True, check=True)
        want = sim_pdot_at_step(p.stdout)
        _, got, _ = study_csv(self.tmp.name, "off.csv", "--n", "1", "--nominal", "--duration",
                              "3", "--altitude", "1000", "--brake-time", "2.0013")
        self.close(got[0]["pdot_brake_dps2"], want, "roll acceleration at a step at 2.0013 s")
        self.close(got[0]["turn_rate_dps"], self._sim_csv_end(["--duration", "3",
                                                               "--brake-time", "2.0013"]),
                   "turn rate at 3 s")

    def _sim_csv_end(self, args):
        path = os.path.join(self.tmp.name, "off-sim.csv")
        subprocess.run([self.sim, *args, "--csv", path, "--svg", ""], capture_output=True,
                       text=True, check=True)
        with open(path) as f:
            return [r for r in csv.DictReader(f) if r["model"] == "barrows"][-1]["turn_rate_dps"]

    def test_the_vehicle_is_pfam_sims(self):
        # pfam-sim's defaults, and R = (b - t) / (2 sin Theta)
        self.assertEqual([float(self.mc[c]) for c in COLUMNS[1:10]], MEAN)
        self.assertAlmostEqual(float(self.mc["arc_radius_m"]),
                               (3.0 - 0.15) / (2.0 * np.sin(0.611)), delta=1e-15 * 2.5)


class Determinism(unittest.TestCase):
    """Trajectory i's numbers are its own: the same bytes whatever --batch, in
    a longer study, and on a Dask cluster. The case mixes landings (inside
    the run, from 7 m) with flights that end in the air, and the brake step."""

    ARGS = ("--n", "12", "--duration", "2", "--altitude", "7", "--wind-sigma", "1,1,1",
            "--brake-time", "0.5", "--seed", "7")

    def test_chunk_sizes(self):
        with tempfile.TemporaryDirectory() as tmp:
            _, rows, ref = study_csv(tmp, "a.csv", *self.ARGS, "--batch", "12")
            landed = sum(r["landed"] == "1" for r in rows)
            self.assertTrue(0 < landed < 12, f"want a mix of landings, got {landed} of 12")
            for b in ("1", "5"):
                _, _, got = study_csv(tmp, f"b{b}.csv", *self.ARGS, "--batch", b)
                self.assertEqual(got, ref, f"--batch {b} differs from --batch 12")

    def test_a_prefix_of_the_ids(self):
        with tempfile.TemporaryDirectory() as tmp:
            _, rows, _ = study_csv(tmp, "a.csv", *self.ARGS)
            args = list(self.ARGS)
            args[1] = "4"
            _, few, _ = study_csv(tmp, "b.csv", *args)
            self.assertEqual(few, rows[:4])

    def test_dask_equals_local(self):
        try:
            import dask.distributed  # noqa: F401
        except ImportError as e:
            self.skipTest(f"dask.distributed is not importable ({e}; Debian: apt-get install "
                          "python3-distributed)")
        with tempfile.TemporaryDirectory() as tmp:
            args = list(self.ARGS)
            args[1] = "32"
            _, _, ref = study_csv(tmp, "a.csv", *args, "--batch", "32")
            _, _, got = study_csv(tmp, "b.csv", *args, "--batch", "8", "--dask", "--workers",
                                  "2")
            self.assertEqual(got, ref, "--dask differs from the local run")


class TheCsv(unittest.TestCase):
    def test_columns_and_draws(self):
        n, seed = 20, 3
        with tempfile.TemporaryDirectory() as tmp:
            header, rows, data = study_csv(tmp, "a.csv", "--n", str(n), "--seed", str(seed),
                                           "--duration", "1.5", "--altitude", "5",
                                           "--batch", "6")
        self.assertEqual(header, COLUMNS)
        self.assertEqual(len(rows), n)
        self.assertNotIn(b"nan", data)
        self.assertNotIn(b"\r", data)
        self.assertEqual([int(r["id"]) for r in rows], list(range(n)))
        draws = np.array([[float(r[c]) for c in COLUMNS[1:10]] for r in rows])
        # the numbers round-trip: equal to the draws as derived here
        np.testing.assert_array_equal(draws, expected_draws(seed, range(n)))
        b, t, th = draws[:, 5], draws[:, 7], draws[:, 8]
        R = np.array([float(r["arc_radius_m"]) for r in rows])
        np.testing.assert_allclose(2.0 * R * np.sin(th) + t, b, rtol=1e-14)
        for r in rows:
            self.assertIn(r["landed"], ("0", "1"))
            t_end = float(r["t_end_s"])
            if r["landed"] == "1":
                self.assertEqual(float(r["altitude_m"]), 0.0)
                self.assertLess(t_end, 1.5)
            else:
                self.assertEqual(t_end, 1.5)
                self.assertGreater(float(r["altitude_m"]), 0.0)
            self.assertEqual(r["pdot_brake_dps2"], "")  # no brake within 1.5 s

    def test_straight_without_east_wind_or_brake(self):
        # the vehicle is symmetric: with no east wind and no brake it stays
        # in the north-down plane
        with tempfile.TemporaryDirectory() as tmp:
            _, rows, _ = study_csv(tmp, "a.csv", "--n", "4", "--duration", "5",
                                   "--wind-sigma", "1,0,0.2", "--brake", "0")
        for r in rows:
            self.assertEqual(float(r["east_m"]), 0.0)
            self.assertEqual(float(r["bank_deg"]), 0.0)
            self.assertGreater(float(r["north_m"]), 0.0)

    def test_the_opposite_brake_mirrors_the_flight(self):
        args = ("--n", "1", "--nominal", "--duration", "6", "--brake-time", "1")
        with tempfile.TemporaryDirectory() as tmp:
            _, right, _ = study_csv(tmp, "a.csv", *args, "--brake", "0.5")
            _, left, _ = study_csv(tmp, "b.csv", *args, "--brake", "-0.5")
        a, b = right[0], left[0]
        self.assertGreater(abs(float(a["east_m"])), 0.1)
        for c, sign in (("east_m", -1), ("heading_deg", -1), ("bank_deg", -1),
                        ("turn_rate_dps", -1), ("pdot_brake_dps2", -1), ("north_m", 1),
                        ("altitude_m", 1), ("airspeed_mps", 1)):
            x, y = float(a[c]), sign * float(b[c])
            self.assertLessEqual(abs(x - y), 1e-12 * max(1.0, abs(x)), c)

    def test_svg(self):
        with tempfile.TemporaryDirectory() as tmp:
            svg = os.path.join(tmp, "a.svg")
            p = study("--n", "5", "--duration", "0.5", "--csv", "", "--svg", svg)
            self.assertIn("wrote " + svg, p.stdout)
            with open(svg) as f:
                text = f.read()
        self.assertTrue(text.startswith("<svg "))
        self.assertTrue(text.rstrip().endswith("</svg>"))
        self.assertEqual(text.count('<circle cx'), 5 + 1)  # the points and the CEP


    def test_png(self):
        # a PNG where matplotlib is importable; else exit 1, saying so
        try:
            import matplotlib  # noqa: F401
            have = True
        except ImportError:
            have = False
        with tempfile.TemporaryDirectory() as tmp:
            png = os.path.join(tmp, "a.png")
            p = study("--n", "5", "--duration", "0.5", "--csv", "", "--svg", "", "--png", png,
                      check=False)
            if have:
                self.assertEqual(p.returncode, 0, p.stderr)
                with open(png, "rb") as f:
                    self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n")
            else:
                self.assertEqual(p.returncode, 1)
                self.assertIn("--png needs matplotlib", p.stderr)
                self.assertFalse(os.path.exists(png))


class BadInput(unittest.TestCase):
    def usage(self, *args):
        p = study(*args, check=False)
        self.assertEqual(p.returncode, 2, f"{args}: {p.stderr}")
        # one line naming the option, not the usage
        self.assertTrue(p.stderr.startswith("monte_carlo: "), p.stderr)
        self.assertTrue(p.stderr.endswith("; see --help\n"), p.stderr)
        self.assertEqual(p.stderr.count("\n"), 1, p.stderr)
        self.assertEqual(p.stdout, "")
        return p.stderr

    def refused(self, *args, says=()):
        p = study("--csv", "", "--svg", "", *args, check=False)
        self.assertEqual(p.returncode, 1, f"{args}: {p.stderr}")
        for s in says:
            self.assertIn(s, p.stderr)
        self.assertEqual(p.stdout, "")
        return p.stderr

    def test_usage_errors(self):
        self.usage("--bogus")
        self.assertIn("--n", self.usage("--n", "ten"))
        self.assertIn("--step", self.usage("--step", "fast"))
        self.usage("--wind", "1,2")
        self.usage("--dask", "tcp://a:1", "extra")
        # an option given twice: the second value would replace the first
        self.assertEqual(self.usage("--n", "3", "--n", "4"),
                         "monte_carlo: --n given twice; see --help\n")
        self.assertEqual(self.usage("--nominal", "--seed", "2", "--nominal"),
                         "monte_carlo: --nominal given twice; see --help\n")

    def test_impossible_values(self):
        self.refused("--n", "-5", says=("--n", "-5"))
        self.refused("--n", "0", says=("--n",))
        self.refused("--step", "0", says=("--step",))
        self.refused("--step", "-0.001", says=("--step",))
        self.refused("--duration", "0", says=("--duration",))
        self.refused("--batch", "0", says=("--batch",))
        self.refused("--span-sigma", "-1", says=("--span-sigma",))
        self.refused("--wind-sigma", "1,nan,0", says=("--wind-sigma (east)",))
        self.refused("--payload-mass", "-8", says=("--payload-mass",))
        self.refused("--density", "inf", says=("--density",))
        # a density that underflows the apparent mass (m11 = 0.0477521 rho
        # for the paper's wing): refused as pfam-sim and pfam-panel refuse it,
        # by pfam_matrix itself, in its words
        self.refused("--n", "1", "--nominal", "--density", "1e-320",
                     says=("trajectory 0: the dispersed vehicle is refused: pfam_matrix: "
                           "PFAM_EDOM: the apparent mass underflows: rho terms.m[0] = ",))

    def test_a_dispersed_canopy_the_library_refuses(self):
        # thickness sigma 0.1 about 0.15: the first trajectory whose drawn
        # thickness is not positive, found from the streams here, must be
        # the one named, with the member, whatever the chunk it is in
        sigma = list(SIGMA)
        sigma[7] = 0.1
        d = expected_draws(1, range(200), sigma=sigma)
        bad = [i for i in range(200) if not (0.0 < d[i, 7] < d[i, 6])]
        self.assertTrue(bad and bad[0] > 0)
        for batch in ("1", "3", "1000"):
            err = self.refused("--n", "200", "--thickness-sigma", "0.1", "--batch", batch)
            self.assertIn(f"trajectory {bad[0]}: the dispersed canopy's thickness", err)
            self.assertIn("PFAM_EDOM", err)

    def test_a_dispersed_half_angle_beyond_the_semicircle(self):
        d = expected_draws(1, range(50), mean=MEAN[:8] + [1.55], sigma=SIGMA[:8] + [0.05])
        first = next(i for i in range(50) if d[i, 8] > np.pi / 2)
        err = self.refused("--n", "50", "--half-angle", "1.55", "--half-angle-sigma", "0.05")
        self.assertIn(f"trajectory {first}: the dispersed canopy's arc_half_angle", err)

    def test_a_dispersed_mass_that_is_not_positive(self):
        sigma = list(SIGMA)
        sigma[3] = 5.0
        d = expected_draws(1, range(100), sigma=sigma)
        first = next(i for i in range(100) if d[i, 3] <= 0.0)
        err = self.refused("--n", "100", "--payload-mass-sigma", "5")
        self.assertIn(f"trajectory {first}: payload_mass", err)

    def test_output_errors(self):
        with tempfile.TemporaryDirectory() as tmp:
            missing = os.path.join(tmp, "no-such-dir", "a.csv")
            svg = os.path.join(tmp, "a.svg")
            p = study("--n", "2", "--duration", "0.1", "--csv", missing, "--svg", svg,
                      check=False)
            self.assertEqual(p.returncode, 1)
            self.assertIn(missing, p.stderr)
            self.assertEqual(os.listdir(tmp), [], "both files or neither")
            if os.path.exists("/dev/full"):
                with open("/dev/full", "w") as full:
                    q = subprocess.run([sys.executable, SCRIPT, "--n", "1", "--duration",
                                        "0.1", "--csv", "", "--svg", ""], stdout=full,
                                       stderr=subprocess.PIPE, text=True)
                self.assertEqual(q.returncode, 1)
                self.assertIn("standard output", q.stderr)

    def test_two_names_of_one_file(self):
        # the SVG would replace the CSV, and "wrote" name both: refused
        # before the runs, naming both, whether or not the file exists yet
        with tempfile.TemporaryDirectory() as tmp:
            for csv_path, svg_path in (("x", "./x"), ("x", "x"), ("x", os.path.join(tmp, "x")),
                                       ("link", "target")):
                if csv_path == "link":
                    os.symlink("target", os.path.join(tmp, "link"))
                p = study("--n", "2", "--duration", "0.1", "--csv", csv_path, "--svg", svg_path,
                          check=False, cwd=tmp)
                self.assertEqual(p.returncode, 1, p.stderr)
                why = "given twice" if csv_path == svg_path else f"the same file as {csv_path}"
                self.assertEqual(p.stderr, f"monte_carlo: cannot write {svg_path}: {why}\n")
                self.assertEqual(p.stdout, "")
                self.assertEqual(sorted(os.listdir(tmp)), ["link"] if csv_path == "link" else [])
            open(os.path.join(tmp, "target"), "w").close()  # and once the file is there
            p = study("--n", "2", "--duration", "0.1", "--csv", "target", "--svg", "link",
                      check=False, cwd=tmp)
            self.assertEqual(p.returncode, 1, p.stderr)
            self.assertEqual(p.stderr, "monte_carlo: cannot write link: the same file as target\n")

    def test_devices_and_links_are_written_in_place(self):
        # a rename over /dev/full or a symbolic link would replace the device
        # or the link with a regular file
        with tempfile.TemporaryDirectory() as tmp:
            real, link = os.path.join(tmp, "real.csv"), os.path.join(tmp, "link.csv")
            svg = os.path.join(tmp, "a.svg")
            open(real, "w").close()
            os.symlink("real.csv", link)
            study("--n", "2", "--duration", "0.1", "--csv", link, "--svg", svg)
            self.assertTrue(os.path.islink(link))
            with open(real) as f:
                self.assertTrue(f.readline().startswith("id,"))
            if os.path.exists("/dev/full") and stat.S_ISCHR(os.stat("/dev/full").st_mode):
                os.unlink(svg)
                p = study("--n", "2", "--duration", "0.1", "--csv", "/dev/full", "--svg", svg,
                          check=False)
                self.assertEqual(p.returncode, 1)
                self.assertIn("/dev/full", p.stderr)
                self.assertTrue(stat.S_ISCHR(os.stat("/dev/full").st_mode))
                self.assertFalse(os.path.exists(svg), "both files or neither")


if __name__ == "__main__":
    unittest.main()
