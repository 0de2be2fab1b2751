/*
 * test_panel_fast.c: the fast method of pfam_panel_solve against the dense
 * one.
 *
 * Reference: the dense method on the same mesh, which sums the same
 * integrals directly. The fast method differs from it only by the
 * truncation of its far-field expansions, which far_tolerance bounds
 * relative to the matrix's largest entry (include/parafoil_am/panel.h), and
 * by the single precision of its near-field blocks (about 1e-7). The meshes
 * are small, with exact_diameters at its least (7), so that a far field
 * exists at a few hundred panels.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "mesh_support.h"
#include "pfam_test.h"

/* max |A - B| / max |B| */
static double rel_diff(const pfam_mat6 *A, const pfam_mat6 *B)
{
  double d = 0.0;
  int i, j;
  for (i = 0; i < 6; ++i)
    for (j = 0; j < 6; ++j)
      d = fmax(d, fabs(A->m[i][j] - B->m[i][j]));
  return d / pfamt_maxabs(B);
}

static pfam_panel_result solve(const pfam_mesh *m, const pfam_panel_options *o)
{
  const double ref[3] = {0.1, -0.2, 0.3};
  pfam_panel_result r = pfamt_result();
  pfam_diag why = PFAMT_DIAG1;
  const pfam_status s = pfam_panel_solve(m, ref, 1.225, o, &r, &why);
  if (s != PFAM_OK)
    fail_msg("pfam_panel_solve: %s: %s", pfam_strerror(s), why.message);
  return r;
}

static pfam_panel_options with(pfam_panel_engine engine, int symmetry, double far_tol)
{
  pfam_panel_options o = pfamt_panel_defaults();
  o.engine = engine;
  o.symmetry = symmetry;
  o.far_tolerance = far_tol;
  o.exact_diameters = 7.0;
  return o;
}

static pfam_mesh canopy(int na, int ns, int nt)
{
  const pfam_canopy c = pfamt_canopy(2.0 * 2.5 * sin(0.611) + 0.15, 1.0, 0.15, 2.5, 0.611);
  pfam_mesh m;
  assert_status(pfamt_mesh_canopy(&c, NULL, na, ns, nt, &m), PFAM_OK);
  return m;
}

/* The far-field tolerance holds at each rung of the ladder, on an
 * ellipsoid and on the canopy, with and without the symmetry plane. */
static void test_matches_dense(void **state)
{
  static const double tols[] = {1e-2, 1e-3, 1e-5, 1e-7};
  pfam_mesh ell = pfamt_ellipsoid(3, 2, 1, 0, 40, 20), can = canopy(24, 24, 2);
  const pfam_mesh *meshes[2] = {&ell, &can};
  int b, sym;
  size_t k;
  (void)state;
  for (b = 0; b < 2; ++b)
    for (sym = 0; sym < 2; ++sym) {
      const pfam_panel_options od = with(PFAM_ENGINE_DENSE_GMRES, sym, 1e-5);
      const pfam_panel_result d = solve(meshes[b], &od);
      assert_int_equal(d.engine, PFAM_ENGINE_DENSE_GMRES);
      assert_int_equal(d.far_order, 0);
      for (k = 0; k < sizeof tols / sizeof tols[0]; ++k) {
        const pfam_panel_options of = with(PFAM_ENGINE_FAST, sym, tols[k]);
        const pfam_panel_result f = solve(meshes[b], &of);
        const double e = rel_diff(&f.A, &d.A);
        print_message("%s, %s: far tolerance %.0e: %.2e from dense (order %d, angle %.2f, "
                      "%d iterations against %d)\n",
                      b ? "canopy" : "ellipsoid", sym ? "half" : "whole", tols[k], e, f.far_order,
                      f.opening_angle, f.iterations, d.iterations);
        assert_int_equal(f.engine, PFAM_ENGINE_FAST);
        assert_true(f.far_order >= 2 && f.far_order <= 8);
        assert_true(e <= tols[k]);
        if (k == 0) /* the far field is there to be in error: order 2 shows it */
          assert_true(e > 1e-7);
        assert_int_equal(f.panels, d.panels);
        /* the block preconditioner: no more iterations than dense's, and
         * fewer with the plane, whose two systems dense counts apart */
        assert_true(f.iterations <= d.iterations);
        if (sym)
          assert_true(f.iterations < d.iterations);
        assert_int_equal(f.unknowns, d.unknowns);
        assert_true(f.asymmetry < 1e-3);
      }
    }
  pfam_mesh_free(&ell);
  pfam_mesh_free(&can);
}

/* Each thread writes only its own nodes and rows, in a fixed order: the
 * matrix is the same bit for bit on one thread, two, seven or a hundred
 * (more than the 64 the module starts). */
static void test_threads_do_not_change_the_result(void **state)
{
  pfam_mesh m = pfamt_ellipsoid(3, 2, 1, 0, 40, 20);
  pfam_panel_options o = with(PFAM_ENGINE_FAST, 0, 1e-5);
  pfam_panel_result r1 = pfamt_result(), r2 = pfamt_result(), r7 = pfamt_result(),
                    r100 = pfamt_result();
  (void)state;
  o.threads = 1;
  r1 = solve(&m, &o);
  o.threads = 2;
  r2 = solve(&m, &o);
  o.threads = 7;
  r7 = solve(&m, &o);
  o.threads = 100;
  r100 = solve(&m, &o);
  assert_memory_equal(&r1.A, &r2.A, sizeof r1.A);
  assert_memory_equal(&r1.A, &r100.A, sizeof r1.A);
  assert_memory_equal(&r1.A, &r7.A, sizeof r1.A);
  assert_int_equal(r1.iterations, r7.iterations);
  pfam_mesh_free(&m);
}

/* Bodies far apart interact only through the far field: the fast matrix
 * of two spheres 40 radii apart is the dense one, and each sphere's share
 * is its own within the interaction, (1/40)^3 relative. */
static void test_far_bodies(void **state)
{
  pfam_mesh a = pfamt_ellipsoid(1, 1, 1, 2, 16, 12), b = pfamt_ellipsoid(1, 1, 1, 2, 16, 12);
  const double apart[3] = {40, 0, 0};
  pfam_mesh two;
  pfam_panel_options of = with(PFAM_ENGINE_FAST, 0, 1e-7),
                     od = with(PFAM_ENGINE_DENSE_GMRES, 0, 1e-5);
  pfam_panel_result f = pfamt_result(), d = pfamt_result(), one = pfamt_result();
  (void)state;
  pfamt_affine(&b, 1.0, apart);
  two = pfamt_merge(&a, &b);
  f = solve(&two, &of);
  d = solve(&two, &od);
  one = solve(&a, &od);
  assert_true(rel_diff(&f.A, &d.A) <= 1e-7);
  assert_rel(f.A.m[0][0], 2.0 * one.A.m[0][0], 1e-4);
  assert_rel(f.A.m[2][2], 2.0 * one.A.m[2][2], 1e-4);
  pfam_mesh_free(&a);
  pfam_mesh_free(&b);
  pfam_mesh_free(&two);
}

/* A plate 5000 times wider than thick: the system's conditioning grows as
 * that ratio, and the near blocks, single precision otherwise, are kept in
 * double (1e-4 off before); the memory says which. */
static void test_thin_plate(void **state)
{
  pfam_mesh m = pfamt_cube(14, 1.0), c = pfamt_cube(14, 1.0);
  pfam_panel_options of = with(PFAM_ENGINE_FAST, 0, 1e-5),
                     od = with(PFAM_ENGINE_DENSE_GMRES, 0, 1e-5);
  pfam_panel_result f = pfamt_result(), d = pfamt_result(), fc = pfamt_result();
  size_t i;
  (void)state;
  for (i = 0; i < m.nv; ++i)
    m.v[i][2] *= 2e-4;
  of.tolerance = od.tolerance = 1e-12;
  of.max_iterations = od.max_iterations = 5000;
  f = solve(&m, &of);
  d = solve(&m, &od);
  fc = solve(&c, &of);
  print_message("plate: %.2e from dense, %zu bytes (the cube: %zu)\n", rel_diff(&f.A, &d.A),
                f.bytes, fc.bytes);
  assert_true(rel_diff(&f.A, &d.A) <= 1e-5);
  assert_true(f.bytes > fc.bytes + 4 * f.panels * 500);
  pfam_mesh_free(&m);
  pfam_mesh_free(&c);
}

/* PFAM_ENGINE_AUTO: dense below PFAM_ENGINE_FAST__FROM unknowns, fast from
 * there, and dense whatever the size where fast cannot run. */
static void test_auto(void **state)
{
  pfam_mesh small = pfamt_ellipsoid(3, 2, 1, 0, 24, 12);
  pfam_mesh big = pfamt_ellipsoid(3, 2, 1, 0, 64, 32); /* 2048 panels */
  pfam_panel_options o = pfamt_panel_defaults();
  pfam_panel_result r = pfamt_result();
  (void)state;
  assert_int_equal(o.engine, PFAM_ENGINE_AUTO);
  assert_int_equal(big.nf, 2048);
  r = solve(&small, &o);
  assert_int_equal(r.engine, PFAM_ENGINE_DENSE_GMRES);
  r = solve(&big, &o);
  assert_int_equal(r.engine, PFAM_ENGINE_FAST);
  assert_true(r.far_order > 0 && r.opening_angle > 0.0);
  o.symmetry = 1; /* 1024 unknowns */
  r = solve(&big, &o);
  assert_int_equal(r.engine, PFAM_ENGINE_DENSE_GMRES);
  o.symmetry = 0;
  o.exact_diameters = PFAMT_INF;
  r = solve(&big, &o);
  assert_int_equal(r.engine, PFAM_ENGINE_DENSE_GMRES);
  pfam_mesh_free(&small);
  pfam_mesh_free(&big);
}

static void expect(const pfam_mesh *m, const pfam_panel_options *o, pfam_status want,
                   const char *needle)
{
  const double ref[3] = {0, 0, 0};
  pfam_panel_result r = pfamt_result();
  pfam_diag why = PFAMT_DIAG1;
  pfamt_fill(&r, sizeof r);
  assert_status(pfam_panel_solve(m, ref, 1.0, o, &r, &why), want);
  assert_untouched(&r);
  if (strstr(why.message, needle) == NULL)
    fail_msg("'%s' does not say '%s'", why.message, needle);
}

/* Every option of the method has a status, in the order of status.h. */
static void test_options(void **state)
{
  pfam_mesh m = pfamt_ellipsoid(1, 1, 1, 2, 8, 6);
  pfam_panel_options o;
  (void)state;
  o = with((pfam_panel_engine)7, 0, 1e-5);
  expect(&m, &o, PFAM_EINVAL, "unknown engine 7");
  o.far_tolerance = PFAMT_NAN; /* EINVAL first */
  expect(&m, &o, PFAM_EINVAL, "unknown engine 7");
  o = with(PFAM_ENGINE_FAST, 0, PFAMT_NAN);
  expect(&m, &o, PFAM_ENONFINITE, "far-field tolerance");
  o.far_tolerance = PFAMT_INF;
  expect(&m, &o, PFAM_ENONFINITE, "far-field tolerance");
  o.far_tolerance = 1e-8;
  expect(&m, &o, PFAM_EDOM, "far-field tolerance 1e-08 is not in [1e-7, 1e-2]");
  o.far_tolerance = 0.02;
  expect(&m, &o, PFAM_EDOM, "far-field tolerance 0.02");
  o = with(PFAM_ENGINE_FAST, 0, 1e-5);
  o.threads = -1;
  expect(&m, &o, PFAM_EDOM, "threads -1");
  o.threads = 1025;
  expect(&m, &o, PFAM_EDOM, "threads 1025");
  o = with(PFAM_ENGINE_FAST, 0, 1e-5);
  o.exact_diameters = PFAMT_INF;
  expect(&m, &o, PFAM_EDOM, "finite exact_diameters");
  o.max_iterations = 1;
  o.exact_diameters = 7.0;
  expect(&m, &o, PFAM_ECONVERGE, "did not reach the tolerance");
  /* the dense method ignores the fast one's options, but not their domain */
  o = with(PFAM_ENGINE_DENSE_GMRES, 0, 1e-5);
  o.threads = -1;
  expect(&m, &o, PFAM_EDOM, "threads -1");
  pfam_mesh_free(&m);
}

/* The fast method's own figures: time split between building the
 * operator and solving, memory that is less than the dense matrix's. */
static void test_diagnostics(void **state)
{
  pfam_mesh m = pfamt_ellipsoid(3, 2, 1, 0, 48, 24);
  const pfam_panel_options of = with(PFAM_ENGINE_FAST, 0, 1e-5);
  const pfam_panel_result f = solve(&m, &of);
  (void)state;
  assert_true(f.seconds_assembly > 0.0 && f.seconds_solve > 0.0);
  assert_true(f.seconds >= f.seconds_assembly + f.seconds_solve);
  assert_true(f.bytes < 8 * m.nf * m.nf);
  assert_true(f.iterations > 0);
  pfam_mesh_free(&m);
}

int main(void)
{
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_matches_dense), cmocka_unit_test(test_threads_do_not_change_the_result),
      cmocka_unit_test(test_far_bodies),    cmocka_unit_test(test_thin_plate),
      cmocka_unit_test(test_auto),          cmocka_unit_test(test_options),
      cmocka_unit_test(test_diagnostics),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
