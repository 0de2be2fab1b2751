/*
 * test_ellipsoid.c: pfam_ellipsoid_matrix (Lamb, Hydrodynamics, sec. 373, NULL)
 * and pfam_carlson_rd.
 */
#include <math.h>

#include "pfam_test.h"

#include "internal.h" /* pfami_carlson_rd */

static const double PI = 3.14159265358979323846;

static pfam_mat6 ell(double a, double b, double c, double rho)
{
  const double s[3] = {a, b, c};
  pfam_mat6 A;
  assert_status(pfam_ellipsoid_matrix(s, rho, &A, NULL), PFAM_OK);
  return A;
}

/* Carlson's R_D: special values and published ones (Carlson 1995, sec. 3). */
static void test_carlson_rd(void **state)
{
  double r;
  (void)state;
  assert_status(pfami_carlson_rd(2.0, 2.0, 2.0, &r), PFAM_OK);
  assert_rel(r, pow(2.0, -1.5), TOL_16EPS); /* R_D(x,x,x) = x^-3/2 */
  assert_status(pfami_carlson_rd(0.0, 3.0, 3.0, &r), PFAM_OK);
  assert_rel(r, 3.0 * PI / (4.0 * pow(3.0, 1.5)), TOL_16EPS); /* R_D(0,y,y) = 3 pi/(4 y^3/2) */
  assert_status(pfami_carlson_rd(0.0, 2.0, 1.0, &r), PFAM_OK);
  assert_rel(r, 1.7972103521034, 1e-13);
  assert_status(pfami_carlson_rd(2.0, 3.0, 4.0, &r), PFAM_OK);
  assert_rel(r, 0.16510527294261, 1e-13);
  /* homogeneity of degree -3/2 */
  {
    double r1, r2;
    assert_status(pfami_carlson_rd(0.3, 7.0, 2.0, &r1), PFAM_OK);
    assert_status(pfami_carlson_rd(0.3e6, 7.0e6, 2.0e6, &r2), PFAM_OK);
    assert_rel(r2, r1 * 1e-9, TOL_16EPS);
  }
  /* the coefficients of any ellipsoid sum to 2 */
  {
    const double a = 1.7, b = 0.4, c = 0.031;
    double ra, rb, rc;
    assert_status(pfami_carlson_rd(b * b, c * c, a * a, &ra), PFAM_OK);
    assert_status(pfami_carlson_rd(c * c, a * a, b * b, &rb), PFAM_OK);
    assert_status(pfami_carlson_rd(a * a, b * b, c * c, &rc), PFAM_OK);
    assert_rel(2.0 / 3.0 * a * b * c * (ra + rb + rc), 2.0, TOL_16EPS);
  }
  r = 7.0;
  assert_status(pfami_carlson_rd(0.0, 0.0, 1.0, &r), PFAM_EDOM);
  assert_status(pfami_carlson_rd(-1.0, 1.0, 1.0, &r), PFAM_EDOM);
  assert_status(pfami_carlson_rd(1.0, -1.0, 1.0, &r), PFAM_EDOM);
  assert_status(pfami_carlson_rd(1.0, 1.0, -1.0, &r), PFAM_EDOM);
  assert_status(pfami_carlson_rd(1.0, 1.0, PFAMT_NAN, &r), PFAM_ENONFINITE);
  assert_status(pfami_carlson_rd(1e-300, 1e-300, 1e-300, &r), PFAM_EDOM); /* 1e450 overflows */
  assert_status(pfami_carlson_rd(1.0, 1.0, 0.0, &r), PFAM_EDOM);
  assert_status(pfami_carlson_rd(PFAMT_NAN, 1.0, 1.0, &r), PFAM_ENONFINITE);
  assert_status(pfami_carlson_rd(1.0, PFAMT_INF, 1.0, &r), PFAM_ENONFINITE);
  assert_status(pfami_carlson_rd(1.0, 1.0, 1.0, NULL), PFAM_EINVAL);
  /* Near the centre of the Taylor series (relative spread below 0.0015 at
   * once, or after one or two duplication steps) and far from it, against
   * R_D to 50 digits (mpmath's elliprd). The series' third- and fourth-order
   * terms are 1e-12 to 1e-13 of the value there. Tolerance 16 eps. */
  {
    static const double ref[][4] = {
        {1.0, 1.001, 1.002, 0.99790401030883837},  {1.0028, 1.0, 0.9995, 0.99961100921707282},
        {0.9987, 1.0013, 1.0, 1.0000003621431492}, {2.0, 2.0, 2.0059, 0.35261717216811985},
        {1.0, 1.0, 1.1, 0.91736795298779917},      {0.3, 7.0, 2.0, 0.34794174012215956},
        {0.0, 1.0, 1.0003, 2.3553995229807111},
    };
    size_t n;
    for (n = 0; n < sizeof ref / sizeof ref[0]; ++n) {
      assert_status(pfami_carlson_rd(ref[n][0], ref[n][1], ref[n][2], &r), PFAM_OK);
      assert_rel(r, ref[n][3], TOL_16EPS);
    }
    r = 7.0;
  }
  /* a value that underflows to 0 (found by fuzz_core) */
  assert_status(
      pfami_carlson_rd(1.566563505500489e-267, 5.4208881035996376e+303, 2.075787209226805e+301, &r),
      PFAM_EDOM);
  assert_true(r == 7.0);
}

/* The sphere: m = (2/3) pi r^3 rho, no rotational term (Lamb sec. 92). */
static void test_sphere(void **state)
{
  const pfam_mat6 A = ell(1.3, 1.3, 1.3, 1.2);
  int i, j;
  (void)state;
  for (i = 0; i < 3; ++i)
    assert_rel(A.m[i][i], 2.0 / 3.0 * PI * 1.3 * 1.3 * 1.3 * 1.2, TOL_16EPS);
  for (i = 0; i < 6; ++i)
    for (j = 0; j < 6; ++j)
      if (i != j || i >= 3)
        assert_true(A.m[i][j] == 0.0);
}

/* Prolate spheroids against Lamb's table (sec. 373): k1 = m_axial/V,
 * k2 = m_transverse/V, k' = I/(V (a^2 + b^2)/5); half a unit in the last
 * printed digit. */
static void test_prolate_spheroids(void **state)
{
  static const struct {
    double ratio, k1, k2, kp, h1, h2, hp;
  } lamb[] = {
      {2.0, 0.2100, 0.7042, 0.2394, 5e-5, 5e-5, 5e-5},
      {4.0, 0.08156, 0.8598, 0.6079, 5e-6, 5e-5, 5e-5},
      {10.0, 0.02071, 0.9602, 0.8835, 5e-6, 5e-5, 5e-5},
  };
  size_t k;
  (void)state;
  for (k = 0; k < sizeof lamb / sizeof lamb[0]; ++k) {
    const double a = lamb[k].ratio, b = 1.0, V = 4.0 / 3.0 * PI * a * b * b;
    const pfam_mat6 A = ell(a, b, b, 1.0);
    assert_abs(A.m[0][0] / V, lamb[k].k1, lamb[k].h1);
    assert_abs(A.m[1][1] / V, lamb[k].k2, lamb[k].h2);
    assert_abs(A.m[2][2] / V, lamb[k].k2, lamb[k].h2);
    assert_abs(A.m[4][4] / (V * (a * a + b * b) / 5.0), lamb[k].kp, lamb[k].hp);
    assert_true(A.m[3][3] == 0.0); /* about its own axis */
    assert_rel(A.m[4][4], A.m[5][5], TOL_16EPS);
  }
}

/* complete elliptic integrals K(e), E(e) by the arithmetic-geometric mean
 * (independent of Carlson's integrals): K = pi/(2 M), E = K (1 - sum 2^(n-1) c_n^2) */
static void agm_KE(double e, double *K, double *E)
{
  double a = 1.0, g = sqrt(1.0 - e * e), c = e, sum = 0.5 * c * c, p = 0.5;
  int n;
  for (n = 0; n < 60 && fabs(a - g) > 1e-17 * a; ++n) {
    const double an = 0.5 * (a + g);
    c = 0.5 * (a - g);
    g = sqrt(a * g);
    a = an;
    p *= 2.0;
    sum += p * c * c;
  }
  *K = PI / (2.0 * a);
  *E = *K * (1.0 - sum);
}

/* The thin elliptic disk (c -> 0) against its closed forms with K, E of
 * modulus e (docs/validation.md, "The exact ellipsoid"), and the circle:
 * 8 r^3/3, 16 r^5/45. */
static void test_thin_disk(void **state)
{
  const double a = 2.0, b = 1.0, e2 = 1.0 - b * b / (a * a), e = sqrt(e2), t = 1e-9;
  double K, E;
  pfam_mat6 A;
  (void)state;
  agm_KE(e, &K, &E);
  A = ell(a, b, t, 1.0);
  assert_rel(A.m[2][2], 4.0 / 3.0 * PI * a * b * b / E, 1e-8);
  assert_rel(A.m[3][3], 4.0 / 15.0 * PI * a * pow(b, 4) * e2 / ((1 + e2) * E - (1 - e2) * K), 1e-8);
  assert_rel(A.m[4][4],
             4.0 / 15.0 * PI * pow(a, 3) * b * b * e2 / ((2 * e2 - 1) * E + (1 - e2) * K), 1e-8);
  A = ell(1.0, 1.0, t, 1.0);
  assert_rel(A.m[2][2], 8.0 / 3.0, 1e-8);
  assert_rel(A.m[3][3], 16.0 / 45.0, 1e-8);
  assert_rel(A.m[4][4], 16.0 / 45.0, 1e-8);
}

/* No cancellation for thin bodies: the departure from the disk must fall in
 * proportion to the thickness, from t/a = 1e-4 (where the O(t^2) terms have
 * died out) down to 1e-10, far below the 1e-6 required. A formula that
 * cancels shows a floor of rounding noise instead. */
static void test_thin_precision(void **state)
{
  const double a = 2.0, b = 1.0, e2 = 0.75;
  double K, E, disk[3], prev[3] = {0, 0, 0};
  int n, k;
  (void)state;
  agm_KE(sqrt(e2), &K, &E);
  disk[0] = 4.0 / 3.0 * PI * a * b * b / E;
  disk[1] = 4.0 / 15.0 * PI * a * pow(b, 4) * e2 / ((1 + e2) * E - (1 - e2) * K);
  disk[2] = 4.0 / 15.0 * PI * pow(a, 3) * b * b * e2 / ((2 * e2 - 1) * E + (1 - e2) * K);
  for (n = 4; n <= 10; ++n) {
    const double t = a * pow(10.0, -n);
    const pfam_mat6 A = ell(a, b, t, 1.0);
    const double got[3] = {A.m[2][2], A.m[3][3], A.m[4][4]};
    for (k = 0; k < 3; ++k) {
      const double dev = (got[k] - disk[k]) / disk[k];
      if (n > 4)
        assert_rel(dev / prev[k], 0.1, 0.01);
      prev[k] = dev;
    }
  }
}

/*
 * Between the sphere and the thin disk: oblate spheroids and triaxial
 * ellipsoids. Reference: Lamb's coefficients alpha0, beta0, gamma0 as
 * integrals, by 40-digit quadrature (mpmath), put into Lamb's formulas for
 * the six terms without any of the library's rearrangements; 17 digits
 * quoted. The library agrees to 3 eps; tolerance 16 eps.
 */
static void test_oblate_and_triaxial(void **state)
{
  static const struct {
    double a, b, c, want[6];
  } ref[] = {
      {1.0,
       1.0,
       0.5,
       {0.6483952523583104, 0.6483952523583104, 2.3353772201132486, 0.17727898981607228,
        0.17727898981607228, 0.0}},
      {1.0,
       1.0,
       0.2,
       {0.11941504131050921, 0.11941504131050921, 2.5197731270494916, 0.312444118881301,
        0.312444118881301, 0.0}},
      {1.0,
       1.0,
       0.05,
       {8.0265129171142583e-3, 8.0265129171142583e-3, 2.6277812015384046, 0.34964252563051477,
        0.34964252563051477, 0.0}},
      {3.0,
       2.0,
       1.0,
       {4.6560012697568818, 9.1619709065627375, 34.218917658492723, 9.6325576313697077,
        35.599830507687977, 3.9141914749957226}},
      {1.5,
       0.5,
       0.075,
       {5.8554150882034403e-3, 0.032445620407307453, 1.3861556518968882, 0.036332507706806708,
        0.53112907846846503, 0.010377563393564882}},
      {1.0,
       0.6,
       0.3,
       {0.12169062320458094, 0.28461168087923038, 1.0716242207454605, 0.026635117493891191,
        0.13268682815338154, 0.018282828209694667}},
  };
  size_t n;
  int k;
  (void)state;
  for (n = 0; n < sizeof ref / sizeof ref[0]; ++n) {
    const pfam_mat6 A = ell(ref[n].a, ref[n].b, ref[n].c, 1.0);
    for (k = 0; k < 6; ++k) {
      if (ref[n].want[k] == 0.0)
        assert_true(A.m[k][k] == 0.0);
      else
        assert_rel(A.m[k][k], ref[n].want[k], TOL_16EPS);
    }
  }
}

/*
 * Thin disks down to axis ratios of 1e-300, where the squares of the
 * semi-axes span 1e-600 and a square of the thickness underflows from 1e-154
 * on (it once gave m33 5.6e-6 off at 1e-160). References: the thin-disk
 * closed forms with K, E of modulus e (as in test_thin_disk), whose relative
 * corrections, O(t/a), are below 1e-20; for the edgewise masses and I_z, the
 * leading terms alpha0 = 2 b t (K - E)/(a^2 e^2), alpha0 + beta0 = 2 t E/b
 * (from m33), m = c_i V/2 and I_z = (V/10)(a^2 - b^2)(beta0 - alpha0). A
 * density of 2^1020 keeps the masses, which fall as t^2, from underflowing
 * below t = 1e-140 (they are compared with the references for the density
 * folded into t^2). Tolerance 16 eps; 256 eps for I_z, whose reference is a
 * difference of two closed forms.
 */
static void test_thin_disk_extreme(void **state)
{
  const double axes[2][2] = {{1.0, 1.0}, {1.0, 0.5}};
  int q, n, k;
  (void)state;
  for (q = 0; q < 2; ++q) {
    const double a = axes[q][0], b = axes[q][1], e2 = 1.0 - b * b / (a * a);
    double K, E, kme;
    agm_KE(sqrt(e2), &K, &E);
    kme = e2 > 0.0 ? (K - E) / e2 : PI / 4.0; /* (K - E)/e^2 -> pi/4 for the circle */
    for (n = 20; n <= 300; n += 20) {
      const double t = a * pow(10.0, -n), rho = n > 140 ? ldexp(1.0, 1020) : 1.0;
      const double ts = t * (n > 140 ? ldexp(1.0, 510) : 1.0); /* rho t^2 = ts^2 */
      const double al = 2.0 * b * ts * kme / (a * a), be = 2.0 * ts * E / b - al;
      const double V = 4.0 / 3.0 * PI * a * b * ts;
      double want[6], got[6];
      const double s[3] = {a, b, t};
      pfam_mat6 A;
      assert_status(pfam_ellipsoid_matrix(s, rho, &A, NULL), PFAM_OK);
      want[0] = al * V / 2.0;
      want[1] = be * V / 2.0;
      want[2] = 4.0 / 3.0 * PI * a * b * b / E;
      want[3] = e2 > 0.0 ? 4.0 / 15.0 * PI * a * pow(b, 4) * e2 / ((1 + e2) * E - (1 - e2) * K)
                         : 16.0 / 45.0;
      want[4] = e2 > 0.0
                    ? 4.0 / 15.0 * PI * pow(a, 3) * b * b * e2 / ((2 * e2 - 1) * E + (1 - e2) * K)
                    : 16.0 / 45.0;
      want[5] = V / 10.0 * (a * a - b * b) * (be - al);
      for (k = 0; k < 6; ++k)
        got[k] = k == 2 || k == 3 || k == 4 ? A.m[k][k] / rho : A.m[k][k];
      for (k = 0; k < 5; ++k)
        assert_rel(got[k], want[k], TOL_16EPS);
      if (q == 0)
        assert_true(got[5] == 0.0); /* the circle: no fluid moves in-plane */
      else
        assert_rel(got[5], want[5], TOL_256EPS);
    }
  }
}

/*
 * A needle (prolate spheroid b = c = 1e-30, 1e-60 of a): the squares span
 * 1e-120 there. Reference: Lamb's closed form for the prolate spheroid,
 * alpha0 = 2 (1 - e^2)/e^3 (artanh e - e), beta0 = gamma0 = 1 - alpha0/2,
 * evaluated with 400 digits (mpmath); 17 digits quoted. Tolerance 16 eps.
 * Needles thinner than 2^-760 are refused: no density gives them a nonzero
 * m11 and a finite I22 together (src/core/ellipsoid.c).
 */
static void test_needle(void **state)
{
  static const struct {
    double r, m11, m22, I22;
  } ref[] = {
      {1e-30, 2.8806603441223700e-118, 4.1887902047863910e-60, 8.3775804095727820e-61},
      {1e-60, 5.7741741090885560e-238, 4.1887902047863910e-120, 8.3775804095727820e-121},
  };
  size_t n;
  (void)state;
  for (n = 0; n < 2; ++n) {
    const pfam_mat6 A = ell(1.0, ref[n].r, ref[n].r, 1.0);
    assert_rel(A.m[0][0], ref[n].m11, TOL_16EPS);
    assert_rel(A.m[1][1], ref[n].m22, TOL_16EPS);
    assert_rel(A.m[2][2], ref[n].m22, TOL_16EPS);
    assert_true(A.m[3][3] == 0.0);
    assert_rel(A.m[4][4], ref[n].I22, TOL_16EPS);
    assert_rel(A.m[5][5], ref[n].I22, TOL_16EPS);
  }
  {
    const double thin[3] = {1.0, ldexp(1.0, -770), ldexp(1.0, -900)};
    const double flat_thin[3] = {1.0, 1.0, 1e-320}; /* m11 ~ 3e-640 rho */
    pfam_mat6 A;
    pfamt_fill(&A, sizeof A);
    assert_status(pfam_ellipsoid_matrix(thin, ldexp(1.0, 1020), &A, NULL), PFAM_EDOM);
    assert_status(pfam_ellipsoid_matrix(flat_thin, ldexp(1.0, 1020), &A, NULL), PFAM_EDOM);
    assert_untouched(&A);
  }
}

/* The paper's ellipsoid 3 : 1 : 0.15 (span along y): k_B = 4 m22/(pi t^2 c)
 * = 0.331; VSAERO gave 0.33 (text after Eq. 40). */
static void test_paper_kB(void **state)
{
  const pfam_mat6 A = ell(0.5, 1.5, 0.075, 1.0);
  const double kB = 4.0 * A.m[1][1] / (PI * 0.15 * 0.15 * 1.0);
  (void)state;
  assert_abs(kB, 0.331, 5e-4);
  assert_abs(kB, 0.33, 5e-3);
}

/* Lengths times s: masses s^3, inertias s^5; permuting the axes permutes the
 * diagonal; linear in rho. */
static void test_properties(void **state)
{
  const pfam_mat6 A = ell(3.0, 2.0, 1.0, 1.0), B = ell(6.0, 4.0, 2.0, 1.0);
  const pfam_mat6 P = ell(1.0, 3.0, 2.0, 1.0), R = ell(3.0, 2.0, 1.0, 1.225);
  int i;
  (void)state;
  for (i = 0; i < 3; ++i) {
    assert_rel(B.m[i][i], 8.0 * A.m[i][i], TOL_16EPS);
    assert_rel(B.m[3 + i][3 + i], 32.0 * A.m[3 + i][3 + i], TOL_16EPS);
  }
  for (i = 0; i < 6; ++i)
    assert_rel(R.m[i][i], 1.225 * A.m[i][i], TOL_2EPS);
  /* (a, b, c) = (3, 2, 1) -> (1, 3, 2): x takes c's role, y a's, z b's */
  assert_rel(P.m[0][0], A.m[2][2], TOL_16EPS);
  assert_rel(P.m[1][1], A.m[0][0], TOL_16EPS);
  assert_rel(P.m[2][2], A.m[1][1], TOL_16EPS);
  assert_rel(P.m[3][3], A.m[5][5], TOL_16EPS);
  assert_rel(P.m[4][4], A.m[3][3], TOL_16EPS);
  assert_rel(P.m[5][5], A.m[4][4], TOL_16EPS);
  /* a longer body along x moves less fluid along x */
  assert_true(A.m[0][0] < A.m[1][1] && A.m[1][1] < A.m[2][2]);
}

/* Permuting the semi-axes permutes the diagonal, also at extreme shapes,
 * where which axis is the largest, the middle or the smallest decides the
 * scaling before R_D: a ribbon (1, 2^-300, 2^-600), thin disks
 * (1, 0.5, 1e-250) and (1, 0.5, 1e-300) and a needle (1, 2^-345, 2^-345),
 * whose R_D would be subnormal if the largest axis were mistaken for the
 * middle one, each in all six orders, at a
 * density of 2^1000 that keeps every term in range. Tolerance 16 eps (the
 * products of the semi-axes round in another order). */
static void test_permutations_extreme(void **state)
{
  static const double sets[4][3] = {
      {1.0, 0x1p-300, 0x1p-600}, {1.0, 0.5, 1e-250}, {1.0, 0.5, 1e-300}, {1.0, 0x1p-345, 0x1p-345}};
  static const int perm[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  const double rho = 0x1p1000;
  int q, p, i;
  (void)state;
  for (q = 0; q < 4; ++q) {
    pfam_mat6 B;
    assert_status(pfam_ellipsoid_matrix(sets[q], rho, &B, NULL), PFAM_OK);
    for (p = 0; p < 6; ++p) {
      double s[3];
      pfam_mat6 A;
      for (i = 0; i < 3; ++i)
        s[i] = sets[q][perm[p][i]];
      assert_status(pfam_ellipsoid_matrix(s, rho, &A, NULL), PFAM_OK);
      for (i = 0; i < 3; ++i) {
        const int k = perm[p][i];
        assert_rel(A.m[i][i], B.m[k][k], TOL_16EPS);
        assert_rel(A.m[3 + i][3 + i], B.m[3 + k][3 + k], TOL_16EPS);
      }
    }
  }
}

/* Reads and writes stay within the arrays: the semi-axes followed by a NaN,
 * the output inside a guard of sentinel bytes. */
static void test_bounds(void **state)
{
  struct {
    double s[3], after;
  } in = {{3.0, 2.0, 1.0}, 0.0};
  struct {
    unsigned char before[64];
    pfam_mat6 A;
    unsigned char after[64];
  } out;
  struct {
    unsigned char before[16];
    double r;
    unsigned char after[16];
  } rd;
  (void)state;
  in.after = PFAMT_NAN;
  pfamt_fill(&out, sizeof out);
  assert_status(pfam_ellipsoid_matrix(in.s, 1.0, &out.A, NULL), PFAM_OK);
  assert_true(pfamt_is_sentinel(out.before, sizeof out.before));
  assert_true(pfamt_is_sentinel(out.after, sizeof out.after));
  pfamt_fill(&rd, sizeof rd);
  assert_status(pfami_carlson_rd(1.0, 2.0, 3.0, &rd.r), PFAM_OK);
  assert_true(pfamt_is_sentinel(rd.before, sizeof rd.before));
  assert_true(pfamt_is_sentinel(rd.after, sizeof rd.after));
}

static void test_bad_input(void **state)
{
  const double ok[3] = {1.0, 2.0, 3.0};
  const double nf[3] = {PFAMT_NAN, PFAMT_INF, -PFAMT_INF};
  pfam_mat6 A;
  int i, k;
  (void)state;
  pfamt_fill(&A, sizeof A);
  assert_status(pfam_ellipsoid_matrix(NULL, 1.0, &A, NULL), PFAM_EINVAL);
  assert_status(pfam_ellipsoid_matrix(ok, 1.0, NULL, NULL), PFAM_EINVAL);
  for (k = 0; k < 3; ++k) {
    assert_status(pfam_ellipsoid_matrix(ok, nf[k], &A, NULL), PFAM_ENONFINITE);
    for (i = 0; i < 3; ++i) {
      double s[3] = {1.0, 2.0, 3.0};
      s[i] = nf[k];
      assert_status(pfam_ellipsoid_matrix(s, 1.0, &A, NULL), PFAM_ENONFINITE);
      s[i] = k == 0 ? 0.0 : k == 1 ? -1.0 : -0.0;
      assert_status(pfam_ellipsoid_matrix(s, 1.0, &A, NULL), PFAM_EDOM);
    }
  }
  assert_status(pfam_ellipsoid_matrix(ok, 0.0, &A, NULL), PFAM_EDOM);
  assert_status(pfam_ellipsoid_matrix(ok, -1.0, &A, NULL), PFAM_EDOM);
  {
    const double huge[3] = {1e110, 1e110, 1e110}, tiny[3] = {1e-110, 1e-110, 1e-110};
    assert_status(pfam_ellipsoid_matrix(huge, 1.0, &A, NULL), PFAM_EDOM);
    assert_status(pfam_ellipsoid_matrix(tiny, 1.0, &A, NULL), PFAM_EDOM);
  }
  /* precedence (status.h): a non-finite input beats a bad one; NULL both */
  {
    const double neg[3] = {-1.0, 2.0, 3.0}, nan3[3] = {1.0, PFAMT_NAN, -3.0};
    double r = 7.0;
    assert_status(pfam_ellipsoid_matrix(neg, PFAMT_NAN, &A, NULL), PFAM_ENONFINITE);
    assert_status(pfam_ellipsoid_matrix(nan3, 1.0, &A, NULL), PFAM_ENONFINITE);
    assert_status(pfam_ellipsoid_matrix(nan3, -1.0, &A, NULL), PFAM_ENONFINITE);
    assert_status(pfam_ellipsoid_matrix(neg, -1.0, &A, NULL), PFAM_EDOM);
    assert_status(pfam_ellipsoid_matrix(nan3, 1.0, NULL, NULL), PFAM_EINVAL);
    assert_status(pfami_carlson_rd(-1.0, 1.0, PFAMT_INF, &r), PFAM_ENONFINITE);
    assert_status(pfami_carlson_rd(0.0, 0.0, PFAMT_NAN, &r), PFAM_ENONFINITE);
    assert_status(pfami_carlson_rd(PFAMT_NAN, 1.0, 1.0, NULL), PFAM_EINVAL);
    assert_true(r == 7.0);
  }
  assert_untouched(&A);
}

/* The words of each refusal (diag.h), as the front ends print them */
static void test_messages(void **state)
{
  pfam_mat6 A;
  pfam_diag d = {0};
  (void)state;
  assert_status(pfam_ellipsoid_matrix((double[3]){1.0, -2.0, 3.0}, 1.0, &A, &d), PFAM_EDOM);
  assert_diag(&d, PFAM_EDOM, "semi_axes", "semi_axes[1] = -2 is not > 0");
  assert_status(pfam_ellipsoid_matrix((double[3]){1.0, 2.0, 3.0}, 0.0, &A, &d), PFAM_EDOM);
  assert_diag(&d, PFAM_EDOM, "rho", "rho = 0 is not > 0");
  assert_status(pfam_ellipsoid_matrix((double[3]){1e300, 1e-300, 1e-300}, 1.0, &A, &d), PFAM_EDOM);
  assert_diag(&d, PFAM_EDOM, "semi_axes", "too far apart in size");
}

int main(void)
{
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_messages),
      cmocka_unit_test(test_carlson_rd),
      cmocka_unit_test(test_sphere),
      cmocka_unit_test(test_prolate_spheroids),
      cmocka_unit_test(test_thin_disk),
      cmocka_unit_test(test_thin_precision),
      cmocka_unit_test(test_paper_kB),
      cmocka_unit_test(test_properties),
      cmocka_unit_test(test_bad_input),
      cmocka_unit_test(test_oblate_and_triaxial),
      cmocka_unit_test(test_thin_disk_extreme),
      cmocka_unit_test(test_needle),
      cmocka_unit_test(test_bounds),
      cmocka_unit_test(test_permutations_extreme),
  };
  return cmocka_run_group_tests_name("ellipsoid", tests, NULL, NULL);
}
