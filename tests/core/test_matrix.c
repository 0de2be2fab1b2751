/*
 * test_matrix.c: pfam_matrix, Eqs. 25, 27 and 29 of Barrows (2002).
 *
 * The independent reference is the printed matrix algebra itself: Eq. 27 and
 * Eq. 25 built below from 3x3 cross-product and selection matrices exactly
 * as printed (with the Nomenclature's Q = S2 a_pr^x M a_ro^x), and Eq. 29
 * written entry by entry.
 */
#include <math.h>

#include "pfam_test.h"
#include "ref_barrows2002.h"

typedef double m3[3][3];

static void skew(const double a[3], m3 X)
{
  X[0][0] = 0.0;
  X[0][1] = -a[2];
  X[0][2] = a[1];
  X[1][0] = a[2];
  X[1][1] = 0.0;
  X[1][2] = -a[0];
  X[2][0] = -a[1];
  X[2][1] = a[0];
  X[2][2] = 0.0;
}

static void mul(m3 A, m3 B, m3 C)
{
  m3 R;
  int i, j, k;
  for (i = 0; i < 3; ++i)
    for (j = 0; j < 3; ++j) {
      R[i][j] = 0.0;
      for (k = 0; k < 3; ++k)
        R[i][j] += A[i][k] * B[k][j];
    }
  memcpy(C, R, sizeof R);
}

/* Eqs. 25 and 27, literally, times rho. */
static void eq27(const pfam_terms *t, double rho, const double o[3], pfam_mat6 *A)
{
  const double a_ro[3] = {-o[0], -o[1], -t->a_rc - o[2]};
  const double a_pr[3] = {0.0, 0.0, -(t->a_pc - t->a_rc)};
  m3 M = {{t->m[0], 0, 0}, {0, t->m[1], 0}, {0, 0, t->m[2]}};
  m3 I = {{t->I[0], 0, 0}, {0, t->I[1], 0}, {0, 0, t->I[2]}};
  m3 S2 = {{0, 0, 0}, {0, 1, 0}, {0, 0, 0}};
  m3 Xro, Xpr, D, L, Q, T1, T2, J, U;
  int i, j;

  skew(a_ro, Xro);
  skew(a_pr, Xpr);
  mul(Xpr, S2, T1); /* a_pr^x S2 */
  for (i = 0; i < 3; ++i)
    for (j = 0; j < 3; ++j)
      D[i][j] = Xro[i][j] + T1[i][j];
  mul(S2, Xpr, T2); /* S2 a_pr^x */
  for (i = 0; i < 3; ++i)
    for (j = 0; j < 3; ++j)
      L[i][j] = T2[i][j] + Xro[i][j];
  mul(M, D, U);   /* M D */
  mul(L, M, L);   /* (S2 a_pr^x + a_ro^x) M */
  mul(T2, M, Q);  /* S2 a_pr^x M */
  mul(Q, Xro, Q); /* Q = S2 a_pr^x M a_ro^x */
  mul(Xro, M, T1);
  mul(T1, Xro, T1); /* a_ro^x M a_ro^x */
  mul(Xpr, M, T2);
  mul(T2, Xpr, T2);
  mul(T2, S2, T2); /* a_pr^x M a_pr^x S2 */
  for (i = 0; i < 3; ++i)
    for (j = 0; j < 3; ++j)
      J[i][j] = I[i][j] - T1[i][j] - T2[i][j] - Q[i][j] - Q[j][i];
  for (i = 0; i < 3; ++i)
    for (j = 0; j < 3; ++j) {
      A->m[i][j] = rho * M[i][j];
      A->m[i][3 + j] = -rho * U[i][j];
      A->m[3 + i][j] = rho * L[i][j];
      A->m[3 + i][3 + j] = rho * J[i][j];
    }
}

static pfam_terms paper_arched(void)
{
  pfam_canopy c = pfamt_paper_arched();
  pfam_terms t;
  assert_status(pfam_arched_terms(&c, &t, NULL), PFAM_OK);
  return t;
}

/* Non-paper terms with distinct values everywhere, so no coincidence hides a
 * transposed index. */
static pfam_terms odd_terms(void)
{
  pfam_terms t = {{0.31, 0.57, 1.93}, {0.29, 0.071, 0.043}, 2.2, 0.4};
  return t;
}

static const double points[][3] = {
    {0.0, 0.0, 0.0},  {0.0, 0.0, -2.35}, {0.0, 0.0, 1.7},   {0.3, 0.0, -1.0},
    {0.0, 0.4, -1.0}, {0.25, -0.6, 0.9}, {-1.3, 2.1, -3.3},
};
#define NPOINTS (sizeof points / sizeof points[0])

/* Eq. 27 equals the literal printed form at every point, on or off the plane
 * of symmetry. */
static void test_eq27_literal(void **state)
{
  const pfam_terms ts[2] = {paper_arched(), odd_terms()};
  size_t i, k;
  (void)state;
  for (k = 0; k < 2; ++k)
    for (i = 0; i < NPOINTS; ++i) {
      pfam_mat6 A, B;
      assert_status(pfam_matrix(&ts[k], 1.225, points[i], &A, NULL), PFAM_OK);
      eq27(&ts[k], 1.225, points[i], &B);
      assert_mat6(&A, &B, TOL_16EPS);
    }
}

/* On the line through the centres, Eq. 29 entry by entry, with Eq. 28. */
static void test_eq29_on_axis(void **state)
{
  const pfam_terms t = odd_terms();
  const double heights[4] = {0.0, 0.4, 2.2, -1.5}; /* height of O above c */
  int n, i, j;
  (void)state;
  for (n = 0; n < 4; ++n) {
    const double o[3] = {0.0, 0.0, -heights[n]};
    const double apo = t.a_pc - heights[n], aro = t.a_rc - heights[n];
    double W[6][6] = {{0}};
    pfam_mat6 A;
    assert_status(pfam_matrix(&t, 1.0, o, &A, NULL), PFAM_OK);
    W[0][0] = t.m[0];
    W[1][1] = t.m[1];
    W[2][2] = t.m[2];
    W[0][4] = W[4][0] = -t.m[0] * apo;
    W[1][3] = W[3][1] = t.m[1] * aro;
    W[3][3] = t.I[0] + aro * aro * t.m[1];
    W[4][4] = t.I[1] + apo * apo * t.m[0];
    W[5][5] = t.I[2];
    for (i = 0; i < 6; ++i)
      for (j = 0; j < 6; ++j)
        assert_rel_floor(A.m[i][j], W[i][j], TOL_16EPS, 1.0);
    /* Eq. 28's first form of J_o22; it cancels, so the tolerance is taken
     * relative to the size of its summands */
    {
      const double apr = t.a_pc - t.a_rc;
      const double sz = t.I[1] + t.m[0] * (fabs(aro) + fabs(apr)) * (fabs(aro) + fabs(apr));
      assert_rel_floor(A.m[4][4],
                       t.I[1] + aro * aro * t.m[0] + apr * apr * t.m[0] + 2.0 * apr * aro * t.m[0],
                       TOL_16EPS, sz);
    }
  }
}

/* Exactly symmetric and positive definite everywhere. */
static void test_symmetric_positive_definite(void **state)
{
  const pfam_terms ts[2] = {paper_arched(), odd_terms()};
  size_t i, k;
  (void)state;
  for (k = 0; k < 2; ++k)
    for (i = 0; i < NPOINTS; ++i) {
      pfam_mat6 A;
      assert_status(pfam_matrix(&ts[k], 1.0, points[i], &A, NULL), PFAM_OK);
      assert_true(pfamt_asym(&A) == 0.0);
      assert_true(pfamt_cholesky_ok(&A));
    }
}

/* Eq. 45: the arched wing about the confluence point has J_c11 = R^2 m_f22. */
static void test_eq45(void **state)
{
  pfam_canopy c = pfamt_paper_arched();
  pfam_terms t = paper_arched(), f;
  const double o[3] = {0.0, 0.0, 0.0};
  pfam_mat6 A;
  (void)state;
  assert_status(pfam_flat_terms(&c, &f, NULL), PFAM_OK);
  assert_status(pfam_matrix(&t, 1.0, o, &A, NULL), PFAM_OK);
  assert_rel(A.m[3][3], REF_ARC_RADIUS * REF_ARC_RADIUS * f.m[1], TOL_16EPS);
}

/* Along z, J11 is smallest at the roll centre (= I11) and J22 at the pitch
 * centre (= I22); both are parabolas in the height of O. */
static void test_minimum_inertia_centres(void **state)
{
  const pfam_terms t = paper_arched();
  pfam_mat6 A, B;
  const double d = 1e-3;
  double o[3] = {0.0, 0.0, -t.a_rc};
  (void)state;
  assert_status(pfam_matrix(&t, 1.0, o, &A, NULL), PFAM_OK);
  assert_rel(A.m[3][3], t.I[0], TOL_2EPS);
  o[2] = -t.a_rc + d;
  assert_status(pfam_matrix(&t, 1.0, o, &B, NULL), PFAM_OK);
  assert_true(B.m[3][3] > A.m[3][3]);
  assert_rel(B.m[3][3] - A.m[3][3], t.m[1] * d * d, 1e-6);
  o[2] = -t.a_rc - d;
  assert_status(pfam_matrix(&t, 1.0, o, &B, NULL), PFAM_OK);
  assert_true(B.m[3][3] > A.m[3][3]);

  o[2] = -t.a_pc;
  assert_status(pfam_matrix(&t, 1.0, o, &A, NULL), PFAM_OK);
  assert_rel(A.m[4][4], t.I[1], TOL_2EPS);
  o[2] = -t.a_pc + d;
  assert_status(pfam_matrix(&t, 1.0, o, &B, NULL), PFAM_OK);
  assert_true(B.m[4][4] > A.m[4][4]);
  o[2] = -t.a_pc - d;
  assert_status(pfam_matrix(&t, 1.0, o, &B, NULL), PFAM_OK);
  assert_true(B.m[4][4] > A.m[4][4]);
}

/* A(rho) = rho A(1). */
static void test_linear_in_rho(void **state)
{
  const pfam_terms t = odd_terms();
  pfam_mat6 A1, A2;
  int i, j;
  (void)state;
  assert_status(pfam_matrix(&t, 1.0, points[5], &A1, NULL), PFAM_OK);
  assert_status(pfam_matrix(&t, 0.7364, points[5], &A2, NULL), PFAM_OK);
  for (i = 0; i < 6; ++i)
    for (j = 0; j < 6; ++j)
      assert_rel_floor(A2.m[i][j], 0.7364 * A1.m[i][j], TOL_16EPS, 1e-300);
}

/* Lengths times s: the 11 block scales as s^3, 12 as s^4, 22 as s^5. */
static void test_scaling(void **state)
{
  const double s = 2.9;
  pfam_canopy c = pfamt_paper_arched();
  pfam_canopy cs = pfamt_canopy(3.0 * s, s, 0.15 * s, 2.5 * s, 0.611);
  const double o[3] = {0.2, -0.1, 0.5}, os[3] = {0.2 * s, -0.1 * s, 0.5 * s};
  pfam_terms t, ts;
  pfam_mat6 A, As;
  int i, j;
  (void)state;
  assert_status(pfam_arched_terms(&c, &t, NULL), PFAM_OK);
  assert_status(pfam_arched_terms(&cs, &ts, NULL), PFAM_OK);
  assert_status(pfam_matrix(&t, 1.0, o, &A, NULL), PFAM_OK);
  assert_status(pfam_matrix(&ts, 1.0, os, &As, NULL), PFAM_OK);
  for (i = 0; i < 6; ++i)
    for (j = 0; j < 6; ++j) {
      const double p = pow(s, 3 + (i >= 3) + (j >= 3));
      assert_rel_floor(As.m[i][j], p * A.m[i][j], TOL_256EPS, p * pfamt_maxabs(&A));
    }
}

/* Flat wing: one centre, so about it the matrix is diagonal, diag(M, I). */
static void test_flat_diagonal_at_centroid(void **state)
{
  pfam_canopy c = pfamt_paper_flat();
  pfam_terms t;
  const double o[3] = {0.0, 0.0, -2.5};
  pfam_mat6 A;
  int i, j;
  (void)state;
  c.arc_radius = 2.5;
  assert_status(pfam_flat_terms(&c, &t, NULL), PFAM_OK);
  assert_status(pfam_matrix(&t, 1.0, o, &A, NULL), PFAM_OK);
  for (i = 0; i < 6; ++i)
    for (j = 0; j < 6; ++j)
      if (i != j)
        assert_true(A.m[i][j] == 0.0);
  for (i = 0; i < 3; ++i) {
    assert_true(A.m[i][i] == t.m[i]);
    assert_true(A.m[3 + i][3 + i] == t.I[i]);
  }
}

/* o may point into the output. */
static void test_aliasing(void **state)
{
  const pfam_terms t = odd_terms();
  pfam_mat6 A, B;
  (void)state;
  assert_status(pfam_matrix(&t, 1.0, points[6], &B, NULL), PFAM_OK);
  memset(&A, 0, sizeof A);
  memcpy(&A.m[2][0], points[6], sizeof points[6]);
  assert_status(pfam_matrix(&t, 1.0, &A.m[2][0], &A, NULL), PFAM_OK);
  assert_memory_equal(&A, &B, sizeof A);
}

static void test_bad_input(void **state)
{
  const pfam_terms good = odd_terms();
  const double o[3] = {0.0, 0.0, 0.0};
  const double nonfinite[3] = {PFAMT_NAN, PFAMT_INF, -PFAMT_INF};
  pfam_mat6 A;
  int f, k;
  (void)state;

  pfamt_fill(&A, sizeof A);
  assert_status(pfam_matrix(NULL, 1.0, o, &A, NULL), PFAM_EINVAL);
  assert_status(pfam_matrix(&good, 1.0, NULL, &A, NULL), PFAM_EINVAL);
  assert_untouched(&A);
  assert_status(pfam_matrix(&good, 1.0, o, NULL, NULL), PFAM_EINVAL);

  for (k = 0; k < 3; ++k) {
    /* each of the 8 terms, each non-finite value */
    for (f = 0; f < 8; ++f) {
      pfam_terms t = good;
      double *p = f < 3 ? &t.m[f] : f < 6 ? &t.I[f - 3] : f == 6 ? &t.a_pc : &t.a_rc;
      *p = nonfinite[k];
      assert_status(pfam_matrix(&t, 1.0, o, &A, NULL), PFAM_ENONFINITE);
      assert_untouched(&A);
    }
    assert_status(pfam_matrix(&good, nonfinite[k], o, &A, NULL), PFAM_ENONFINITE);
    for (f = 0; f < 3; ++f) {
      double ob[3] = {0.0, 0.0, 0.0};
      ob[f] = nonfinite[k];
      assert_status(pfam_matrix(&good, 1.0, ob, &A, NULL), PFAM_ENONFINITE);
    }
    assert_untouched(&A);
  }

  for (f = 0; f < 3; ++f) {
    pfam_terms t = good;
    t.m[f] = 0.0;
    assert_status(pfam_matrix(&t, 1.0, o, &A, NULL), PFAM_EDOM);
    t.m[f] = -1.0;
    assert_status(pfam_matrix(&t, 1.0, o, &A, NULL), PFAM_EDOM);
    t = good;
    t.I[f] = -1e-300;
    assert_status(pfam_matrix(&t, 1.0, o, &A, NULL), PFAM_EDOM);
    assert_untouched(&A);
  }
  assert_status(pfam_matrix(&good, 0.0, o, &A, NULL), PFAM_EDOM);
  assert_status(pfam_matrix(&good, -1.225, o, &A, NULL), PFAM_EDOM);
  assert_untouched(&A);

  /* finite but overflowing: m (o)^2 */
  {
    const double far[3] = {1e200, 0.0, 0.0};
    assert_status(pfam_matrix(&good, 1.0, far, &A, NULL), PFAM_EDOM);
    assert_untouched(&A);
  }

  /* the edge I = 0 is inside the domain (zero-thickness limit) */
  {
    pfam_terms t = good;
    t.I[0] = 0.0;
    assert_status(pfam_matrix(&t, 1.0, o, &A, NULL), PFAM_OK);
  }
}

/* Reads and writes stay within the arrays: o and the terms followed by a
 * NaN, the output inside a guard of sentinel bytes. */
static void test_bounds(void **state)
{
  struct {
    pfam_terms t;
    double after;
  } t;
  struct {
    double o[3], after;
  } o = {{0.25, -0.6, 0.9}, 0.0};
  struct {
    unsigned char before[64];
    pfam_mat6 A;
    unsigned char after[64];
  } out;
  pfam_mat6 W;
  (void)state;
  t.t = odd_terms();
  t.after = PFAMT_NAN;
  o.after = PFAMT_NAN;
  pfamt_fill(&out, sizeof out);
  assert_status(pfam_matrix(&t.t, 1.225, o.o, &out.A, NULL), PFAM_OK);
  assert_true(pfamt_is_sentinel(out.before, sizeof out.before));
  assert_true(pfamt_is_sentinel(out.after, sizeof out.after));
  eq27(&t.t, 1.225, o.o, &W);
  assert_mat6(&out.A, &W, TOL_16EPS);
}

/* Precedence (status.h): every finiteness test comes before every domain
 * test, so a NaN density or origin beats a bad term, and NULL beats both. */
static void test_precedence(void **state)
{
  const double o[3] = {0.0, 0.0, 0.0}, nan_o[3] = {0.0, PFAMT_NAN, 0.0};
  pfam_terms bad = odd_terms(), nan_t = odd_terms();
  pfam_mat6 A;
  (void)state;
  bad.m[1] = -1.0;
  nan_t.a_rc = PFAMT_INF;
  pfamt_fill(&A, sizeof A);
  assert_status(pfam_matrix(&bad, PFAMT_NAN, o, &A, NULL), PFAM_ENONFINITE);
  assert_status(pfam_matrix(&bad, 1.0, nan_o, &A, NULL), PFAM_ENONFINITE);
  assert_status(pfam_matrix(&bad, -PFAMT_INF, o, &A, NULL), PFAM_ENONFINITE);
  assert_status(pfam_matrix(&nan_t, -1.0, o, &A, NULL), PFAM_ENONFINITE);
  assert_status(pfam_matrix(&bad, 0.0, o, &A, NULL), PFAM_EDOM);
  assert_status(pfam_matrix(&nan_t, PFAMT_NAN, NULL, &A, NULL), PFAM_EINVAL);
  assert_untouched(&A);
}

/* The words of each refusal (diag.h), as the front ends print them */
static void test_messages(void **state)
{
  pfam_terms t;
  pfam_mat6 A;
  pfam_diag d = {0};
  const double o[3] = {0.0, 0.0, 0.0}, bad_o[3] = {0.0, PFAMT_NAN, 0.0};
  (void)state;
  assert_status(pfam_arched_terms(
                    &(pfam_canopy){3.0, 1.0, 0.15, 2.5, 0.611, 0.85, 1.0, PFAM_HSTAR_QUARTER_THETA},
                    &t, NULL),
                PFAM_OK);
  assert_status(pfam_matrix(&t, -1.225, o, &A, &d), PFAM_EDOM);
  assert_diag(&d, PFAM_EDOM, "rho", "rho = -1.225 is not > 0");
  assert_status(pfam_matrix(&t, 1.225, bad_o, &A, &d), PFAM_ENONFINITE);
  assert_diag(&d, PFAM_ENONFINITE, "o", "o[1] = nan");
  t.m[2] = 0.0;
  assert_status(pfam_matrix(&t, 1.225, o, &A, &d), PFAM_EDOM);
  assert_diag(&d, PFAM_EDOM, "terms.m", "terms.m[2] = 0 is not > 0");
  t.m[2] = 1.0;
  t.I[1] = -0.5;
  assert_status(pfam_matrix(&t, 1.225, o, &A, &d), PFAM_EDOM);
  assert_diag(&d, PFAM_EDOM, "terms.I", "terms.I[1] = -0.5 is negative");
  t.I[1] = 1e300;
  assert_status(pfam_matrix(&t, 1e10, o, &A, &d), PFAM_EDOM);
  assert_diag(&d, PFAM_EDOM, "", "overflows double precision");
  assert_status(pfam_matrix(NULL, 1.225, o, &A, &d), PFAM_EINVAL);
  assert_diag(&d, PFAM_EINVAL, "terms", "a NULL pointer");
  /* a density so small that the masses underflow: refused, never a matrix
   * of zeros; the smallest normal mass is accepted */
  t.I[1] = 0.5;
  pfamt_fill(&A, sizeof A);
  assert_status(pfam_matrix(&t, 5e-324, o, &A, &d), PFAM_EDOM);
  assert_diag(&d, PFAM_EDOM, "rho", "the apparent mass underflows");
  assert_untouched(&A);
  t.m[0] = t.m[1] = t.m[2] = 1.0;
  t.I[0] = t.I[1] = t.I[2] = 0.0;
  assert_status(pfam_matrix(&t, DBL_MIN, o, &A, &d), PFAM_OK);
  assert_status(pfam_matrix(&t, nextafter(DBL_MIN, 0.0), o, &A, &d), PFAM_EDOM);
  /* an inertia that matters underflows: refused; one below 1e-6 of the
   * largest, or zero, may */
  t.I[0] = 1.0;
  t.I[1] = 1e-300;
  t.I[2] = 0.0;
  t.m[0] = t.m[1] = t.m[2] = 1e10;
  assert_status(pfam_matrix(&t, 1e-20, o, &A, &d), PFAM_OK);
  t.I[1] = 0.5;
  assert_status(pfam_matrix(&t, 1e-308, o, &A, &d), PFAM_EDOM);
  assert_diag(&d, PFAM_EDOM, "rho", "the apparent inertia underflows: rho terms.I[0]");
  t.I[0] = t.I[1] = 0.0; /* the last inertia alone */
  t.I[2] = 1.0;
  assert_status(pfam_matrix(&t, 1e-308, o, &A, &d), PFAM_EDOM);
  assert_diag(&d, PFAM_EDOM, "rho", "the apparent inertia underflows: rho terms.I[2] = 1e-308 x 1");
}

int main(void)
{
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_messages),
      cmocka_unit_test(test_eq27_literal),
      cmocka_unit_test(test_eq29_on_axis),
      cmocka_unit_test(test_symmetric_positive_definite),
      cmocka_unit_test(test_eq45),
      cmocka_unit_test(test_minimum_inertia_centres),
      cmocka_unit_test(test_linear_in_rho),
      cmocka_unit_test(test_scaling),
      cmocka_unit_test(test_flat_diagonal_at_centroid),
      cmocka_unit_test(test_aliasing),
      cmocka_unit_test(test_bad_input),
      cmocka_unit_test(test_precedence),
      cmocka_unit_test(test_bounds),
  };
  return cmocka_run_group_tests_name("matrix", tests, NULL, NULL);
}
