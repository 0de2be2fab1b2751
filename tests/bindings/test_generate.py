"""Tests of src/bindings/generate.py, run by ctest (bindings/generate):
every entry of api.py matches its C declaration, a mismatch is an error that
names the function and the argument, and --check names each generated file
that is out of date (exit 1) and passes on the committed tree (exit 0)."""

import contextlib
import io
import os
import shutil
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(ROOT, "src", "bindings"))
import api  # noqa: E402
import generate  # noqa: E402


def entry(name):
    return next(f for f in api.CORE if f.c_name == name)


class Declarations(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.decls, cls.statuses = generate.read_headers()

    def test_every_entry_matches_its_header(self):
        for f in api.CORE:
            with self.subTest(f=f.c_name):
                generate.check_entry(f, self.decls)
        self.assertEqual(self.statuses["PFAM_EDOM"], -3)

    def mismatch(self, f, *words):
        with self.assertRaises(generate.Error) as cm:
            generate.check_entry(f, self.decls)
        for w in words:
            self.assertIn(w, str(cm.exception))

    def test_a_mismatch_is_an_error(self):
        m = entry("pfam_matrix")
        # two arguments swapped: the order
        args = list(m.args)
        args[1], args[2] = args[2], args[1]
        self.mismatch(m._replace(args=tuple(args)), "pfam_matrix (matrix.h), argument 2",
                      "'double rho'", "'const double [3] o'")
        # a kind whose C type is not the header's
        args = list(m.args)
        args[1] = args[1]._replace(kind="vec3")
        self.mismatch(m._replace(args=tuple(args)), "argument 2", "'const double [3] rho'")
        # a name the header does not use
        args = list(m.args)
        args[1] = args[1]._replace(c_name="density")
        self.mismatch(m._replace(args=tuple(args)), "'double density'")
        # an argument missing
        self.mismatch(m._replace(args=m.args[:-1]), "takes 5 arguments", "api.py has 4")
        # a function no header declares
        self.mismatch(m._replace(c_name="pfam_matrix_of_nothing"), "no header declares it")

    def test_contracts_are_read(self):
        _, _, doc, _ = self.decls["pfam_matrix"]
        self.assertTrue(doc["brief"].startswith("The apparent-mass matrix A_o"))
        self.assertIn("[mass/length^3]", doc["params"]["rho"][1])
        self.assertEqual([c for c, _ in doc["retvals"]],
                         ["PFAM_OK", "PFAM_EINVAL", "PFAM_ENONFINITE", "PFAM_EDOM"])


class Outputs(unittest.TestCase):
    def test_the_stubs_and_the_generated_c_read(self):
        import ast
        files = generate.generate()
        tree = ast.parse(files["src/python/parafoil_am/__init__.pyi"])
        defs = {n.name: [a.arg for a in n.args.args] for n in tree.body
                if isinstance(n, ast.FunctionDef)}
        for f in api.CORE:
            if f.py:  # every bound function, with its Python keywords in order
                self.assertEqual(defs[f.py], [a.py or a.c_name for a in f.args
                                              if not a.kind.startswith("out_")], f.py)
        for p in api.PANEL:
            self.assertIn(p.py, defs)
        c = files["src/python/ext/pfam_generated.c"]
        self.assertIn('PFPY_FAST("accelerations", py_accelerations, DOC_ACCELERATIONS)', c)
        self.assertIn("pfam_matrix(&a_t, in[4][0], in[5], (pfam_mat6 *)(void *)out[0], diag)", c)
        gw = files["src/matlab/gateways/pfam_nonlinear.c"]
        self.assertIn("pfamx_nargs(fn, nlhs, nrhs, 3, 4, 2)", gw)
        self.assertIn("(nrhs <= 3 || pfamx_flags(fn, prhs[3], 4, \"flags\", &flags))", gw)


class Check(unittest.TestCase):
    def run_main(self, *argv):
        err = io.StringIO()
        with contextlib.redirect_stderr(err), contextlib.redirect_stdout(io.StringIO()):
            status = generate.main(list(argv))
        return status, err.getvalue()

    def test_the_committed_files_are_up_to_date(self):
        self.assertEqual(self.run_main("--check"), (0, ""))

    def test_out_of_date_files_are_named(self):
        files = generate.generate()
        with tempfile.TemporaryDirectory() as tmp:
            for rel, text in files.items():
                os.makedirs(os.path.join(tmp, os.path.dirname(rel)), exist_ok=True)
                with open(os.path.join(tmp, rel), "w") as f:
                    f.write(text)
            with open(os.path.join(tmp, "src/matlab/help/pfam_matrix.m"), "a") as f:
                f.write("% edited by hand\n")
            os.remove(os.path.join(tmp, "src/python/parafoil_am/__init__.pyi"))
            shutil.copy(os.path.join(tmp, "src/matlab/gateways/pfam_matrix.c"),
                        os.path.join(tmp, "src/matlab/gateways/pfam_old.c"))
            root, generate.ROOT = generate.ROOT, tmp
            try:
                status, err = self.run_main("--check")
                self.assertEqual(status, 1)
                self.assertIn("src/matlab/help/pfam_matrix.m is out of date", err)
                self.assertIn("src/python/parafoil_am/__init__.pyi is out of date", err)
                self.assertIn("src/matlab/gateways/pfam_old.c is not generated any more", err)
                self.assertEqual(err.count("out of date"), 2)
                # and writing brings them back
                self.assertEqual(self.run_main()[0], 0)
                self.assertEqual(self.run_main("--check"), (0, ""))
                self.assertFalse(os.path.exists(os.path.join(tmp, "src/matlab/gateways/pfam_old.c")))
            finally:
                generate.ROOT = root


if __name__ == "__main__":
    unittest.main()
