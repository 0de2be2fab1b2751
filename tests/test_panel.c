/*
 * test_panel.c: the panel module on small meshes (CI keeps to a few hundred
 * panels; the accuracy at 2000 and 8000 panels is checked by
 * pfam-panel-validate, docs/validation.md).
 *
 * Independent references: the exact ellipsoid (pfam_ellipsoid_matrix, Lamb
 * sec. 373), the rigid change of reference point (pfam_translate), the
 * rotation of the body, and the panel method's own O(1/N) convergence.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include <parafoil_am/panel.h>

#include "pfam_test.h"

static const char *scratch = ".";

static pfam_mesh ellipsoid(double a, double b, double c, int polar, int na, int nl)
{
  const double s[3] = {a, b, c};
  pfam_mesh m;
  assert_status(pfam_mesh_ellipsoid(s, polar, na, nl, &m), PFAM_OK);
  return m;
}

static pfam_panel_result solve(const pfam_mesh *m, const double ref[3], pfam_panel_options *o)
{
  pfam_panel_result r;
  char why[PFAM_WHY_LEN] = "";
  pfam_status s = pfam_panel_solve(m, ref, 1.0, o, &r, why);
  if (s != PFAM_OK)
    fail_msg("pfam_panel_solve: %s: %s", pfam_strerror(s), why);
  return r;
}

static double rel_err(double got, double want)
{
  return fabs(got / want - 1.0);
}

/* The sphere: the error of every diagonal term falls like 1/N (about 4x per
 * doubling of the resolution), and at 768 panels it is within 1%; the
 * rotational terms vanish (exactly 0 for a sphere). */
static void test_sphere_convergence(void **state)
{
  const double zero[3] = {0, 0, 0}, m_exact = 2.0 / 3.0 * 3.14159265358979323846;
  pfam_panel_options o = pfam_panel_defaults();
  pfam_mesh c = ellipsoid(1, 1, 1, 0, 16, 12), f = ellipsoid(1, 1, 1, 0, 32, 24);
  pfam_panel_result rc = solve(&c, zero, &o), rf = solve(&f, zero, &o);
  int k;
  (void)state;
  for (k = 0; k < 3; ++k) {
    const double ec = rel_err(rc.A.m[k][k], m_exact), ef = rel_err(rf.A.m[k][k], m_exact);
    assert_true(ef < 0.01);
    assert_true(ec / ef > 3.0 && ec / ef < 6.0);
    assert_true(rf.A.m[3 + k][3 + k] < 1e-4 * m_exact);
  }
  assert_int_equal(rf.panels, 32 * 24);
  assert_true(rf.asymmetry < 1e-12);
  pfam_mesh_free(&c);
  pfam_mesh_free(&f);
}

/* The (3, 2, 1) ellipsoid: Richardson extrapolation from 192 and 768 panels
 * against the exact matrix (within 0.1%; the 768-panel result alone is
 * within 1.5%), and zero off-diagonal terms about the centre. */
static void test_ellipsoid_richardson(void **state)
{
  const double zero[3] = {0, 0, 0}, ax[3] = {3, 2, 1};
  pfam_panel_options o = pfam_panel_defaults();
  pfam_mesh c = ellipsoid(3, 2, 1, 0, 16, 12), f = ellipsoid(3, 2, 1, 0, 32, 24);
  pfam_panel_result rc = solve(&c, zero, &o), rf = solve(&f, zero, &o);
  pfam_mat6 E, R;
  int i, j;
  (void)state;
  assert_status(pfam_ellipsoid_matrix(ax, 1.0, &E), PFAM_OK);
  assert_status(pfam_panel_richardson(&rc.A, 192.0, &rf.A, 768.0, 1.0, &R), PFAM_OK);
  for (i = 0; i < 6; ++i) {
    assert_true(rel_err(rf.A.m[i][i], E.m[i][i]) < 0.015);
    print_message("term %d: 192 panels %+.3f%%, 768 %+.3f%%, Richardson %+.4f%%\n", i,
                  100 * (rc.A.m[i][i] / E.m[i][i] - 1), 100 * (rf.A.m[i][i] / E.m[i][i] - 1),
                  100 * (R.m[i][i] / E.m[i][i] - 1));
    assert_true(rel_err(R.m[i][i], E.m[i][i]) < 0.001);
    for (j = 0; j < 6; ++j)
      if (i != j)
        assert_true(fabs(rf.A.m[i][j]) < 1e-10 * E.m[5][5]);
  }
  pfam_mesh_free(&c);
  pfam_mesh_free(&f);
}

/* Moving the reference point agrees with pfam_translate: the discrete
 * problem transforms exactly, so only the solver tolerance separates them. */
static void test_reference_point(void **state)
{
  const double zero[3] = {0, 0, 0}, q[3] = {0.3, -0.2, 0.5};
  pfam_panel_options o = pfam_panel_defaults();
  pfam_mesh m = ellipsoid(3, 2, 1, 0, 16, 10);
  pfam_panel_result r0, rq;
  pfam_mat6 T;
  (void)state;
  o.tolerance = 1e-13;
  r0 = solve(&m, zero, &o);
  rq = solve(&m, q, &o);
  assert_status(pfam_translate(&r0.A, q, &T), PFAM_OK);
  assert_mat6(&rq.A, &T, 1e-10);
  assert_true(fabs(rq.A.m[0][4]) > 0.1); /* coupling appears: not vacuous */
  pfam_mesh_free(&m);
}

/* A rotated mesh gives the rotated matrix, diag(R, R) A diag(R, R)^T. */
static void test_rotation(void **state)
{
  const double zero[3] = {0, 0, 0}, ang = 0.7, ax[3] = {1.0 / sqrt(14.0), 2.0 / sqrt(14.0),
                                                         3.0 / sqrt(14.0)};
  pfam_panel_options o = pfam_panel_defaults();
  pfam_mesh m = ellipsoid(3, 2, 1, 0, 16, 10), mr = ellipsoid(3, 2, 1, 0, 16, 10);
  double R[3][3];
  pfam_mat6 W, Rot, RotT;
  pfam_panel_result r0, rr;
  size_t i;
  int a, b;
  (void)state;
  /* Rodrigues */
  for (a = 0; a < 3; ++a)
    for (b = 0; b < 3; ++b)
      R[a][b] = (a == b ? cos(ang) : 0.0) + (1.0 - cos(ang)) * ax[a] * ax[b];
  R[0][1] -= sin(ang) * ax[2];
  R[0][2] += sin(ang) * ax[1];
  R[1][0] += sin(ang) * ax[2];
  R[1][2] -= sin(ang) * ax[0];
  R[2][0] -= sin(ang) * ax[1];
  R[2][1] += sin(ang) * ax[0];
  for (i = 0; i < mr.nv; ++i) {
    double x[3];
    for (a = 0; a < 3; ++a)
      x[a] = R[a][0] * m.v[i][0] + R[a][1] * m.v[i][1] + R[a][2] * m.v[i][2];
    memcpy(mr.v[i], x, sizeof x);
  }
  o.tolerance = 1e-13;
  r0 = solve(&m, zero, &o);
  rr = solve(&mr, zero, &o);
  memset(&Rot, 0, sizeof Rot);
  for (a = 0; a < 3; ++a)
    for (b = 0; b < 3; ++b)
      Rot.m[a][b] = Rot.m[3 + a][3 + b] = R[a][b];
  pfamt_mat6_transpose(&Rot, &RotT);
  pfamt_mat6_mul(&Rot, &r0.A, &W);
  pfamt_mat6_mul(&W, &RotT, &W);
  assert_mat6(&rr.A, &W, 1e-10);
  pfam_mesh_free(&m);
  pfam_mesh_free(&mr);
}

/* The symmetry plane and the LU solver give the same matrix as the full
 * GMRES solve. */
static void test_symmetry_and_lu(void **state)
{
  const double ref[3] = {0.2, 0.0, -0.4}, ref_off[3] = {0.2, 0.3, -0.4};
  pfam_panel_options o = pfam_panel_defaults(), os, ol;
  pfam_mesh m = ellipsoid(3, 2, 1, 0, 16, 10);
  pfam_panel_result full, half, lu, half_off, full_off;
  (void)state;
  o.tolerance = 1e-13;
  os = o;
  os.symmetry = 1;
  ol = o;
  ol.solver = PFAM_PANEL_LU;
  full = solve(&m, ref, &o);
  half = solve(&m, ref, &os);
  lu = solve(&m, ref, &ol);
  assert_mat6(&half.A, &full.A, 1e-10);
  assert_mat6(&lu.A, &full.A, 1e-10);
  assert_int_equal(half.unknowns, full.unknowns / 2);
  assert_int_equal(lu.iterations, 0);
  /* a reference point off the plane: the half solve moves its result */
  half_off = solve(&m, ref_off, &os);
  full_off = solve(&m, ref_off, &o);
  assert_mat6(&half_off.A, &full_off.A, 1e-10);
  pfam_mesh_free(&m);
}

/* The canopy mesh: counts, a closed outward surface, the paper's spans, and
 * mirror symmetry (the symmetry-plane solve agrees with the full one). */
static void test_canopy_mesh(void **state)
{
  pfam_canopy flat = pfam_canopy_make(3.0, 1.0, 0.15, 0.0, 0.0);
  pfam_canopy arched = pfam_canopy_make(3.0, 1.0, 0.15, 2.5, 0.611);
  pfam_panel_options o = pfam_panel_defaults(), os;
  const double zero[3] = {0, 0, 0};
  pfam_mesh m;
  double lo = 1e9, hi = -1e9, zlo = 1e9;
  size_t i;
  (void)state;
  assert_status(pfam_mesh_canopy(&flat, 16, 12, 2, &m), PFAM_OK);
  assert_int_equal(m.nf, 16 * 12 + 2 * 2 * 16);
  assert_int_equal(m.nv, 13 * 16 + 2 * (1 * 16 + 1));
  assert_status(pfam_mesh_check(&m, NULL), PFAM_OK);
  for (i = 0; i < m.nv; ++i) {
    lo = fmin(lo, m.v[i][1]);
    hi = fmax(hi, m.v[i][1]);
  }
  assert_rel(hi - lo, 3.0, TOL_16EPS); /* the flat span includes the caps */
  pfam_mesh_free(&m);

  assert_status(pfam_mesh_canopy(&arched, 16, 12, 2, &m), PFAM_OK);
  assert_status(pfam_mesh_check(&m, NULL), PFAM_OK);
  lo = 1e9;
  hi = -1e9;
  for (i = 0; i < m.nv; ++i) {
    lo = fmin(lo, m.v[i][1]);
    hi = fmax(hi, m.v[i][1]);
    zlo = fmin(zlo, m.v[i][2]);
  }
  /* The widest points are on the caps, where the normal is horizontal: the
   * smooth surface spans 2 R sin(Theta) + t = 3.019, "almost exactly 3" (text
   * before Eq. 43); the polygonal mesh spans a little less. */
  assert_true(hi - lo <= 5.0 * sin(0.611) + 0.15 + 1e-12);
  assert_true(hi - lo > 5.0 * sin(0.611) + 0.15 - 0.005);
  assert_rel(-zlo, 2.5 + 0.075, 1e-12); /* the top of the arc, R + t/2 */
  os = o;
  os.symmetry = 1;
  o.tolerance = os.tolerance = 1e-12;
  {
    const pfam_panel_result full = solve(&m, zero, &o), half = solve(&m, zero, &os);
    double a_pc, a_rc;
    assert_mat6(&half.A, &full.A, 1e-9);
    assert_status(pfam_centres(&full.A, &a_pc, &a_rc), PFAM_OK);
    assert_true(a_pc > 2.2 && a_pc < 2.5 && a_rc > 0.0 && a_rc < 0.5); /* two centres */
  }
  pfam_mesh_free(&m);

  /* bad arguments */
  assert_status(pfam_mesh_canopy(&arched, 15, 12, 2, &m), PFAM_EDOM);
  assert_status(pfam_mesh_canopy(&arched, 16, 0, 2, &m), PFAM_EDOM);
  assert_status(pfam_mesh_canopy(&arched, 16, 12, 0, &m), PFAM_EDOM);
  arched.span = -1.0;
  assert_status(pfam_mesh_canopy(&arched, 16, 12, 2, &m), PFAM_EDOM);
  assert_status(pfam_mesh_canopy(NULL, 16, 12, 2, &m), PFAM_EINVAL);
}

/* pfam_mesh_check names what is wrong. */
static void test_mesh_check(void **state)
{
  pfam_mesh m = ellipsoid(1, 1, 1, 0, 8, 4);
  char why[PFAM_WHY_LEN];
  long save[4];
  double vsave[3];
  (void)state;
  assert_status(pfam_mesh_check(&m, why), PFAM_OK);

  m.nf -= 1; /* drop the last face: open */
  assert_status(pfam_mesh_check(&m, why), PFAM_EMESH);
  assert_non_null(strstr(why, "not closed"));
  assert_non_null(strstr(why, "edge"));
  m.nf += 1;

  memcpy(save, m.f[10], sizeof save); /* reverse one quad (0..7 are the pole's triangles) */
  m.f[10][1] = save[3];
  m.f[10][3] = save[1];
  assert_status(pfam_mesh_check(&m, why), PFAM_EMESH);
  assert_non_null(strstr(why, "inconsistent orientation"));
  memcpy(m.f[10], save, sizeof save);

  m.f[7][2] = (long)m.nv; /* out of range */
  assert_status(pfam_mesh_check(&m, why), PFAM_EMESH);
  assert_non_null(strstr(why, "face 8 refers to vertex"));
  m.f[7][2] = m.f[7][0]; /* repeated vertex */
  assert_status(pfam_mesh_check(&m, why), PFAM_EMESH);
  assert_non_null(strstr(why, "twice"));
  pfam_mesh_free(&m);

  m = ellipsoid(1, 1, 1, 0, 8, 4);
  memcpy(vsave, m.v[3], sizeof vsave);
  m.v[3][1] = PFAMT_NAN;
  assert_status(pfam_mesh_check(&m, why), PFAM_ENONFINITE);
  assert_non_null(strstr(why, "vertex 4"));
  memcpy(m.v[3], vsave, sizeof vsave);
  {
    size_t i; /* every face reversed: inward */
    for (i = 0; i < m.nf; ++i) {
      long t;
      if (m.f[i][3] < 0) {
        t = m.f[i][1];
        m.f[i][1] = m.f[i][2];
        m.f[i][2] = t;
      } else {
        t = m.f[i][1];
        m.f[i][1] = m.f[i][3];
        m.f[i][3] = t;
      }
    }
    assert_status(pfam_mesh_check(&m, why), PFAM_EMESH);
    assert_non_null(strstr(why, "inward"));
  }
  pfam_mesh_free(&m);

  m = ellipsoid(1, 1, 1, 0, 8, 4); /* a face of zero area */
  memcpy(m.v[m.f[9][1]], m.v[m.f[9][0]], sizeof m.v[0]);
  assert_status(pfam_mesh_check(&m, why), PFAM_EMESH);
  pfam_mesh_free(&m);
  assert_status(pfam_mesh_check(NULL, why), PFAM_EINVAL);
}

static void write_file(const char *path, const char *text)
{
  FILE *f = fopen(path, "w");
  assert_non_null(f);
  fputs(text, f);
  fclose(f);
}

/* OBJ: a round trip is exact; the reader's syntax and its errors. */
static void test_obj(void **state)
{
  char path[4096], why[PFAM_WHY_LEN];
  pfam_mesh m = ellipsoid(3, 2, 1, 0, 8, 6), r;
  size_t i;
  (void)state;
  snprintf(path, sizeof path, "%s/roundtrip.obj", scratch);
  assert_status(pfam_mesh_write_obj(&m, path), PFAM_OK);
  assert_status(pfam_mesh_read_obj(path, &r, why), PFAM_OK);
  assert_int_equal(r.nv, m.nv);
  assert_int_equal(r.nf, m.nf);
  assert_memory_equal(r.v, m.v, m.nv * sizeof m.v[0]);
  for (i = 0; i < m.nf; ++i)
    assert_memory_equal(r.f[i], m.f[i], sizeof m.f[i]);
  pfam_mesh_free(&r);
  pfam_mesh_free(&m);

  { /* a tetrahedron with every face syntax, a quad split, comments, normals */
    static const char txt[] = "# tetra\nmtllib x.mtl\no t\nv 0 0 0\nv 1 0 0\nv 0 1 0\n"
                              "v 0 0 1 1.0\nvn 0 0 1\nvt 0 0\n"
                              "f 1 3 2\nf 1/1 2/1 4/1\nf -3//1 -2//1 -1//1\nf 1/1/1 4/1/1 3/1/1\n";
    assert_status(pfam_mesh_parse_obj(txt, sizeof txt - 1, &r, why), PFAM_OK);
    assert_int_equal(r.nv, 4);
    assert_int_equal(r.nf, 4);
    assert_true(r.f[2][0] == 1 && r.f[2][1] == 2 && r.f[2][2] == 3 && r.f[2][3] < 0);
    assert_status(pfam_mesh_check(&r, why), PFAM_OK);
    pfam_mesh_free(&r);
  }
  { /* a pentagon becomes a fan of three triangles */
    static const char txt[] = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0.5 1.5 0\nv 0 1 0\nf 1 2 3 4 5\n";
    assert_status(pfam_mesh_parse_obj(txt, sizeof txt - 1, &r, why), PFAM_OK);
    assert_int_equal(r.nf, 3);
    pfam_mesh_free(&r);
  }
  {
    static const struct {
      const char *text, *needle;
      pfam_status s;
    } bad[] = {
        {"v 1 2\n", "line 1", PFAM_EMESH},
        {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n", "line 4", PFAM_EMESH},
        {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 99999999999999999999999\n", "line 4", PFAM_EMESH},
        {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 -4\n", "line 4", PFAM_EMESH},
        {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2\n", "at least three", PFAM_EMESH},
        {"v 0 0 0\nv nan 0 0\n", "line 2", PFAM_ENONFINITE},
        {"v 0 0 inf\n", "line 1", PFAM_ENONFINITE},
        {"v 0 0 0\nf 1 1x 1\n", "line 2", PFAM_EMESH},
        {"# nothing\n", "no vertices", PFAM_EMESH},
        {"v 0 0 0\n", "no faces", PFAM_EMESH},
    };
    size_t k;
    for (k = 0; k < sizeof bad / sizeof bad[0]; ++k) {
      r.nv = 12345;
      assert_status(pfam_mesh_parse_obj(bad[k].text, strlen(bad[k].text), &r, why), bad[k].s);
      assert_non_null(strstr(why, bad[k].needle));
      assert_int_equal(r.nv, 12345); /* untouched */
    }
  }
  snprintf(path, sizeof path, "%s/does-not-exist/none.obj", scratch);
  assert_status(pfam_mesh_read_obj(path, &r, why), PFAM_EIO);
  assert_status(pfam_mesh_write_obj(&r, NULL), PFAM_EINVAL);
  snprintf(path, sizeof path, "%s/open.obj", scratch);
  write_file(path, "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 2 3 4\n");
  assert_status(pfam_mesh_read_obj(path, &r, why), PFAM_OK);
  assert_status(pfam_mesh_check(&r, why), PFAM_EMESH);
  pfam_mesh_free(&r);
}

static void test_richardson(void **state)
{
  pfam_mat6 A1, A2, Ainf, R;
  int i, j;
  (void)state;
  /* exact for an error c/N */
  for (i = 0; i < 6; ++i)
    for (j = 0; j < 6; ++j) {
      Ainf.m[i][j] = 1.0 + i + 0.1 * j;
      A1.m[i][j] = Ainf.m[i][j] + 3.0 * (i - j) / 500.0;
      A2.m[i][j] = Ainf.m[i][j] + 3.0 * (i - j) / 2000.0;
    }
  assert_status(pfam_panel_richardson(&A1, 500.0, &A2, 2000.0, 1.0, &R), PFAM_OK);
  assert_mat6(&R, &Ainf, TOL_256EPS);
  assert_status(pfam_panel_richardson(&A1, 500.0, &A2, 500.0, 1.0, &R), PFAM_EDOM);
  assert_status(pfam_panel_richardson(&A1, 500.0, &A2, 2000.0, 0.0, &R), PFAM_EDOM);
  assert_status(pfam_panel_richardson(&A1, PFAMT_NAN, &A2, 2000.0, 1.0, &R), PFAM_ENONFINITE);
  assert_status(pfam_panel_richardson(NULL, 500.0, &A2, 2000.0, 1.0, &R), PFAM_EINVAL);
  A1.m[2][3] = PFAMT_INF;
  assert_status(pfam_panel_richardson(&A1, 500.0, &A2, 2000.0, 1.0, &R), PFAM_ENONFINITE);
}

static void test_solve_bad_input(void **state)
{
  const double zero[3] = {0, 0, 0}, nan3[3] = {0, PFAMT_NAN, 0};
  pfam_mesh m = ellipsoid(1, 1, 1, 0, 8, 4), shifted = ellipsoid(1, 1, 1, 0, 8, 4);
  pfam_panel_options o = pfam_panel_defaults();
  pfam_panel_result r;
  char why[PFAM_WHY_LEN];
  size_t i;
  (void)state;
  pfamt_fill(&r, sizeof r);
  assert_status(pfam_panel_solve(NULL, zero, 1.0, NULL, &r, why), PFAM_EINVAL);
  assert_status(pfam_panel_solve(&m, NULL, 1.0, NULL, &r, why), PFAM_EINVAL);
  assert_status(pfam_panel_solve(&m, zero, 1.0, NULL, NULL, why), PFAM_EINVAL);
  assert_status(pfam_panel_solve(&m, zero, 0.0, NULL, &r, why), PFAM_EDOM);
  assert_status(pfam_panel_solve(&m, zero, PFAMT_NAN, NULL, &r, why), PFAM_ENONFINITE);
  assert_status(pfam_panel_solve(&m, nan3, 1.0, NULL, &r, why), PFAM_ENONFINITE);
  o.solver = (pfam_panel_solver)7;
  assert_status(pfam_panel_solve(&m, zero, 1.0, &o, &r, why), PFAM_EINVAL);
  o = pfam_panel_defaults();
  o.exact_diameters = 5.0;
  assert_status(pfam_panel_solve(&m, zero, 1.0, &o, &r, why), PFAM_EDOM);
  o = pfam_panel_defaults();
  o.tolerance = 0.0;
  assert_status(pfam_panel_solve(&m, zero, 1.0, &o, &r, why), PFAM_EDOM);
  /* the symmetry plane with a mesh that is not symmetric about y = 0 */
  for (i = 0; i < shifted.nv; ++i)
    shifted.v[i][1] += 0.25;
  o = pfam_panel_defaults();
  o.symmetry = 1;
  assert_status(pfam_panel_solve(&shifted, zero, 1.0, &o, &r, why), PFAM_EMESH);
  assert_non_null(strstr(why, "symmetr"));
  /* an open mesh */
  m.nf -= 2;
  assert_status(pfam_panel_solve(&m, zero, 1.0, NULL, &r, why), PFAM_EMESH);
  m.nf += 2;
  assert_untouched(&r);
  /* the generators' own arguments */
  {
    const double ax[3] = {1, 1, 1}, bad[3] = {1, -1, 1};
    pfam_mesh e;
    assert_status(pfam_mesh_ellipsoid(ax, 3, 8, 4, &e), PFAM_EINVAL);
    assert_status(pfam_mesh_ellipsoid(bad, 0, 8, 4, &e), PFAM_EDOM);
    assert_status(pfam_mesh_ellipsoid(ax, 0, 7, 4, &e), PFAM_EDOM);
    assert_status(pfam_mesh_ellipsoid(ax, 0, 8, 1, &e), PFAM_EDOM);
    assert_status(pfam_mesh_alloc(0, 4, &e), PFAM_EDOM);
  }
  pfam_mesh_free(&m);
  pfam_mesh_free(&shifted);
  pfam_mesh_free(NULL);
}

int main(int argc, char **argv)
{
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_sphere_convergence),
      cmocka_unit_test(test_ellipsoid_richardson),
      cmocka_unit_test(test_reference_point),
      cmocka_unit_test(test_rotation),
      cmocka_unit_test(test_symmetry_and_lu),
      cmocka_unit_test(test_canopy_mesh),
      cmocka_unit_test(test_mesh_check),
      cmocka_unit_test(test_obj),
      cmocka_unit_test(test_richardson),
      cmocka_unit_test(test_solve_bad_input),
  };
  if (argc > 1)
    scratch = argv[1];
  return cmocka_run_group_tests_name("panel", tests, NULL, NULL);
}
