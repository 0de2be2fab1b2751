/*
 * test_lissaman_brown.c: pfam_lissaman_brown_terms, the Lissaman-Brown
 * (1993) model, against a hand-checked case and against Barrows' flat terms.
 */
#include <math.h>

#include "pfam_test.h"

static const double PI = 3.14159265358979323846;

/*
 * The paper's arched wing (b = 3, c = 1, t = 0.15, R = 2.5, Theta = 0.611,
 * a* = Theta/4). Reference values: the model's formulas, as listed in
 * terms.h and docs/validation.md, evaluated independently (Python, double
 * precision); m22 also by hand:
 * 1 + 2 (0.15275/0.15)^2 9 (1 - 0.0225) = 19.245, times 0.267 x 0.0225 = 0.1156.
 */
static void test_hand_checked(void **state)
{
  pfam_canopy c = pfamt_canopy(3.0, 1.0, 0.15, 2.5, 0.611);
  pfam_terms t, ba;
  (void)state;
  assert_status(pfam_lissaman_brown_terms(&c, &t, NULL), PFAM_OK);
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
  /* Barrows' m22 is about twice as large on this wing (0.116 against 0.222) */
  assert_status(pfam_arched_terms(&c, &ba, NULL), PFAM_OK);
  assert_rel(ba.m[1] / t.m[1], 1.92, 0.01);
  /* and its roll inertia about the roll centre ten times smaller */
  assert_true(t.I[0] / ba.I[0] > 10.0);
}

/* a* = 0 (flat): the same forms as Barrows' Eqs. 34-39 with other constants:
 * 0.666 = 0.848 pi/4 (k_A), 0.267 = 0.339 pi/4 (k_B), 0.785 = pi/4,
 * and 0.0555 against 0.055 for yaw. I11 and I22 are identical. */
static void test_flat_against_barrows(void **state)
{
  pfam_canopy c = pfamt_canopy(4.0, 1.3, 0.2, 3.0, 0.0);
  pfam_terms lb, bf;
  (void)state;
  assert_status(pfam_lissaman_brown_terms(&c, &lb, NULL), PFAM_OK);
  assert_status(pfam_flat_terms(&c, &bf, NULL), PFAM_OK);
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
  assert_status(pfam_flat_terms(&c, &bf, NULL), PFAM_OK);
  assert_rel(lb.m[0], bf.m[0], 5e-4);
  assert_rel(lb.m[1], bf.m[1], 3e-3);
}

/* h* follows the canopy's option. */
static void test_hstar_option(void **state)
{
  pfam_canopy c = pfamt_canopy(3.0, 1.0, 0.15, 2.5, 0.611);
  pfam_terms t;
  const double as = (1.0 - cos(0.611)) / (2.0 * sin(0.611));
  (void)state;
  c.hstar = PFAM_HSTAR_ARC;
  assert_status(pfam_lissaman_brown_terms(&c, &t, NULL), PFAM_OK);
  assert_rel(t.m[0], 0.666 * (1.0 + 8.0 / 3.0 * as * as) * 0.0225 * 3.0, TOL_16EPS);
  assert_rel(t.I[2], 0.0555 * (1.0 + 8.0 * as * as) * 0.0225 * 27.0, TOL_16EPS);
}

/* The formulas of terms.h written out literally, with a*, t* and AR as
 * separate numbers (the library uses (a* b / t)^2 for (a* / t*)^2 AR^2). */
static void literal(const pfam_canopy *c, double as, pfam_terms *w)
{
  const double b = c->span, ch = c->chord, t = c->thickness;
  const double ts = t / ch, AR = b / ch, f = AR / (1.0 + AR);
  w->m[0] = 0.666 * (1.0 + 8.0 / 3.0 * as * as) * t * t * b;
  w->m[1] = 0.267 * (1.0 + 2.0 * (as / ts) * (as / ts) * AR * AR * (1.0 - ts * ts)) * t * t * ch;
  w->m[2] = 0.785 * sqrt(1.0 + 2.0 * as * as * (1.0 - ts * ts)) * f * b * ch * ch;
  w->I[0] = 0.055 * f * b * b * b * ch * ch;
  w->I[1] = 0.0308 * f * (1.0 + PI / 6.0 * (1.0 + AR) * AR * as * as * ts * ts) * pow(ch, 4.0) * b;
  w->I[2] = 0.0555 * (1.0 + 8.0 * as * as) * t * t * b * b * b;
}

/* Chords other than 1, both h* options, against the literal formulas:
 * t* = t/c and AR = b/c each enter, so a chord of 1 would hide t c for t/c.
 * The radius is the one that fits the span, R = (b - t)/(2 sin Theta).
 * Tolerance 256 eps: the literal order rounds differently. */
static void test_other_chords(void **state)
{
  const double chords[3] = {0.37, 1.9, 6.5};
  int n, h, k;
  (void)state;
  for (n = 0; n < 3; ++n)
    for (h = 0; h < 2; ++h) {
      const double ch = chords[n], th = 0.45 + 0.3 * n;
      const double as = h ? (1.0 - cos(th)) / (2.0 * sin(th)) : th / 4.0;
      pfam_canopy c;
      pfam_terms t, w;
      assert_status(pfam_canopy_from_span_angle(3.3 * ch, ch, 0.17 * ch, th, &c, NULL), PFAM_OK);
      c.hstar = (pfam_hstar)h;
      assert_status(pfam_lissaman_brown_terms(&c, &t, NULL), PFAM_OK);
      literal(&c, as, &w);
      for (k = 0; k < 3; ++k) {
        assert_rel(t.m[k], w.m[k], TOL_256EPS);
        assert_rel(t.I[k], w.I[k], TOL_256EPS);
      }
      assert_rel(t.a_pc, c.arc_radius * sin(th) / th, TOL_16EPS);
      assert_rel(c.arc_radius, 3.13 * ch / (2.0 * sin(th)), TOL_16EPS);
      assert_true(t.a_rc == t.a_pc);
    }
}

/* Every length times 2^k: masses 2^3k, inertias 2^5k, centres 2^k, bit for
 * bit, far beyond the range where the formulas' products would overflow or
 * underflow in double (the model is evaluated in extended-exponent
 * arithmetic, src/core/lissaman_brown.c). The wing: b = 4, c = 1.3, t = 0.2,
 * Theta = 0.6 and the radius that fits, R = 3.19; scaling keeps the fit. */
static void test_power_of_two_scaling(void **state)
{
  int k, i, h;
  (void)state;
  for (h = 0; h < 2; ++h)
    for (k = -300; k <= 200; k += 25) {
      pfam_canopy a, b;
      pfam_terms ta, tb;
      assert_status(pfam_canopy_from_span_angle(4.0, 1.3, 0.2, 0.6, &a, NULL), PFAM_OK);
      a.hstar = (pfam_hstar)h;
      b = a;
      b.span = ldexp(a.span, k);
      b.chord = ldexp(a.chord, k);
      b.thickness = ldexp(a.thickness, k);
      b.arc_radius = ldexp(a.arc_radius, k);
      assert_status(pfam_lissaman_brown_terms(&a, &ta, NULL), PFAM_OK);
      assert_status(pfam_lissaman_brown_terms(&b, &tb, NULL), PFAM_OK);
      for (i = 0; i < 3; ++i) {
        assert_true(tb.m[i] == ldexp(ta.m[i], 3 * k));
        assert_true(tb.I[i] == ldexp(ta.I[i], 5 * k));
      }
      assert_true(tb.a_pc == ldexp(ta.a_pc, k) && tb.a_rc == tb.a_pc);
    }
}

/*
 * No false refusal: b = 1e110, c = 1e-60, t = 1e-61, Theta = 0.5 has
 * finite terms, but (a* b/t)^2 = 1.6e340 (in m22) and (1 + AR) AR = 1e340
 * (in I22) overflow in double. The 1 + ... of both is then negligible
 * (relative 1e-206 and less), and the references are the remaining
 * products, written in an order that stays in range (for I22,
 * f (1 + AR) AR c^4 b = b^3 c^2 exactly). Tolerance 16 eps.
 */
static void test_extreme_magnitudes(void **state)
{
  const double b = 1e110, ch = 1e-60, t = 1e-61, th = 0.5, as = th / 4.0, ts = t / ch;
  pfam_canopy c = pfamt_canopy(b, ch, t, b / (2.0 * sin(th)), th);
  pfam_terms r;
  (void)state;
  assert_status(pfam_lissaman_brown_terms(&c, &r, NULL), PFAM_OK);
  assert_rel(r.m[1], 0.267 * 2.0 * (as * b) * (as * b) * (1.0 - ts * ts) * ch, TOL_16EPS);
  assert_rel(r.I[1], 0.0308 * PI / 6.0 * as * as * ts * ts * (b * ch) * (b * ch) * b, TOL_16EPS);
  assert_rel(r.I[0], 0.055 * (b * ch) * (b * ch) * b, TOL_16EPS);
  assert_rel(r.m[0], 0.666 * (1.0 + 8.0 / 3.0 * as * as) * (t * b) * t, TOL_16EPS);
}

/* Theta below 2^-64 with b/t large enough that a* b/t matters: a* = Theta/4
 * exactly for both h* options (tan(Theta/2)/2 and Theta/4 agree to 1e-200
 * there), so m22 = 0.267 (1 + 2 (Theta b/4t)^2 (1 - t*^2)) t^2 c, here with
 * Theta b/4t = 1/4: a factor 1.125 from the arch alone. The radius that
 * fits, R = (b - t)/(2 sin Theta) = 5e149, is the centre's height:
 * sin(Theta)/Theta = 1. Tolerance 16 eps. */
static void test_tiny_angle(void **state)
{
  const double th = 1e-100, b = 1e50, t = 1e-50, ch = 2e-50, ts = t / ch;
  int h;
  (void)state;
  for (h = 0; h < 2; ++h) {
    pfam_canopy c;
    pfam_terms r;
    const double q = th * b / (4.0 * t);
    assert_status(pfam_canopy_from_span_angle(b, ch, t, th, &c, NULL), PFAM_OK);
    c.hstar = (pfam_hstar)h;
    assert_status(pfam_lissaman_brown_terms(&c, &r, NULL), PFAM_OK);
    assert_rel(q, 0.25, TOL_2EPS);
    assert_rel(r.m[1], 0.267 * (1.0 + 2.0 * q * q * (1.0 - ts * ts)) * (t * t) * ch, TOL_16EPS);
    assert_rel(c.arc_radius, 5e149, TOL_2EPS);
    assert_true(r.a_pc == c.arc_radius);
  }
}

static void test_bad_input(void **state)
{
  (void)state;
  pfamt_check_bad_canopies(pfam_lissaman_brown_terms);
}

int main(void)
{
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_hand_checked),         cmocka_unit_test(test_flat_against_barrows),
      cmocka_unit_test(test_hstar_option),         cmocka_unit_test(test_other_chords),
      cmocka_unit_test(test_power_of_two_scaling), cmocka_unit_test(test_extreme_magnitudes),
      cmocka_unit_test(test_tiny_angle),           cmocka_unit_test(test_bad_input),
  };
  return cmocka_run_group_tests_name("lissaman_brown", tests, NULL, NULL);
}
