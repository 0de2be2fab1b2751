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

#include "mesh_support.h"
#include "pfam_test.h"

static pfam_mesh ellipsoid(double a, double b, double c, int polar, int na, int nl)
{
  const double s[3] = {a, b, c};
  pfam_mesh m;
  assert_status(pfam_mesh_ellipsoid(s, polar, (size_t)na, (size_t)nl, &m, NULL), PFAM_OK);
  return m;
}

static pfam_panel_result solve(const pfam_mesh *m, const double ref[3], pfam_panel_options *o)
{
  pfam_panel_result r = pfamt_result();
  pfam_diag why = PFAMT_DIAG1;
  pfam_status s = pfam_panel_solve(m, ref, 1.0, o, &r, &why);
  if (s != PFAM_OK)
    fail_msg("pfam_panel_solve: %s: %s", pfam_strerror(s), why.message);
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
  pfam_panel_options o = pfamt_panel_defaults();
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
  pfam_panel_options o = pfamt_panel_defaults();
  pfam_mesh c = ellipsoid(3, 2, 1, 0, 16, 12), f = ellipsoid(3, 2, 1, 0, 32, 24);
  pfam_panel_result rc = solve(&c, zero, &o), rf = solve(&f, zero, &o);
  pfam_mat6 E, R;
  int i, j;
  (void)state;
  assert_status(pfam_ellipsoid_matrix(ax, 1.0, &E, NULL), PFAM_OK);
  assert_status(pfam_panel_richardson(&rc.A, 192.0, &rf.A, 768.0, 1.0, &R, NULL), PFAM_OK);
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
  pfam_panel_options o = pfamt_panel_defaults();
  pfam_mesh m = ellipsoid(3, 2, 1, 0, 16, 10);
  pfam_panel_result r0 = pfamt_result(), rq = pfamt_result();
  pfam_mat6 T;
  (void)state;
  o.tolerance = 1e-13;
  r0 = solve(&m, zero, &o);
  rq = solve(&m, q, &o);
  assert_status(pfam_translate(&r0.A, q, &T, NULL), PFAM_OK);
  assert_mat6(&rq.A, &T, 1e-10);
  assert_true(fabs(rq.A.m[0][4]) > 0.1); /* coupling appears: not vacuous */
  pfam_mesh_free(&m);
  {
    /* a unit cube is solved at half size (2^-1): the point (2, 0, 0) is
     * then exactly (1, 0, 0) in the solver's frame */
    const double two[3] = {2.0, 0.0, 0.0};
    pfam_mesh c = pfamt_cube(2, 1.0);
    r0 = solve(&c, zero, &o);
    rq = solve(&c, two, &o);
    assert_status(pfam_translate(&r0.A, two, &T, NULL), PFAM_OK);
    assert_mat6(&rq.A, &T, 1e-12);
    assert_true(fabs(rq.A.m[1][5]) > 0.5);
    pfam_mesh_free(&c);
  }
}

/* A rotated mesh gives the rotated matrix, diag(R, R) A diag(R, R)^T. */
static void test_rotation(void **state)
{
  const double zero[3] = {0, 0, 0}, ang = 0.7,
               ax[3] = {1.0 / sqrt(14.0), 2.0 / sqrt(14.0), 3.0 / sqrt(14.0)};
  pfam_panel_options o = pfamt_panel_defaults();
  pfam_mesh m = ellipsoid(3, 2, 1, 0, 16, 10), mr = ellipsoid(3, 2, 1, 0, 16, 10);
  double R[3][3];
  pfam_mat6 W, Rot, RotT;
  pfam_panel_result r0 = pfamt_result(), rr = pfamt_result();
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
  pfam_panel_options o = pfamt_panel_defaults(), os, ol;
  pfam_mesh m = ellipsoid(3, 2, 1, 0, 16, 10);
  pfam_panel_result full = pfamt_result(), half = pfamt_result(), lu = pfamt_result(),
                    half_off = pfamt_result(), full_off = pfamt_result();
  (void)state;
  o.tolerance = 1e-13;
  os = o;
  os.symmetry = 1;
  ol = o;
  ol.engine = PFAM_ENGINE_DENSE_LU;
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
  pfam_canopy flat = pfamt_canopy(3.0, 1.0, 0.15, 0.0, 0.0);
  pfam_canopy arched = pfamt_canopy(3.0, 1.0, 0.15, 2.5, 0.611);
  pfam_panel_options o = pfamt_panel_defaults(), os;
  const double zero[3] = {0, 0, 0};
  pfam_mesh m;
  double lo = 1e9, hi = -1e9, zlo = 1e9;
  size_t i;
  (void)state;
  assert_status(pfamt_mesh_canopy(&flat, NULL, 16, 12, 2, &m), PFAM_OK);
  assert_int_equal(m.nf, 16 * 12 + 2 * 2 * 16);
  assert_int_equal(m.nv, 13 * 16 + 2 * (1 * 16 + 1));
  assert_status(pfam_mesh_check(&m, NULL), PFAM_OK);
  for (i = 0; i < m.nv; ++i) {
    lo = fmin(lo, m.v[i][1]);
    hi = fmax(hi, m.v[i][1]);
  }
  assert_rel(hi - lo, 3.0, TOL_16EPS); /* the flat span includes the caps */
  pfam_mesh_free(&m);

  assert_status(pfamt_mesh_canopy(&arched, NULL, 16, 12, 2, &m), PFAM_OK);
  assert_status(pfam_mesh_check(&m, NULL), PFAM_OK);
  lo = 1e9;
  hi = -1e9;
  for (i = 0; i < m.nv; ++i) {
    lo = fmin(lo, m.v[i][1]);
    hi = fmax(hi, m.v[i][1]);
    zlo = fmin(zlo, m.v[i][2]);
  }
  /* The widest points are on the caps, where the normal is horizontal: the
   * mesh honours the span, b = 3 across its caps, on an arc of the canopy's
   * half-angle and the radius that gives that span, (b - t)/(2 sin Theta) =
   * 2.4839 (the canopy's R = 2.5 spans 3.018, within the 5% allowed); the
   * polygonal mesh spans a little less than the smooth surface. */
  {
    const double rad = 2.85 / (2.0 * sin(0.611));
    assert_true(hi - lo <= 3.0 + 1e-12);
    assert_true(hi - lo > 3.0 - 0.005);
    assert_rel(-zlo, rad + 0.075, 1e-12); /* the top of the arc */
  }
  /* a canopy whose span fits its arc exactly is meshed on its own R */
  {
    pfam_canopy exact = arched;
    pfam_mesh e;
    double top = 0.0;
    exact.span = 2.0 * 2.5 * sin(0.611) + 0.15;
    assert_status(pfamt_mesh_canopy(&exact, NULL, 16, 12, 2, &e), PFAM_OK);
    for (i = 0; i < e.nv; ++i)
      top = fmin(top, e.v[i][2]);
    assert_rel(-top, 2.5 + 0.075, 1e-12);
    pfam_mesh_free(&e);
  }
  os = o;
  os.symmetry = 1;
  o.tolerance = os.tolerance = 1e-12;
  {
    const pfam_panel_result full = solve(&m, zero, &o), half = solve(&m, zero, &os);
    double a_pc, a_rc;
    assert_mat6(&half.A, &full.A, 1e-9);
    assert_status(pfam_centres(&full.A, &a_pc, &a_rc, NULL), PFAM_OK);
    assert_true(a_pc > 2.2 && a_pc < 2.5 && a_rc > 0.0 && a_rc < 0.5); /* two centres */
  }
  pfam_mesh_free(&m);

  /* the flat wing about its centroid: symmetric fore and aft, left and
   * right, up and down, so every coupling is zero */
  {
    pfam_canopy f0 = pfamt_canopy(3.0, 1.0, 0.15, 0.0, 0.0);
    pfam_panel_result r = pfamt_result();
    int i2, j2;
    assert_status(pfamt_mesh_canopy(&f0, NULL, 16, 12, 2, &m), PFAM_OK);
    r = solve(&m, zero, &o);
    for (i2 = 0; i2 < 6; ++i2)
      for (j2 = 0; j2 < 6; ++j2)
        if (i2 != j2)
          assert_abs(r.A.m[i2][j2], 0.0, 1e-10 * r.A.m[2][2]);
    pfam_mesh_free(&m);
  }
  /* the generator's largest and smallest counts */
  assert_status(pfamt_mesh_canopy(&arched, NULL, 8, 4096, 1, &m), PFAM_OK);
  assert_int_equal(m.nf, 8 * 4096 + 2 * 8);
  pfam_mesh_free(&m);
  assert_status(pfamt_mesh_canopy(&arched, NULL, 8, 4098, 1, &m), PFAM_EDOM);
  assert_status(pfamt_mesh_canopy(&arched, NULL, 4098, 2, 1, &m), PFAM_EDOM);
  assert_status(pfamt_mesh_canopy(&arched, NULL, 8, 2, 257, &m), PFAM_EDOM);
  /* bad arguments */
  assert_status(pfamt_mesh_canopy(&arched, NULL, 15, 12, 2, &m), PFAM_EDOM);
  assert_status(pfamt_mesh_canopy(&arched, NULL, 16, 0, 2, &m), PFAM_EDOM);
  assert_status(pfamt_mesh_canopy(&arched, NULL, 16, 12, 0, &m), PFAM_EDOM);
  /* an arc so tight that its radius (b - t)/(2 sin Theta) is t/2 or less:
   * the sections would meet on the x axis, and the surface bound no body.
   * Just above t/2 the mesh is a body the check accepts. */
  {
    pfam_canopy tight;
    const double t = 0.15, th = 1.5;
    assert_status(pfam_canopy_from_span_angle(t + t * sin(th), 1.0, t, th, &tight, NULL), PFAM_OK);
    assert_true(tight.arc_radius <= 0.5 * t);
    m.nv = 77;
    assert_status(pfamt_mesh_canopy(&tight, NULL, 16, 12, 2, &m), PFAM_EDOM);
    assert_int_equal(m.nv, 77); /* untouched */
    tight.arc_radius = 0.07;    /* and below it, within the span rule's 5% */
    assert_status(pfam_canopy_check(&tight, NULL), PFAM_OK);
    assert_status(pfamt_mesh_canopy(&tight, NULL, 16, 12, 2, &m), PFAM_EDOM);
    assert_status(pfam_canopy_from_span_angle(t + 1.02 * t * sin(th), 1.0, t, th, &tight, NULL),
                  PFAM_OK);
    assert_status(pfamt_mesh_canopy(&tight, NULL, 16, 12, 2, &m), PFAM_OK);
    assert_status(pfam_mesh_check(&m, NULL), PFAM_OK);
    pfam_mesh_free(&m);
  }
  arched.span = -1.0;
  assert_status(pfamt_mesh_canopy(&arched, NULL, 16, 12, 2, &m), PFAM_EDOM);
  assert_status(pfamt_mesh_canopy(NULL, NULL, 16, 12, 2, &m), PFAM_EINVAL);
}

/* A sliver tetrahedron the mesh check accepts, whose four panels cannot
 * resolve it: the system's matrix comes out 99.8% asymmetric, with a
 * negative surge mass and roll inertia, which the coarse-mesh tolerance of
 * the definiteness test would have let through. Refused, with the reason;
 * the regular tetrahedron of four panels is solved (its matrix exactly
 * symmetric). (Found by the OBJ fuzzer.) */
static void test_unresolved_sliver(void **state)
{
  static const char sliver[] = "v 0 0 0\nv 1 0 0\nv 8.509936051484e-5 -1.0154111829790824 "
                               "-2.2021728200758948\nv 0.35355339059327368 -1.0243046695792615 "
                               "-2.2221213196322513\nf 1 3 2\nf 1 2 4\nf 2 3 4\nf 1 4 3\n";
  static const char regular[] = "v 1 1 1\nv 1 -1 -1\nv -1 1 -1\nv -1 -1 1\n"
                                "f 1 2 3\nf 1 4 2\nf 1 3 4\nf 2 4 3\n";
  const double zero[3] = {0, 0, 0};
  pfam_mesh m;
  pfam_panel_result r = pfamt_result();
  pfam_diag why = PFAMT_DIAG1;
  (void)state;
  assert_status(
      pfam_mesh_read_memory(sliver, sizeof sliver - 1, NULL, &pfamt_as_obj, &m, NULL, &why),
      PFAM_OK);
  assert_status(pfam_mesh_check(&m, &why), PFAM_OK);
  pfamt_fill(&r, sizeof r);
  assert_status(pfam_panel_solve(&m, zero, 1.0, NULL, &r, &why), PFAM_EMESH);
  assert_non_null(strstr(why.message, "the panels do not resolve the body"));
  assert_untouched(&r);
  pfam_mesh_free(&m);
  assert_status(
      pfam_mesh_read_memory(regular, sizeof regular - 1, NULL, &pfamt_as_obj, &m, NULL, &why),
      PFAM_OK);
  assert_status(pfam_panel_solve(&m, zero, 1.0, NULL, &r, &why), PFAM_OK);
  assert_true(r.asymmetry < 1e-3 && r.A.m[0][0] > 0.0);
  assert_rel(r.A.m[0][0], r.A.m[1][1], 1e-12);
  pfam_mesh_free(&m);
}

/* The same body anywhere: a cube 10^6 and 10^12 from the origin gives, about
 * its centre, the matrix of the cube at the origin bit for bit (the
 * offsets and the cube's vertices, multiples of 1/8, are exact in binary,
 * and the solver works about the mesh's own centre); a sphere, whose
 * vertices round to the spacing of doubles at the offset when moved, to
 * within twice that spacing (relative to its radius of 1). */
static void test_position(void **state)
{
  const double far[3][3] = {{0, 0, 0}, {1e6, 1e6, 1e6}, {1e12, -3e12, 2e12}};
  pfam_panel_options o = pfamt_panel_defaults();
  pfam_panel_result r0 = pfamt_result();
  int k;
  (void)state;
  o.tolerance = 1e-13;
  for (k = 0; k < 3; ++k) {
    pfam_mesh m = pfamt_cube(4, 1.0), s = pfamt_ellipsoid(1, 1, 1, 0, 16, 12);
    pfam_panel_result r = pfamt_result(), rs = pfamt_result();
    pfamt_affine(&m, 1.0, far[k]);
    r = solve(&m, far[k], &o);
    if (k == 0)
      r0 = r;
    assert_memory_equal(&r.A, &r0.A, sizeof r.A);
    pfamt_affine(&s, 1.0, far[k]);
    rs = solve(&s, far[k], &o);
    if (k == 0)
      memcpy(&r0.asymmetry, &rs.A.m[0][0], sizeof(double)); /* the sphere's m11 */
    assert_rel(rs.A.m[0][0], r0.asymmetry,
               fmax(1e-12, 2.0 * DBL_EPSILON *
                               fmax(fabs(far[k][0]), fmax(fabs(far[k][1]), fabs(far[k][2])))));
    pfam_mesh_free(&m);
    pfam_mesh_free(&s);
  }
  assert_true(r0.A.m[0][0] > 0.6 && r0.A.m[3][3] > 1e-3); /* a cube: not vacuous */
}

/* The same body in any unit: lengths times 2^40 or 2^-40 give masses times
 * 2^120 and inertias times 2^200, exactly; times 1e100 and 1e-100 the
 * inertias overflow (1e500) and underflow (1e-500) double precision,
 * which is refused with EDOM and said; so is a density that overflows. */
static void test_scale(void **state)
{
  const double zero[3] = {0, 0, 0};
  pfam_panel_options o = pfamt_panel_defaults();
  pfam_panel_result r1 = pfamt_result(), r = pfamt_result();
  pfam_mesh m = pfamt_cube(3, 1.0);
  pfam_diag why = PFAMT_DIAG1;
  int e, i, j;
  (void)state;
  r1 = solve(&m, zero, &o);
  for (e = -40; e <= 40; e += 80) {
    pfam_mesh s = pfamt_cube(3, ldexp(1.0, e));
    r = solve(&s, zero, &o);
    for (i = 0; i < 6; ++i)
      for (j = 0; j < 6; ++j)
        assert_true(r.A.m[i][j] == ldexp(r1.A.m[i][j], e * (3 + (i >= 3) + (j >= 3))));
    pfam_mesh_free(&s);
  }
  {
    pfam_mesh s = pfamt_cube(3, 1e50); /* not a power of two: a few roundings */
    r = solve(&s, zero, &o);
    assert_rel(r.A.m[0][0], r1.A.m[0][0] * 1e150, TOL_256EPS);
    assert_rel(r.A.m[3][3], r1.A.m[3][3] * 1e250, TOL_256EPS);
    pfam_mesh_free(&s);
  }
  {
    pfam_mesh s = pfamt_cube(3, 1e100);
    pfamt_fill(&r, sizeof r);
    assert_status(pfam_panel_solve(&s, zero, 1.0, &o, &r, &why), PFAM_EDOM);
    assert_non_null(strstr(why.message, "overflows"));
    assert_untouched(&r);
    pfam_mesh_free(&s);
    s = pfamt_cube(3, 1e-100);
    assert_status(pfam_panel_solve(&s, zero, 1.0, &o, &r, &why), PFAM_EDOM);
    assert_non_null(strstr(why.message, "the matrix underflows: its entry (4, 4) is the density 1 "
                                        "times "));
    assert_non_null(strstr(why.message, " x 2^-1660, below the normal range of double "
                                        "precision"));
    assert_untouched(&r);
    pfam_mesh_free(&s);
    /* a density whose product with every entry is 0: the density and the
     * entry at unit density named apart ("is 0 times 2^0" said nothing) */
    s = pfamt_cube(3, 1.0);
    assert_status(pfam_panel_solve(&s, zero, 4.9e-324, &o, &r, &why), PFAM_EDOM);
    {
      char want[PFAM_DIAG_MESSAGE_LEN];
      snprintf(want, sizeof want,
               "the matrix underflows: its entry (1, 1) is the density 4.94065645841247e-324 "
               "times %.6g, below the normal range of double precision",
               r1.A.m[0][0]);
      assert_string_equal(why.message, want);
    }
    assert_untouched(&r);
    pfam_mesh_free(&s);
    s = pfamt_cube(3, 10.0); /* m11 about 950: times 1e308 */
    assert_status(pfam_panel_solve(&s, zero, 1e308, &o, &r, &why), PFAM_EDOM);
    assert_non_null(strstr(why.message, "the matrix overflows: its entry (1, 1) is the density "
                                        "1e+308 times "));
    assert_untouched(&r);
    pfam_mesh_free(&s);
  }
  pfam_mesh_free(&m);
}

/* Two bodies in one mesh: two spheres 10 radii apart have about twice the
 * mass of one (the interaction is of the order of (r/d)^3 = 1e-3), and
 * about their midpoint a yaw inertia of 2 m (d/2)^2, with no coupling of
 * yaw to sideslip (the spheres move in opposite directions). */
static void test_two_bodies(void **state)
{
  const double zero[3] = {0, 0, 0}, here[3] = {-5, 0, 0}, there[3] = {5, 0, 0};
  pfam_panel_options o = pfamt_panel_defaults();
  pfam_mesh a = pfamt_ellipsoid(1, 1, 1, 0, 16, 12), b = pfamt_ellipsoid(1, 1, 1, 0, 16, 12), m;
  pfam_panel_result one = pfamt_result(), two = pfamt_result();
  (void)state;
  one = solve(&a, zero, &o);
  pfamt_affine(&a, 1.0, here);
  pfamt_affine(&b, 1.0, there);
  m = pfamt_merge(&a, &b);
  two = solve(&m, zero, &o);
  assert_rel(two.A.m[0][0], 2.0 * one.A.m[0][0], 5e-3);
  assert_rel(two.A.m[1][1], 2.0 * one.A.m[1][1], 5e-3);
  assert_rel(two.A.m[5][5], 2.0 * one.A.m[1][1] * 25.0, 5e-3);
  assert_abs(two.A.m[1][5], 0.0, 1e-12 * two.A.m[5][5]);
  assert_int_equal(two.panels, 2 * one.panels);
  pfam_mesh_free(&a);
  pfam_mesh_free(&b);
  pfam_mesh_free(&m);
}

/* The face-area sums and first moments of the faces at y > 0 and at y < 0
 * (each face by a fan of triangles): what an older, weaker test compared. */
static void half_moments(const pfam_mesh *m, double out[2][4], size_t count[2])
{
  size_t i;
  memset(out, 0, 2 * sizeof out[0]);
  count[0] = count[1] = 0;
  for (i = 0; i < m->nf; ++i) {
    const int32_t *f = m->f[i];
    const int k = f[3] < 0 ? 3 : 4;
    double area = 0.0, c[3] = {0, 0, 0};
    int a, j;
    for (a = 1; a + 1 < k; ++a) {
      double e1[3], e2[3], cr[3], t;
      for (j = 0; j < 3; ++j) {
        e1[j] = m->v[f[a]][j] - m->v[f[0]][j];
        e2[j] = m->v[f[a + 1]][j] - m->v[f[0]][j];
      }
      cr[0] = e1[1] * e2[2] - e1[2] * e2[1];
      cr[1] = e1[2] * e2[0] - e1[0] * e2[2];
      cr[2] = e1[0] * e2[1] - e1[1] * e2[0];
      t = 0.5 * sqrt(cr[0] * cr[0] + cr[1] * cr[1] + cr[2] * cr[2]);
      area += t;
      for (j = 0; j < 3; ++j)
        c[j] += t * (m->v[f[0]][j] + m->v[f[a]][j] + m->v[f[a + 1]][j]) / 3.0;
    }
    {
      const int side = c[1] > 0.0 ? 0 : 1;
      ++count[side];
      out[side][0] += area;
      out[side][1] += c[0];
      out[side][2] += fabs(c[1]);
      out[side][3] += c[2];
    }
  }
}

/* The symmetry plane refuses what is not mirror-symmetric:
 * - an ellipsoid sheared by x += 0.2 y z: its halves have the same face
 *   counts, areas and first moments (checked here), but not the same shape;
 * - a cube whose faces straddle y = 0, and one with a face in the plane;
 * - a cube whose halves are triangulated differently.
 * It accepts meshes offset in x and z, and agrees with the full solve. */
static void test_symmetry_checks(void **state)
{
  const double zero[3] = {0, 0, 0};
  pfam_panel_options o = pfamt_panel_defaults(), os;
  pfam_panel_result r = pfamt_result();
  pfam_diag why = PFAMT_DIAG1;
  (void)state;
  os = o;
  os.symmetry = 1;
  {
    pfam_mesh m = pfamt_ellipsoid(3, 2, 1, 0, 16, 10);
    double h[2][4];
    size_t n[2], i;
    int j;
    for (i = 0; i < m.nv; ++i)
      m.v[i][0] += 0.2 * m.v[i][1] * m.v[i][2];
    half_moments(&m, h, n);
    assert_int_equal(n[0], n[1]);
    for (j = 0; j < 4; ++j)
      assert_abs(h[0][j], h[1][j], 1e-12 * h[0][0]);
    assert_status(pfam_panel_solve(&m, zero, 1.0, &os, &r, &why), PFAM_EMESH);
    assert_non_null(strstr(why.message, "not mirror-symmetric about y = 0: vertex"));
    assert_status(pfam_mesh_check(&m, &why), PFAM_OK); /* a body, solved without the plane */
    r = solve(&m, zero, &o);
    pfam_mesh_free(&m);
  }
  {
    pfam_mesh m = pfamt_cube(3, 1.0); /* an odd grid: the middle faces straddle y = 0 */
    char want[64];
    size_t i;
    assert_status(pfam_panel_solve(&m, zero, 1.0, &os, &r, &why), PFAM_EMESH);
    assert_non_null(strstr(why.message, "crosses the symmetry plane y = 0"));
    for (i = 0; i < m.nf; ++i) { /* the first face with vertices on both sides is named */
      double lo = 1, hi = -1;
      int k;
      for (k = 0; k < 4; ++k) {
        lo = fmin(lo, m.v[m.f[i][k]][1]);
        hi = fmax(hi, m.v[m.f[i][k]][1]);
      }
      if (lo < 0.0 && hi > 0.0)
        break;
    }
    snprintf(want, sizeof want, "face %zu crosses", i + 1);
    assert_non_null(strstr(why.message, want));
    pfam_mesh_free(&m);
  }
  {
    const double down[3] = {0, -0.5, 0};
    pfam_mesh m = pfamt_cube(2, 1.0); /* the body at y <= 0: its face at y = 0 */
    pfamt_affine(&m, 1.0, down);
    assert_status(pfam_panel_solve(&m, zero, 1.0, &os, &r, &why), PFAM_EMESH);
    assert_non_null(strstr(why.message, "lies in the symmetry plane"));
    pfam_mesh_free(&m);
  }
  {
    /* the same cube, its y > 0 quads split into triangles along one
     * diagonal and its y < 0 quads along the other */
    pfam_mesh c = pfamt_cube(2, 1.0), m;
    size_t i, t = 0;
    assert_status(pfam_mesh_alloc(c.nv, 2 * c.nf, &m, NULL), PFAM_OK);
    memcpy(m.v, c.v, c.nv * sizeof *m.v);
    for (i = 0; i < c.nf; ++i) {
      const int32_t *f = c.f[i];
      const double y = c.v[f[0]][1] + c.v[f[1]][1] + c.v[f[2]][1] + c.v[f[3]][1];
      const int d = y > 0.0 ? 0 : 1; /* the diagonal from vertex d */
      const int32_t tri[2][3] = {{f[d], f[d + 1], f[(d + 2) % 4]},
                                 {f[d], f[(d + 2) % 4], f[(d + 3) % 4]}};
      int q;
      for (q = 0; q < 2; ++q, ++t) {
        memcpy(m.f[t], tri[q], sizeof tri[q]);
        m.f[t][3] = -1;
      }
    }
    assert_status(pfam_mesh_check(&m, &why), PFAM_OK);
    assert_status(pfam_panel_solve(&m, zero, 1.0, &os, &r, &why), PFAM_EMESH);
    assert_non_null(strstr(why.message, "has no mirror image among the faces"));
    pfam_mesh_free(&m);
    pfam_mesh_free(&c);
  }
  {
    /* only the first face split in two (the second half at the end): the
     * check names face 1, the first whose mirror image is missing */
    pfam_mesh c = pfamt_cube(2, 1.0), m;
    const int32_t *f = c.f[0];
    assert_status(pfam_mesh_alloc(c.nv, c.nf + 1, &m, NULL), PFAM_OK);
    memcpy(m.v, c.v, c.nv * sizeof *m.v);
    memcpy(m.f, c.f, c.nf * sizeof *m.f);
    m.f[c.nf][0] = f[0];
    m.f[c.nf][1] = f[2];
    m.f[c.nf][2] = f[3];
    m.f[c.nf][3] = -1;
    m.f[0][3] = -1; /* (f0, f1, f2) */
    assert_status(pfam_mesh_check(&m, &why), PFAM_OK);
    assert_status(pfam_panel_solve(&m, zero, 1.0, &os, &r, &why), PFAM_EMESH);
    assert_non_null(strstr(why.message, "face 1 has no mirror image among the faces"));
    pfam_mesh_free(&m);
    pfam_mesh_free(&c);
  }
  {
    /* offset along x and z, reference point off the plane */
    const double off[3] = {5.0, 0.0, -7.0}, ref[3] = {4.0, 0.3, -6.5};
    pfam_mesh m = pfamt_ellipsoid(3, 2, 1, 0, 16, 10);
    pfam_panel_result full = pfamt_result(), half = pfamt_result();
    pfamt_affine(&m, 1.0, off);
    o.tolerance = os.tolerance = 1e-13;
    full = solve(&m, ref, &o);
    half = solve(&m, ref, &os);
    assert_mat6(&half.A, &full.A, 1e-10);
    assert_int_equal(half.unknowns, full.unknowns / 2);
    pfam_mesh_free(&m);
  }
}

/* A sphere's rotational terms are zero, and the method gives small numbers
 * in their place: they must not be mistaken for an indefinite matrix. */
static void test_sphere_is_psd(void **state)
{
  static const int res[][2] = {{8, 2}, {8, 4}, {12, 6}, {16, 12}, {24, 16}};
  const double zero[3] = {0, 0, 0};
  pfam_panel_options o = pfamt_panel_defaults();
  size_t k;
  int p;
  (void)state;
  for (k = 0; k < sizeof res / sizeof res[0]; ++k)
    for (p = 0; p < 3; ++p) {
      pfam_mesh m = pfamt_ellipsoid(1, 1, 1, p, res[k][0], res[k][1]);
      const pfam_panel_result r = solve(&m, zero, &o);
      assert_true(r.A.m[3 + p][3 + p] < 1e-12); /* about the polar axis: zero */
      pfam_mesh_free(&m);
    }
}

/* When an argument is bad in two ways, the status is the first of EINVAL,
 * ENONFINITE, EDOM, then EMESH (status.h), whatever the order of the
 * arguments; a NaN in the mesh counts as ENONFINITE before the domain of
 * the other arguments. */
static void test_precedence(void **state)
{
  const double zero[3] = {0, 0, 0}, nan3[3] = {PFAMT_NAN, 0, 0};
  pfam_mesh m = pfamt_ellipsoid(1, 1, 1, 0, 8, 4), open = pfamt_ellipsoid(1, 1, 1, 0, 8, 4);
  pfam_mesh nanm = pfamt_ellipsoid(1, 1, 1, 0, 8, 4);
  pfam_panel_options bad_solver = pfamt_panel_defaults(), bad_tol = pfamt_panel_defaults();
  pfam_panel_result r = pfamt_result();
  pfam_diag why = PFAMT_DIAG1;
  (void)state;
  bad_solver.engine = (pfam_panel_engine)-1;
  bad_tol.tolerance = 2.0;
  open.nf -= 1;
  nanm.v[5][2] = PFAMT_NAN;
  pfamt_fill(&r, sizeof r);
  assert_status(pfam_panel_solve(&m, nan3, PFAMT_NAN, &bad_solver, &r, &why), PFAM_EINVAL);
  assert_status(pfam_panel_solve(&nanm, zero, -1.0, &bad_solver, &r, &why), PFAM_EINVAL);
  assert_status(pfam_panel_solve(&m, nan3, -1.0, &bad_tol, &r, &why), PFAM_ENONFINITE);
  assert_status(pfam_panel_solve(&nanm, zero, -1.0, &bad_tol, &r, &why), PFAM_ENONFINITE);
  assert_non_null(strstr(why.message, "vertex 6"));
  assert_status(pfam_panel_solve(&m, zero, PFAMT_INF, &bad_tol, &r, &why), PFAM_ENONFINITE);
  assert_status(pfam_panel_solve(&open, zero, -1.0, NULL, &r, &why), PFAM_EDOM);
  assert_non_null(strstr(why.message, "density"));
  assert_status(pfam_panel_solve(&open, zero, 1.0, &bad_tol, &r, &why), PFAM_EDOM);
  assert_status(pfam_panel_solve(&open, zero, 1.0, NULL, &r, &why), PFAM_EMESH);
  assert_untouched(&r);
  pfam_mesh_free(&m);
  pfam_mesh_free(&open);
  pfam_mesh_free(&nanm);
}

/* A mesh with vertices no face uses (an OBJ file often has some), solved
 * with and without the symmetry plane; and the six-quad cube, whose
 * rotations move no fluid at the panel centroids (zero right-hand sides). */
static void test_stray_vertices_and_zero_rhs(void **state)
{
  const double zero[3] = {0, 0, 0};
  pfam_mesh e = pfamt_ellipsoid(3, 2, 1, 0, 16, 10), m, c = pfamt_cube(1, 1.0);
  pfam_panel_options o = pfamt_panel_defaults(), os;
  pfam_panel_result a = pfamt_result(), b = pfamt_result(), r = pfamt_result();
  int i, j;
  (void)state;
  o.tolerance = 1e-13;
  os = o;
  os.symmetry = 1;
  a = solve(&e, zero, &o);
  assert_status(pfam_mesh_alloc(e.nv + 3, e.nf, &m, NULL), PFAM_OK);
  memcpy(m.v + 3, e.v, e.nv * sizeof *m.v);
  for (i = 0; i < 3; ++i) /* far off, and asymmetric */
    for (j = 0; j < 3; ++j)
      m.v[i][j] = 1e3 * (i + 1) + j;
  for (i = 0; i < (int)e.nf; ++i)
    for (j = 0; j < 4; ++j)
      m.f[i][j] = e.f[i][j] < 0 ? -1 : e.f[i][j] + 3;
  b = solve(&m, zero, &os);
  assert_mat6(&b.A, &a.A, 1e-10);
  b = solve(&m, zero, &o);
  assert_mat6(&b.A, &a.A, 1e-12);
  r = solve(&c, zero, &o);
  for (i = 3; i < 6; ++i)
    assert_true(r.A.m[i][i] == 0.0);
  assert_true(r.A.m[0][0] > 0.9); /* 0.948: one panel a side is coarse */
  pfam_mesh_free(&e);
  pfam_mesh_free(&m);
  pfam_mesh_free(&c);
}

/* A thin ellipsoid (1 : 1 : 0.02) at a tight tolerance takes GMRES through
 * restarts (60 steps against cycles of 40), and still agrees with LU. */
static void test_gmres_restarts(void **state)
{
  const double zero[3] = {0, 0, 0};
  pfam_panel_options o = pfamt_panel_defaults(), ol;
  pfam_mesh m = pfamt_ellipsoid(1, 1, 0.02, 2, 16, 10);
  pfam_panel_result g = pfamt_result(), l = pfamt_result();
  (void)state;
  o.tolerance = 1e-12;
  ol = o;
  ol.engine = PFAM_ENGINE_DENSE_LU;
  g = solve(&m, zero, &o);
  l = solve(&m, zero, &ol);
  assert_true(g.iterations > 40);
  assert_mat6(&g.A, &l.A, 1e-9);
  pfam_mesh_free(&m);
}

/* The far field: beyond exact_diameters panel diameters the one-point forms
 * stand in for the exact integrals, which changes the result by a little
 * (less than 0.1% at 10 diameters, on the canopy) but not by nothing. */
static void test_far_field(void **state)
{
  const double zero[3] = {0, 0, 0};
  const pfam_canopy c = pfamt_canopy(3.0, 1.0, 0.15, 2.5, 0.611);
  pfam_panel_options o = pfamt_panel_defaults(), ox;
  pfam_panel_result near = pfamt_result(), exact = pfamt_result();
  pfam_mesh m;
  int k;
  double most = 0.0;
  (void)state;
  assert_status(pfamt_mesh_canopy(&c, NULL, 24, 24, 2, &m), PFAM_OK);
  ox = o;
  ox.exact_diameters = PFAMT_INF;
  near = solve(&m, zero, &o);
  exact = solve(&m, zero, &ox);
  for (k = 0; k < 6; ++k)
    most = fmax(most, fabs(near.A.m[k][k] / exact.A.m[k][k] - 1.0));
  assert_true(most > 1e-7 && most < 1e-3);
  pfam_mesh_free(&m);
}

/* The progress callback: the stages in order, fractions in [0, 1] that do
 * not go back within a stage, "done" at 1 last, and no more calls than one
 * per 64 rows of the assembly. */
typedef struct calls {
  int n, assembly, solve, done, order_ok;
  double last;
  char stage[16];
} calls;

static void on_progress(void *ctx, const char *stage, double f)
{
  calls *c = (calls *)ctx;
  if (strcmp(stage, c->stage) != 0) {
    if ((strcmp(c->stage, "") == 0 && strcmp(stage, "assembly") != 0) ||
        (strcmp(c->stage, "assembly") == 0 && strcmp(stage, "solve") != 0) ||
        (strcmp(c->stage, "solve") == 0 && strcmp(stage, "done") != 0))
      c->order_ok = 0;
    snprintf(c->stage, sizeof c->stage, "%s", stage);
    c->last = 0.0;
  }
  if (!(f >= c->last && f <= 1.0))
    c->order_ok = 0;
  c->last = f;
  ++c->n;
  c->assembly += strcmp(stage, "assembly") == 0;
  c->solve += strcmp(stage, "solve") == 0;
  c->done += strcmp(stage, "done") == 0 && f == 1.0;
}

static void test_progress(void **state)
{
  const double zero[3] = {0, 0, 0};
  pfam_panel_options o = pfamt_panel_defaults();
  pfam_mesh m = pfamt_ellipsoid(3, 2, 1, 0, 16, 12); /* 192 panels */
  calls c;
  int s;
  (void)state;
  for (s = 0; s < 2; ++s) {
    memset(&c, 0, sizeof c);
    c.order_ok = 1;
    o.progress = on_progress;
    o.progress_ctx = &c;
    o.engine = s == 0 ? PFAM_ENGINE_DENSE_GMRES : PFAM_ENGINE_DENSE_LU;
    (void)solve(&m, zero, &o);
    assert_true(c.order_ok);
    assert_int_equal(c.assembly, 3); /* rows 0, 64 and 128 of 192 */
    assert_true(c.solve >= 1);
    assert_int_equal(c.done, 1);
    assert_string_equal(c.stage, "done");
  }
  pfam_mesh_free(&m);
}

/* GMRES that runs out of iterations says so, and leaves the result alone. */
static void test_not_converged(void **state)
{
  const double zero[3] = {0, 0, 0};
  pfam_panel_options o = pfamt_panel_defaults();
  pfam_mesh m = pfamt_ellipsoid(3, 2, 1, 0, 16, 10);
  pfam_panel_result r = pfamt_result();
  pfam_diag why = PFAMT_DIAG1;
  (void)state;
  o.max_iterations = 3;
  o.tolerance = 1e-14;
  pfamt_fill(&r, sizeof r);
  assert_status(pfam_panel_solve(&m, zero, 1.0, &o, &r, &why), PFAM_ECONVERGE);
  assert_non_null(strstr(why.message, "GMRES did not reach the tolerance 1e-14 in 3 iterations"));
  assert_untouched(&r);
  o.max_iterations = 0;
  assert_status(pfam_panel_solve(&m, zero, 1.0, &o, &r, &why), PFAM_EDOM);
  assert_non_null(strstr(why.message, "max_iterations"));
  o.max_iterations = 40;
  o.tolerance = 1e-10;
  r = solve(&m, zero, &o); /* enough */
  assert_true(r.iterations <= 6 * 40);
  pfam_mesh_free(&m);
}

/* Richardson extrapolation: exact for an error c/N; refused for meshes
 * that are not a real refinement of one body, and for a result that is
 * not a generalized inertia. */
static void test_richardson(void **state)
{
  const double ax[3] = {3, 2, 1}, d[3] = {0.3, 0.0, -0.5};
  pfam_mat6 A1, A2, Ainf, R, E;
  int i, j;
  (void)state;
  assert_status(pfam_ellipsoid_matrix(ax, 1.0, &E, NULL), PFAM_OK);
  assert_status(pfam_translate(&E, d, &Ainf, NULL), PFAM_OK); /* with couplings */
  for (i = 0; i < 6; ++i)
    for (j = 0; j < 6; ++j) {
      /* an error c/N, symmetric, 2% at N = 500 */
      const double err = 0.02 * Ainf.m[i][j] * (1.0 + 0.1 * (i + j));
      A1.m[i][j] = Ainf.m[i][j] + err;
      A2.m[i][j] = Ainf.m[i][j] + err * 500.0 / 2000.0;
    }
  assert_status(pfam_panel_richardson(&A1, 500.0, &A2, 2000.0, 1.0, &R, NULL), PFAM_OK);
  assert_mat6(&R, &Ainf, TOL_256EPS);
  assert_status(pfam_panel_richardson(&A1, 500.0, &A2, 2000.0, 1.0, &A1, NULL),
                PFAM_OK); /* aliasing */
  assert_mat6(&A1, &Ainf, TOL_256EPS);
  memcpy(&A1, &A2, sizeof A1);
  for (i = 0; i < 6; ++i)
    for (j = 0; j < 6; ++j)
      A1.m[i][j] = Ainf.m[i][j] + 0.02 * Ainf.m[i][j] * (1.0 + 0.1 * (i + j));
  pfamt_fill(&R, sizeof R);
  /* not a refinement: the same count, more in the coarse one, or too close */
  assert_status(pfam_panel_richardson(&A1, 500.0, &A2, 500.0, 1.0, &R, NULL), PFAM_EDOM);
  assert_status(pfam_panel_richardson(&A1, 2000.0, &A2, 500.0, 1.0, &R, NULL), PFAM_EDOM);
  assert_status(pfam_panel_richardson(&A1, 1500.0, &A2, 2000.0, 1.0, &R, NULL), PFAM_EDOM);
  assert_status(pfam_panel_richardson(&A1, 1333.0, &A2, 2000.0, 1.0, &R, NULL), PFAM_OK);
  pfamt_fill(&R, sizeof R);
  assert_status(pfam_panel_richardson(&A1, 500.0, &A2, 2000.0, 0.0, &R, NULL), PFAM_EDOM);
  assert_status(pfam_panel_richardson(&A1, PFAMT_NAN, &A2, 2000.0, 1.0, &R, NULL), PFAM_ENONFINITE);
  assert_status(pfam_panel_richardson(NULL, 500.0, &A2, 2000.0, 1.0, &R, NULL), PFAM_EINVAL);
  /* two bodies: a translational mass 30% apart */
  {
    pfam_mat6 B = A1;
    B.m[1][1] = A2.m[1][1] - 0.3 * A2.m[2][2];
    assert_status(pfam_panel_richardson(&B, 500.0, &A2, 2000.0, 1.0, &R, NULL), PFAM_EDOM);
    B.m[1][1] = A2.m[1][1] - 0.2 * A2.m[2][2]; /* 20%: taken */
    assert_status(pfam_panel_richardson(&B, 500.0, &A2, 2000.0, 1.0, &R, NULL), PFAM_OK);
  }
  /* the same two bodies a hundred times larger, where the inertias
   * (length^5) are far above the masses (length^3): masses are compared
   * with masses */
  {
    pfam_mat6 B = A1, C = A2;
    for (i = 0; i < 6; ++i)
      for (j = 0; j < 6; ++j) {
        const double L = pow(100.0, 3 + (i >= 3) + (j >= 3));
        B.m[i][j] *= L;
        C.m[i][j] *= L;
      }
    assert_true(C.m[3][3] > 100.0 * C.m[2][2] && C.m[5][5] > 100.0 * C.m[2][2]);
    assert_status(pfam_panel_richardson(&B, 500.0, &C, 2000.0, 1.0, &R, NULL), PFAM_OK);
    B.m[1][1] = C.m[1][1] - 0.3 * C.m[2][2];
    assert_status(pfam_panel_richardson(&B, 500.0, &C, 2000.0, 1.0, &R, NULL), PFAM_EDOM);
  }
  pfamt_fill(&R, sizeof R);
  /* an extrapolation that couples surge and pitch beyond what the two
   * inertias allow (|A15| > sqrt(A11 A55)): not a generalized inertia */
  {
    pfam_mat6 B = A2;
    B.m[0][4] = B.m[4][0] = A2.m[0][4] - 10.0 * sqrt(A2.m[0][0] * A2.m[4][4]);
    assert_status(pfam_panel_richardson(&B, 1000.0, &A2, 2000.0, 1.0, &R, NULL), PFAM_ENOTSPD);
    assert_untouched(&R);
  }
  pfamt_fill(&R, sizeof R);
  /* an extrapolation past zero: the coarse yaw inertia twice the fine one */
  {
    pfam_mat6 B = A2;
    B.m[5][5] = 3.0 * A2.m[5][5];
    assert_status(pfam_panel_richardson(&B, 1000.0, &A2, 2000.0, 1.0, &R, NULL), PFAM_ENOTSPD);
  }
  A1.m[2][3] = PFAMT_INF;
  assert_status(pfam_panel_richardson(&A1, 500.0, &A2, 2000.0, 1.0, &R, NULL), PFAM_ENONFINITE);
  /* finite inputs whose extrapolation overflows */
  A1.m[2][3] = A1.m[3][2] = -1e308;
  A2.m[2][3] = A2.m[3][2] = 1e308;
  assert_status(pfam_panel_richardson(&A1, 500.0, &A2, 2000.0, 1.0, &R, NULL), PFAM_EDOM);
  assert_untouched(&R);
}

static void test_solve_bad_input(void **state)
{
  const double zero[3] = {0, 0, 0}, nan3[3] = {0, PFAMT_NAN, 0};
  pfam_mesh m = ellipsoid(1, 1, 1, 0, 8, 4), shifted = ellipsoid(1, 1, 1, 0, 8, 4);
  pfam_panel_options o = pfamt_panel_defaults();
  pfam_panel_result r = pfamt_result();
  pfam_diag why = PFAMT_DIAG1;
  size_t i;
  (void)state;
  pfamt_fill(&r, sizeof r);
  assert_status(pfam_panel_solve(NULL, zero, 1.0, NULL, &r, &why), PFAM_EINVAL);
  assert_status(pfam_panel_solve(&m, NULL, 1.0, NULL, &r, &why), PFAM_EINVAL);
  assert_status(pfam_panel_solve(&m, zero, 1.0, NULL, NULL, &why), PFAM_EINVAL);
  assert_status(pfam_panel_solve(&m, zero, 0.0, NULL, &r, &why), PFAM_EDOM);
  assert_status(pfam_panel_solve(&m, zero, PFAMT_NAN, NULL, &r, &why), PFAM_ENONFINITE);
  assert_status(pfam_panel_solve(&m, nan3, 1.0, NULL, &r, &why), PFAM_ENONFINITE);
  o.engine = (pfam_panel_engine)7;
  assert_status(pfam_panel_solve(&m, zero, 1.0, &o, &r, &why), PFAM_EINVAL);
  o = pfamt_panel_defaults();
  o.exact_diameters = 5.0;
  assert_status(pfam_panel_solve(&m, zero, 1.0, &o, &r, &why), PFAM_EDOM);
  o = pfamt_panel_defaults();
  o.tolerance = 0.0;
  assert_status(pfam_panel_solve(&m, zero, 1.0, &o, &r, &why), PFAM_EDOM);
  /* the symmetry plane with a mesh that is not symmetric about y = 0 */
  for (i = 0; i < shifted.nv; ++i)
    shifted.v[i][1] += 0.25;
  o = pfamt_panel_defaults();
  o.symmetry = 1;
  assert_status(pfam_panel_solve(&shifted, zero, 1.0, &o, &r, &why), PFAM_EMESH);
  assert_non_null(strstr(why.message, "symmetr"));
  /* an open mesh */
  m.nf -= 2;
  assert_status(pfam_panel_solve(&m, zero, 1.0, NULL, &r, &why), PFAM_EMESH);
  m.nf += 2;
  assert_untouched(&r);
  o = pfamt_panel_defaults();
  o.exact_diameters = PFAMT_NAN;
  assert_status(pfam_panel_solve(&m, zero, 1.0, &o, &r, &why), PFAM_ENONFINITE);
  assert_non_null(strstr(why.message, "exact_diameters"));
  o = pfamt_panel_defaults();
  o.tolerance = PFAMT_INF;
  assert_status(pfam_panel_solve(&m, zero, 1.0, &o, &r, &why), PFAM_ENONFINITE);
  assert_non_null(strstr(why.message, "tolerance"));
  {
    pfam_mesh none = m;
    none.v = NULL;
    assert_status(pfam_panel_solve(&none, zero, 1.0, NULL, &r, &why), PFAM_EINVAL);
    assert_non_null(strstr(why.message, "no vertex array"));
    none = m;
    none.f = NULL;
    assert_status(pfam_panel_solve(&none, zero, 1.0, NULL, &r, &why), PFAM_EINVAL);
    assert_non_null(strstr(why.message, "no face array"));
  }
  assert_untouched(&r);
  /* the generators' own arguments */
  {
    const double ax[3] = {1, 1, 1}, bad[3] = {1, -1, 1}, nan_ax[3] = {1, PFAMT_NAN, 1};
    const pfam_canopy ok = pfamt_canopy(3.0, 1.0, 0.15, 2.5, 0.611);
    pfam_canopy thick = pfamt_canopy(0.1, 1.0, 0.15, 0.0, 0.0); /* span below t */
    pfam_mesh e;
    pfamt_fill(&e, sizeof e);
    assert_status(pfam_mesh_ellipsoid(ax, 3, 8, 4, &e, NULL), PFAM_EINVAL);
    assert_status(pfam_mesh_ellipsoid(NULL, 0, 8, 4, &e, NULL), PFAM_EINVAL);
    assert_status(pfam_mesh_ellipsoid(ax, 0, 8, 4, NULL, NULL), PFAM_EINVAL);
    assert_status(pfam_mesh_ellipsoid(nan_ax, 0, 8, 4, &e, NULL), PFAM_ENONFINITE);
    assert_status(pfam_mesh_ellipsoid(bad, 0, 8, 4, &e, NULL), PFAM_EDOM);
    {
      const double flat_x[3] = {0, 1, 1};
      assert_status(pfam_mesh_ellipsoid(flat_x, 0, 8, 4, &e, NULL), PFAM_EDOM);
    }
    assert_status(pfam_mesh_ellipsoid(ax, 0, 7, 4, &e, NULL), PFAM_EDOM);
    assert_status(pfam_mesh_ellipsoid(ax, 0, 8, 1, &e, NULL), PFAM_EDOM);
    assert_status(pfamt_mesh_canopy(&ok, NULL, 16, 12, 2, NULL), PFAM_EINVAL);
    assert_status(pfamt_mesh_canopy(&thick, NULL, 16, 12, 2, &e), PFAM_EDOM);
    assert_status(pfam_mesh_alloc(0, 4, &e, NULL), PFAM_EDOM);
    assert_status(pfam_mesh_alloc(4, (size_t)1 << 29, &e, NULL), PFAM_EDOM);
    assert_status(pfam_mesh_alloc((size_t)1 << 29, 4, &e, NULL), PFAM_EDOM);
    assert_status(pfam_mesh_alloc(4, 0, &e, NULL), PFAM_EDOM);
    assert_status(pfam_mesh_alloc(4, 4, NULL, NULL), PFAM_EINVAL);
    assert_untouched(&e);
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
      cmocka_unit_test(test_unresolved_sliver),
      cmocka_unit_test(test_position),
      cmocka_unit_test(test_scale),
      cmocka_unit_test(test_two_bodies),
      cmocka_unit_test(test_symmetry_checks),
      cmocka_unit_test(test_sphere_is_psd),
      cmocka_unit_test(test_not_converged),
      cmocka_unit_test(test_gmres_restarts),
      cmocka_unit_test(test_far_field),
      cmocka_unit_test(test_progress),
      cmocka_unit_test(test_precedence),
      cmocka_unit_test(test_stray_vertices_and_zero_rhs),
      cmocka_unit_test(test_richardson),
      cmocka_unit_test(test_solve_bad_input),
  };
  (void)argc;
  (void)argv;
  return cmocka_run_group_tests_name("panel", tests, NULL, NULL);
}
