/*
 * test_dynamics.c: pfam_momentum, pfam_nonlinear and pfam_accelerations,
 * Barrows (2002) Eqs. 26 and 58-69 as corrected in docs/equations.md.
 *
 * Independent references: Kirchhoff's invariants of free motion (energy,
 * |p|, p.h), the paper's expanded Eqs. 60, 61, 66-68 with their errata
 * corrected, the rigid change of reference point, and Galilean invariance.
 */
#include <math.h>

#include "pfam_test.h"

/* A parafoil-like system about the confluence point O: the paper's arched
 * wing at sea-level density, and a real mass of 12 kg whose centre is
 * 0.4 m below O. Units: m, kg, s. */
typedef struct sys {
  pfam_mat6 A_R, A_a;
  double wind[3]; /* initial wind, body axes */
  double drag;    /* f_ext = -drag (v - wind): a force of the air-relative motion */
  double damp;    /* g_ext = -damp w */
  unsigned flags;
  int printed_sign; /* add 2 w x p to f: the sign printed in Eqs. 60-61 */
} sys;

static void make_sys(sys *s)
{
  pfam_canopy c = pfamt_canopy(3.0, 1.0, 0.15, 2.5, 0.611);
  pfam_terms t;
  const double o[3] = {0.0, 0.0, 0.0}, r[3] = {0.05, 0.0, 0.4};
  const pfam_mat3 J = {{{12.0, 0.0, 0.3}, {0.0, 11.0, 0.0}, {0.3, 0.0, 3.0}}};
  memset(s, 0, sizeof *s);
  assert_status(pfam_arched_terms(&c, &t, NULL), PFAM_OK);
  assert_status(pfam_matrix(&t, 1.225, o, &s->A_a, NULL), PFAM_OK);
  assert_status(pfam_rigid_matrix(12.0, r, &J, &s->A_R, NULL), PFAM_OK);
}

static void add6(const pfam_mat6 *A, const pfam_mat6 *B, pfam_mat6 *C)
{
  int i, j;
  for (i = 0; i < 6; ++i)
    for (j = 0; j < 6; ++j)
      C->m[i][j] = A->m[i][j] + B->m[i][j];
}

/* state x = [v(3), w(3), wind(3)]; wind is earth-fixed: d(wind)/dt = -w x wind */
static void deriv(const sys *s, const double x[9], double dx[9])
{
  const double *v = x, *w = x + 3, *W = x + 6;
  double f[3], g[3];
  int i;
  for (i = 0; i < 3; ++i) {
    f[i] = -s->drag * (v[i] - W[i]);
    g[i] = -s->damp * w[i];
  }
  if (s->printed_sign) {
    pfam_mat6 A;
    double p[3], h[3];
    add6(&s->A_R, &s->A_a, &A);
    assert_status(pfam_momentum(&A, v, w, p, h, NULL), PFAM_OK);
    f[0] += 2.0 * (w[1] * p[2] - w[2] * p[1]);
    f[1] += 2.0 * (w[2] * p[0] - w[0] * p[2]);
    f[2] += 2.0 * (w[0] * p[1] - w[1] * p[0]);
  }
  assert_status(pfam_accelerations(&s->A_R, &s->A_a, v, w, W, f, g, s->flags, dx, dx + 3, NULL),
                PFAM_OK);
  dx[6] = -(w[1] * W[2] - w[2] * W[1]);
  dx[7] = -(w[2] * W[0] - w[0] * W[2]);
  dx[8] = -(w[0] * W[1] - w[1] * W[0]);
}

static void rk4(const sys *s, double x[9], double h, int steps)
{
  double k1[9], k2[9], k3[9], k4[9], y[9];
  int n, i;
  for (n = 0; n < steps; ++n) {
    deriv(s, x, k1);
    for (i = 0; i < 9; ++i)
      y[i] = x[i] + 0.5 * h * k1[i];
    deriv(s, y, k2);
    for (i = 0; i < 9; ++i)
      y[i] = x[i] + 0.5 * h * k2[i];
    deriv(s, y, k3);
    for (i = 0; i < 9; ++i)
      y[i] = x[i] + h * k3[i];
    deriv(s, y, k4);
    for (i = 0; i < 9; ++i)
      x[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
  }
}

/* energy, |p|, p.h of the whole system, in still air */
static void invariants(const sys *s, const double x[9], double out[3])
{
  pfam_mat6 A;
  double p[3], h[3];
  add6(&s->A_R, &s->A_a, &A);
  assert_status(pfam_momentum(&A, x, x + 3, p, h, NULL), PFAM_OK);
  out[0] = 0.5 * pfamt_quad(&A, x, x + 3);
  out[1] = sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
  out[2] = p[0] * h[0] + p[1] * h[1] + p[2] * h[2];
}

static const double x0[9] = {8.0, 0.6, 3.0, 0.25, -0.15, 0.45, 0.0, 0.0, 0.0};

/* the largest relative change of the three invariants over the run */
static double drift(const sys *s, double h, int steps)
{
  double x[9], a[3], b[3], worst = 0.0;
  int k;
  memcpy(x, x0, sizeof x);
  invariants(s, x, a);
  rk4(s, x, h, steps);
  invariants(s, x, b);
  for (k = 0; k < 3; ++k) {
    const double e = fabs(b[k] / a[k] - 1.0);
    worst = e > worst ? e : worst;
  }
  return worst;
}

/* Free motion (no force, still air, Munk kept) conserves 1/2 x^T A x, |p|
 * and p.h; RK4 drift is below 1e-9 over 10^4 steps and fourth order. */
static void test_kirchhoff_invariants(void **state)
{
  sys s;
  double fine, d1, d2;
  (void)state;
  make_sys(&s);
  fine = drift(&s, 1e-3, 10000); /* 10 s */
  print_message("invariant drift, RK4 h = 1e-3 s, 10^4 steps: %.3g\n", fine);
  assert_true(fine < 1e-9);
  /* fourth order, on the trajectory: successive differences of the state at
   * t = 10 s for h, h/2, h/4 shrink 16-fold */
  {
    double xa[9], xb[9], xc[9], e1 = 0.0, e2 = 0.0;
    int i;
    memcpy(xa, x0, sizeof xa);
    memcpy(xb, x0, sizeof xb);
    memcpy(xc, x0, sizeof xc);
    rk4(&s, xa, 0.02, 500);
    rk4(&s, xb, 0.01, 1000);
    rk4(&s, xc, 0.005, 2000);
    for (i = 0; i < 6; ++i) {
      e1 = fmax(e1, fabs(xa[i] - xb[i]));
      e2 = fmax(e2, fabs(xb[i] - xc[i]));
    }
    print_message("state at 10 s: |x(h) - x(h/2)| = %.3g, |x(h/2) - x(h/4)| = %.3g, "
                  "ratio %.2f (4th order: 16)\n",
                  e1, e2, e1 / e2);
    assert_true(e1 / e2 > 13.0 && e1 / e2 < 19.0);
  }
  /* the invariants converge at least as fast (here as h^5: the leading
   * local error of the invariants averages out over the oscillation) */
  d1 = drift(&s, 0.02, 500);
  d2 = drift(&s, 0.01, 1000);
  print_message("invariant drift h = 0.02: %.3g, h = 0.01: %.3g, ratio %.2f\n", d1, d2, d1 / d2);
  assert_true(d1 / d2 > 13.0);
}

/* Keep that test honest: the sign printed in Eqs. 60-61 (+w x p) makes the
 * energy drift by orders of magnitude more. */
static void test_printed_sign_drifts(void **state)
{
  sys s;
  double good, bad;
  (void)state;
  make_sys(&s);
  good = drift(&s, 1e-3, 10000);
  s.printed_sign = 1;
  bad = drift(&s, 1e-3, 10000);
  print_message("drift with +w x p: %.3g (against %.3g)\n", bad, good);
  assert_true(bad > 1e-3);
  assert_true(bad > 1e6 * good);
}

/* The same physical motion about O and about Q = O + d. */
static void test_reference_point_independence(void **state)
{
  sys s;
  const double d[3] = {0.2, -0.3, -1.8};
  const double v[3] = {9.0, 1.0, 2.5}, w[3] = {0.3, -0.2, 0.5}, wind[3] = {-2.0, 3.0, 0.5};
  const double f[3] = {5.0, -3.0, 110.0}, g[3] = {1.5, -8.0, 0.7};
  double vq[3], gq[3], dv, dvo[3], dwo[3], dvq[3], dwq[3], wxd[3];
  pfam_mat6 AqR, Aqa;
  int i, fl;
  (void)state;
  make_sys(&s);
  assert_status(pfam_translate(&s.A_R, d, &AqR, NULL), PFAM_OK);
  assert_status(pfam_translate(&s.A_a, d, &Aqa, NULL), PFAM_OK);
  vq[0] = v[0] + w[1] * d[2] - w[2] * d[1];
  vq[1] = v[1] + w[2] * d[0] - w[0] * d[2];
  vq[2] = v[2] + w[0] * d[1] - w[1] * d[0];
  gq[0] = g[0] - (d[1] * f[2] - d[2] * f[1]);
  gq[1] = g[1] - (d[2] * f[0] - d[0] * f[2]);
  gq[2] = g[2] - (d[0] * f[1] - d[1] * f[0]);
  for (fl = 0; fl < 2; ++fl) {
    assert_status(pfam_accelerations(&s.A_R, &s.A_a, v, w, wind, f, g, 0u, dvo, dwo, NULL),
                  PFAM_OK);
    assert_status(pfam_accelerations(&AqR, &Aqa, vq, w, wind, f, gq, 0u, dvq, dwq, NULL), PFAM_OK);
    wxd[0] = dwo[1] * d[2] - dwo[2] * d[1];
    wxd[1] = dwo[2] * d[0] - dwo[0] * d[2];
    wxd[2] = dwo[0] * d[1] - dwo[1] * d[0];
    for (i = 0; i < 3; ++i) {
      assert_rel_floor(dwq[i], dwo[i], 1e-12, 1.0);
      dv = dvo[i] + wxd[i];
      assert_rel_floor(dvq[i], dv, 1e-12, 1.0);
    }
  }
}

/* A body moving with the air (v = wind, w = 0, no force) feels nothing. */
static void test_moving_with_the_air(void **state)
{
  sys s;
  const double wind[3] = {4.0, -7.0, 1.5}, z[3] = {0, 0, 0};
  double dv[3], dw[3];
  int i;
  (void)state;
  make_sys(&s);
  assert_status(pfam_accelerations(&s.A_R, &s.A_a, wind, z, wind, z, z, 0u, dv, dw, NULL), PFAM_OK);
  for (i = 0; i < 3; ++i) {
    assert_abs(dv[i], 0.0, 1e-13);
    assert_abs(dw[i], 0.0, 1e-13);
  }
}

/* Galilean invariance: with any wind, the trajectory in air-relative
 * variables (u = v - wind, w) is the still-air trajectory. The wind is
 * earth-fixed, so in the body it turns: d(wind)/dt = -w x wind. */
static void test_galilean_invariance(void **state)
{
  sys s;
  double xa[9], xb[9];
  int i;
  (void)state;
  make_sys(&s);
  s.drag = 3.0;
  s.damp = 4.0;
  memcpy(xa, x0, sizeof xa);
  memcpy(xb, x0, sizeof xb);
  xb[6] = 5.0; /* wind */
  xb[7] = -3.0;
  xb[8] = 0.8;
  for (i = 0; i < 3; ++i)
    xb[i] += xb[6 + i]; /* same air-relative start */
  rk4(&s, xa, 1e-3, 5000);
  rk4(&s, xb, 1e-3, 5000);
  for (i = 0; i < 3; ++i) {
    assert_rel_floor(xb[i] - xb[6 + i], xa[i], 1e-10, 1.0);
    assert_rel_floor(xb[3 + i], xa[3 + i], 1e-10, 1.0);
  }
  /* and the wind did turn in the body (the test is not vacuous) */
  assert_true(fabs(xb[6] - 5.0) > 0.1);
}

/* --- equivalence with the paper's expanded equations ------------------ */
typedef double m3[3][3];
static void mv3(m3 A, const double x[3], double y[3])
{
  int i;
  for (i = 0; i < 3; ++i)
    y[i] = A[i][0] * x[0] + A[i][1] * x[1] + A[i][2] * x[2];
}
static void cross3(const double a[3], const double b[3], double c[3])
{
  c[0] = a[1] * b[2] - a[2] * b[1];
  c[1] = a[2] * b[0] - a[0] * b[2];
  c[2] = a[0] * b[1] - a[1] * b[0];
}

/* For Barrows' matrices the general terms equal Eqs. 60, 61, 66, 67 and 68
 * term by term, once Eq. 60-61's sign and Eq. 68's order are corrected. */
static void test_paper_equations(void **state)
{
  pfam_canopy c = pfamt_canopy(3.0, 1.0, 0.15, 2.5, 0.611);
  pfam_terms t;
  const double rho = 1.225, o[3] = {0.3, 0.0, -1.0};
  const double v[3] = {9.0, 1.2, 2.5}, w[3] = {0.3, -0.2, 0.5};
  const double mR = 12.0, r[3] = {0.05, 0.0, 0.4};
  const pfam_mat3 Jcg = {{{12.0, 0.0, 0.3}, {0.0, 11.0, 0.0}, {0.3, 0.0, 3.0}}};
  pfam_mat6 Aa, AR;
  m3 M = {{0}}, D, DT, J, JR;
  double a_ro[3], a_pr[3], Dw[3], q[3], MDTv[3], DTMv[3], MDw[3], x1[3], x2[3], x3[3], Mv[3];
  double f[3], g[3], fw[3], gw[3], printed[3], diff = 0.0;
  int i, j;
  (void)state;
  assert_status(pfam_arched_terms(&c, &t, NULL), PFAM_OK);
  assert_status(pfam_matrix(&t, rho, o, &Aa, NULL), PFAM_OK);
  for (i = 0; i < 3; ++i)
    M[i][i] = rho * t.m[i];
  a_ro[0] = -o[0];
  a_ro[1] = -o[1];
  a_ro[2] = -t.a_rc - o[2];
  a_pr[0] = a_pr[1] = 0.0;
  a_pr[2] = -(t.a_pc - t.a_rc);
  /* D = a_ro^x + a_pr^x S2 (text after Eq. 61) */
  {
    const m3 X = {{0, -a_ro[2], a_ro[1]}, {a_ro[2], 0, -a_ro[0]}, {-a_ro[1], a_ro[0], 0}};
    for (i = 0; i < 3; ++i)
      for (j = 0; j < 3; ++j)
        D[i][j] = X[i][j];
    D[0][1] += -a_pr[2]; /* (a_pr^x S2)[0][1] */
  }
  for (i = 0; i < 3; ++i)
    for (j = 0; j < 3; ++j) {
      DT[i][j] = D[j][i];
      J[i][j] = Aa.m[3 + i][3 + j]; /* J_oa, Eq. 25 */
    }

  /* Eq. 61 corrected: f = -w x M (v - D w) */
  mv3(D, w, Dw);
  for (i = 0; i < 3; ++i)
    q[i] = v[i] - Dw[i];
  mv3(M, q, x1);
  cross3(w, x1, fw);
  /* Eq. 68 corrected: g = v x M D w + w x D^T M v - w x J w */
  mv3(M, Dw, MDw);
  cross3(v, MDw, x1);
  mv3(M, v, Mv);
  mv3(DT, Mv, DTMv);
  cross3(w, DTMv, x2);
  mv3(J, w, q);
  cross3(w, q, x3);
  assert_status(pfam_nonlinear(&Aa, v, w, PFAM_OMIT_MUNK, f, g, NULL), PFAM_OK);
  for (i = 0; i < 3; ++i) {
    gw[i] = x1[i] + x2[i] - x3[i];
    assert_rel_floor(f[i], -fw[i], TOL_256EPS, 1.0);
    assert_rel_floor(g[i], gw[i], TOL_256EPS, 1.0);
  }
  /* Eq. 66 (Munk kept): g = -v x M (v - D w) + w x D^T M v - w x J w */
  assert_status(pfam_nonlinear(&Aa, v, w, 0u, f, g, NULL), PFAM_OK);
  {
    double Mq[3], vMq[3];
    for (i = 0; i < 3; ++i)
      q[i] = v[i] - Dw[i];
    mv3(M, q, Mq);
    cross3(v, Mq, vMq);
    for (i = 0; i < 3; ++i)
      assert_rel_floor(g[i], -vMq[i] + x2[i] - x3[i], TOL_256EPS, 1.0);
  }
  /* The printed Eq. 68 has w x M D^T v; it differs since m11 != m22. */
  {
    m3 MDT;
    int k;
    for (i = 0; i < 3; ++i)
      for (j = 0; j < 3; ++j) {
        MDT[i][j] = 0.0;
        for (k = 0; k < 3; ++k)
          MDT[i][j] += M[i][k] * DT[k][j];
      }
    mv3(MDT, v, MDTv);
    cross3(w, MDTv, printed);
    for (i = 0; i < 3; ++i)
      diff = fmax(diff, fabs(printed[i] - x2[i]));
    assert_true(diff > 1e-2 * (fabs(x2[0]) + fabs(x2[1]) + fabs(x2[2])));
  }

  /* Real mass: Eq. 60 corrected, f = -w x m (v - r^x w); Eq. 67,
   * g = m r^x v^x w - w^x J_oR w. */
  assert_status(pfam_rigid_matrix(mR, r, &Jcg, &AR, NULL), PFAM_OK);
  assert_status(pfam_nonlinear(&AR, v, w, 0u, f, g, NULL), PFAM_OK);
  {
    double rw[3], vw[3], rvw[3];
    cross3(r, w, rw);
    for (i = 0; i < 3; ++i)
      q[i] = mR * (v[i] - rw[i]);
    cross3(w, q, fw);
    cross3(v, w, vw);
    cross3(r, vw, rvw);
    for (i = 0; i < 3; ++i)
      for (j = 0; j < 3; ++j)
        JR[i][j] = AR.m[3 + i][3 + j];
    mv3(JR, w, q);
    cross3(w, q, x3);
    for (i = 0; i < 3; ++i) {
      assert_rel_floor(f[i], -fw[i], TOL_256EPS, 1.0);
      assert_rel_floor(g[i], mR * rvw[i] - x3[i], TOL_256EPS, 10.0);
    }
  }
}

/* The Munk flag changes g by exactly v x (A11 v), and nothing else. */
static void test_munk_flag(void **state)
{
  sys s;
  const double v[3] = {9.0, 1.2, 2.5}, w[3] = {0.3, -0.2, 0.5}, z[3] = {0, 0, 0};
  const double wind[3] = {1.0, 2.0, -0.5};
  double f0[3], g0[3], f1[3], g1[3], Av[3], vAv[3], u[3], dv0[3], dw0[3], dv1[3], dw1[3];
  pfam_mat6 A;
  int i;
  (void)state;
  make_sys(&s);
  assert_status(pfam_nonlinear(&s.A_a, v, w, 0u, f0, g0, NULL), PFAM_OK);
  assert_status(pfam_nonlinear(&s.A_a, v, w, PFAM_OMIT_MUNK, f1, g1, NULL), PFAM_OK);
  for (i = 0; i < 3; ++i)
    Av[i] = s.A_a.m[i][0] * v[0] + s.A_a.m[i][1] * v[1] + s.A_a.m[i][2] * v[2];
  cross3(v, Av, vAv);
  for (i = 0; i < 3; ++i) {
    assert_true(f1[i] == f0[i]);
    assert_rel_floor(g1[i] - g0[i], vAv[i], TOL_256EPS, 10.0);
  }
  assert_true(fabs(vAv[0]) + fabs(vAv[1]) + fabs(vAv[2]) > 1.0); /* not vacuous */

  /* in the accelerations: (A_R + A_a)(x'_omit - x'_keep) = [0; u x (A11a u)] */
  assert_status(pfam_accelerations(&s.A_R, &s.A_a, v, w, wind, z, z, 0u, dv0, dw0, NULL), PFAM_OK);
  assert_status(
      pfam_accelerations(&s.A_R, &s.A_a, v, w, wind, z, z, PFAM_OMIT_MUNK, dv1, dw1, NULL),
      PFAM_OK);
  add6(&s.A_R, &s.A_a, &A);
  for (i = 0; i < 3; ++i) {
    u[i] = v[i] - wind[i];
    dv1[i] -= dv0[i];
    dw1[i] -= dw0[i];
  }
  for (i = 0; i < 3; ++i)
    Av[i] = s.A_a.m[i][0] * u[0] + s.A_a.m[i][1] * u[1] + s.A_a.m[i][2] * u[2];
  cross3(u, Av, vAv);
  for (i = 0; i < 6; ++i) {
    const double lhs = A.m[i][0] * dv1[0] + A.m[i][1] * dv1[1] + A.m[i][2] * dv1[2] +
                       A.m[i][3] * dw1[0] + A.m[i][4] * dw1[1] + A.m[i][5] * dw1[2];
    assert_abs(lhs, i < 3 ? 0.0 : vAv[i - 3], 1e-11);
  }
}

/* Eq. 26 against the plain product; p may alias v. */
static void test_momentum(void **state)
{
  sys s;
  double v[3] = {9.0, 1.2, 2.5}, w[3] = {0.3, -0.2, 0.5}, p[3], h[3];
  int i;
  (void)state;
  make_sys(&s);
  assert_status(pfam_momentum(&s.A_a, v, w, p, h, NULL), PFAM_OK);
  for (i = 0; i < 3; ++i) {
    double pi = 0.0, hi = 0.0;
    int j;
    for (j = 0; j < 3; ++j) {
      pi += s.A_a.m[i][j] * v[j] + s.A_a.m[i][3 + j] * w[j];
      hi += s.A_a.m[3 + i][j] * v[j] + s.A_a.m[3 + i][3 + j] * w[j];
    }
    assert_rel(p[i] + 1.0, pi + 1.0, TOL_16EPS);
    assert_rel(h[i] + 1.0, hi + 1.0, TOL_16EPS);
  }
  assert_status(pfam_momentum(&s.A_a, v, w, v, w, NULL), PFAM_OK);
  assert_memory_equal(v, p, sizeof p);
  assert_memory_equal(w, h, sizeof h);
}

static void test_bad_input(void **state)
{
  sys s;
  const double v[3] = {9.0, 1.2, 2.5}, w[3] = {0.3, -0.2, 0.5}, z[3] = {0, 0, 0};
  const double nonfinite[3] = {PFAMT_NAN, PFAMT_INF, -PFAMT_INF};
  double a[3], b[3];
  int i, k;
  (void)state;
  make_sys(&s);
  pfamt_fill(a, sizeof a);
  pfamt_fill(b, sizeof b);

  /* NULLs */
  assert_status(pfam_momentum(NULL, v, w, a, b, NULL), PFAM_EINVAL);
  assert_status(pfam_momentum(&s.A_a, NULL, w, a, b, NULL), PFAM_EINVAL);
  assert_status(pfam_momentum(&s.A_a, v, NULL, a, b, NULL), PFAM_EINVAL);
  assert_status(pfam_momentum(&s.A_a, v, w, NULL, b, NULL), PFAM_EINVAL);
  assert_status(pfam_momentum(&s.A_a, v, w, a, NULL, NULL), PFAM_EINVAL);
  assert_status(pfam_nonlinear(NULL, v, w, 0u, a, b, NULL), PFAM_EINVAL);
  assert_status(pfam_nonlinear(&s.A_a, NULL, w, 0u, a, b, NULL), PFAM_EINVAL);
  assert_status(pfam_nonlinear(&s.A_a, v, NULL, 0u, a, b, NULL), PFAM_EINVAL);
  assert_status(pfam_nonlinear(&s.A_a, v, w, 0u, NULL, b, NULL), PFAM_EINVAL);
  assert_status(pfam_nonlinear(&s.A_a, v, w, 0u, a, NULL, NULL), PFAM_EINVAL);
  assert_status(pfam_nonlinear(&s.A_a, v, w, 2u, a, b, NULL), PFAM_EINVAL);
  assert_status(pfam_nonlinear(&s.A_a, v, w, 0x80000000u, a, b, NULL), PFAM_EINVAL);
  {
    const pfam_mat6 *R = &s.A_R, *P = &s.A_a;
    assert_status(pfam_accelerations(NULL, P, v, w, z, z, z, 0u, a, b, NULL), PFAM_EINVAL);
    assert_status(pfam_accelerations(R, NULL, v, w, z, z, z, 0u, a, b, NULL), PFAM_EINVAL);
    assert_status(pfam_accelerations(R, P, NULL, w, z, z, z, 0u, a, b, NULL), PFAM_EINVAL);
    assert_status(pfam_accelerations(R, P, v, NULL, z, z, z, 0u, a, b, NULL), PFAM_EINVAL);
    assert_status(pfam_accelerations(R, P, v, w, NULL, z, z, 0u, a, b, NULL), PFAM_EINVAL);
    assert_status(pfam_accelerations(R, P, v, w, z, NULL, z, 0u, a, b, NULL), PFAM_EINVAL);
    assert_status(pfam_accelerations(R, P, v, w, z, z, NULL, 0u, a, b, NULL), PFAM_EINVAL);
    assert_status(pfam_accelerations(R, P, v, w, z, z, z, 0u, NULL, b, NULL), PFAM_EINVAL);
    assert_status(pfam_accelerations(R, P, v, w, z, z, z, 0u, a, NULL, NULL), PFAM_EINVAL);
    assert_status(pfam_accelerations(R, P, v, w, z, z, z, 4u, a, b, NULL), PFAM_EINVAL);
  }

  /* non-finite: every matrix entry, every vector component */
  for (k = 0; k < 3; ++k) {
    for (i = 0; i < 36; ++i) {
      pfam_mat6 B = s.A_a;
      B.m[i / 6][i % 6] = nonfinite[k];
      assert_status(pfam_momentum(&B, v, w, a, b, NULL), PFAM_ENONFINITE);
      assert_status(pfam_nonlinear(&B, v, w, 0u, a, b, NULL), PFAM_ENONFINITE);
      assert_status(pfam_accelerations(&s.A_R, &B, v, w, z, z, z, 0u, a, b, NULL), PFAM_ENONFINITE);
      assert_status(pfam_accelerations(&B, &s.A_a, v, w, z, z, z, 0u, a, b, NULL), PFAM_ENONFINITE);
    }
    for (i = 0; i < 15; ++i) {
      double vec[5][3] = {{9, 1, 2}, {0.3, -0.2, 0.5}, {0, 0, 0}, {0, 0, 100}, {0, 0, 0}};
      vec[i / 3][i % 3] = nonfinite[k];
      assert_status(pfam_accelerations(&s.A_R, &s.A_a, vec[0], vec[1], vec[2], vec[3], vec[4], 0u,
                                       a, b, NULL),
                    PFAM_ENONFINITE);
      if (i < 6) {
        assert_status(pfam_momentum(&s.A_a, vec[0], vec[1], a, b, NULL), PFAM_ENONFINITE);
        assert_status(pfam_nonlinear(&s.A_a, vec[0], vec[1], 0u, a, b, NULL), PFAM_ENONFINITE);
      }
    }
  }

  /* not symmetric, not positive definite, singular */
  {
    pfam_mat6 B = s.A_R, Z, N;
    int j;
    B.m[0][4] += 1e-6;
    assert_status(pfam_accelerations(&B, &s.A_a, v, w, z, z, z, 0u, a, b, NULL), PFAM_ENOTSPD);
    assert_status(pfam_accelerations(&s.A_R, &B, v, w, z, z, z, 0u, a, b, NULL), PFAM_ENOTSPD);
    memset(&Z, 0, sizeof Z);
    {
      double ok1[3], ok2[3]; /* the apparent mass alone is positive definite */
      assert_status(pfam_accelerations(&Z, &s.A_a, v, w, z, z, z, 0u, ok1, ok2, NULL), PFAM_OK);
    }
    for (i = 0; i < 6; ++i)
      for (j = 0; j < 6; ++j)
        N.m[i][j] = -s.A_R.m[i][j];
    assert_status(pfam_accelerations(&s.A_R, &N, v, w, z, z, z, 0u, a, b, NULL), PFAM_ENOTSPD);
    N = s.A_R;
    N.m[5][5] = -N.m[5][5];
    assert_status(pfam_accelerations(&N, &Z, v, w, z, z, z, 0u, a, b, NULL), PFAM_ENOTSPD);
    /* the apparent mass alone with I = 0 is only semi-definite: singular */
    {
      pfam_terms t = {{0.05, 0.2, 1.8}, {0.0, 0.07, 0.04}, 2.3, 0.2};
      const double o[3] = {0, 0, 0};
      assert_status(pfam_matrix(&t, 1.0, o, &N, NULL), PFAM_OK);
      N.m[3][3] = N.m[1][3] * N.m[1][3] / N.m[1][1]; /* roll row dependent on sway */
      assert_status(pfam_accelerations(&Z, &N, v, w, z, z, z, 0u, a, b, NULL), PFAM_ENOTSPD);
    }
  }
  /* finite inputs, overflowing result */
  {
    const double huge[3] = {1e200, 1e200, 1e200}, max[3] = {1e308, 1e308, 1e308};
    assert_status(pfam_momentum(&s.A_a, max, max, a, b, NULL), PFAM_EDOM);
    assert_status(pfam_nonlinear(&s.A_a, huge, huge, 0u, a, b, NULL), PFAM_EDOM);
    assert_status(pfam_nonlinear(&s.A_a, huge, z, 0u, a, b, NULL), PFAM_EDOM); /* g alone */
    assert_status(pfam_accelerations(&s.A_R, &s.A_a, huge, huge, z, z, z, 0u, a, b, NULL),
                  PFAM_EDOM);
  }
  assert_untouched(&a);
  assert_untouched(&b);
}

/* 6x6 Gaussian elimination with partial pivoting: an independent solve. */
static void gauss6(double M[6][7], double x[6])
{
  int i, j, k;
  for (k = 0; k < 6; ++k) {
    int p = k;
    for (i = k + 1; i < 6; ++i)
      if (fabs(M[i][k]) > fabs(M[p][k]))
        p = i;
    for (j = 0; j < 7; ++j) {
      const double t = M[k][j];
      M[k][j] = M[p][j];
      M[p][j] = t;
    }
    for (i = k + 1; i < 6; ++i) {
      const double f = M[i][k] / M[k][k];
      for (j = k; j < 7; ++j)
        M[i][j] -= f * M[k][j];
    }
  }
  for (i = 5; i >= 0; --i) {
    double t = M[i][6];
    for (j = i + 1; j < 6; ++j)
      t -= M[i][j] * x[j];
    x[i] = t / M[i][i];
  }
}

/*
 * Matrices asymmetric within PFAM_SYMMETRY_RTOL (0.9e-12 of the largest
 * diagonal entry, in several entries of each): the inertia on the left of
 * Eq. 69 is the symmetric part of the sum, (A + A^T)/2, and the momenta on
 * the right are A [v; w] with A as given (dynamics.h). Reference: that
 * system built here from pfam_nonlinear and solved by Gaussian elimination.
 * Tolerance 1e-14 relative to the largest component; a solver that used one
 * triangle only would be off by about 1e-13.
 */
static void test_near_symmetric_pair(void **state)
{
  sys s;
  const double v[3] = {9.0, 1.2, 2.5}, w[3] = {0.3, -0.2, 0.5}, wind[3] = {-2.0, 3.0, 0.5};
  const double f[3] = {5.0, -3.0, 110.0}, g[3] = {1.5, -8.0, 0.7};
  pfam_mat6 R, A;
  double M[6][7], x[6], dv[3], dw[3], u[3], fr[3], gr[3], fa[3], ga[3], c[3], big = 0.0;
  double tr = 0.0, ta = 0.0;
  int i, j, fl;
  (void)state;
  make_sys(&s);
  R = s.A_R;
  A = s.A_a;
  for (i = 0; i < 6; ++i) {
    tr = fmax(tr, R.m[i][i]);
    ta = fmax(ta, A.m[i][i]);
  }
  R.m[0][4] += 0.9e-12 * tr;
  R.m[5][1] -= 0.9e-12 * tr;
  R.m[2][3] += 0.7e-12 * tr;
  A.m[1][3] += 0.9e-12 * ta;
  A.m[4][0] -= 0.9e-12 * ta;
  A.m[0][1] += 0.8e-12 * ta;
  A.m[2][0] -= 0.8e-12 * ta;
  for (fl = 0; fl < 2; ++fl) {
    const unsigned flags = fl ? PFAM_OMIT_MUNK : 0u;
    for (i = 0; i < 3; ++i)
      u[i] = v[i] - wind[i];
    assert_status(pfam_nonlinear(&R, v, w, 0u, fr, gr, NULL), PFAM_OK);
    assert_status(pfam_nonlinear(&A, u, w, flags, fa, ga, NULL), PFAM_OK);
    cross3(w, wind, c);
    for (i = 0; i < 6; ++i) {
      for (j = 0; j < 6; ++j)
        M[i][j] = 0.5 * (R.m[i][j] + R.m[j][i]) + 0.5 * (A.m[i][j] + A.m[j][i]);
      M[i][6] = (i < 3 ? f[i] + fr[i] + fa[i] : g[i - 3] + gr[i - 3] + ga[i - 3]) -
                (A.m[i][0] * c[0] + A.m[i][1] * c[1] + A.m[i][2] * c[2]);
    }
    gauss6(M, x);
    assert_status(pfam_accelerations(&R, &A, v, w, wind, f, g, flags, dv, dw, NULL), PFAM_OK);
    for (i = 0; i < 6; ++i)
      big = fmax(big, fabs(x[i]));
    for (i = 0; i < 3; ++i) {
      assert_abs(dv[i], x[i], 1e-14 * big);
      assert_abs(dw[i], x[3 + i], 1e-14 * big);
    }
  }
}

/* Pivots of the factorization: one must exceed 16 eps S_jj (src/core/cholesky.h).
 * With S = identity but for the block [[1, l], [l, l^2 + k ulp]], l = 1 +
 * 105/256 (an exact square), the second pivot is exactly k ulp: k = 32 is
 * 16.09 eps S_11 (accepted), k = 30 is 15.09 eps (refused). */
static void test_pivot_threshold(void **state)
{
  const double l = 1.0 + 105.0 / 256.0, z[3] = {0, 0, 0}, f[3] = {1.0, 2.0, 3.0};
  pfam_mat6 S, Z;
  double dv[3], dw[3];
  int i;
  (void)state;
  memset(&S, 0, sizeof S);
  memset(&Z, 0, sizeof Z);
  for (i = 0; i < 6; ++i)
    S.m[i][i] = 1.0;
  S.m[0][1] = S.m[1][0] = l;
  S.m[1][1] = l * l + 32.0 * DBL_EPSILON;
  assert_status(pfam_accelerations(&S, &Z, z, z, z, f, z, 0u, dv, dw, NULL), PFAM_OK);
  /* and the solution is right: dv0 + l dv1 = 1, l dv0 + S11 dv1 = 2 */
  assert_rel(dv[1], (2.0 - l) / (32.0 * DBL_EPSILON), 1e-3);
  S.m[1][1] = l * l + 30.0 * DBL_EPSILON;
  assert_status(pfam_accelerations(&S, &Z, z, z, z, f, z, 0u, dv, dw, NULL), PFAM_ENOTSPD);
  assert_status(pfam_accelerations(&Z, &S, z, z, z, f, z, 0u, dv, dw, NULL), PFAM_ENOTSPD);
}

/* The Munk flag on a general (non-symmetric) matrix still changes g by
 * exactly v x (A11 v): the omitted part is A11 v, not A21^T v or A12^T. */
static void test_munk_flag_general(void **state)
{
  pfam_mat6 A;
  const double v[3] = {9.0, 1.2, 2.5}, w[3] = {0.3, -0.2, 0.5};
  double f0[3], g0[3], f1[3], g1[3], Av[3], vAv[3];
  unsigned seed = 777u;
  int i, j;
  (void)state;
  for (i = 0; i < 6; ++i)
    for (j = 0; j < 6; ++j) {
      seed = seed * 1103515245u + 12345u;
      A.m[i][j] = (double)(seed >> 8) / 16777216.0 - 0.5;
    }
  assert_status(pfam_nonlinear(&A, v, w, 0u, f0, g0, NULL), PFAM_OK);
  assert_status(pfam_nonlinear(&A, v, w, PFAM_OMIT_MUNK, f1, g1, NULL), PFAM_OK);
  for (i = 0; i < 3; ++i)
    Av[i] = A.m[i][0] * v[0] + A.m[i][1] * v[1] + A.m[i][2] * v[2];
  cross3(v, Av, vAv);
  for (i = 0; i < 3; ++i) {
    assert_true(f1[i] == f0[i]);
    assert_rel_floor(g1[i] - g0[i], vAv[i], TOL_256EPS, 10.0);
  }
}

/* An overflow in the last component of g alone is refused too. */
static void test_overflow_each_component(void **state)
{
  pfam_mat6 A;
  const double z[3] = {0, 0, 0}, w[3] = {10.0, 0.0, 0.0};
  double f[3], g[3];
  int i;
  (void)state;
  memset(&A, 0, sizeof A);
  for (i = 0; i < 6; ++i)
    A.m[i][i] = 1.0;
  A.m[4][3] = 1e307; /* h_y = 1e308, finite; g_z = -(w x h)_z = -w_x h_y = -1e309 */
  pfamt_fill(f, sizeof f);
  pfamt_fill(g, sizeof g);
  assert_status(pfam_nonlinear(&A, z, w, 0u, f, g, NULL), PFAM_EDOM);
  assert_untouched(&f);
  assert_untouched(&g);
  A.m[4][3] = 1e306; /* g_z = -1e308: in range */
  assert_status(pfam_nonlinear(&A, z, w, 0u, f, g, NULL), PFAM_OK);
  assert_rel(g[2], -1e308, TOL_2EPS);
}

/* Reads and writes stay within the arrays: every input vector followed by
 * a NaN and every matrix by a row of NaNs, every output inside a guard of
 * sentinel bytes. */
static void test_bounds(void **state)
{
  sys s;
  struct {
    pfam_mat6 A;
    double after[8];
  } R, P;
  struct {
    double x[3], after;
  } v = {{9.0, 1.2, 2.5}, 0.0}, w = {{0.3, -0.2, 0.5}, 0.0}, z = {{0, 0, 0}, 0.0};
  struct {
    unsigned char before[32];
    double x[3];
    unsigned char between[32];
    double y[3];
    unsigned char after[32];
  } out;
  int i;
  (void)state;
  make_sys(&s);
  R.A = s.A_R;
  P.A = s.A_a;
  for (i = 0; i < 8; ++i)
    R.after[i] = P.after[i] = PFAMT_NAN;
  v.after = w.after = z.after = PFAMT_NAN;
#define GUARDS_OK()                                                                                \
  assert_true(pfamt_is_sentinel(out.before, sizeof out.before) &&                                  \
              pfamt_is_sentinel(out.between, sizeof out.between) &&                                \
              pfamt_is_sentinel(out.after, sizeof out.after))
  pfamt_fill(&out, sizeof out);
  assert_status(pfam_momentum(&P.A, v.x, w.x, out.x, out.y, NULL), PFAM_OK);
  GUARDS_OK();
  assert_status(pfam_nonlinear(&P.A, v.x, w.x, 0u, out.x, out.y, NULL), PFAM_OK);
  GUARDS_OK();
  assert_status(pfam_nonlinear(&P.A, v.x, w.x, PFAM_OMIT_MUNK, out.x, out.y, NULL), PFAM_OK);
  GUARDS_OK();
  assert_status(pfam_accelerations(&R.A, &P.A, v.x, w.x, z.x, z.x, z.x, 0u, out.x, out.y, NULL),
                PFAM_OK);
  GUARDS_OK();
#undef GUARDS_OK
}

/* Precedence (status.h): an overflowing right-hand side is PFAM_EDOM even
 * when the matrices are also not symmetric or their sum not positive
 * definite; a non-finite input beats both; a bad flag beats everything. */
static void test_precedence(void **state)
{
  sys s;
  const double huge[3] = {1e200, 1e200, 1e200}, z[3] = {0, 0, 0};
  const double nan3[3] = {0.0, PFAMT_NAN, 0.0};
  pfam_mat6 asym, neg;
  double a[3], b[3];
  int i, j;
  (void)state;
  make_sys(&s);
  asym = s.A_R;
  asym.m[0][4] += 1e-3;
  for (i = 0; i < 6; ++i)
    for (j = 0; j < 6; ++j)
      neg.m[i][j] = -s.A_R.m[i][j];
  pfamt_fill(a, sizeof a);
  pfamt_fill(b, sizeof b);
  /* overflow and asymmetry; overflow and an indefinite sum */
  assert_status(pfam_accelerations(&asym, &s.A_a, huge, huge, z, z, z, 0u, a, b, NULL), PFAM_EDOM);
  assert_status(pfam_accelerations(&s.A_R, &asym, huge, huge, z, z, z, 0u, a, b, NULL), PFAM_EDOM);
  assert_status(pfam_accelerations(&s.A_R, &neg, huge, huge, z, z, z, 0u, a, b, NULL), PFAM_EDOM);
  /* the diagonal of the sum overflows, and the pair is not symmetric */
  {
    pfam_mat6 R1 = s.A_R, R2 = s.A_R;
    R1.m[5][5] = 1.7e308;
    R2.m[5][5] = 1.7e308;
    R2.m[0][4] += 1e300; /* asymmetric beyond 1e-12 of the largest diagonal entry */
    assert_status(pfam_accelerations(&R1, &R2, z, z, z, z, z, 0u, a, b, NULL), PFAM_EDOM);
  }
  /* only the last component of the right-hand side overflows, the pair is
   * not symmetric: g_z = -(w x h)_z = -w_x h_y with h_y = 1e308, w_x = 10 */
  {
    pfam_mat6 I6, B;
    const double w10[3] = {10.0, 0.0, 0.0};
    memset(&I6, 0, sizeof I6);
    for (i = 0; i < 6; ++i)
      I6.m[i][i] = 1.0;
    B = I6;
    B.m[4][3] = 1e307;
    assert_status(pfam_accelerations(&I6, &B, z, w10, z, z, z, 0u, a, b, NULL), PFAM_EDOM);
    B.m[4][3] = 1e306; /* g_z = -1e308, in range: only the asymmetry is left */
    assert_status(pfam_accelerations(&I6, &B, z, w10, z, z, z, 0u, a, b, NULL), PFAM_ENOTSPD);
  }
  /* non-finite beats overflow and asymmetry */
  assert_status(pfam_accelerations(&asym, &s.A_a, huge, nan3, z, z, z, 0u, a, b, NULL),
                PFAM_ENONFINITE);
  assert_status(pfam_accelerations(&s.A_R, &neg, huge, huge, z, nan3, z, 0u, a, b, NULL),
                PFAM_ENONFINITE);
  /* a bad flag beats a non-finite input */
  assert_status(pfam_accelerations(&asym, &s.A_a, nan3, nan3, z, z, z, 2u, a, b, NULL),
                PFAM_EINVAL);
  assert_status(pfam_nonlinear(&s.A_a, nan3, huge, 4u, a, b, NULL), PFAM_EINVAL);
  assert_status(pfam_nonlinear(&s.A_a, nan3, huge, 0u, a, b, NULL), PFAM_ENONFINITE);
  assert_status(pfam_momentum(&s.A_a, huge, nan3, a, b, NULL), PFAM_ENONFINITE);
  assert_untouched(&a);
  assert_untouched(&b);
  /* each alone, for contrast */
  assert_status(pfam_accelerations(&asym, &s.A_a, z, z, z, z, z, 0u, a, b, NULL), PFAM_ENOTSPD);
  assert_status(pfam_accelerations(&s.A_R, &neg, z, z, z, z, z, 0u, a, b, NULL), PFAM_ENOTSPD);
  assert_untouched(&a);
}

/* The words of each refusal (diag.h), as the front ends print them */
static void test_messages(void **state)
{
  pfam_mat6 A, B;
  pfam_diag d = {0};
  const double v[3] = {7.8, 0.0, 4.1}, w[3] = {0.2, 0.0, 0.0}, z[3] = {0.0, 0.0, 0.0};
  double x[3], y[3];
  int i;
  (void)state;
  memset(&A, 0, sizeof A);
  for (i = 0; i < 6; ++i)
    A.m[i][i] = 1.0 + i;
  B = A;
  assert_status(pfam_nonlinear(&A, v, w, 2U, x, y, &d), PFAM_EINVAL);
  assert_diag(&d, PFAM_EINVAL, "flags", "flags = 2 has bits other than PFAM_OMIT_MUNK (1)");
  B.m[2][4] = PFAMT_INF;
  assert_status(pfam_momentum(&B, v, w, x, y, &d), PFAM_ENONFINITE);
  assert_diag(&d, PFAM_ENONFINITE, "A_o", "A_o[2][4] = inf");
  B = A;
  B.m[0][5] = 0.5;
  assert_status(pfam_accelerations(&A, &B, v, w, z, z, z, 0U, x, y, &d), PFAM_ENOTSPD);
  assert_diag(&d, PFAM_ENOTSPD, "A_app",
              "A_app is not symmetric: A_app[0][5] = 0.5 but A_app[5][0] = 0");
  B = A;
  B.m[3][3] = -10.0;
  assert_status(pfam_accelerations(&A, &B, v, w, z, z, z, 0U, x, y, &d), PFAM_ENOTSPD);
  assert_diag(&d, PFAM_ENOTSPD, "", "A_real + A_app is not positive definite");
  /* a non-finite input names itself, before the failure it causes */
  assert_status(
      pfam_accelerations(&A, &B, v, w, (double[3]){0.0, PFAMT_NAN, 0.0}, z, z, 0U, x, y, &d),
      PFAM_ENONFINITE);
  assert_diag(&d, PFAM_ENONFINITE, "wind", "wind[1] = nan");
  assert_status(pfam_accelerations(&A, &A, v, w, z, z, z, 0U, x, NULL, &d), PFAM_EINVAL);
  assert_diag(&d, PFAM_EINVAL, "dw", "a NULL pointer");
}

int main(void)
{
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_messages),
      cmocka_unit_test(test_kirchhoff_invariants),
      cmocka_unit_test(test_printed_sign_drifts),
      cmocka_unit_test(test_reference_point_independence),
      cmocka_unit_test(test_moving_with_the_air),
      cmocka_unit_test(test_galilean_invariance),
      cmocka_unit_test(test_paper_equations),
      cmocka_unit_test(test_munk_flag),
      cmocka_unit_test(test_momentum),
      cmocka_unit_test(test_bad_input),
      cmocka_unit_test(test_precedence),
      cmocka_unit_test(test_near_symmetric_pair),
      cmocka_unit_test(test_pivot_threshold),
      cmocka_unit_test(test_munk_flag_general),
      cmocka_unit_test(test_overflow_each_component),
      cmocka_unit_test(test_bounds),
  };
  return cmocka_run_group_tests_name("dynamics", tests, NULL, NULL);
}
