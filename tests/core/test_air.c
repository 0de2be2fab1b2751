/*
 * test_air.c: pfam_enclosed_air_matrix, the rigid-body inertia of the air
 * enclosed by the canopy (Eq. 59's form).
 *
 * References: an independent quadrature of the body that pfam_mesh_canopy
 * meshes (tensor Gauss rules over the arc, the section and the caps, with
 * the 6x6 integrand of Eq. 59 formed at each node about O); the paper's wing
 * worked by hand along another route (moments about the confluence point,
 * int sin^2 and cos^2 over the arc, Pappus's volume); the flat wing as an
 * elliptic cylinder and two half-ellipsoids by textbook formulas.
 */
#include <math.h>

#include "pfam_test.h"

static const double PI = 3.14159265358979323846;

/* ---- the oracle: Gauss-Legendre rules and the quadrature of the body ---- */

/* n-point Gauss-Legendre nodes and weights on [lo, hi], n <= 64, by Newton
 * on P_n from Chebyshev starting values (Numerical Recipes, gauleg). */
static void gauss(int n, double lo, double hi, double *x, double *w)
{
  int i, j;
  for (i = 0; i < (n + 1) / 2; ++i) {
    double z = cos(PI * (i + 0.75) / (n + 0.5)), z1, pp = 1.0;
    int it;
    for (it = 0; it < 100; ++it) {
      double p1 = 1.0, p2 = 0.0;
      for (j = 0; j < n; ++j) {
        const double p3 = p2;
        p2 = p1;
        p1 = ((2.0 * j + 1.0) * z * p2 - j * p3) / (j + 1.0);
      }
      pp = n * (z * p1 - p2) / (z * z - 1.0);
      z1 = z;
      z = z1 - p1 / pp;
      if (fabs(z - z1) <= 1e-16)
        break;
    }
    x[i] = 0.5 * (lo + hi) - 0.5 * (hi - lo) * z;
    x[n - 1 - i] = 0.5 * (lo + hi) + 0.5 * (hi - lo) * z;
    w[i] = w[n - 1 - i] = (hi - lo) / ((1.0 - z * z) * pp * pp);
  }
}

/* adds the integrand of Eq. 59 at point p with weight wt (rho dV), about o:
 * [I, -r^x; r^x, |r|^2 I - r r^T], r = p - o */
static void add_point(pfam_mat6 *A, const double p[3], const double o[3], double wt)
{
  const double r[3] = {p[0] - o[0], p[1] - o[1], p[2] - o[2]};
  const double X[3][3] = {{0, -r[2], r[1]}, {r[2], 0, -r[0]}, {-r[1], r[0], 0}};
  int i, j;
  for (i = 0; i < 3; ++i) {
    A->m[i][i] += wt;
    for (j = 0; j < 3; ++j) {
      A->m[i][3 + j] -= wt * X[i][j];
      A->m[3 + i][j] += wt * X[i][j];
      /* the diagonal as the other two squares: |r|^2 - r_i^2 cancels for
       * a chord 2^200 times the span */
      A->m[3 + i][3 + j] +=
          wt * (i == j ? r[(i + 1) % 3] * r[(i + 1) % 3] + r[(i + 2) % 3] * r[(i + 2) % 3]
                       : -r[i] * r[j]);
    }
  }
}

#define NQ 24   /* Gauss points along the arc and for the caps' polar angle */
#define NR 6    /* radial points: the integrands are of degree <= 5 in r */
#define NPSI 12 /* trapezoid points around: exact for trig degree < 12 */

/* The body of the canopy (docs/panel.md, pfam_mesh_canopy): elliptic
 * sections (semi-axes c/2 along x, t/2 across the arc) along the arc of
 * radius R_m = (b - t)/(2 sin Theta), or along y for b - t at height R for a
 * flat wing, and half-ellipsoids (c/2, t/2, t/2) at the tips. */
static void oracle(const pfam_canopy *c, double rho, const double o[3], pfam_mat6 *A)
{
  const double a = 0.5 * c->chord, h = 0.5 * c->thickness, th = c->arc_half_angle;
  const int arched = th > 0.0;
  const double Rm = arched ? (c->span - c->thickness) / (2.0 * sin(th)) : c->arc_radius;
  const double L = c->span - c->thickness;
  double xq[NQ], wq[NQ], xr[NR], wr[NR], xt[NQ], wt[NQ];
  int i, j, k, side;

  memset(A, 0, sizeof *A);
  if (arched)
    gauss(NQ, -th, th, xq, wq);
  else
    gauss(NQ, -0.5 * L, 0.5 * L, xq, wq);
  gauss(NR, 0.0, 1.0, xr, wr);
  gauss(NQ, 0.0, 0.5 * PI, xt, wt);
  /* the constant part: x = a r cos psi, s = h r sin psi (outward),
   * dV = a h r ds dpsi times rho_arc = R_m + s (arched) or dy (flat) */
  for (i = 0; i < NQ; ++i)
    for (j = 0; j < NR; ++j)
      for (k = 0; k < NPSI; ++k) {
        const double ps = 2.0 * PI * k / NPSI, r = xr[j];
        const double x = a * r * cos(ps), s = h * r * sin(ps);
        const double w = rho * wq[i] * wr[j] * (2.0 * PI / NPSI) * a * h * r;
        double p[3];
        p[0] = x;
        if (arched) {
          p[1] = (Rm + s) * sin(xq[i]);
          p[2] = -(Rm + s) * cos(xq[i]);
          add_point(A, p, o, w * (Rm + s));
        } else {
          p[1] = xq[i];
          p[2] = -Rm - s;
          add_point(A, p, o, w);
        }
      }
  /* the caps: local x, n (across), w (along the tangent, outward) =
   * (a q sin u cos psi, h q sin u sin psi, h q cos u), dV = a h h q^2 sin u */
  for (side = -1; side <= 1; side += 2) {
    const double S = arched ? sin(th) : 0.0, C = arched ? cos(th) : 1.0;
    const double T[3] = {0.0, side * (arched ? Rm * S : 0.5 * L), arched ? -Rm * C : -Rm};
    const double nr[3] = {0.0, side * S, -C}, sd[3] = {0.0, side * C, S};
    for (i = 0; i < NQ; ++i)
      for (j = 0; j < NR; ++j)
        for (k = 0; k < NPSI; ++k) {
          const double ps = 2.0 * PI * k / NPSI, q = xr[j], u = xt[i];
          const double x = a * q * sin(u) * cos(ps), n = h * q * sin(u) * sin(ps);
          const double w = h * q * cos(u);
          const double p[3] = {x, T[1] + n * nr[1] + w * sd[1], T[2] + n * nr[2] + w * sd[2]};
          add_point(A, p, o, rho * wt[i] * wr[j] * (2.0 * PI / NPSI) * a * h * h * q * q * sin(u));
        }
  }
}

static pfam_mat6 air(const pfam_canopy *c, double rho, const double o[3])
{
  pfam_mat6 A;
  assert_status(pfam_enclosed_air_matrix(c, rho, o, &A, NULL), PFAM_OK);
  return A;
}

/* every entry within rtol of sqrt(D_i D_j), D_k the largest diagonal entry
 * of want's diagonal block k (a bound on the entries of a positive
 * semi-definite block, |A_ij| <= sqrt(A_ii A_jj)): the blocks differ by up
 * to two powers of the length */
static void assert_blocks(const pfam_mat6 *got, const pfam_mat6 *want, double rtol)
{
  double D[2] = {0.0, 0.0};
  int i, j;
  for (i = 0; i < 6; ++i)
    D[i / 3] = fmax(D[i / 3], want->m[i][i]);
  for (i = 0; i < 6; ++i)
    for (j = 0; j < 6; ++j)
      assert_abs(got->m[i][j], want->m[i][j], rtol * sqrt(D[i / 3] * D[j / 3]));
}

/* the centroid's z and the central inertias from a matrix about O on the z
 * axis (exact for O = G) */
static void centroid_of(const pfam_mat6 *A, const double o[3], double *Gz, double J[3])
{
  const double m = A->m[0][0], d = A->m[0][4] / m;
  *Gz = o[2] + d;
  J[0] = A->m[3][3] - m * d * d;
  J[1] = A->m[4][4] - m * d * d;
  J[2] = A->m[5][5];
}

/* ---- tests ---------------------------------------------------------------- */

/* Against the quadrature, about points on and off the plane of symmetry, for
 * arched wings from the nearly flat to the semicircle, thin and thick, a
 * span 4% off its arc (the body is on R_m, not R), the edge R_m = t/2, flat
 * wings, and lengths of very different sizes. The rule's error is below
 * 1e-14 (the arc's integrand is entire, 24 Gauss points; the rest
 * polynomial and exact); 1e-12 of each block's largest entry. */
static void test_quadrature(void **state)
{
  const double half_pi = 1.5707963267948966;
  pfam_canopy cs[10];
  const double os[3][3] = {{0.0, 0.0, 0.0}, {0.3, -0.7, -2.2}, {-1.5, 2.0, 0.4}};
  int i, k;
  (void)state;
  assert_status(pfam_canopy_from_span_angle(3.0, 1.0, 0.15, 0.611, &cs[0], NULL), PFAM_OK);
  cs[1] = pfamt_canopy(3.0, 1.0, 0.15, 2.5, 0.611); /* the paper's R */
  assert_status(pfam_canopy_from_span_angle(3.0, 1.0, 0.15, half_pi, &cs[2], NULL), PFAM_OK);
  assert_status(pfam_canopy_from_span_angle(3.0, 1.0, 1.0, 1.2, &cs[3], NULL), PFAM_OK); /* t = c */
  assert_status(pfam_canopy_from_span_angle(3.0, 1.0, 0.15, 0.05, &cs[4], NULL), PFAM_OK);
  cs[5] = pfamt_canopy(3.0, 1.0, 0.15, 1.04 * 1.4250000000000000 / sin(0.611), 0.611);
  cs[5].span = 3.0;
  /* R_m = t/2 at the semicircle: b - t = t */
  cs[6] = pfamt_canopy(0.3, 1.0, 0.15, 0.075, half_pi);
  cs[7] = pfamt_canopy(3.0, 1.0, 0.15, 0.0, 0.0); /* flat, about its centroid */
  cs[8] = pfamt_canopy(3.0, 0.8, 0.3, 1.7, 0.0);  /* flat, R places it */
  /* a chord 2^200 times the span: c = 2^100, b = 3 2^-100 */
  assert_status(
      pfam_canopy_from_span_angle(3.0 * 0x1p-100, 0x1p100, 0.15 * 0x1p-100, 0.611, &cs[9], NULL),
      PFAM_OK);
  for (i = 0; i < 10; ++i)
    for (k = 0; k < 3; ++k) {
      pfam_mat6 W, A;
      double o[3];
      const double sc = i == 9 ? 0x1p-100 : 1.0;
      o[0] = sc * os[k][0];
      o[1] = sc * os[k][1];
      o[2] = sc * os[k][2];
      oracle(&cs[i], 1.225, o, &W);
      A = air(&cs[i], 1.225, o);
      assert_blocks(&A, &W, 1e-12);
      if (k == 0) {
        /* about the centroid: the central inertias each to 1e-12 */
        double Gz, J[3], Jw[3], g[3];
        centroid_of(&A, o, &Gz, J);
        g[0] = g[1] = 0.0;
        g[2] = Gz;
        A = air(&cs[i], 1.225, g);
        oracle(&cs[i], 1.225, g, &W);
        centroid_of(&W, g, &Gz, Jw);
        assert_rel(A.m[3][3], Jw[0], 1e-12);
        assert_rel(A.m[4][4], Jw[1], 1e-12);
        assert_rel(A.m[5][5], Jw[2], 1e-12);
        assert_abs(A.m[0][4], 0.0, 1e-12 * A.m[0][0] * cs[i].span); /* G is there */
      }
    }
}

/* The paper's wing (b = 3, c = 1, t = 0.15, Theta = 0.611, R from the span)
 * worked by hand along another route: Pappus's volume
 * V = pi a h (b - t) Theta/sin Theta + (4/3) pi a h^2, and the moments about
 * the confluence point with y^2 + z^2 = rho_arc^2 and int sin^2, cos^2 =
 * Theta -+ S C (docs/dynamics.md, section 2, gives the figures:
 * V = 0.369377 m^3, 0.452486 kg at 1.225 kg/m^3, G 2.32275 m above the
 * confluence point). The two routes agree to 1e-14; asserted to 1e-13. */
static void test_paper_wing_by_hand(void **state)
{
  const double b = 3.0, t = 0.15, Th = 0.611, a = 0.5, h = 0.075, S = sin(Th), C = cos(Th);
  const double Rm = (b - t) / (2.0 * S), Ar = PI * a * h, Vc = 2.0 / 3.0 * PI * a * h * h;
  const double W = 2.0 / 15.0 * PI * a * h * h * h * h, X = 2.0 / 15.0 * PI * a * a * a * h * h;
  const double Q = PI * a * h * h * h / 4.0, P = Rm * Rm * Rm * Ar + 0.75 * Rm * Ar * h * h;
  const double V = PI * a * h * (b - t) * Th / S + 4.0 / 3.0 * PI * a * h * h;
  /* heights above the confluence point: the arc's int rho^2 cos phi, the
   * cap's centroid 3h/8 along the tangent from the tip section's centre */
  const double zt = 2.0 * S * (Rm * Rm * Ar + Ar * h * h / 4.0);
  const double zG = (zt + 2.0 * Vc * (Rm * C - 3.0 * h / 8.0 * S)) / V;
  const double x2 = 2.0 * Th * Rm * Ar * a * a / 4.0 + 2.0 * X;
  const double y2 = (Th - S * C) * P + 2.0 * (Rm * Rm * S * S * Vc + W + 2.0 * Rm * S * C * Q);
  const double z2 = (Th + S * C) * P + 2.0 * (Rm * Rm * C * C * Vc + W - 2.0 * Rm * C * S * Q);
  const double o[3] = {0.0, 0.0, 0.0};
  pfam_canopy c;
  int k;
  (void)state;
  assert_status(pfam_canopy_from_span_angle(b, 1.0, t, Th, &c, NULL), PFAM_OK);
  for (k = 0; k < 2; ++k) {
    const double rho = k == 0 ? 1.0 : 1.225;
    const pfam_mat6 A = air(&c, rho, o);
    double Gz, J[3];
    assert_rel(A.m[0][0], rho * V, 1e-13);
    assert_rel(A.m[0][4], -rho * V * zG, 1e-13); /* m (G_z - O_z), G_z = -zG */
    assert_rel(A.m[3][3], rho * (y2 + z2), 1e-13);
    assert_rel(A.m[4][4], rho * (x2 + z2), 1e-13);
    assert_rel(A.m[5][5], rho * (x2 + y2), 1e-13);
    centroid_of(&A, o, &Gz, J);
    assert_rel(Gz, -zG, 1e-13);
    /* J_yy about G: the subtraction loses a factor 65, hence 1e-11 */
    assert_rel(J[0], rho * (y2 + z2 - V * zG * zG), 1e-12);
    assert_rel(J[1], rho * (x2 + z2 - V * zG * zG), 1e-11);
  }
  /* the figures docs/dynamics.md prints, to their 6 digits */
  {
    const pfam_mat6 A = air(&c, 1.225, o);
    assert_rel(A.m[0][0] / 1.225, 0.369377, 5e-6);
    assert_rel(A.m[0][0], 0.452486, 5e-6);
    assert_rel(A.m[0][4] / A.m[0][0], -2.32275, 5e-6);
  }
}

/* The flat wing: an elliptic cylinder of length L = b - t and semi-axes a
 * (x), h (z), and two half-ellipsoids (a, h, h) at y = +-L/2 (with the
 * cylinder, one whole ellipsoid's volume); the caps' inertias about their
 * flat faces (1/5) V_c (sum of squares), moved to their centroids at 3h/8
 * and then to the wing's. Exact formulas: 16 eps. */
static void test_flat_wing(void **state)
{
  const double b = 3.0, cc = 1.0, t = 0.15, a = 0.5 * cc, h = 0.5 * t, L = b - t;
  const double mc = PI * a * h * L, Vc = 2.0 / 3.0 * PI * a * h * h, d = 3.0 * h / 8.0;
  const double far = L / 2.0 + d; /* each cap's centroid from the wing's */
  const double V = mc + 4.0 / 3.0 * PI * a * h * h;
  const double Jx = mc * (L * L / 12.0 + h * h / 4.0) +
                    2.0 * (Vc * 2.0 * h * h / 5.0 - Vc * d * d + Vc * far * far);
  const double Jy = mc * (a * a + h * h) / 4.0 + 2.0 * Vc * (a * a + h * h) / 5.0;
  const double Jz = mc * (L * L / 12.0 + a * a / 4.0) +
                    2.0 * (Vc * (a * a + h * h) / 5.0 - Vc * d * d + Vc * far * far);
  int k;
  (void)state;
  for (k = 0; k < 2; ++k) {
    const double R = k == 0 ? 0.0 : 1.7;
    const pfam_canopy c = pfamt_canopy(b, cc, t, R, 0.0);
    const double o[3] = {0.0, 0.0, -R};
    const pfam_mat6 A = air(&c, 1.0, o);
    const double oc[3] = {0.0, 0.0, 0.0};
    const pfam_mat6 B = air(&c, 1.0, oc);
    int i, j;
    assert_rel(A.m[0][0], V, TOL_16EPS);
    assert_rel(A.m[0][0], PI * a * h * L + 4.0 / 3.0 * PI * a * h * h, TOL_16EPS);
    assert_rel(A.m[3][3], Jx, TOL_16EPS);
    assert_rel(A.m[4][4], Jy, TOL_16EPS);
    assert_rel(A.m[5][5], Jz, TOL_16EPS);
    for (i = 0; i < 6; ++i)
      for (j = 0; j < 6; ++j)
        if (i != j)
          assert_true(A.m[i][j] == 0.0); /* about G: no coupling */
    /* about the confluence point, R below G */
    assert_rel_floor(B.m[0][4], -V * R, TOL_16EPS, 1e-300);
    assert_rel(B.m[3][3], Jx + V * R * R, TOL_16EPS);
  }
}

/* Theta -> 0 at fixed span (R = (b - t)/(2 sin Theta)): the mass and the
 * inertias about the centroid tend to the flat wing's, with an error that
 * falls as Theta^2 (100 per decade, within 20%), down to 2 eps at 1e-8; at
 * Theta = 1e-300 (R = 1.4e300) they are the flat wing's to 2 eps. */
static void test_flat_limit(void **state)
{
  const pfam_canopy f = pfamt_canopy(3.0, 1.0, 0.15, 0.0, 0.0);
  const double z[3] = {0.0, 0.0, 0.0};
  const pfam_mat6 F = air(&f, 1.0, z);
  double prev[4] = {0, 0, 0, 0};
  int n, q;
  (void)state;
  for (n = 1; n <= 9; ++n) {
    const double th = n <= 8 ? pow(10.0, -n) : 1e-300;
    pfam_canopy c;
    pfam_mat6 A;
    double g[3] = {0.0, 0.0, 0.0}, Gz, J[3], err[4];
    assert_status(pfam_canopy_from_span_angle(3.0, 1.0, 0.15, th, &c, NULL), PFAM_OK);
    g[2] = -c.arc_radius; /* about the confluence point m R^2 would overflow */
    A = air(&c, 1.0, g);
    g[2] += A.m[0][4] / A.m[0][0];
    A = air(&c, 1.0, g); /* about (nearly) G */
    centroid_of(&A, g, &Gz, J);
    err[0] = fabs(A.m[0][0] - F.m[0][0]) / F.m[0][0];
    for (q = 0; q < 3; ++q)
      err[q + 1] = fabs(J[q] - F.m[3 + q][3 + q]) / F.m[3 + q][3 + q];
    for (q = 0; q < 4; ++q) {
      if (n >= 2 && n <= 5)
        assert_in_range((int)(prev[q] / err[q] + 0.5), 80, 120);
      if (n >= 8)
        assert_true(err[q] <= 4.0 * DBL_EPSILON);
      prev[q] = err[q];
    }
    assert_true(err[0] > 0.0 || n >= 8);
  }
}

/* Exactly symmetric, positive definite, and the parallel-axis rule: the
 * matrix about O2 equals pfam_translate of the one about O1 by O2 - O1, and
 * pfam_rigid_matrix of the mass, G - O and the central inertias. */
static void test_properties(void **state)
{
  const pfam_canopy c = pfamt_canopy(3.0, 1.0, 0.15, 2.5, 0.611);
  const double o1[3] = {0.0, 0.0, 0.0}, o2[3] = {0.4, -1.1, -3.0};
  const double d[3] = {o2[0] - o1[0], o2[1] - o1[1], o2[2] - o1[2]};
  const pfam_mat6 A1 = air(&c, 1.225, o1), A2 = air(&c, 1.225, o2);
  pfam_mat6 T, R;
  pfam_mat3 J;
  double Gz, Jd[3], rg[3];
  (void)state;
  assert_true(pfamt_asym(&A1) == 0.0);
  assert_true(pfamt_asym(&A2) == 0.0);
  assert_true(pfamt_cholesky_ok(&A1));
  assert_true(pfamt_cholesky_ok(&A2));
  assert_status(pfam_translate(&A1, d, &T, NULL), PFAM_OK);
  assert_mat6(&A2, &T, TOL_256EPS);
  centroid_of(&A1, o1, &Gz, Jd);
  memset(&J, 0, sizeof J);
  J.m[0][0] = Jd[0];
  J.m[1][1] = Jd[1];
  J.m[2][2] = Jd[2];
  rg[0] = -o2[0];
  rg[1] = -o2[1];
  rg[2] = Gz - o2[2];
  assert_status(pfam_rigid_matrix(A1.m[0][0], rg, &J, &R, NULL), PFAM_OK);
  assert_mat6(&A2, &R, TOL_256EPS);
  /* the kinetic energy is positive for any motion */
  {
    const double v[3] = {1.0, -2.0, 0.5}, w[3] = {0.3, 0.1, -0.2};
    assert_true(pfamt_quad(&A2, v, w) > 0.0);
  }
}

/* rho scales every entry: by a power of two exactly, by 1.225 to one
 * rounding. Lengths scaled by 2^k scale mass by 2^3k, the coupling by 2^4k
 * and the inertias by 2^5k exactly, for wings arched and flat. */
static void test_scaling(void **state)
{
  pfam_canopy c0;
  const double o[3] = {0.3, -0.2, -2.0};
  int w, k, i, j;
  (void)state;
  for (w = 0; w < 2; ++w) {
    if (w == 0)
      assert_status(pfam_canopy_from_span_angle(3.0, 1.0, 0.15, 0.611, &c0, NULL), PFAM_OK);
    else
      c0 = pfamt_canopy(3.0, 1.0, 0.15, 1.2, 0.0);
    {
      const pfam_mat6 A = air(&c0, 1.0, o), A2 = air(&c0, 2.0, o), A3 = air(&c0, 1.225, o);
      for (i = 0; i < 6; ++i)
        for (j = 0; j < 6; ++j) {
          assert_true(A2.m[i][j] == 2.0 * A.m[i][j]);
          assert_abs(A3.m[i][j], 1.225 * A.m[i][j], TOL_2EPS * fabs(1.225 * A.m[i][j]));
        }
    }
    for (k = -150; k <= 150; k += 100) {
      const double s = ldexp(1.0, k);
      pfam_canopy c = c0;
      const double os[3] = {o[0] * s, o[1] * s, o[2] * s};
      pfam_mat6 A, B;
      c.span *= s;
      c.chord *= s;
      c.thickness *= s;
      c.arc_radius *= s;
      A = air(&c0, 1.0, o);
      B = air(&c, 1.0, os);
      for (i = 0; i < 6; ++i)
        for (j = 0; j < 6; ++j)
          assert_true(B.m[i][j] == ldexp(A.m[i][j], k * (3 + (i >= 3) + (j >= 3))));
    }
  }
}

/* The shared table of bad canopies: each refused with its status and the
 * output untouched; the edges of the domain accepted. About (0, 0, -R),
 * near the centroid (a flat wing at R = 1e300 is in the table). */
static pfam_status as_terms(const pfam_canopy *c, pfam_terms *out, pfam_diag *diag)
{
  pfam_mat6 A;
  double o[3] = {0.0, 0.0, 0.0};
  pfam_status s;
  if (c != NULL)
    o[2] = -c->arc_radius;
  pfamt_fill(&A, sizeof A);
  s = pfam_enclosed_air_matrix(c, 1.225, o, out != NULL ? &A : NULL, diag);
  if (s == PFAM_OK) {
    memset(out, 0, sizeof *out);
    out->m[0] = A.m[0][0];
  } else {
    assert_untouched(&A);
  }
  return s;
}

static void test_bad_canopies(void **state)
{
  (void)state;
  pfamt_check_bad_canopies(as_terms);
}

/* Every status, the output untouched, and the order EINVAL, ENONFINITE,
 * EDOM (status.h). */
static void test_status(void **state)
{
  const double half_pi = 1.5707963267948966;
  const pfam_canopy good = pfamt_canopy(3.0, 1.0, 0.15, 2.5, 0.611);
  const double o[3] = {0.0, 0.0, 0.0}, onan[3] = {0.0, PFAMT_NAN, 0.0};
  pfam_canopy c;
  pfam_mat6 A;
  (void)state;
  pfamt_fill(&A, sizeof A);
  /* EINVAL */
  assert_status(pfam_enclosed_air_matrix(NULL, 1.0, o, &A, NULL), PFAM_EINVAL);
  assert_status(pfam_enclosed_air_matrix(&good, 1.0, NULL, &A, NULL), PFAM_EINVAL);
  assert_status(pfam_enclosed_air_matrix(&good, 1.0, o, NULL, NULL), PFAM_EINVAL);
  c = good;
  c.hstar = (pfam_hstar)5;
  assert_status(pfam_enclosed_air_matrix(&c, 1.0, o, &A, NULL), PFAM_EINVAL);
  /* ENONFINITE */
  assert_status(pfam_enclosed_air_matrix(&good, PFAMT_NAN, o, &A, NULL), PFAM_ENONFINITE);
  assert_status(pfam_enclosed_air_matrix(&good, PFAMT_INF, o, &A, NULL), PFAM_ENONFINITE);
  assert_status(pfam_enclosed_air_matrix(&good, 1.0, onan, &A, NULL), PFAM_ENONFINITE);
  c = good;
  c.thickness = -PFAMT_INF;
  assert_status(pfam_enclosed_air_matrix(&c, 1.0, o, &A, NULL), PFAM_ENONFINITE);
  /* EDOM: the density */
  assert_status(pfam_enclosed_air_matrix(&good, 0.0, o, &A, NULL), PFAM_EDOM);
  assert_status(pfam_enclosed_air_matrix(&good, -1.225, o, &A, NULL), PFAM_EDOM);
  /* EDOM: no room between the caps (flat, b = t and b < t) */
  c = pfamt_canopy(0.15, 1.0, 0.15, 0.0, 0.0);
  assert_status(pfam_enclosed_air_matrix(&c, 1.0, o, &A, NULL), PFAM_EDOM);
  c.span = 0.1;
  assert_status(pfam_enclosed_air_matrix(&c, 1.0, o, &A, NULL), PFAM_EDOM);
  /* arched, b < t within the span rule: b = 1, t = 1.02, R S = 0.001 */
  c = pfamt_canopy(1.0, 2.0, 1.02, 0.002, 0.5235987755982988);
  assert_status(pfam_canopy_check(&c, NULL), PFAM_OK);
  assert_status(pfam_enclosed_air_matrix(&c, 1.0, o, &A, NULL), PFAM_EDOM);
  /* R_m < t/2: b - t < t sin(Theta), a body that would overlap itself; the
   * edge b - t = t is accepted (test_quadrature) */
  c = pfamt_canopy(0.29, 1.0, 0.15, 0.07, half_pi);
  assert_status(pfam_canopy_check(&c, NULL), PFAM_OK);
  assert_status(pfam_enclosed_air_matrix(&c, 1.0, o, &A, NULL), PFAM_EDOM);
  /* R_m overflows: b - t = 0.04 of a span that the arc (R sin Theta =
   * 1e-310) does not need, within the 5% of the rule */
  c = pfamt_canopy(1.0, 1.0, 0.96, 1.0, 1e-310);
  assert_status(pfam_canopy_check(&c, NULL), PFAM_OK);
  assert_status(pfam_enclosed_air_matrix(&c, 1.0, o, &A, NULL), PFAM_EDOM);
  /* the result overflows: lengths of 1e103 give inertias of 1e515, and a
   * point O far away gives m |r|^2 beyond range */
  assert_status(pfam_canopy_from_span_angle(3e103, 1e103, 0.15e103, 0.611, &c, NULL), PFAM_OK);
  assert_status(pfam_enclosed_air_matrix(&c, 1.0, o, &A, NULL), PFAM_EDOM);
  {
    const double ofar[3] = {1e160, 0.0, 0.0};
    assert_status(pfam_enclosed_air_matrix(&good, 1.0, ofar, &A, NULL), PFAM_EDOM);
  }
  /* the span rule, from pfam_canopy_check */
  c = pfamt_canopy(4.0, 1.0, 0.15, 2.5, 0.611);
  assert_status(pfam_enclosed_air_matrix(&c, 1.0, o, &A, NULL), PFAM_EDOM);
  assert_untouched(&A);

  /* precedence */
  c = good;
  c.hstar = (pfam_hstar)5;
  c.span = PFAMT_NAN;
  assert_status(pfam_enclosed_air_matrix(&c, PFAMT_NAN, onan, &A, NULL), PFAM_EINVAL);
  assert_status(pfam_enclosed_air_matrix(&good, PFAMT_NAN, NULL, &A, NULL), PFAM_EINVAL);
  c = pfamt_canopy(-3.0, 1.0, 0.15, 2.5, 0.611); /* EDOM canopy, NaN rho */
  assert_status(pfam_enclosed_air_matrix(&c, PFAMT_NAN, o, &A, NULL), PFAM_ENONFINITE);
  assert_status(pfam_enclosed_air_matrix(&c, 1.0, onan, &A, NULL), PFAM_ENONFINITE);
  assert_status(pfam_enclosed_air_matrix(&c, -1.0, o, &A, NULL), PFAM_EDOM);
  c = good;
  c.k_A = PFAMT_NAN; /* a NaN member and a bad density */
  assert_status(pfam_enclosed_air_matrix(&c, -1.0, o, &A, NULL), PFAM_ENONFINITE);
  assert_untouched(&A);
}

/* o may point into A_o: the same result as from a separate o. */
static void test_aliasing(void **state)
{
  const pfam_canopy c = pfamt_canopy(3.0, 1.0, 0.15, 2.5, 0.611);
  const double o[3] = {0.25, -0.5, -1.75};
  pfam_mat6 W, A;
  int p;
  (void)state;
  W = air(&c, 1.225, o);
  for (p = 0; p < 34; p += 11) {
    pfamt_fill(&A, sizeof A);
    memcpy(&A.m[0][0] + p, o, sizeof o);
    assert_status(pfam_enclosed_air_matrix(&c, 1.225, &A.m[0][0] + p, &A, NULL), PFAM_OK);
    assert_memory_equal(&A, &W, sizeof A);
  }
}

/* The words of each refusal (diag.h), as the front ends print them */
static void test_messages(void **state)
{
  pfam_canopy c = pfamt_canopy(0.29, 1.0, 0.15, 0.07, 1.5707963267948966);
  const double o[3] = {0.0, 0.0, 0.0};
  pfam_mat6 A;
  pfam_diag d = {0};
  (void)state;
  assert_status(pfam_enclosed_air_matrix(&c, 1.225, o, &A, &d), PFAM_EDOM);
  assert_diag(&d, PFAM_EDOM, "span",
              "the arc's radius (b - t)/(2 sin Theta) = 0.07 is below t/2 = 0.075, so the "
              "sections cross the axis through the confluence point and the body has no volume "
              "of its own");
  c = pfamt_canopy(3.0, 1.0, 0.15, 2.5, 0.611);
  assert_status(pfam_enclosed_air_matrix(&c, PFAMT_NAN, o, &A, &d), PFAM_ENONFINITE);
  assert_diag(&d, PFAM_ENONFINITE, "rho", "rho = nan");
  c.span = 9.0; /* the canopy's EDOM waits for a non-finite o */
  assert_status(pfam_enclosed_air_matrix(&c, 1.225, (double[3]){PFAMT_INF, 0.0, 0.0}, &A, &d),
                PFAM_ENONFINITE);
  assert_diag(&d, PFAM_ENONFINITE, "o", "o[0] = inf");
  assert_status(pfam_enclosed_air_matrix(&c, 1.225, o, &A, &d), PFAM_EDOM);
  assert_diag(&d, PFAM_EDOM, "span", "does not fit");
}

int main(void)
{
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_messages),
      cmocka_unit_test(test_quadrature),
      cmocka_unit_test(test_paper_wing_by_hand),
      cmocka_unit_test(test_flat_wing),
      cmocka_unit_test(test_flat_limit),
      cmocka_unit_test(test_properties),
      cmocka_unit_test(test_scaling),
      cmocka_unit_test(test_bad_canopies),
      cmocka_unit_test(test_status),
      cmocka_unit_test(test_aliasing),
  };
  return cmocka_run_group_tests_name("air", tests, NULL, NULL);
}
