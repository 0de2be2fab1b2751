/*
 * test_translate.c: pfam_translate, the rigid change of reference point
 * (Barrows 2002, Eqs. 22-23 applied to the 6x6 matrix).
 *
 * Independent references: the naive congruence T^T A T with full 6x6
 * products, pfam_matrix at the new point, and the parallel-axis form of
 * Eq. 59 for a rigid body.
 */
#include <math.h>

#include "pfam_test.h"

static const pfam_terms odd = {{0.31, 0.57, 1.93}, {0.29, 0.071, 0.043}, 2.2, 0.4};

/* T = [I, d^x; 0, I] */
static void make_T(const double d[3], pfam_mat6 *T)
{
  int i;
  memset(T, 0, sizeof *T);
  for (i = 0; i < 6; ++i)
    T->m[i][i] = 1.0;
  T->m[0][4] = -d[2];
  T->m[0][5] = d[1];
  T->m[1][3] = d[2];
  T->m[1][5] = -d[0];
  T->m[2][3] = -d[1];
  T->m[2][4] = d[0];
}

/* A pseudo-random general (non-symmetric) matrix. */
static void general(pfam_mat6 *A)
{
  unsigned s = 12345u;
  int i, j;
  for (i = 0; i < 6; ++i)
    for (j = 0; j < 6; ++j) {
      s = s * 1103515245u + 12345u;
      A->m[i][j] = (double)(s >> 8) / 16777216.0 * 2.0 - 1.0;
    }
}

/* Against T^T A T with full products, for a non-symmetric matrix too. */
static void test_naive_congruence(void **state)
{
  const double d[3] = {0.7, -1.1, 2.3};
  pfam_mat6 A, T, Tt, W, Q;
  (void)state;
  general(&A);
  make_T(d, &T);
  pfamt_mat6_transpose(&T, &Tt);
  pfamt_mat6_mul(&A, &T, &W);
  pfamt_mat6_mul(&Tt, &W, &W);
  assert_status(pfam_translate(&A, d, &Q, NULL), PFAM_OK);
  assert_mat6(&Q, &W, TOL_16EPS);
}

/* pfam_translate(pfam_matrix(o), d) = pfam_matrix(o + d), on and off the
 * plane of symmetry. */
static void test_matches_matrix(void **state)
{
  const double os[3][3] = {{0, 0, 0}, {0, 0, -2.2}, {0.3, -0.2, 0.5}};
  const double ds[4][3] = {{0, 0, -1.0}, {0.5, 0, 0.3}, {0, 0.8, 0}, {-1.2, 0.9, 3.1}};
  int i, k;
  (void)state;
  for (i = 0; i < 3; ++i)
    for (k = 0; k < 4; ++k) {
      const double q[3] = {os[i][0] + ds[k][0], os[i][1] + ds[k][1], os[i][2] + ds[k][2]};
      pfam_mat6 Ao, Aq, W;
      assert_status(pfam_matrix(&odd, 1.1, os[i], &Ao, NULL), PFAM_OK);
      assert_status(pfam_matrix(&odd, 1.1, q, &W, NULL), PFAM_OK);
      assert_status(pfam_translate(&Ao, ds[k], &Aq, NULL), PFAM_OK);
      assert_mat6(&Aq, &W, TOL_16EPS);
    }
}

/* d, then -d, returns the original; d1 then d2 equals d1 + d2. */
static void test_round_trip_and_composition(void **state)
{
  const double o[3] = {0.1, 0.2, -0.7};
  const double d1[3] = {0.4, -0.9, 1.6}, d2[3] = {-2.0, 0.3, 0.25};
  const double m1[3] = {-0.4, 0.9, -1.6}, d12[3] = {-1.6, -0.6, 1.85};
  pfam_mat6 A, B, C, D;
  (void)state;
  assert_status(pfam_matrix(&odd, 1.0, o, &A, NULL), PFAM_OK);
  assert_status(pfam_translate(&A, d1, &B, NULL), PFAM_OK);
  assert_status(pfam_translate(&B, m1, &C, NULL), PFAM_OK);
  assert_mat6(&C, &A, TOL_16EPS);
  assert_status(pfam_translate(&B, d2, &C, NULL), PFAM_OK);
  assert_status(pfam_translate(&A, d12, &D, NULL), PFAM_OK);
  assert_mat6(&C, &D, TOL_16EPS);
}

/* 1/2 x^T A x is the same for the same physical motion: v_q = v_o + w x d. */
static void test_kinetic_energy_invariant(void **state)
{
  const double o[3] = {0.3, -0.4, 0.2}, d[3] = {1.5, -0.5, -2.5};
  const double v[3] = {10.0, -1.2, 2.0}, w[3] = {0.3, -0.25, 0.6};
  const double vq[3] = {v[0] + w[1] * d[2] - w[2] * d[1], v[1] + w[2] * d[0] - w[0] * d[2],
                        v[2] + w[0] * d[1] - w[1] * d[0]};
  pfam_mat6 A, B;
  (void)state;
  assert_status(pfam_matrix(&odd, 1.0, o, &A, NULL), PFAM_OK);
  assert_status(pfam_translate(&A, d, &B, NULL), PFAM_OK);
  assert_rel(pfamt_quad(&B, vq, w), pfamt_quad(&A, v, w), TOL_256EPS);
}

/* Rigid body: moving diag(m, m, m, J_cg) from the centre of mass by d = -r
 * gives Eq. 59, [m I, -m r^x; m r^x, J_cg - m r^x r^x]. */
static void test_parallel_axis_eq59(void **state)
{
  const double m = 2.5, r[3] = {0.3, -0.2, 1.4}, mr[3] = {-0.3, 0.2, -1.4};
  const double J[3][3] = {{1.0, 0.02, -0.1}, {0.02, 1.5, 0.03}, {-0.1, 0.03, 0.7}};
  const double X[3][3] = {{0, -r[2], r[1]}, {r[2], 0, -r[0]}, {-r[1], r[0], 0}};
  pfam_mat6 A, B, W;
  int i, j, k;
  (void)state;
  memset(&A, 0, sizeof A);
  memset(&W, 0, sizeof W);
  for (i = 0; i < 3; ++i) {
    A.m[i][i] = W.m[i][i] = m;
    for (j = 0; j < 3; ++j) {
      double xx = 0.0;
      A.m[3 + i][3 + j] = J[i][j];
      W.m[i][3 + j] = -m * X[i][j];
      W.m[3 + i][j] = m * X[i][j];
      for (k = 0; k < 3; ++k)
        xx += X[i][k] * X[k][j];
      W.m[3 + i][3 + j] = J[i][j] - m * xx;
    }
  }
  assert_status(pfam_translate(&A, mr, &B, NULL), PFAM_OK);
  assert_mat6(&B, &W, TOL_16EPS);
}

/* A symmetric input stays symmetric to rounding; d = 0 is the identity. */
static void test_symmetry_and_identity(void **state)
{
  const double o[3] = {0.5, 0.5, -3.0}, d[3] = {-0.7, 1.3, 2.9}, z[3] = {0, 0, 0};
  pfam_mat6 A, B;
  (void)state;
  assert_status(pfam_matrix(&odd, 1.0, o, &A, NULL), PFAM_OK);
  assert_status(pfam_translate(&A, d, &B, NULL), PFAM_OK);
  assert_true(pfamt_asym(&B) <= 4.0 * DBL_EPSILON * pfamt_maxabs(&B));
  assert_true(pfamt_cholesky_ok(&B));
  assert_status(pfam_translate(&A, z, &B, NULL), PFAM_OK);
  assert_mat6(&B, &A, 0.0);
}

/* In place, and with d inside the matrix being overwritten. */
static void test_aliasing(void **state)
{
  const double o[3] = {0.1, 0.0, -1.0};
  pfam_mat6 A, B, W;
  double d[3];
  (void)state;
  assert_status(pfam_matrix(&odd, 1.0, o, &A, NULL), PFAM_OK);
  memcpy(d, &A.m[3][0], sizeof d);
  assert_status(pfam_translate(&A, d, &W, NULL), PFAM_OK);
  B = A;
  assert_status(pfam_translate(&B, &B.m[3][0], &B, NULL), PFAM_OK);
  assert_memory_equal(&B, &W, sizeof B);
}

/* Reads and writes stay within the arrays: d and the matrix followed by
 * NaNs, the output inside a guard of sentinel bytes; also on the failure
 * path, which scans the inputs again. */
static void test_bounds(void **state)
{
  struct {
    pfam_mat6 A;
    double after[8];
  } in;
  struct {
    double d[3], after;
  } d = {{0.7, -1.1, 2.3}, 0.0}, far = {{1e160, -1e160, 1e160}, 0.0};
  struct {
    unsigned char before[64];
    pfam_mat6 Q;
    unsigned char after[64];
  } out;
  pfam_mat6 W;
  int i;
  (void)state;
  general(&in.A);
  for (i = 0; i < 8; ++i)
    in.after[i] = PFAMT_NAN;
  d.after = far.after = PFAMT_NAN;
  pfamt_fill(&out, sizeof out);
  assert_status(pfam_translate(&in.A, d.d, &out.Q, NULL), PFAM_OK);
  assert_true(pfamt_is_sentinel(out.before, sizeof out.before));
  assert_true(pfamt_is_sentinel(out.after, sizeof out.after));
  assert_status(pfam_translate(&in.A, d.d, &W, NULL), PFAM_OK);
  assert_memory_equal(&W, &out.Q, sizeof W);
  assert_status(pfam_translate(&in.A, far.d, &W, NULL), PFAM_EDOM); /* not ENONFINITE */
}

static void test_bad_input(void **state)
{
  const double d[3] = {0.1, 0.2, 0.3};
  const double nonfinite[3] = {PFAMT_NAN, PFAMT_INF, -PFAMT_INF};
  pfam_mat6 A, Q;
  int i, k;
  (void)state;
  general(&A);
  pfamt_fill(&Q, sizeof Q);
  assert_status(pfam_translate(NULL, d, &Q, NULL), PFAM_EINVAL);
  assert_status(pfam_translate(&A, NULL, &Q, NULL), PFAM_EINVAL);
  assert_status(pfam_translate(&A, d, NULL, NULL), PFAM_EINVAL);
  assert_untouched(&Q);
  for (k = 0; k < 3; ++k) {
    for (i = 0; i < 36; ++i) {
      pfam_mat6 B = A;
      B.m[i / 6][i % 6] = nonfinite[k];
      assert_status(pfam_translate(&B, d, &Q, NULL), PFAM_ENONFINITE);
    }
    for (i = 0; i < 3; ++i) {
      double db[3] = {0.1, 0.2, 0.3};
      db[i] = nonfinite[k];
      assert_status(pfam_translate(&A, db, &Q, NULL), PFAM_ENONFINITE);
    }
    assert_untouched(&Q);
  }
  {
    const double far[3] = {1e160, -1e160, 1e160};
    assert_status(pfam_translate(&A, far, &Q, NULL), PFAM_EDOM);
    assert_untouched(&Q);
  }
  /* precedence (status.h): a non-finite entry beats an overflow; NULL both */
  {
    const double far[3] = {1e160, -1e160, 1e160};
    pfam_mat6 B = A;
    B.m[5][0] = PFAMT_NAN;
    assert_status(pfam_translate(&B, far, &Q, NULL), PFAM_ENONFINITE);
    assert_status(pfam_translate(&B, far, NULL, NULL), PFAM_EINVAL);
    assert_untouched(&Q);
  }
}

/* The words of each refusal (diag.h), as the front ends print them */
static void test_messages(void **state)
{
  pfam_mat6 A, Q;
  pfam_diag d = {0};
  (void)state;
  memset(&A, 0, sizeof A);
  A.m[0][0] = DBL_MAX;
  assert_status(pfam_translate(&A, (double[3]){0.0, 0.0, 10.0}, &Q, &d), PFAM_EDOM);
  assert_diag(&d, PFAM_EDOM, "", "the matrix moved by d overflows double precision");
  assert_status(pfam_translate(&A, (double[3]){0.0, PFAMT_NAN, 0.0}, &Q, &d), PFAM_ENONFINITE);
  assert_diag(&d, PFAM_ENONFINITE, "d", "d[1] = nan");
}

int main(void)
{
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_messages),
      cmocka_unit_test(test_naive_congruence),
      cmocka_unit_test(test_matches_matrix),
      cmocka_unit_test(test_round_trip_and_composition),
      cmocka_unit_test(test_kinetic_energy_invariant),
      cmocka_unit_test(test_parallel_axis_eq59),
      cmocka_unit_test(test_symmetry_and_identity),
      cmocka_unit_test(test_aliasing),
      cmocka_unit_test(test_bounds),
      cmocka_unit_test(test_bad_input),
  };
  return cmocka_run_group_tests_name("translate", tests, NULL, NULL);
}
