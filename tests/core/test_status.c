/*
 * test_status.c: pfam_strerror and pfam_version.
 */
#include <stdio.h>

#include "pfam_test.h"

#ifndef PFAM_CMAKE_VERSION
#  error "the build passes the CMake project version as PFAM_CMAKE_VERSION"
#endif

static void test_strerror(void **state)
{
  const pfam_status codes[9] = {PFAM_OK,    PFAM_EINVAL,  PFAM_ENONFINITE,
                                PFAM_EDOM,  PFAM_ENOTSPD, PFAM_ENOMEM,
                                PFAM_EMESH, PFAM_EIO,     PFAM_ECONVERGE};
  int i, j;
  (void)state;
  for (i = 0; i < 9; ++i) {
    assert_non_null(pfam_strerror(codes[i]));
    assert_true(strlen(pfam_strerror(codes[i])) > 0);
    assert_string_not_equal(pfam_strerror(codes[i]), "unknown status");
    for (j = 0; j < i; ++j)
      assert_string_not_equal(pfam_strerror(codes[i]), pfam_strerror(codes[j]));
  }
  assert_string_equal(pfam_strerror((pfam_status)1), "unknown status");
  assert_string_equal(pfam_strerror((pfam_status)-9), "unknown status");
  assert_string_equal(pfam_strerror((pfam_status)-1000000), "unknown status");
  assert_int_equal(PFAM_OK, 0);
  assert_int_equal(PFAM_EINVAL, -1);
  assert_int_equal(PFAM_ENONFINITE, -2);
  assert_int_equal(PFAM_EDOM, -3);
  assert_int_equal(PFAM_ENOTSPD, -4);
  assert_int_equal(PFAM_ENOMEM, -5);
  assert_int_equal(PFAM_EMESH, -6);
  assert_int_equal(PFAM_EIO, -7);
  assert_int_equal(PFAM_ECONVERGE, -8);
}

static void test_version(void **state)
{
  char want[32];
  (void)state;
  snprintf(want, sizeof want, "%d.%d.%d", PFAM_VERSION_MAJOR, PFAM_VERSION_MINOR,
           PFAM_VERSION_PATCH);
  assert_string_equal(pfam_version(), want);
  assert_string_equal(pfam_version(), PFAM_CMAKE_VERSION);
}

int main(void)
{
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_strerror),
      cmocka_unit_test(test_version),
  };
  return cmocka_run_group_tests_name("status", tests, NULL, NULL);
}
