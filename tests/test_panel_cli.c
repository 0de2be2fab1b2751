/*
 * test_panel_cli.c: pfam-panel, run as a user would run it.
 * argv[1]: pfam-panel, argv[2]: a scratch directory.
 */
#include <stdio.h>
#include <stdlib.h>

#include "pfam_test.h"

static const char *prog, *dir;
static char out[1 << 16], err[1 << 16];

static int run(const char *args)
{
  return pfamt_run(prog, args, dir, "pfam-panel", out, sizeof out, err, sizeof err);
}

/* the 36 numbers of "key":[[...],...] */
static void matrix_after(const char *s, const char *key, pfam_mat6 *A)
{
  char pat[64];
  const char *p;
  int i, j;
  snprintf(pat, sizeof pat, "\"%s\":[", key);
  p = strstr(s, pat);
  assert_non_null(p);
  p += strlen(pat);
  for (i = 0; i < 6; ++i) {
    assert_true(*p == '[');
    ++p;
    for (j = 0; j < 6; ++j) {
      char *end;
      A->m[i][j] = strtod(p, &end);
      assert_true(end != p);
      p = end + 1;
    }
    if (*p == ',')
      ++p;
  }
}

static void test_canopy_json(void **state)
{
  pfam_mat6 A;
  double pc, rc;
  (void)state;
  assert_int_equal(run("--canopy --panels 240 --symmetry --format json"), 0);
  assert_true(pfamt_json_object(out));
  matrix_after(out, "A", &A);
  assert_true(pfamt_asym(&A) == 0.0); /* symmetrised */
  assert_true(pfamt_cholesky_ok(&A));
  assert_true(pfamt_json_number(out, "panels") > 200);
  assert_true(pfamt_json_number(out, "asymmetry") < 1e-2);
  assert_true(pfamt_json_number(out, "seconds") > 0.0);
  /* the centres printed are Eqs. 56-57 of the matrix printed */
  assert_status(pfam_centres(&A, &pc, &rc), PFAM_OK);
  assert_rel(pfamt_json_number(out, "a_pc"), pc, 1e-15);
  assert_rel(pfamt_json_number(out, "a_rc"), rc, 1e-15);
  assert_non_null(strstr(out, "\"parametric\":[["));
}

/* the generated mesh, written and read back, gives the same matrix */
static void test_write_and_read_mesh(void **state)
{
  char args[8192];
  pfam_mat6 A, B;
  (void)state;
  snprintf(args, sizeof args, "--canopy --panels 240 --write-mesh \"%s/c.obj\" --format json", dir);
  assert_int_equal(run(args), 0);
  matrix_after(out, "A", &A);
  snprintf(args, sizeof args, "--mesh \"%s/c.obj\" --format json", dir);
  assert_int_equal(run(args), 0);
  matrix_after(out, "A", &B);
  assert_memory_equal(&A, &B, sizeof A);
  assert_int_equal(run(args + 0 /* text too */), 0);
  snprintf(args, sizeof args, "--mesh \"%s/c.obj\"", dir);
  assert_int_equal(run(args), 0);
  assert_non_null(strstr(out, "centres (Eqs. 56-57)"));
  assert_non_null(strstr(out, "diagnostics:"));
}

static void test_richardson(void **state)
{
  pfam_mat6 A, F, C;
  (void)state;
  assert_int_equal(run("--canopy --panels 480 --symmetry --richardson --format json"), 0);
  assert_true(pfamt_json_object(out));
  matrix_after(out, "A", &A);
  matrix_after(out, "A_fine", &F);
  matrix_after(out, "A_coarse", &C);
  assert_true(pfamt_json_number(out, "panels_coarse") < pfamt_json_number(out, "panels"));
  /* the extrapolation goes beyond the fine result, away from the coarse */
  assert_true((A.m[0][0] - F.m[0][0]) * (F.m[0][0] - C.m[0][0]) > 0.0);
}

static void test_bad_meshes(void **state)
{
  char args[8192], path[4096];
  FILE *f;
  (void)state;
  snprintf(path, sizeof path, "%s/open.obj", dir);
  f = fopen(path, "w");
  assert_non_null(f);
  /* a unit cube without its top face */
  fputs("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
        "f 1 4 3 2\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n",
        f);
  fclose(f);
  snprintf(args, sizeof args, "--mesh \"%s\"", path);
  assert_int_equal(run(args), 1);
  assert_string_equal(out, "");
  assert_non_null(strstr(err, "edge"));
  assert_non_null(strstr(err, "not closed"));

  snprintf(path, sizeof path, "%s/garbled.obj", dir);
  f = fopen(path, "w");
  assert_non_null(f);
  fputs("v 0 0 0\nv 1 0\n", f);
  fclose(f);
  snprintf(args, sizeof args, "--mesh \"%s\"", path);
  assert_int_equal(run(args), 1);
  assert_non_null(strstr(err, "line 2"));

  snprintf(args, sizeof args, "--mesh \"%s/missing.obj\"", dir);
  assert_int_equal(run(args), 1);
  assert_non_null(strstr(err, pfam_strerror(PFAM_EIO)));
}

static void test_usage_and_values(void **state)
{
  const char *usage[] = {"",
                         "--canopy --mesh x.obj",
                         "--bogus",
                         "--canopy --panels 3",
                         "--canopy --solver cholesky",
                         "--canopy --format xml",
                         "--canopy --panels",
                         "--mesh x.obj --richardson",
                         "--canopy --coarse y.obj"};
  const char *values[] = {"--canopy --panels 100 --density 0",
                          "--canopy --panels 100 --exact-diameters 3",
                          "--canopy --panels 100 --thickness 2",
                          "--canopy --panels 100 --tolerance 0",
                          "--canopy --panels 200 --richardson"};
  size_t i;
  (void)state;
  for (i = 0; i < sizeof usage / sizeof usage[0]; ++i)
    if (run(usage[i]) != 2) {
      print_error("'%s' did not give exit status 2\n", usage[i]);
      fail();
    }
  for (i = 0; i < sizeof values / sizeof values[0]; ++i) {
    if (run(values[i]) != 1) {
      print_error("'%s' did not give exit status 1\n", values[i]);
      fail();
    }
    assert_string_equal(out, "");
  }
  assert_int_equal(run("--help"), 0);
  assert_non_null(strstr(out, "usage:"));
}

int main(int argc, char **argv)
{
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_canopy_json), cmocka_unit_test(test_write_and_read_mesh),
      cmocka_unit_test(test_richardson), cmocka_unit_test(test_bad_meshes),
      cmocka_unit_test(test_usage_and_values),
  };
  if (argc != 3) {
    fprintf(stderr, "usage: test_panel_cli PFAM_PANEL SCRATCH_DIR\n");
    return 2;
  }
  prog = argv[1];
  dir = argv[2];
  return cmocka_run_group_tests_name("panel_cli", tests, NULL, NULL);
}
