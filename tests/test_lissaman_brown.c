/*
 * test_lissaman_brown.c: pfam_lissaman_brown_terms, the Lissaman-Brown
 * (1993) model, against a hand-checked case and against Barrows' flat terms.
 */
#include <math.h>

#include "pfam_test.h"

static const double PI = 3.14159265358979323846;

/*
 * The paper's arched wing (b = 3, c = 1, t = 0.15, R = 2.5, Theta = 0.611,
 * a* = Theta/4). Reference values: the formulas of the issue evaluated
 * independently (Python, double precision); m22 also by hand:
 * 1 + 2 (0.15275/0.15)^2 9 (1 - 0.0225) = 19.245, times 0.267 x 0.0225 = 0.1156.
 */
static void test_hand_checked(void **state)
{
  pfam_canopy c = pfam_canopy_make(3.0, 1.0, 0.15, 2.5, 0.611);
  pfam_terms t, ba;
  (void)state;
  assert_status(pfam_lissaman_brown_terms(&c, &t), PFAM_OK);
  assert_rel(t.m[0], 0.047752107592499995, TOL_16EPS);
  assert_rel(t.m[1], 0.1156207287290625, TOL_16EPS);
  assert_rel(t.m[2], 1.8060846869688312, TOL_16EPS);
  assert_rel(t.I[0], 1.11375, TOL_16EPS);
  assert_rel(t.I[1], 0.0695285904375406, TOL_16EPS);
  assert_rel(t.I[2], 0.040009742083125, TOL_16EPS);
  assert_abs(t.m[1], 0.1156, 5e-5); /* the hand value */
  /* the single centre sits at the arc centroid, Eq. 44 */
  assert_rel(t.a_pc, 2.5 * sin(0.611) / 0.611, TOL_2EPS);
  assert_true(t.a_rc == t.a_pc);
  /* Barrows' m22 is about twice as large on this wing (issue note: 0.11 vs 0.22) */
  assert_status(pfam_arched_terms(&c, &ba), PFAM_OK);
  assert_rel(ba.m[1] / t.m[1], 1.92, 0.01);
  /* and its roll inertia about the roll centre ten times smaller */
  assert_true(t.I[0] / ba.I[0] > 10.0);
}

/* a* = 0 (flat): the same forms as Barrows' Eqs. 34-39 with other constants:
 * 0.666 = 0.848 pi/4 (k_A), 0.267 = 0.339 pi/4 (k_B), 0.785 = pi/4,
 * and 0.0555 against 0.055 for yaw. I11 and I22 are identical. */
static void test_flat_against_barrows(void **state)
{
  pfam_canopy c = pfam_canopy_make(4.0, 1.3, 0.2, 3.0, 0.0);
  pfam_terms lb, bf;
  (void)state;
  assert_status(pfam_lissaman_brown_terms(&c, &lb), PFAM_OK);
  assert_status(pfam_flat_terms(&c, &bf), PFAM_OK);
  assert_rel(lb.m[0] / bf.m[0], 0.666 / (0.85 * PI / 4.0), TOL_16EPS);
  assert_rel(lb.m[1] / bf.m[1], 0.267 / (1.0 * PI / 4.0), TOL_16EPS);
  assert_rel(lb.m[2] / bf.m[2], 0.785 / (PI / 4.0), TOL_16EPS);
  assert_rel(lb.I[0], bf.I[0], TOL_16EPS);
  assert_rel(lb.I[1], bf.I[1], TOL_16EPS);
  assert_rel(lb.I[2] / bf.I[2], 0.0555 / 0.055, TOL_16EPS);
  assert_true(lb.a_pc == 3.0 && lb.a_rc == 3.0);
  /* with the model's own k_A = 0.848 and k_B = 0.339, Barrows' flat forms
   * give the same masses to the rounding of the published constants */
  c.k_A = 0.848;
  c.k_B = 0.339;
  assert_status(pfam_flat_terms(&c, &bf), PFAM_OK);
  assert_rel(lb.m[0], bf.m[0], 5e-4);
  assert_rel(lb.m[1], bf.m[1], 3e-3);
}

/* h* follows the canopy's option. */
static void test_hstar_option(void **state)
{
  pfam_canopy c = pfam_canopy_make(3.0, 1.0, 0.15, 2.5, 0.611);
  pfam_terms t;
  const double as = (1.0 - cos(0.611)) / (2.0 * sin(0.611));
  (void)state;
  c.hstar = PFAM_HSTAR_ARC;
  assert_status(pfam_lissaman_brown_terms(&c, &t), PFAM_OK);
  assert_rel(t.m[0], 0.666 * (1.0 + 8.0 / 3.0 * as * as) * 0.0225 * 3.0, TOL_16EPS);
  assert_rel(t.I[2], 0.0555 * (1.0 + 8.0 * as * as) * 0.0225 * 27.0, TOL_16EPS);
}

static void test_bad_input(void **state)
{
  (void)state;
  pfamt_check_bad_canopies(pfam_lissaman_brown_terms);
}

int main(void)
{
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_hand_checked),
      cmocka_unit_test(test_flat_against_barrows),
      cmocka_unit_test(test_hstar_option),
      cmocka_unit_test(test_bad_input),
  };
  return cmocka_run_group_tests_name("lissaman_brown", tests, NULL, NULL);
}
