/*
 * test_canopy.c: pfam_canopy_make and pfam_canopy_check.
 */
#include <math.h>

#include "pfam_test.h"

/* The paper's constants: k_A = 0.85, k_B = 1.0 (text after Eq. 40) and
 * h* = Theta/4 (Eq. 43). */
static void test_make(void **state)
{
  pfam_canopy c = pfam_canopy_make(3.0, 1.0, 0.15, 2.5, 0.611);
  (void)state;
  assert_true(c.span == 3.0 && c.chord == 1.0 && c.thickness == 0.15);
  assert_true(c.arc_radius == 2.5 && c.arc_half_angle == 0.611);
  assert_true(c.k_A == 0.85 && c.k_B == 1.0);
  assert_int_equal(c.hstar, PFAM_HSTAR_QUARTER_THETA);
}

/* The field name names the first offending member; untouched on success. */
static void test_field_names(void **state)
{
  static const struct {
    int member;
    double value;
    const char *name;
    pfam_status status;
  } cases[] = {
      {0, -1.0, "span", PFAM_EDOM},          {1, PFAMT_NAN, "chord", PFAM_ENONFINITE},
      {2, 2.0, "thickness", PFAM_EDOM},      {3, -1.0, "arc_radius", PFAM_EDOM},
      {4, 2.0, "arc_half_angle", PFAM_EDOM}, {5, PFAMT_INF, "k_A", PFAM_ENONFINITE},
      {6, 0.0, "k_B", PFAM_EDOM},            {7, 5.0, "hstar", PFAM_EINVAL},
  };
  size_t i;
  (void)state;
  for (i = 0; i < sizeof cases / sizeof cases[0]; ++i) {
    pfam_canopy c = pfam_canopy_make(3.0, 1.0, 0.15, 2.5, 0.611);
    const char *field = NULL;
    switch (cases[i].member) {
    case 0: c.span = cases[i].value; break;
    case 1: c.chord = cases[i].value; break;
    case 2: c.thickness = cases[i].value; break;
    case 3: c.arc_radius = cases[i].value; break;
    case 4: c.arc_half_angle = cases[i].value; break;
    case 5: c.k_A = cases[i].value; break;
    case 6: c.k_B = cases[i].value; break;
    default: c.hstar = (pfam_hstar)5; break;
    }
    assert_status(pfam_canopy_check(&c, &field), cases[i].status);
    assert_non_null(field);
    assert_string_equal(field, cases[i].name);
    assert_status(pfam_canopy_check(&c, NULL), cases[i].status);
  }
  {
    const char *field = "unchanged";
    pfam_canopy c = pfam_canopy_make(3.0, 1.0, 0.15, 2.5, 0.611);
    assert_status(pfam_canopy_check(&c, &field), PFAM_OK);
    assert_string_equal(field, "unchanged");
    assert_status(pfam_canopy_check(NULL, &field), PFAM_EINVAL);
    assert_string_equal(field, "canopy");
  }
}

/* The field of a non-finite member, for every member (the long names too). */
static void test_nonfinite_field_names(void **state)
{
  static const char *const names[7] = {"span", "chord", "thickness", "arc_radius",
                                       "arc_half_angle", "k_A", "k_B"};
  int i;
  (void)state;
  for (i = 0; i < 7; ++i) {
    pfam_canopy c = pfam_canopy_make(3.0, 1.0, 0.15, 2.5, 0.611);
    double *m[7];
    const char *field = NULL;
    m[0] = &c.span;
    m[1] = &c.chord;
    m[2] = &c.thickness;
    m[3] = &c.arc_radius;
    m[4] = &c.arc_half_angle;
    m[5] = &c.k_A;
    m[6] = &c.k_B;
    *m[i] = i % 2 ? -PFAMT_INF : PFAMT_NAN;
    assert_status(pfam_canopy_check(&c, &field), PFAM_ENONFINITE);
    assert_non_null(field);
    assert_string_equal(field, names[i]);
  }
}

/* Precedence: EINVAL before ENONFINITE before EDOM. */
static void test_precedence(void **state)
{
  pfam_canopy c = pfam_canopy_make(-1.0, PFAMT_NAN, 0.15, 2.5, 0.611);
  const char *field = NULL;
  (void)state;
  assert_status(pfam_canopy_check(&c, &field), PFAM_ENONFINITE);
  assert_string_equal(field, "chord");
  c.hstar = (pfam_hstar)3;
  assert_status(pfam_canopy_check(&c, &field), PFAM_EINVAL);
  assert_string_equal(field, "hstar");
}

int main(void)
{
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_make),
      cmocka_unit_test(test_field_names),
      cmocka_unit_test(test_precedence),
      cmocka_unit_test(test_nonfinite_field_names),
  };
  return cmocka_run_group_tests_name("canopy", tests, NULL, NULL);
}
