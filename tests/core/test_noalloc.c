/*
 * test_noalloc.c: the library makes no heap allocation.
 *
 * This executable is linked from the library's own sources with
 * -Wl,--wrap=malloc,... so every allocation call in them lands in the
 * counters below. It drives every public function through its success and
 * error paths and asserts that the counters stay at zero. A positive control
 * shows that the counters do see a call from wrapped code. The same calls
 * must leave errno as it was (status.h): no sqrt of a negative number, no
 * ldexp or scalbn on overflow, on any path.
 */
#include <errno.h>
#include <math.h>
#include <stdlib.h>

#include "pfam_test.h"

#include "failalloc.h"
#include "internal.h" /* pfami_carlson_rd */

static void exercise(void)
{
  pfam_canopy c = pfamt_canopy(3.0, 1.0, 0.15, 2.5, 0.611), bad = c;
  pfam_terms t;
  pfam_mat6 A, B;
  const double o[3] = {0.1, -0.2, 0.3}, d[3] = {1.0, 2.0, -3.0};
  pfam_diag field;
  double pc, rc;
  int h;

  bad.span = PFAMT_NAN;
  for (h = 0; h < 2; ++h) {
    c.hstar = (pfam_hstar)h;
    assert_status(pfam_canopy_check(&c, &field), PFAM_OK);
    assert_status(pfam_canopy_check(&bad, &field), PFAM_ENONFINITE);
    assert_status(pfam_flat_terms(&c, &t, NULL), PFAM_OK);
    assert_status(pfam_flat_terms(&bad, &t, NULL), PFAM_ENONFINITE);
    assert_status(pfam_arched_terms(&bad, &t, NULL), PFAM_ENONFINITE);
    assert_status(pfam_arched_terms(&c, &t, NULL), PFAM_OK);
    assert_status(pfam_matrix(&t, 1.2, o, &A, NULL), PFAM_OK);
    assert_status(pfam_matrix(&t, -1.0, o, &A, NULL), PFAM_EDOM);
    assert_status(pfam_translate(&A, d, &B, NULL), PFAM_OK);
    assert_status(pfam_translate(NULL, d, &B, NULL), PFAM_EINVAL);
    assert_status(pfam_centres(&A, &pc, &rc, NULL), PFAM_OK);
    assert_status(pfam_centres(NULL, &pc, &rc, NULL), PFAM_EINVAL);
  }
  {
    const pfam_mat3 J = {{{1.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, {0.0, 0.0, 1.0}}};
    const double v[3] = {9.0, 0.5, 3.0}, w[3] = {0.1, 0.2, -0.1}, z[3] = {0, 0, 0};
    pfam_mat6 R;
    double a[3], b[3];
    assert_status(pfam_lissaman_brown_terms(&c, &t, NULL), PFAM_OK);
    assert_status(pfam_lissaman_brown_terms(&bad, &t, NULL), PFAM_ENONFINITE);
    assert_status(pfam_corrected_terms(&c, &t, NULL), PFAM_OK);
    assert_status(pfam_corrected_terms(&bad, &t, NULL), PFAM_ENONFINITE);
    assert_status(pfam_corrected_check(&c, &field), PFAM_OK);
    assert_status(pfam_rigid_matrix(5.0, o, &J, &R, NULL), PFAM_OK);
    assert_status(pfam_rigid_matrix(-5.0, o, &J, &R, NULL), PFAM_EDOM);
    assert_status(pfam_momentum(&A, v, w, a, b, NULL), PFAM_OK);
    assert_status(pfam_nonlinear(&A, v, w, PFAM_OMIT_MUNK, a, b, NULL), PFAM_OK);
    assert_status(pfam_nonlinear(&A, v, w, 8u, a, b, NULL), PFAM_EINVAL);
    assert_status(pfam_accelerations(&R, &A, v, w, z, z, z, 0u, a, b, NULL), PFAM_OK);
    assert_status(pfam_accelerations(&A, &A, v, w, z, z, z, 0u, a, b, NULL), PFAM_OK);
    B = R;
    B.m[0][0] = -1.0;
    assert_status(pfam_accelerations(&B, &B, v, w, z, z, z, 0u, a, b, NULL), PFAM_ENOTSPD);
    {
      pfam_mat3 K = J;
      K.m[0][0] = -1.0; /* a negative first pivot */
      assert_status(pfam_rigid_matrix(5.0, o, &K, &R, NULL), PFAM_ENOTSPD);
      K = J;
      K.m[1][1] = 0.0; /* a zero second pivot */
      assert_status(pfam_rigid_matrix(5.0, o, &K, &R, NULL), PFAM_ENOTSPD);
      K = J;
      K.m[2][2] = -1.0;
      assert_status(pfam_rigid_matrix(5.0, o, &K, &R, NULL), PFAM_ENOTSPD);
    }
  }
  {
    /* the extended-exponent paths, with an overflow and an underflow, on
     * wings whose radius fits their span (R = (b - t)/(2 sin Theta)) */
    pfam_canopy x;
    assert_status(pfam_canopy_from_span_angle(1e300, 1e300, 0.5e300, 0.5, &x, NULL), PFAM_OK);
    assert_status(pfam_arched_terms(&x, &t, NULL), PFAM_EDOM);
    assert_status(pfam_flat_terms(&x, &t, NULL), PFAM_EDOM);
    assert_status(pfam_lissaman_brown_terms(&x, &t, NULL), PFAM_EDOM);
    assert_status(pfam_canopy_from_span_angle(3.0, 1.0, 1e-200, 1e-300, &x, NULL), PFAM_OK);
    assert_status(pfam_arched_terms(&x, &t, NULL), PFAM_OK);
    assert_status(pfam_lissaman_brown_terms(&x, &t, NULL), PFAM_OK);
    /* a span near DBL_MAX, where the span rule halves its lengths */
    x = pfamt_canopy(0.99 * DBL_MAX, 1.0, 1e-310, 0.51 * DBL_MAX, 1.5707963267948966);
    assert_status(pfam_arched_terms(&x, &t, NULL), PFAM_OK);
    /* the span rule refuses, in the check and in each model */
    x = pfamt_canopy(4.0, 1.0, 0.15, 2.5, 0.611);
    assert_status(pfam_canopy_check(&x, &field), PFAM_EDOM);
    assert_status(pfam_flat_terms(&x, &t, NULL), PFAM_EDOM);
    assert_status(pfam_arched_terms(&x, &t, NULL), PFAM_EDOM);
    assert_status(pfam_lissaman_brown_terms(&x, &t, NULL), PFAM_EDOM);
  }
  {
    /* the constructors: success, each refusal, and the radius that
     * overflows and the angle that underflows at the subnormal end */
    pfam_canopy x;
    const double unit = 4.9406564584124654e-324;
    assert_status(pfam_canopy_from_span_angle(3.0, 1.0, 0.15, 0.611, &x, NULL), PFAM_OK);
    assert_status(pfam_canopy_from_span_angle(3.0, 1.0, 0.15, 0.611, NULL, NULL), PFAM_EINVAL);
    assert_status(pfam_canopy_from_span_angle(3.0, PFAMT_NAN, 0.15, 0.611, &x, NULL),
                  PFAM_ENONFINITE);
    assert_status(pfam_canopy_from_span_angle(3.0, 1.0, 0.15, 2.0, &x, NULL), PFAM_EDOM);
    assert_status(pfam_canopy_from_span_angle(3.0, 1.0, 0.15, unit, &x, NULL), PFAM_EDOM);
    assert_status(pfam_canopy_from_span_angle(3.0, 0.1, 0.15, 0.611, &x, NULL), PFAM_EDOM);
    assert_status(pfam_canopy_from_span_angle(3.0 * unit, unit, unit, 0.5235987755982988, &x, NULL),
                  PFAM_OK);
    assert_status(pfam_canopy_from_span_radius(3.0, 1.0, 0.15, 2.5, &x, NULL), PFAM_OK);
    assert_status(pfam_canopy_from_span_radius(3.0, 1.0, 0.15, DBL_MAX, &x, NULL), PFAM_OK);
    assert_status(pfam_canopy_from_span_radius(3.0, 1.0, 0.15, 2.5, NULL, NULL), PFAM_EINVAL);
    assert_status(pfam_canopy_from_span_radius(PFAMT_INF, 1.0, 0.15, 2.5, &x, NULL),
                  PFAM_ENONFINITE);
    assert_status(pfam_canopy_from_span_radius(3.0, 1.0, 0.15, 1.0, &x, NULL), PFAM_EDOM);
    assert_status(pfam_canopy_from_span_radius(3.0, 1.0, 0.15, unit, &x, NULL), PFAM_EDOM);
    assert_status(pfam_canopy_from_span_radius(1.0, 1.0, 0.9999999999999999, DBL_MAX, &x, NULL),
                  PFAM_EDOM);
    assert_status(pfam_canopy_from_span_radius(3.0, 0.1, 0.15, 2.5, &x, NULL), PFAM_EDOM);
  }
  {
    const double ax[3] = {1.5, 0.5, 0.075};
    double r;
    const double thin[3] = {1.0, 0.5, 1e-300}, huge[3] = {1e300, 1e300, 1e300};
    assert_status(pfam_ellipsoid_matrix(ax, 1.0, &A, NULL), PFAM_OK);
    assert_status(pfam_ellipsoid_matrix(thin, 0x1p1000, &A, NULL), PFAM_OK);
    assert_status(pfam_ellipsoid_matrix(thin, 1.0, &A, NULL), PFAM_EDOM);
    assert_status(pfam_ellipsoid_matrix(huge, 1.0, &A, NULL), PFAM_EDOM);
    assert_status(pfami_carlson_rd(0.0, 2.0, 1.0, &r), PFAM_OK);
    assert_status(pfami_carlson_rd(-1.0, 2.0, 1.0, &r), PFAM_EDOM);
  }
  {
    /* the enclosed air: arched, flat, nearly flat, each refusal, and an
     * overflow (the sin, tan and frexp of its paths) */
    pfam_canopy x;
    const double far[3] = {1e160, 0.0, 0.0};
    assert_status(pfam_enclosed_air_matrix(&c, 1.225, o, &A, NULL), PFAM_OK);
    assert_status(pfam_enclosed_air_matrix(&bad, 1.225, o, &A, NULL), PFAM_ENONFINITE);
    assert_status(pfam_enclosed_air_matrix(&c, -1.0, o, &A, NULL), PFAM_EDOM);
    assert_status(pfam_enclosed_air_matrix(NULL, 1.0, o, &A, NULL), PFAM_EINVAL);
    assert_status(pfam_enclosed_air_matrix(&c, 1.0, far, &A, NULL), PFAM_EDOM);
    x = pfamt_canopy(3.0, 1.0, 0.15, 0.5, 0.0);
    assert_status(pfam_enclosed_air_matrix(&x, 1.0, o, &A, NULL), PFAM_OK);
    assert_status(pfam_canopy_from_span_angle(3.0, 1.0, 0.15, 1e-3, &x, NULL), PFAM_OK);
    assert_status(pfam_enclosed_air_matrix(&x, 1.0, o, &A, NULL), PFAM_OK);
    x = pfamt_canopy(1.0, 1.0, 0.96, 1.0, 1e-310); /* R_m overflows */
    assert_status(pfam_enclosed_air_matrix(&x, 1.0, o, &A, NULL), PFAM_EDOM);
    x = pfamt_canopy(0.29, 1.0, 0.15, 0.07, 1.5707963267948966); /* R_m < t/2 */
    assert_status(pfam_enclosed_air_matrix(&x, 1.0, o, &A, NULL), PFAM_EDOM);
    assert_status(pfam_canopy_from_span_angle(3e103, 1e103, 0.15e103, 0.611, &x, NULL), PFAM_OK);
    assert_status(pfam_enclosed_air_matrix(&x, 1.0, o, &A, NULL), PFAM_EDOM);
  }
  assert_non_null(pfam_strerror(PFAM_EDOM));
  assert_non_null(pfam_version());
}

static void test_no_allocation(void **state)
{
  (void)state;
  pfamt_alloc_reset(-1);
  exercise();
  assert_int_equal(pfamt_alloc_calls, 0);
  assert_int_equal(pfamt_alloc_frees, 0);
}

/* errno is left alone, whether it was 0 or held a caller's value. */
static void test_errno_untouched(void **state)
{
  (void)state;
  errno = 0;
  exercise();
  assert_int_equal(errno, 0);
  errno = ERANGE;
  exercise();
  assert_int_equal(errno, ERANGE);
  errno = 0;
}

/* The counters work: a call from wrapped code is seen. */
static void test_positive_control(void **state)
{
  /* through volatile pointers, which the optimiser cannot pair and drop */
  void *(*volatile alloc)(size_t) = malloc;
  void (*volatile release)(void *) = free;
  void *p;
  (void)state;
  pfamt_alloc_reset(-1);
  p = alloc(16);
  release(p);
  assert_int_equal(pfamt_alloc_calls, 1);
  assert_int_equal(pfamt_alloc_frees, 1);
}

int main(void)
{
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_no_allocation),
      cmocka_unit_test(test_errno_untouched),
      cmocka_unit_test(test_positive_control),
  };
  return cmocka_run_group_tests_name("noalloc", tests, NULL, NULL);
}
