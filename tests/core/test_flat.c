/*
 * test_flat.c: pfam_flat_terms, Eqs. 34-39, against Table 1 of Barrows
 * (2002), the paper's accuracy claim, and properties.
 */
#include <math.h>

#include "pfam_test.h"
#include "ref_barrows2002.h"

static const double PI = 3.14159265358979323846;

static double term(const pfam_terms *t, int k)
{
  return k < 3 ? t->m[k] : t->I[k - 3];
}

/* Table 1, "Approximation" column: half a unit in the printed last digit. */
static void test_table1(void **state)
{
  pfam_canopy c = pfamt_paper_flat();
  pfam_terms t;
  int k;
  (void)state;
  assert_status(pfam_flat_terms(&c, &t, NULL), PFAM_OK);
  for (k = 0; k < 6; ++k) {
    if (k == REF_M11)
      continue; /* the one exception, below */
    assert_abs(term(&t, k), ref_table1[k].approx, ref_table1[k].half_unit);
  }
}

/*
 * Exception: Table 1 prints m_f11 = 0.0449. Eq. 34 with the printed inputs
 * (k_A = 0.85, t = 0.15, b = 3) gives 0.85 pi 0.0225 3/4 = 0.045062...,
 * 1.6 units of the printed digit away; the printed value needs
 * k_A = 0.8469. Neither k_A = 0.85 nor Lissaman and Brown's 0.848 (which
 * gives 0.04496) reaches it, so it is the paper's rounding or input. The test
 * pins our value to Eq. 34 and states the gap: 2 units (2e-4) separate them.
 */
static void test_table1_m11_exception(void **state)
{
  pfam_canopy c = pfamt_paper_flat();
  pfam_terms t;
  const double eq34 = 0.85 * PI * (0.15 * 0.15 * 3.0 / 4.0);
  (void)state;
  assert_status(pfam_flat_terms(&c, &t, NULL), PFAM_OK);
  assert_rel(t.m[0], eq34, TOL_2EPS);
  assert_rel(eq34, 0.045062219624928596, TOL_2EPS); /* independent evaluation */
  assert_abs(t.m[0], ref_table1[REF_M11].approx, 2e-4);
  assert_true(fabs(t.m[0] - ref_table1[REF_M11].approx) > ref_table1[REF_M11].half_unit);
}

/*
 * The paper's claim (text after Table 1): the approximations agree with
 * VSAERO "within about 10%" except the yaw term. Asserted as bounds on our
 * numbers; the yaw term is 30% off, and the test states that too.
 */
static void test_table1_accuracy_claim(void **state)
{
  pfam_canopy c = pfamt_paper_flat();
  pfam_terms t;
  int k;
  (void)state;
  assert_status(pfam_flat_terms(&c, &t, NULL), PFAM_OK);
  for (k = 0; k < 5; ++k)
    assert_true(fabs(term(&t, k) / ref_table1[k].vsaero - 1.0) < 0.10);
  assert_true(fabs(t.I[2] / ref_table1[REF_I33].vsaero - 1.0) > 0.25);
  assert_true(fabs(t.I[2] / ref_table1[REF_I33].vsaero - 1.0) < 0.35);
}

/* Each equation term by term, independently written, on a non-paper case. */
static void test_equations(void **state)
{
  pfam_canopy c = pfamt_canopy(8.0, 2.5, 0.4, 6.0, 0.0);
  pfam_terms t;
  const double b = 8.0, ch = 2.5, th = 0.4, AR = b / ch, S = b * ch;
  (void)state;
  c.k_A = 0.9;
  c.k_B = 0.339;
  assert_status(pfam_flat_terms(&c, &t, NULL), PFAM_OK);
  assert_rel(t.m[0], 0.9 * PI * th * th * b / 4.0, TOL_16EPS);
  assert_rel(t.m[1], 0.339 * PI * th * th * ch / 4.0, TOL_16EPS);
  assert_rel(t.m[2], AR / (1.0 + AR) * PI * ch * ch * b / 4.0, TOL_16EPS);
  assert_rel(t.I[0], 0.055 * AR / (1.0 + AR) * b * S * S, TOL_16EPS);
  assert_rel(t.I[1], 0.0308 * AR / (1.0 + AR) * ch * ch * ch * S, TOL_16EPS);
  assert_rel(t.I[2], 0.055 * b * b * b * th * th, TOL_16EPS);
  assert_true(t.a_pc == 6.0 && t.a_rc == 6.0); /* one centre at height R */
}

/* Theta does not enter the flat terms; R = 0 puts the centre at the origin. */
static void test_theta_ignored_and_r_zero(void **state)
{
  pfam_canopy a = pfamt_paper_flat(), b = pfamt_paper_flat();
  pfam_terms ta, tb;
  (void)state;
  b.arc_radius = 2.5;
  b.arc_half_angle = 0.611;
  a.arc_radius = 2.5;
  assert_status(pfam_flat_terms(&a, &ta, NULL), PFAM_OK);
  assert_status(pfam_flat_terms(&b, &tb, NULL), PFAM_OK);
  assert_memory_equal(&ta, &tb, sizeof ta);
  a.arc_radius = 0.0;
  assert_status(pfam_flat_terms(&a, &ta, NULL), PFAM_OK);
  assert_true(ta.a_pc == 0.0 && ta.a_rc == 0.0);
}

/* Every length times s: masses s^3, inertias s^5, centres s. */
static void test_scaling(void **state)
{
  const double s = 3.7;
  pfam_canopy a = pfamt_canopy(3.0, 1.0, 0.15, 2.5, 0.0);
  pfam_canopy b = pfamt_canopy(3.0 * s, s, 0.15 * s, 2.5 * s, 0.0);
  pfam_terms ta, tb;
  int k;
  (void)state;
  assert_status(pfam_flat_terms(&a, &ta, NULL), PFAM_OK);
  assert_status(pfam_flat_terms(&b, &tb, NULL), PFAM_OK);
  for (k = 0; k < 3; ++k) {
    assert_rel(tb.m[k], ta.m[k] * s * s * s, TOL_16EPS);
    assert_rel(tb.I[k], ta.I[k] * s * s * s * s * s, TOL_16EPS);
  }
  assert_rel(tb.a_pc, ta.a_pc * s, TOL_2EPS);
  assert_rel(tb.a_rc, ta.a_rc * s, TOL_2EPS);
}

/* Limits: m33 tends to strip theory pi c^2 b/4 as AR grows (Eq. 36). */
static void test_high_aspect_ratio_limit(void **state)
{
  pfam_canopy c = pfamt_canopy(1e6, 1.0, 0.15, 0.0, 0.0);
  pfam_terms t;
  (void)state;
  assert_status(pfam_flat_terms(&c, &t, NULL), PFAM_OK);
  assert_rel(t.m[2], PI * 1e6 / 4.0, 1.1e-6); /* AR/(1+AR) = 1 - 1e-6 */
}

/* m11 and m22 are linear in k_A and k_B, and nothing else depends on them. */
static void test_k_factors(void **state)
{
  pfam_canopy a = pfamt_paper_flat(), b = pfamt_paper_flat();
  pfam_terms ta, tb;
  (void)state;
  b.k_A = 2.0 * a.k_A;
  b.k_B = 0.339;
  assert_status(pfam_flat_terms(&a, &ta, NULL), PFAM_OK);
  assert_status(pfam_flat_terms(&b, &tb, NULL), PFAM_OK);
  assert_rel(tb.m[0], 2.0 * ta.m[0], TOL_2EPS);
  assert_rel(tb.m[1], 0.339 * ta.m[1], TOL_2EPS);
  assert_true(tb.m[2] == ta.m[2] && tb.I[0] == ta.I[0] && tb.I[1] == ta.I[1] && tb.I[2] == ta.I[2]);
}

/* Every length times 2^k, and k_A, k_B times 2^k: bit for bit the fast
 * path's terms, scaled. Outside [2^-64, 2^64) the inputs take the
 * extended-exponent path (src/core/flat.c), which runs the same operations. Two
 * wings: a flat one (R = 6 places its centres), and the same lengths arched
 * to Theta = 0.5 with the radius that fits their span, R = (b - t)/(2 sin
 * Theta) = 7.93 (the flat terms ignore Theta, but the wing must be valid;
 * scaling keeps it so, exactly). */
static void test_power_of_two_scaling(void **state)
{
  int k, i, n;
  (void)state;
  for (n = 0; n < 2; ++n)
    for (k = -300; k <= 200; k += 20) {
      pfam_canopy a = pfamt_canopy(8.0, 2.5, 0.4, 6.0, 0.0), b;
      pfam_terms ta, tb;
      if (n == 1)
        assert_status(pfam_canopy_from_span_angle(8.0, 2.5, 0.4, 0.5, &a, NULL), PFAM_OK);
      a.k_A = 0.9;
      a.k_B = 0.339;
      b = a;
      b.span = ldexp(a.span, k);
      b.chord = ldexp(a.chord, k);
      b.thickness = ldexp(a.thickness, k);
      b.arc_radius = ldexp(a.arc_radius, k);
      assert_status(pfam_flat_terms(&a, &ta, NULL), PFAM_OK);
      assert_status(pfam_flat_terms(&b, &tb, NULL), PFAM_OK);
      for (i = 0; i < 3; ++i) {
        assert_true(tb.m[i] == ldexp(ta.m[i], 3 * k));
        assert_true(tb.I[i] == ldexp(ta.I[i], 5 * k));
      }
      assert_true(tb.a_pc == ldexp(ta.a_pc, k) && tb.a_rc == tb.a_pc);
      b = a;
      b.k_A = ldexp(a.k_A, k);
      b.k_B = ldexp(a.k_B, -k);
      assert_status(pfam_flat_terms(&b, &tb, NULL), PFAM_OK);
      assert_true(tb.m[0] == ldexp(ta.m[0], k) && tb.m[1] == ldexp(ta.m[1], -k));
      assert_true(tb.m[2] == ta.m[2] && tb.I[0] == ta.I[0] && tb.I[2] == ta.I[2]);
    }
}

/*
 * No false refusal, no spurious underflow. b = 1e120, c = t = 1e-100 has
 * finite terms (I33 = 0.055 b^3 t^2 = 5.5e158), though b^3 = 1e360 would
 * overflow in the printed order; t = c = 1e-160 with b = 1e100 has
 * m11 = 7e-221, a normal number, though t^2 = 1e-320 is subnormal (two
 * digits). References: the same equations in an order that stays in range.
 * Tolerance 16 eps.
 */
static void test_extreme_magnitudes(void **state)
{
  pfam_canopy c = pfamt_canopy(1e120, 1e-100, 1e-100, 0.0, 0.0);
  pfam_terms t;
  double b = 1e120, ch = 1e-100, th = 1e-100;
  (void)state;
  assert_status(pfam_flat_terms(&c, &t, NULL), PFAM_OK);
  assert_rel(t.I[2], 0.055 * (b * th) * (b * th) * b, TOL_16EPS);
  assert_rel(t.I[0], 0.055 * (b * ch) * (b * ch) * b, TOL_16EPS); /* f = 1 */
  assert_rel(t.I[1], 0.0308 * (ch * b) * ch * ch * ch, TOL_16EPS);
  assert_rel(t.m[2], PI / 4.0 * (ch * b) * ch, TOL_16EPS);
  b = 1e100;
  ch = th = 1e-160;
  c = pfamt_canopy(b, ch, th, 0.0, 0.0);
  assert_status(pfam_flat_terms(&c, &t, NULL), PFAM_OK);
  assert_rel(t.m[0], 0.85 * PI / 4.0 * (th * b) * th, TOL_16EPS);
  assert_rel(t.m[2], PI / 4.0 * (ch * b) * ch, TOL_16EPS);
  assert_rel(t.I[2], 0.055 * (b * th) * (b * th) * b, TOL_16EPS);
  assert_true(t.m[1] == 0.0); /* pi/4 t^2 c = 8e-481: a true underflow */
}

static void test_bad_input(void **state)
{
  pfam_canopy c = pfamt_canopy(2e103, 1.0, 1e-100, 0.0, 0.0);
  pfam_terms t;
  (void)state;
  pfamt_check_bad_canopies(pfam_flat_terms);
  /* far beyond DBL_MAX (I33 = 5.5e1498): refused, through the slow path */
  {
    pfam_canopy h = pfamt_canopy(1e300, 1e300, 1e300, 0.0, 0.0);
    pfamt_fill(&t, sizeof t);
    assert_status(pfam_flat_terms(&h, &t, NULL), PFAM_EDOM);
    assert_untouched(&t);
  }
  /* I11 = 0.055 b S^2 = 4.4e308 overflows while the masses do not */
  pfamt_fill(&t, sizeof t);
  assert_status(pfam_flat_terms(&c, &t, NULL), PFAM_EDOM);
  assert_untouched(&t);
}

int main(void)
{
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_table1),
      cmocka_unit_test(test_table1_m11_exception),
      cmocka_unit_test(test_table1_accuracy_claim),
      cmocka_unit_test(test_equations),
      cmocka_unit_test(test_theta_ignored_and_r_zero),
      cmocka_unit_test(test_scaling),
      cmocka_unit_test(test_high_aspect_ratio_limit),
      cmocka_unit_test(test_k_factors),
      cmocka_unit_test(test_power_of_two_scaling),
      cmocka_unit_test(test_extreme_magnitudes),
      cmocka_unit_test(test_bad_input),
  };
  return cmocka_run_group_tests_name("flat", tests, NULL, NULL);
}
