/*
 * test_centres.c: pfam_centres, Eqs. 56 and 57 of Barrows (2002).
 */
#include <math.h>

#include "pfam_test.h"

/* Eqs. 56-57 recover the centres put into Eq. 27, for the model's own
 * matrix and for one moved to c from elsewhere. */
static void test_recover(void **state)
{
  pfam_canopy c = pfamt_paper_arched();
  pfam_terms t;
  const double zero[3] = {0, 0, 0}, elsewhere[3] = {0.4, -0.3, -1.9};
  const double back[3] = {-0.4, 0.3, 1.9};
  pfam_mat6 A, B;
  double pc, rc;
  (void)state;
  assert_status(pfam_arched_terms(&c, &t, NULL), PFAM_OK);
  assert_status(pfam_matrix(&t, 1.225, zero, &A, NULL), PFAM_OK);
  assert_status(pfam_centres(&A, &pc, &rc, NULL), PFAM_OK);
  assert_rel(pc, t.a_pc, TOL_2EPS);
  assert_rel(rc, t.a_rc, TOL_2EPS);

  assert_status(pfam_matrix(&t, 1.225, elsewhere, &B, NULL), PFAM_OK);
  assert_status(pfam_translate(&B, back, &B, NULL), PFAM_OK);
  assert_status(pfam_centres(&B, &pc, &rc, NULL), PFAM_OK);
  assert_rel(pc, t.a_pc, TOL_16EPS);
  assert_rel(rc, t.a_rc, TOL_256EPS);
}

/* The flat wing: both centres at the centroid, height R. */
static void test_flat(void **state)
{
  pfam_canopy c = pfamt_canopy(3.0, 1.0, 0.15, 4.0, 0.0);
  pfam_terms t;
  const double zero[3] = {0, 0, 0};
  pfam_mat6 A;
  double pc, rc;
  (void)state;
  assert_status(pfam_flat_terms(&c, &t, NULL), PFAM_OK);
  assert_status(pfam_matrix(&t, 1.0, zero, &A, NULL), PFAM_OK);
  assert_status(pfam_centres(&A, &pc, &rc, NULL), PFAM_OK);
  assert_rel(pc, 4.0, TOL_2EPS);
  assert_rel(rc, 4.0, TOL_2EPS);
}

/* Outputs may point into the matrix. */
static void test_aliasing(void **state)
{
  pfam_mat6 A;
  double want_pc, want_rc;
  (void)state;
  memset(&A, 0, sizeof A);
  A.m[0][0] = 2.0;
  A.m[0][4] = -3.0;
  A.m[1][1] = 4.0;
  A.m[1][3] = 1.0;
  assert_status(pfam_centres(&A, &want_pc, &want_rc, NULL), PFAM_OK);
  assert_status(pfam_centres(&A, &A.m[0][0], &A.m[1][1], NULL), PFAM_OK);
  assert_true(A.m[0][0] == want_pc && A.m[1][1] == want_rc);
  assert_true(want_pc == 1.5 && want_rc == 0.25);
}

/* The matrix followed by NaNs: only A_c11, A_c15, A_c22, A_c24 and the
 * finiteness scan read it, all within bounds. */
static void test_bounds(void **state)
{
  struct {
    pfam_mat6 A;
    double after[8];
  } in;
  double pc, rc;
  int i;
  (void)state;
  memset(&in.A, 0, sizeof in.A);
  in.A.m[0][0] = 2.0;
  in.A.m[0][4] = -3.0;
  in.A.m[1][1] = 4.0;
  in.A.m[1][3] = 1.0;
  for (i = 0; i < 8; ++i)
    in.after[i] = PFAMT_NAN;
  assert_status(pfam_centres(&in.A, &pc, &rc, NULL), PFAM_OK);
  assert_true(pc == 1.5 && rc == 0.25);
}

static void test_bad_input(void **state)
{
  const double zero[3] = {0, 0, 0};
  const pfam_terms t = {{0.31, 0.57, 1.93}, {0.29, 0.071, 0.043}, 2.2, 0.4};
  pfam_mat6 A;
  double pc, rc;
  int i;
  (void)state;
  assert_status(pfam_matrix(&t, 1.0, zero, &A, NULL), PFAM_OK);
  pfamt_fill(&pc, sizeof pc);
  pfamt_fill(&rc, sizeof rc);
  assert_status(pfam_centres(NULL, &pc, &rc, NULL), PFAM_EINVAL);
  assert_status(pfam_centres(&A, NULL, &rc, NULL), PFAM_EINVAL);
  assert_status(pfam_centres(&A, &pc, NULL, NULL), PFAM_EINVAL);
  for (i = 0; i < 36; ++i) {
    pfam_mat6 B = A;
    B.m[i / 6][i % 6] = i % 2 ? PFAMT_NAN : -PFAMT_INF;
    assert_status(pfam_centres(&B, &pc, &rc, NULL), PFAM_ENONFINITE);
  }
  {
    pfam_mat6 B = A;
    B.m[0][0] = 0.0;
    assert_status(pfam_centres(&B, &pc, &rc, NULL), PFAM_EDOM);
    B.m[0][0] = -1.0;
    assert_status(pfam_centres(&B, &pc, &rc, NULL), PFAM_EDOM);
    B = A;
    B.m[1][1] = 0.0;
    assert_status(pfam_centres(&B, &pc, &rc, NULL), PFAM_EDOM);
    B = A;
    B.m[0][0] = 1e-310; /* finite, but -A15/A11 overflows */
    B.m[0][4] = 1e10;
    assert_status(pfam_centres(&B, &pc, &rc, NULL), PFAM_EDOM);
    B = A;
    B.m[1][1] = 1e-310; /* and A24/A22 */
    B.m[1][3] = 1e10;
    assert_status(pfam_centres(&B, &pc, &rc, NULL), PFAM_EDOM);
  }
  /* precedence (status.h): NaN beats a bad diagonal; NULL beats both */
  {
    pfam_mat6 B = A;
    B.m[0][0] = -1.0;
    B.m[5][5] = PFAMT_NAN;
    assert_status(pfam_centres(&B, &pc, &rc, NULL), PFAM_ENONFINITE);
    assert_status(pfam_centres(&B, &pc, NULL, NULL), PFAM_EINVAL);
  }
  assert_untouched(&pc);
  assert_untouched(&rc);
}

/* The words of each refusal (diag.h), as the front ends print them */
static void test_messages(void **state)
{
  pfam_mat6 A;
  pfam_diag d = {0};
  double pc, rc;
  (void)state;
  memset(&A, 0, sizeof A);
  A.m[0][0] = 1.0;
  assert_status(pfam_centres(&A, &pc, &rc, &d), PFAM_EDOM);
  assert_diag(&d, PFAM_EDOM, "A_c", "A_c[1][1] = 0 is not > 0");
  A.m[1][1] = 1.0;
  A.m[3][5] = PFAMT_NAN;
  assert_status(pfam_centres(&A, &pc, &rc, &d), PFAM_ENONFINITE);
  assert_diag(&d, PFAM_ENONFINITE, "A_c", "A_c[3][5] = nan");
}

int main(void)
{
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_messages), cmocka_unit_test(test_recover),
      cmocka_unit_test(test_flat),     cmocka_unit_test(test_aliasing),
      cmocka_unit_test(test_bounds),   cmocka_unit_test(test_bad_input),
  };
  return cmocka_run_group_tests_name("centres", tests, NULL, NULL);
}
