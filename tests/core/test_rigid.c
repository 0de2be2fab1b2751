/*
 * test_rigid.c: pfam_rigid_matrix, Eq. 59.
 */
#include <math.h>

#include "pfam_test.h"

static const pfam_mat3 J0 = {{{1.2, 0.05, -0.1}, {0.05, 0.9, 0.02}, {-0.1, 0.02, 0.6}}};
static const double r0[3] = {0.3, -0.1, 2.4};

/* Eq. 59 written out with the cross-product matrix. */
static void test_eq59_literal(void **state)
{
  const double m = 3.5, *r = r0;
  const double X[3][3] = {{0, -r[2], r[1]}, {r[2], 0, -r[0]}, {-r[1], r[0], 0}};
  pfam_mat6 A, W;
  int i, j, k;
  (void)state;
  memset(&W, 0, sizeof W);
  for (i = 0; i < 3; ++i) {
    W.m[i][i] = m;
    for (j = 0; j < 3; ++j) {
      double xx = 0.0;
      for (k = 0; k < 3; ++k)
        xx += X[i][k] * X[k][j];
      W.m[i][3 + j] = -m * X[i][j];
      W.m[3 + i][j] = m * X[i][j];
      W.m[3 + i][3 + j] = J0.m[i][j] - m * xx;
    }
  }
  assert_status(pfam_rigid_matrix(m, r0, &J0, &A, NULL), PFAM_OK);
  assert_mat6(&A, &W, TOL_16EPS);
  assert_true(pfamt_asym(&A) == 0.0);
  assert_true(pfamt_cholesky_ok(&A));
}

/* Kinetic energy: 1/2 x^T A x = 1/2 m |v + w x r|^2 + 1/2 w^T J_cg w. */
static void test_kinetic_energy(void **state)
{
  const double m = 3.5, v[3] = {12.0, -1.0, 4.0}, w[3] = {0.2, -0.4, 0.7};
  const double vc[3] = {v[0] + w[1] * r0[2] - w[2] * r0[1], v[1] + w[2] * r0[0] - w[0] * r0[2],
                        v[2] + w[0] * r0[1] - w[1] * r0[0]};
  double Jw = 0.0;
  pfam_mat6 A;
  int i, j;
  (void)state;
  for (i = 0; i < 3; ++i)
    for (j = 0; j < 3; ++j)
      Jw += w[i] * J0.m[i][j] * w[j];
  assert_status(pfam_rigid_matrix(m, r0, &J0, &A, NULL), PFAM_OK);
  assert_rel(pfamt_quad(&A, v, w), m * (vc[0] * vc[0] + vc[1] * vc[1] + vc[2] * vc[2]) + Jw,
             TOL_256EPS);
}

/* Moving the matrix to the centre of mass gives diag(m, m, m, J_cg). */
static void test_translate_to_cg(void **state)
{
  pfam_mat6 A, B, W;
  int i, j;
  (void)state;
  assert_status(pfam_rigid_matrix(3.5, r0, &J0, &A, NULL), PFAM_OK);
  assert_status(pfam_translate(&A, r0, &B, NULL), PFAM_OK);
  memset(&W, 0, sizeof W);
  for (i = 0; i < 3; ++i) {
    W.m[i][i] = 3.5;
    for (j = 0; j < 3; ++j)
      W.m[3 + i][3 + j] = J0.m[i][j];
  }
  assert_mat6(&B, &W, TOL_16EPS);
}

/* Rounding-level asymmetry is accepted (and the symmetric part used). */
static void test_near_symmetric(void **state)
{
  pfam_mat3 J = J0;
  const pfam_mat3 Jup = {{{0.5, 0.0, 0.0}, {0.0, 1.0, 0.0}, {0.0, 0.0, 2.0}}};
  pfam_mat6 A, B;
  (void)state;
  assert_status(pfam_rigid_matrix(3.5, r0, &Jup, &A, NULL), PFAM_OK); /* rising diagonal */
  J.m[0][1] += 1e-15;
  assert_status(pfam_rigid_matrix(3.5, r0, &J, &A, NULL), PFAM_OK);
  assert_status(pfam_rigid_matrix(3.5, r0, &J0, &B, NULL), PFAM_OK);
  assert_mat6(&A, &B, 1e-14);
  assert_true(pfamt_asym(&A) == 0.0);
}

/* A centre of mass almost on an axis: the parallel-axis diagonal is
 * m (r_j^2 + r_k^2), not |r|^2 - r_i^2, which cancels (found by fuzz_core). */
static void test_offset_along_an_axis(void **state)
{
  const double r[3] = {0.05, 0.0, 4.86e-63};
  const pfam_mat3 J = {{{1e-300, 0, 0}, {0, 1e-300, 0}, {0, 0, 1e-300}}};
  pfam_mat6 A;
  (void)state;
  assert_status(pfam_rigid_matrix(12.0, r, &J, &A, NULL), PFAM_OK);
  assert_rel(A.m[3][3], 1e-300 + 12.0 * r[2] * r[2], TOL_16EPS);
  assert_true(fabs(A.m[3][5]) <= sqrt(A.m[3][3]) * sqrt(A.m[5][5]) * (1.0 + 1e-12));
  /* a huge mass with a tiny offset: m r^2 must not underflow in r^2 first */
  {
    const double r2[3] = {0.0, -2.35e-185, 0.0};
    assert_status(pfam_rigid_matrix(5.5e303, r2, &J, &A, NULL), PFAM_OK);
    assert_rel(A.m[3][3], 1e-300 + 5.5e303 * -2.35e-185 * -2.35e-185, 1e-14);
    assert_true(fabs(A.m[2][3]) <= sqrt(A.m[2][2]) * sqrt(A.m[3][3]) * (1.0 + 1e-12));
  }
}

static void test_bad_input(void **state)
{
  const double nonfinite[3] = {PFAMT_NAN, PFAMT_INF, -PFAMT_INF};
  pfam_mat6 A;
  int i, k;
  (void)state;
  pfamt_fill(&A, sizeof A);
  assert_status(pfam_rigid_matrix(1.0, NULL, &J0, &A, NULL), PFAM_EINVAL);
  assert_status(pfam_rigid_matrix(1.0, r0, NULL, &A, NULL), PFAM_EINVAL);
  assert_status(pfam_rigid_matrix(1.0, r0, &J0, NULL, NULL), PFAM_EINVAL);
  for (k = 0; k < 3; ++k) {
    assert_status(pfam_rigid_matrix(nonfinite[k], r0, &J0, &A, NULL), PFAM_ENONFINITE);
    for (i = 0; i < 3; ++i) {
      double r[3] = {0.1, 0.2, 0.3};
      r[i] = nonfinite[k];
      assert_status(pfam_rigid_matrix(1.0, r, &J0, &A, NULL), PFAM_ENONFINITE);
    }
    for (i = 0; i < 9; ++i) {
      pfam_mat3 J = J0;
      J.m[i / 3][i % 3] = nonfinite[k];
      assert_status(pfam_rigid_matrix(1.0, r0, &J, &A, NULL), PFAM_ENONFINITE);
    }
  }
  assert_status(pfam_rigid_matrix(0.0, r0, &J0, &A, NULL), PFAM_EDOM);
  assert_status(pfam_rigid_matrix(-1.0, r0, &J0, &A, NULL), PFAM_EDOM);
  {
    pfam_mat3 J = J0;
    J.m[0][1] += 1e-6; /* not symmetric */
    assert_status(pfam_rigid_matrix(1.0, r0, &J, &A, NULL), PFAM_ENOTSPD);
    J = J0;
    J.m[2][2] = -0.6; /* indefinite */
    assert_status(pfam_rigid_matrix(1.0, r0, &J, &A, NULL), PFAM_ENOTSPD);
    memset(&J, 0, sizeof J);
    J.m[0][0] = J.m[1][1] = 1.0; /* singular */
    assert_status(pfam_rigid_matrix(1.0, r0, &J, &A, NULL), PFAM_ENOTSPD);
    J = J0;
    J.m[0][0] = 0.0; /* the first pivot */
    assert_status(pfam_rigid_matrix(1.0, r0, &J, &A, NULL), PFAM_ENOTSPD);
    J = J0;
    J.m[1][1] = J.m[0][1] * J.m[0][1] / J.m[0][0]; /* the second pivot, exactly 0 */
    assert_status(pfam_rigid_matrix(1.0, r0, &J, &A, NULL), PFAM_ENOTSPD);
  }
  {
    const double far[3] = {1e200, 0.0, 0.0};
    assert_status(pfam_rigid_matrix(1e200, far, &J0, &A, NULL), PFAM_EDOM);
  }
  assert_untouched(&A);
}

/*
 * Positive definiteness of J_cg by its Cholesky pivots: a pivot must exceed
 * 16 eps J_jj (src/core/rigid.c, as src/core/cholesky.h), below that J_cg is singular
 * to working precision. Cases where the off-diagonal entries decide:
 * - l10 = 1 + 105/256 has an exact square, so with J11 = l10^2 + 32 ulp the
 *   second pivot is exactly 32 ulp = 16.09 eps J11, just accepted; with
 *   30 ulp = 15.09 eps J11, refused; the same for the third pivot;
 * - a second pivot at rounding level with J21 = J20 = 0, so that the third
 *   pivot alone would pass: refused all the same;
 * - every diagonal entry and the leading 2x2 minor positive, but J21 makes
 *   the whole indefinite: refused, and J21 a little smaller: accepted.
 */
static void test_definiteness_pivots(void **state)
{
  const double l10 = 1.0 + 105.0 / 256.0, ulp = DBL_EPSILON; /* ulp of J11 in [1, 2) */
  pfam_mat3 J = {{{1.0, l10, 0.0}, {l10, l10 * l10 + 32.0 * ulp, 0.0}, {0.0, 0.0, 1.0}}};
  pfam_mat6 A;
  (void)state;
  assert_true(J.m[1][1] - l10 * l10 == 32.0 * ulp); /* exact */
  assert_true(32.0 * ulp > 16.0 * DBL_EPSILON * J.m[1][1]);
  assert_true(32.0 * ulp < 16.16 * DBL_EPSILON * J.m[1][1]); /* the margin is 0.6% */
  assert_status(pfam_rigid_matrix(1.0, r0, &J, &A, NULL), PFAM_OK);
  J.m[1][1] = l10 * l10 + 30.0 * ulp;
  assert_status(pfam_rigid_matrix(1.0, r0, &J, &A, NULL), PFAM_ENOTSPD);
  /* the third pivot likewise: J20 = l10, J21 = 0 make it exactly J22 - l10^2 */
  {
    pfam_mat3 K = {{{1.0, 0.0, l10}, {0.0, 1.0, 0.0}, {l10, 0.0, l10 * l10 + 32.0 * ulp}}};
    assert_status(pfam_rigid_matrix(1.0, r0, &K, &A, NULL), PFAM_OK);
    K.m[2][2] = l10 * l10 + 30.0 * ulp;
    assert_status(pfam_rigid_matrix(1.0, r0, &K, &A, NULL), PFAM_ENOTSPD);
  }
  /* l21 = (J21 - l20 l10)/sqrt(d1): with J21 = l20 l10 = 0.27 it is 0 and
   * J = [[1, 0.9, 0.3], [0.9, 1, 0.27], [0.3, 0.27, 1]] is definite
   * (d2 = 0.91); J21 = -0.27 makes l21^2 = 0.54^2/0.19 and d2 < 0 */
  {
    pfam_mat3 K = {{{1.0, 0.9, 0.3}, {0.9, 1.0, 0.27}, {0.3, 0.27, 1.0}}};
    assert_status(pfam_rigid_matrix(1.0, r0, &K, &A, NULL), PFAM_OK);
    K.m[1][2] = K.m[2][1] = -0.27;
    assert_status(pfam_rigid_matrix(1.0, r0, &K, &A, NULL), PFAM_ENOTSPD);
  }
  /* a first pivot other than 1: l10 = J10/sqrt(J00), l20 = J20/sqrt(J00).
   * J = [[4, 0, 0.9], [0, 1, 0], [0.9, 0, 0.25]] has d2 = 0.25 - 0.2025 > 0,
   * and J22 = 0.2 makes it indefinite; the same through J10. */
  {
    pfam_mat3 K = {{{4.0, 0.0, 0.9}, {0.0, 1.0, 0.0}, {0.9, 0.0, 0.25}}};
    assert_status(pfam_rigid_matrix(1.0, r0, &K, &A, NULL), PFAM_OK);
    K.m[2][2] = 0.2;
    assert_status(pfam_rigid_matrix(1.0, r0, &K, &A, NULL), PFAM_ENOTSPD);
    memset(&K, 0, sizeof K);
    K.m[0][0] = 4.0;
    K.m[0][1] = K.m[1][0] = 0.9;
    K.m[1][1] = 0.25;
    K.m[2][2] = 1.0;
    assert_status(pfam_rigid_matrix(1.0, r0, &K, &A, NULL), PFAM_OK);
    K.m[1][1] = 0.2;
    assert_status(pfam_rigid_matrix(1.0, r0, &K, &A, NULL), PFAM_ENOTSPD);
  }
  /* rounding-level second pivot, harmless third */
  J.m[1][1] = l10 * l10 + 8.0 * ulp;
  assert_status(pfam_rigid_matrix(1.0, r0, &J, &A, NULL), PFAM_ENOTSPD);
  /* J21 decides: with J = [[1, 0.9, 0], [0.9, 1, x], [0, x, 1]], d1 = 0.19
   * and d2 = 1 - x^2/0.19 */
  {
    pfam_mat3 K = {{{1.0, 0.9, 0.0}, {0.9, 1.0, 0.44}, {0.0, 0.44, 1.0}}};
    assert_status(pfam_rigid_matrix(1.0, r0, &K, &A, NULL), PFAM_ENOTSPD); /* 0.44^2 > 0.19 */
    K.m[1][2] = K.m[2][1] = 0.43;                                          /* 0.43^2 < 0.19 */
    assert_status(pfam_rigid_matrix(1.0, r0, &K, &A, NULL), PFAM_OK);
    /* J21 = 0: J20 decides, through l20 and l21 = -l20 l10/sqrt(d1) */
    K.m[1][2] = K.m[2][1] = 0.0;
    K.m[0][2] = K.m[2][0] = 0.45; /* d2 = 1 - 0.2025 - 0.863 < 0 */
    assert_status(pfam_rigid_matrix(1.0, r0, &K, &A, NULL), PFAM_ENOTSPD);
    K.m[0][2] = K.m[2][0] = 0.3; /* d2 = 1 - 0.09 - 0.384 > 0 */
    assert_status(pfam_rigid_matrix(1.0, r0, &K, &A, NULL), PFAM_OK);
  }
}

/* The symmetric part of J_cg is what is used: a J_cg asymmetric within the
 * tolerance gives bit for bit the matrix of its symmetric part (formed here
 * as the library documents it, (J + J^T)/2), whichever triangle is off. */
static void test_symmetric_part(void **state)
{
  pfam_mat3 J = J0, S;
  pfam_mat6 A, B;
  int i, j;
  (void)state;
  J.m[0][1] += 3e-14;
  J.m[2][1] -= 5e-14;
  for (i = 0; i < 3; ++i)
    for (j = 0; j < 3; ++j)
      S.m[i][j] = 0.5 * (J.m[i][j] + J.m[j][i]);
  assert_status(pfam_rigid_matrix(3.5, r0, &J, &A, NULL), PFAM_OK);
  assert_status(pfam_rigid_matrix(3.5, r0, &S, &B, NULL), PFAM_OK);
  assert_memory_equal(&A, &B, sizeof A);
}

/* Symmetry is judged against the largest diagonal entry, whatever its size:
 * with J_cg of size 1e-6 an asymmetry of 1e-17 (1e-11 of the diagonal) is
 * refused, one of 1e-19 (1e-13) accepted. */
static void test_symmetry_scale(void **state)
{
  pfam_mat3 J = {{{1e-6, 0.0, 0.0}, {0.0, 2e-6, 0.0}, {0.0, 0.0, 3e-6}}};
  pfam_mat6 A;
  (void)state;
  J.m[1][2] = 1e-17;
  assert_status(pfam_rigid_matrix(1.0, r0, &J, &A, NULL), PFAM_ENOTSPD);
  J.m[1][2] = 1e-19;
  assert_status(pfam_rigid_matrix(1.0, r0, &J, &A, NULL), PFAM_OK);
}

/* Reads and writes stay within the arrays: r_cg followed by a NaN, and the
 * output inside a guard of sentinel bytes. */
static void test_bounds(void **state)
{
  struct {
    double r[3], after;
  } in = {{0.3, -0.1, 2.4}, 0.0};
  struct {
    unsigned char before[64];
    pfam_mat6 A;
    unsigned char after[64];
  } out;
  (void)state;
  in.after = PFAMT_NAN;
  pfamt_fill(&out, sizeof out);
  assert_status(pfam_rigid_matrix(3.5, in.r, &J0, &out.A, NULL), PFAM_OK);
  assert_true(pfamt_is_sentinel(out.before, sizeof out.before));
  assert_true(pfamt_is_sentinel(out.after, sizeof out.after));
}

/* Precedence (status.h): inputs bad in two ways at once get the first code
 * of EINVAL, ENONFINITE, EDOM, ENOTSPD. An overflowing result is PFAM_EDOM
 * even when J_cg is also not symmetric or not positive definite. */
static void test_precedence(void **state)
{
  const double far[3] = {1e200, 0.0, 0.0}, nan_r[3] = {PFAMT_NAN, 0.0, 0.0};
  pfam_mat3 asym = J0, indef = J0;
  pfam_mat6 A;
  (void)state;
  asym.m[0][1] += 1e-3;
  indef.m[2][2] = -0.6;
  pfamt_fill(&A, sizeof A);
  assert_status(pfam_rigid_matrix(1e200, far, &asym, &A, NULL), PFAM_EDOM);
  assert_status(pfam_rigid_matrix(1e200, far, &indef, &A, NULL), PFAM_EDOM);
  assert_status(pfam_rigid_matrix(-1.0, r0, &asym, &A, NULL), PFAM_EDOM);
  assert_status(pfam_rigid_matrix(-1.0, r0, &indef, &A, NULL), PFAM_EDOM);
  assert_status(pfam_rigid_matrix(1.0, nan_r, &asym, &A, NULL), PFAM_ENONFINITE);
  assert_status(pfam_rigid_matrix(-1.0, nan_r, &J0, &A, NULL), PFAM_ENONFINITE);
  assert_status(pfam_rigid_matrix(PFAMT_INF, far, &indef, &A, NULL), PFAM_ENONFINITE);
  assert_status(pfam_rigid_matrix(PFAMT_NAN, r0, &J0, NULL, NULL), PFAM_EINVAL);
  assert_untouched(&A);
  /* each alone, for contrast */
  assert_status(pfam_rigid_matrix(1.0, r0, &asym, &A, NULL), PFAM_ENOTSPD);
  assert_status(pfam_rigid_matrix(1e200, far, &J0, &A, NULL), PFAM_EDOM);
  assert_untouched(&A);
}

/* The words of each refusal (diag.h), as the front ends print them */
static void test_messages(void **state)
{
  const double r[3] = {0.0, 0.0, -0.25};
  pfam_mat3 J = {{{8.0, 0.0, 0.0}, {0.0, 7.0, 0.0}, {0.0, 0.0, 1.0}}};
  pfam_mat6 A;
  pfam_diag d = {0};
  (void)state;
  assert_status(pfam_rigid_matrix(0.0, r, &J, &A, &d), PFAM_EDOM);
  assert_diag(&d, PFAM_EDOM, "mass", "mass = 0 is not > 0");
  J.m[0][1] = 1.0;
  assert_status(pfam_rigid_matrix(9.0, r, &J, &A, &d), PFAM_ENOTSPD);
  assert_diag(&d, PFAM_ENOTSPD, "J_cg", "J_cg is not symmetric: J_cg[0][1] = 1 but J_cg[1][0] = 0");
  J.m[0][1] = 0.0;
  J.m[2][2] = -1.0;
  assert_status(pfam_rigid_matrix(9.0, r, &J, &A, &d), PFAM_ENOTSPD);
  assert_diag(&d, PFAM_ENOTSPD, "J_cg", "is not positive definite");
  J.m[1][2] = PFAMT_NAN;
  assert_status(pfam_rigid_matrix(9.0, r, &J, &A, &d), PFAM_ENONFINITE);
  assert_diag(&d, PFAM_ENONFINITE, "J_cg", "J_cg[1][2] = nan");
}

int main(void)
{
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_messages),
      cmocka_unit_test(test_eq59_literal),
      cmocka_unit_test(test_kinetic_energy),
      cmocka_unit_test(test_translate_to_cg),
      cmocka_unit_test(test_near_symmetric),
      cmocka_unit_test(test_offset_along_an_axis),
      cmocka_unit_test(test_bad_input),
      cmocka_unit_test(test_precedence),
      cmocka_unit_test(test_definiteness_pivots),
      cmocka_unit_test(test_symmetric_part),
      cmocka_unit_test(test_symmetry_scale),
      cmocka_unit_test(test_bounds),
  };
  return cmocka_run_group_tests_name("rigid", tests, NULL, NULL);
}
