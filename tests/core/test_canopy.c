/*
 * test_canopy.c: pfam_canopy_make, the constructors and pfam_canopy_check: the
 * domain, and the words of every refusal.
 */
#include <math.h>

#include "pfam_test.h"

/* The paper's constants: k_A = 0.85, k_B = 1.0 (text after Eq. 40) and
 * h* = Theta/4 (Eq. 43); the canopy checked, the output and the diag
 * untouched on success and the output on failure. */
static void test_make(void **state)
{
  pfam_canopy c, keep;
  pfam_diag d;
  (void)state;
  pfamt_fill(&d, sizeof d);
  assert_status(pfam_canopy_make(3.0, 1.0, 0.15, 2.5, 0.611, &c, &d), PFAM_OK);
  assert_untouched(&d);
  assert_true(c.span == 3.0 && c.chord == 1.0 && c.thickness == 0.15);
  assert_true(c.arc_radius == 2.5 && c.arc_half_angle == 0.611);
  assert_true(c.k_A == 0.85 && c.k_B == 1.0);
  assert_int_equal(c.hstar, PFAM_HSTAR_QUARTER_THETA);
  assert_status(pfam_canopy_make(3.0, 1.0, 0.15, 0.0, 0.0, &c, NULL), PFAM_OK); /* flat, R = 0 */
  /* refused: a span that does not fit its arc, a NaN, a NULL output */
  pfamt_fill(&c, sizeof c);
  keep = c;
  memset(&d, 0, sizeof d);
  assert_status(pfam_canopy_make(9.0, 1.0, 0.15, 2.5, 0.611, &c, &d), PFAM_EDOM);
  assert_memory_equal(&c, &keep, sizeof c);
  assert_diag(&d, PFAM_EDOM, "span", "b = 9 does not fit 2 R sin(Theta) + t = 3.018 within 5%");
  assert_status(pfam_canopy_make(3.0, 1.0, PFAMT_NAN, 2.5, 0.611, &c, &d), PFAM_ENONFINITE);
  assert_diag(&d, PFAM_ENONFINITE, "thickness", "thickness = nan");
  assert_memory_equal(&c, &keep, sizeof c);
  assert_status(pfam_canopy_make(3.0, 1.0, 0.15, 2.5, 0.611, NULL, &d), PFAM_EINVAL);
  assert_diag(&d, PFAM_EINVAL, "out", NULL);
}

/* The words of each refusal, as every front end prints them (the programs,
 * Python and Octave test the same words) */
static void test_messages(void **state)
{
  static const struct {
    double b, c, t, R, th;
    const char *field, *message;
  } cases[] = {
      {-1.0, 1.0, 0.15, 2.5, 0.611, "span", "span = -1 is not > 0"},
      {3.0, 0.0, 0.15, 2.5, 0.611, "chord", "chord = 0 is not > 0"},
      {3.0, 1.0, 0.0, 2.5, 0.611, "thickness", "thickness = 0 is not > 0"},
      {3.0, 1.0, 1.5, 2.5, 0.611, "thickness", "thickness = 1.5 is more than the chord, 1"},
      {3.0, 1.0, 0.15, -2.5, 0.0, "arc_radius", "arc_radius = -2.5 is not >= 0 for a flat wing"},
      {3.0, 1.0, 0.15, -2.5, 0.611, "arc_radius", "arc_radius = -2.5 is not > 0"},
      {3.0, 1.0, 0.15, 0.0, 0.611, "arc_radius", "arc_radius = 0 is not > 0"},
      {3.0, 1.0, 0.15, 2.5, 2.0, "arc_half_angle", "arc_half_angle = 2 is not in [0, pi/2]"},
      {3.0, 1.0, 0.15, 2.5, -0.1, "arc_half_angle", "arc_half_angle = -0.1 is not in [0, pi/2]"},
      {0.1, 1.0, 0.15, 2.5, 0.611, "span",
       "b = 0.1 does not fit 2 R sin(Theta) + t = 3.018 within 5%"},
      {3.0, 1.0, 0.15, 2.5, PFAMT_INF, "arc_half_angle", "arc_half_angle = inf"},
      {3.0000000000000004, 1.0, 0.15, 1e300, 0.611, "span",
       "b = 3.0000000000000004 does not fit 2 R sin(Theta) + t = 1.147e+300 within 5%"},
  };
  size_t i;
  (void)state;
  for (i = 0; i < sizeof cases / sizeof cases[0]; ++i) {
    pfam_canopy c = pfamt_canopy(cases[i].b, cases[i].c, cases[i].t, cases[i].R, cases[i].th);
    pfam_diag d = {0};
    assert_true(pfam_canopy_check(&c, &d) != PFAM_OK);
    assert_string_equal(d.field, cases[i].field);
    assert_string_equal(d.message, cases[i].message);
  }
  {
    pfam_canopy c = pfamt_canopy(3.0, 1.0, 0.15, 2.5, 0.611);
    pfam_diag d = {0};
    c.k_A = -0.5;
    assert_status(pfam_canopy_check(&c, &d), PFAM_EDOM);
    assert_string_equal(d.message, "k_A = -0.5 is not > 0");
    c.k_A = 0.85;
    c.hstar = (pfam_hstar)7;
    assert_status(pfam_canopy_check(&c, &d), PFAM_EINVAL);
    assert_string_equal(d.message,
                        "hstar = 7 is not PFAM_HSTAR_QUARTER_THETA (0) or PFAM_HSTAR_ARC (1)");
    assert_status(pfam_canopy_check(NULL, &d), PFAM_EINVAL);
    assert_string_equal(d.field, "canopy");
  }
  /* the constructors' own refusals */
  {
    pfam_canopy c;
    pfam_diag d = {0};
    assert_status(pfam_canopy_from_span_angle(3.0, 1.0, 0.15, 0.0, &c, &d), PFAM_EDOM);
    assert_diag(&d, PFAM_EDOM, "arc_half_angle", "arc_half_angle = 0 is not in (0, pi/2]");
    assert_status(pfam_canopy_from_span_angle(1.0, 1.0, 2.0, 0.5, &c, &d), PFAM_EDOM);
    assert_diag(&d, PFAM_EDOM, "span", "b = 1 is not more than the thickness, 2");
    assert_status(pfam_canopy_from_span_angle(3.0, 1.0, 0.15, 4.9406564584124654e-324, &c, &d),
                  PFAM_EDOM);
    assert_diag(&d, PFAM_EDOM, "arc_half_angle", "beyond the largest double");
    assert_status(pfam_canopy_from_span_radius(6.15, 1.0, 0.15, 2.5, &c, &d), PFAM_EDOM);
    assert_diag(&d, PFAM_EDOM, "span", "b - t = 6 is more than 2 R = 5 (beyond the semicircle)");
    assert_status(pfam_canopy_from_span_radius(3.0, 1.0, 0.15, -1.0, &c, &d), PFAM_EDOM);
    assert_diag(&d, PFAM_EDOM, "arc_radius", "arc_radius = -1 is not > 0");
    /* R = 0 is refused as a radius, not read as an infinite (b - t)/2R */
    assert_status(pfam_canopy_from_span_radius(3.0, 1.0, 0.15, 0.0, &c, &d), PFAM_EDOM);
    assert_diag(&d, PFAM_EDOM, "arc_radius", "arc_radius = 0 is not > 0");
    assert_status(pfam_canopy_from_span_radius(1.0, 1.0, 0.9999999999999999, DBL_MAX, &c, &d),
                  PFAM_EDOM);
    assert_diag(&d, PFAM_EDOM, "arc_radius", "underflows to 0");
    assert_status(pfam_canopy_from_span_radius(3.0, PFAMT_NAN, 0.15, 2.5, &c, &d), PFAM_ENONFINITE);
    assert_diag(&d, PFAM_ENONFINITE, "chord", "chord = nan");
    assert_status(pfam_canopy_from_span_radius(3.0, 1.0, 0.15, -PFAMT_INF, &c, &d),
                  PFAM_ENONFINITE);
    assert_diag(&d, PFAM_ENONFINITE, "arc_radius", "arc_radius = -inf");
    assert_status(pfam_canopy_from_span_angle(3.0, 1.0, 0.15, 0.611, NULL, &d), PFAM_EINVAL);
    assert_diag(&d, PFAM_EINVAL, "out", NULL);
    /* a derived canopy the check refuses: its member, in the check's words */
    assert_status(pfam_canopy_from_span_angle(3.0, 0.1, 0.15, 0.611, &c, &d), PFAM_EDOM);
    assert_diag(&d, PFAM_EDOM, "thickness", "thickness = 0.15 is more than the chord, 0.1");
  }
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
      {0, -1.0, "span", PFAM_EDOM},
      {1, PFAMT_NAN, "chord", PFAM_ENONFINITE},
      {2, 2.0, "thickness", PFAM_EDOM},
      {3, -1.0, "arc_radius", PFAM_EDOM},
      {4, 2.0, "arc_half_angle", PFAM_EDOM},
      {5, PFAMT_INF, "k_A", PFAM_ENONFINITE},
      {6, 0.0, "k_B", PFAM_EDOM},
      {7, 5.0, "hstar", PFAM_EINVAL},
  };
  size_t i;
  (void)state;
  for (i = 0; i < sizeof cases / sizeof cases[0]; ++i) {
    pfam_canopy c = pfamt_canopy(3.0, 1.0, 0.15, 2.5, 0.611);
    pfam_diag field = {0};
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
    assert_string_equal(field.field, cases[i].name);
    assert_status(pfam_canopy_check(&c, NULL), cases[i].status);
  }
  {
    pfam_diag field;
    pfam_canopy c = pfamt_canopy(3.0, 1.0, 0.15, 2.5, 0.611);
    pfamt_fill(&field, sizeof field);
    assert_status(pfam_canopy_check(&c, &field), PFAM_OK);
    assert_untouched(&field);
    assert_status(pfam_canopy_check(NULL, &field), PFAM_EINVAL);
    assert_string_equal(field.field, "canopy");
  }
}

/* The field of a non-finite member, for every member (the long names too). */
static void test_nonfinite_field_names(void **state)
{
  static const char *const names[7] = {"span",           "chord", "thickness", "arc_radius",
                                       "arc_half_angle", "k_A",   "k_B"};
  int i;
  (void)state;
  for (i = 0; i < 7; ++i) {
    pfam_canopy c = pfamt_canopy(3.0, 1.0, 0.15, 2.5, 0.611);
    double *m[7];
    pfam_diag field = {0};
    m[0] = &c.span;
    m[1] = &c.chord;
    m[2] = &c.thickness;
    m[3] = &c.arc_radius;
    m[4] = &c.arc_half_angle;
    m[5] = &c.k_A;
    m[6] = &c.k_B;
    *m[i] = i % 2 ? -PFAMT_INF : PFAMT_NAN;
    assert_status(pfam_canopy_check(&c, &field), PFAM_ENONFINITE);
    assert_string_equal(field.field, names[i]);
  }
}

/* Precedence: EINVAL before ENONFINITE before EDOM. */
static void test_precedence(void **state)
{
  pfam_canopy c = pfamt_canopy(-1.0, PFAMT_NAN, 0.15, 2.5, 0.611);
  pfam_diag field = {0};
  (void)state;
  assert_status(pfam_canopy_check(&c, &field), PFAM_ENONFINITE);
  assert_string_equal(field.field, "chord");
  c.hstar = (pfam_hstar)3;
  assert_status(pfam_canopy_check(&c, &field), PFAM_EINVAL);
  assert_string_equal(field.field, "hstar");
}

/*
 * The span rule (canopy.h): an arched wing's span must fit its arc and tip
 * caps, L = 2 R sin(Theta) + t, to PFAM_SPAN_RTOL = 5% of b, that is
 * L/1.05 <= b <= L/0.95, and for a given b, 0.95 b <= L <= 1.05 b. Each edge
 * from both sides, moving b and moving R, for Theta from the semicircle down
 * to 1e-300 (R = 1.425/sin(Theta) keeps L = 3). "Just" is 1e-13 of the value:
 * some 450 units in the last place, beyond the check's few roundings. The
 * field named is "span", whichever member was moved.
 */
static void test_span_rule_edges(void **state)
{
  const double th[7] = {1.5707963267948966, 1.5, 1.0, 0.611, 1e-3, 1e-12, 1e-300};
  const double in = 1.0 - 1e-13, out = 1.0 + 1e-13;
  int n;
  (void)state;
  for (n = 0; n < 7; ++n) {
    const double s = sin(th[n]), R = 1.425 / s, L = 2.0 * R * s + 0.15;
    const double b_lo = L / 1.05, b_hi = L / 0.95;
    const double R_lo = (0.95 * 3.0 - 0.15) / (2.0 * s), R_hi = (1.05 * 3.0 - 0.15) / (2.0 * s);
    const double ok[6][2] = {{L, R},           {b_lo / in, R},   {b_hi * in, R},
                             {3.0, R_lo / in}, {3.0, R_hi * in}, {3.0, R}};
    const double bad[4][2] = {
        {b_lo / out, R}, {b_hi * out, R}, {3.0, R_lo / out}, {3.0, R_hi * out}};
    int k;
    assert_rel(L, 3.0, TOL_2EPS);
    for (k = 0; k < 6; ++k) {
      pfam_canopy c = pfamt_canopy(ok[k][0], 1.0, 0.15, ok[k][1], th[n]);
      pfam_diag field;
      pfamt_fill(&field, sizeof field);
      assert_status(pfam_canopy_check(&c, &field), PFAM_OK);
      assert_untouched(&field);
    }
    for (k = 0; k < 4; ++k) {
      pfam_canopy c = pfamt_canopy(bad[k][0], 1.0, 0.15, bad[k][1], th[n]);
      pfam_diag field = {0};
      assert_status(pfam_canopy_check(&c, &field), PFAM_EDOM);
      assert_string_equal(field.field, "span");
      assert_status(pfam_canopy_check(&c, NULL), PFAM_EDOM);
    }
  }
}

/* A flat wing has no arc: any R, any span. */
static void test_span_rule_flat(void **state)
{
  const double radii[6] = {0.0, 4.9406564584124654e-324, 1e-300, 2.5, 1e300, DBL_MAX};
  const double spans[3] = {1e-300, 3.0, 1e300};
  int i, j;
  (void)state;
  for (i = 0; i < 6; ++i)
    for (j = 0; j < 3; ++j) {
      pfam_canopy c = pfamt_canopy(spans[j], 1.0, 1e-300, radii[i], 0.0);
      assert_status(pfam_canopy_check(&c, NULL), PFAM_OK);
    }
}

/*
 * The span rule comes last: after the non-finite members (ENONFINITE) and
 * the unknown enum (EINVAL), as the status order says, and also after every
 * other domain check (EDOM), so that the field named is the other member.
 * The wing: b = 4 against its arc's 3.018 (25% off).
 */
static void test_span_precedence(void **state)
{
  static const struct {
    int member;
    double value;
    const char *name;
    pfam_status status;
  } cases[] = {
      {-1, 0.0, "span", PFAM_EDOM}, /* the span rule alone */
      {0, -4.0, "span", PFAM_EDOM}, /* b <= 0: the first check, the same name */
      {1, 0.0, "chord", PFAM_EDOM},
      {2, 2.0, "thickness", PFAM_EDOM},
      {3, -2.5, "arc_radius", PFAM_EDOM},
      {3, 0.0, "arc_radius", PFAM_EDOM}, /* R = 0 with Theta > 0 */
      {4, 1.6, "arc_half_angle", PFAM_EDOM},
      {5, 0.0, "k_A", PFAM_EDOM},
      {6, -1.0, "k_B", PFAM_EDOM},
      {3, PFAMT_INF, "arc_radius", PFAM_ENONFINITE},
      {6, PFAMT_NAN, "k_B", PFAM_ENONFINITE},
      {7, 0.0, "hstar", PFAM_EINVAL},
  };
  size_t i;
  (void)state;
  for (i = 0; i < sizeof cases / sizeof cases[0]; ++i) {
    pfam_canopy c = pfamt_canopy(4.0, 1.0, 0.15, 2.5, 0.611);
    pfam_diag field = {0};
    switch (cases[i].member) {
    case 0: c.span = cases[i].value; break;
    case 1: c.chord = cases[i].value; break;
    case 2: c.thickness = cases[i].value; break;
    case 3: c.arc_radius = cases[i].value; break;
    case 4: c.arc_half_angle = cases[i].value; break;
    case 5: c.k_A = cases[i].value; break;
    case 6: c.k_B = cases[i].value; break;
    case 7: c.hstar = (pfam_hstar)-1; break;
    default: break;
    }
    assert_status(pfam_canopy_check(&c, &field), cases[i].status);
    assert_string_equal(field.field, cases[i].name);
  }
}

/* A flat wing has no span rule, so b <= 0 meets only the first check:
 * "span" and PFAM_EDOM from it alone, and the models refuse it. */
static void test_flat_span(void **state)
{
  const double spans[3] = {0.0, -1.0, -DBL_MAX};
  int i;
  (void)state;
  for (i = 0; i < 3; ++i) {
    pfam_canopy c = pfamt_canopy(spans[i], 1.0, 0.15, 2.5, 0.0);
    pfam_diag field = {0};
    pfam_terms t;
    assert_status(pfam_canopy_check(&c, &field), PFAM_EDOM);
    assert_string_equal(field.field, "span");
    memset(&t, PFAMT_SENTINEL, sizeof t);
    assert_status(pfam_flat_terms(&c, &t, NULL), PFAM_EDOM);
    assert_status(pfam_arched_terms(&c, &t, NULL), PFAM_EDOM);
    assert_untouched(&t);
  }
}

/*
 * A span near DBL_MAX: b = 0.99 DBL_MAX, Theta = pi/2 and R = 0.51 DBL_MAX
 * are consistent (L = 2R + t = 1.02 DBL_MAX, 3% from b), though L itself
 * overflows in double; so is b = DBL_MAX with t = 0.96 DBL_MAX and
 * 2 R sin(Theta) = 0.06 DBL_MAX, where 2 R sin(Theta) + t overflows. Just
 * outside, L = 1.05 DBL_MAX against b = 0.99 DBL_MAX is refused.
 */
static void test_span_rule_near_dbl_max(void **state)
{
  pfam_canopy c = pfamt_canopy(0.99 * DBL_MAX, 1.0, 1e-310, 0.51 * DBL_MAX, 1.5707963267948966);
  pfam_diag field = {0};
  (void)state;
  assert_status(pfam_canopy_check(&c, &field), PFAM_OK);
  c = pfamt_canopy(DBL_MAX, DBL_MAX, 0.96 * DBL_MAX, 0.03 * DBL_MAX, 1.5707963267948966);
  assert_status(pfam_canopy_check(&c, &field), PFAM_OK);
  c = pfamt_canopy(0.99 * DBL_MAX, 1.0, 1e-310, 0.525 * DBL_MAX, 1.5707963267948966);
  assert_status(pfam_canopy_check(&c, &field), PFAM_EDOM);
  assert_string_equal(field.field, "span");
}

/* What a constructor returns: the given members as given, the paper's
 * constants, and a canopy the check accepts. */
static void assert_made(const pfam_canopy *c, double b, double ch, double t)
{
  pfam_diag field;
  pfamt_fill(&field, sizeof field);
  assert_true(c->span == b && c->chord == ch && c->thickness == t);
  assert_true(c->k_A == 0.85 && c->k_B == 1.0);
  assert_int_equal(c->hstar, PFAM_HSTAR_QUARTER_THETA);
  assert_status(pfam_canopy_check(c, &field), PFAM_OK);
  assert_untouched(&field);
}

/*
 * pfam_canopy_from_span_angle: R = (b - t)/(2 sin Theta). References from
 * the exact doubles, to 50 digits (mpmath): the paper's b, t and Theta give
 * R = 2.85/(2 sin 0.611) = 2.48393364894602168 (not the printed 2.5, whose
 * wing spans 3.018); the semicircle R = (b - t)/2; Theta = 1e-300 gives
 * R = 1.425e300; and a wing of span 1e-15 at the smallest subnormal Theta,
 * R = 9.614e307. Tolerance 2 eps: R is rounded twice (b - t, the quotient)
 * after sin.
 */
static void test_from_span_angle(void **state)
{
  static const struct {
    double b, ch, t, th, R;
  } cases[] = {
      {3.0, 1.0, 0.15, 0.611, 2.4839336489460216845},
      {3.0, 1.0, 0.15, 1.5707963267948966, 1.4250000000000000028},
      {8.0, 2.5, 0.4, 0.5, 7.9261526431472550828},
      {7.0, 0.9, 0.3, 1.5, 3.3584128692265284539},
      {3.0, 1.0, 0.15, 1e-8, 142499999.99999999967},
      {3.0, 1.0, 0.15, 1e-300, 1.4249999999999999671e300},
      {1e-15, 1e-16, 5e-17, 4.9406564584124654e-324, 9.6141070320972551687e307},
  };
  size_t i;
  (void)state;
  for (i = 0; i < sizeof cases / sizeof cases[0]; ++i) {
    pfam_canopy c;
    assert_status(
        pfam_canopy_from_span_angle(cases[i].b, cases[i].ch, cases[i].t, cases[i].th, &c, NULL),
        PFAM_OK);
    assert_made(&c, cases[i].b, cases[i].ch, cases[i].t);
    assert_true(c.arc_half_angle == cases[i].th);
    assert_rel(c.arc_radius, cases[i].R, TOL_2EPS);
  }
}

/*
 * pfam_canopy_from_span_radius: Theta = asin((b - t)/(2R)). The paper's R =
 * 2.5 with the span its arc gives, b = 5 sin(0.611) + 0.15 = 3.0184341077400627
 * (the double nearest), returns Theta = 0.611 to 1e-15 (exactly: 0.611 -
 * 1.2e-17, mpmath); b - t = 2R is the semicircle, pi/2 exactly; R = 1e300
 * gives Theta = 1.425e-300; and R = DBL_MAX, where 2R overflows, Theta =
 * 7.927e-309 (subnormal).
 */
static void test_from_span_radius(void **state)
{
  static const struct {
    double b, ch, t, R, th;
  } cases[] = {
      {3.0184341077400627, 1.0, 0.15, 2.5, 0.61099999999999997491},
      {3.0, 1.0, 0.15, 1.425, 1.5707963267948966192},
      {3.0, 1.0, 0.15, 1e300, 1.425e-300},
      {3.0, 1.0, 0.15, DBL_MAX, 7.9268256209319058e-309},
  };
  size_t i;
  pfam_canopy c;
  (void)state;
  for (i = 0; i < sizeof cases / sizeof cases[0]; ++i) {
    assert_status(
        pfam_canopy_from_span_radius(cases[i].b, cases[i].ch, cases[i].t, cases[i].R, &c, NULL),
        PFAM_OK);
    assert_made(&c, cases[i].b, cases[i].ch, cases[i].t);
    assert_true(c.arc_radius == cases[i].R);
    if (cases[i].th >= DBL_MIN)
      assert_rel(c.arc_half_angle, cases[i].th, TOL_2EPS);
    else
      assert_rel(c.arc_half_angle, cases[i].th, 0x1p-50); /* 52 bits less 2 */
  }
  assert_status(pfam_canopy_from_span_radius(3.0184341077400627, 1.0, 0.15, 2.5, &c, NULL),
                PFAM_OK);
  assert_abs(c.arc_half_angle, 0.611, 1e-15);
  assert_status(pfam_canopy_from_span_radius(3.0, 1.0, 0.15, 1.425, &c, NULL), PFAM_OK);
  assert_true(c.arc_half_angle == 1.5707963267948966); /* asin(1), the check's own pi/2 */
}

/*
 * Round trips: Theta -> R -> Theta and R -> Theta -> R. The angle from the
 * radius is as well conditioned as asin: its error is a few eps times
 * tan(Theta)/Theta, which grows to 9.4 at Theta = 1.5 (tolerance 16 eps times
 * that); the radius back from it is within 4 eps.
 */
static void test_constructor_round_trips(void **state)
{
  const double th[8] = {1e-300, 1e-20, 1e-8, 0.1, 0.611, 1.0, 1.5, 1.5707963267948966};
  const double dims[3][3] = {{3.0, 1.0, 0.15}, {8.0, 2.5, 0.4}, {1e-200, 1e-201, 3e-202}};
  int n, d;
  (void)state;
  for (d = 0; d < 3; ++d)
    for (n = 0; n < 8; ++n) {
      const double b = dims[d][0], ch = dims[d][1], t = dims[d][2];
      const double cond = n < 7 ? tan(th[n]) / th[n] : 1.0;
      pfam_canopy a, r, a2;
      assert_status(pfam_canopy_from_span_angle(b, ch, t, th[n], &a, NULL), PFAM_OK);
      assert_status(pfam_canopy_from_span_radius(b, ch, t, a.arc_radius, &r, NULL), PFAM_OK);
      assert_made(&r, b, ch, t);
      assert_true(r.arc_radius == a.arc_radius);
      assert_rel(r.arc_half_angle, th[n], TOL_16EPS * cond);
      assert_status(pfam_canopy_from_span_angle(b, ch, t, r.arc_half_angle, &a2, NULL), PFAM_OK);
      assert_rel(a2.arc_radius, a.arc_radius, 4.0 * DBL_EPSILON);
    }
}

/*
 * Refusals, each with the output untouched (sentinel): NULL out (EINVAL,
 * before a NaN), NaN and Inf in each argument (ENONFINITE, before any
 * domain fault), and the domain (EDOM): b <= t, Theta <= 0 or > pi/2, R <= 0,
 * b - t > 2R (more than the semicircle), a radius that overflows (Theta
 * subnormal with b = 3), an angle that underflows (R so large that (b - t)/2R
 * is below the smallest subnormal), and members the check refuses
 * (c <= 0, t > c, t <= 0).
 */
static void test_constructor_refusals(void **state)
{
  const double half_pi = 1.5707963267948966;
  const double nonfinite[3] = {PFAMT_NAN, PFAMT_INF, -PFAMT_INF};
  static const double angle_edom[][4] = {
      {3.0, 1.0, 3.0, 0.611}, /* b = t */
      {3.0, 4.0, 3.5, 0.611}, /* b < t */
      {3.0, 1.0, 0.15, 0.0},  /* flat: not an arc */
      {3.0, 1.0, 0.15, -0.0},
      {3.0, 1.0, 0.15, -1e-300},
      {3.0, 1.0, 0.15, 1.5707963267948968},      /* just beyond pi/2 */
      {3.0, 1.0, 0.15, 4.9406564584124654e-324}, /* R = 2.9e323 overflows */
      {3.0, 0.0, 0.15, 0.611},                   /* chord */
      {3.0, 0.1, 0.15, 0.611},                   /* t > c */
      {3.0, 1.0, 0.0, 0.611},                    /* t = 0 */
      {3.0, 1.0, -0.15, 0.611},                  /* t < 0 */
      {DBL_MAX, 1.0, -DBL_MAX, 0.611},           /* t < 0, b - t overflows */
  };
  static const double radius_edom[][4] = {
      {3.0, 1.0, 3.0, 2.5},                      /* b = t */
      {3.0, 4.0, 3.5, 2.5},                      /* b < t */
      {3.0, 1.0, 0.15, 0.0},                     /* R = 0 */
      {3.0, 1.0, 0.15, -2.5},                    /* R < 0 */
      {3.0, 1.0, 0.15, 1.4249999},               /* b - t > 2R */
      {3.0, 1.0, 0.15, 1e-300},                  /* (b - t)/2R = 1.4e300 */
      {3.0, 1.0, 0.15, 4.9406564584124654e-324}, /* (b - t)/2R overflows */
      {1.0, 1.0, 0.9999999999999999, DBL_MAX},   /* Theta underflows to 0 */
      {3.0, 0.0, 0.15, 2.5},                     /* chord */
      {3.0, 0.1, 0.15, 2.5},                     /* t > c */
      {3.0, 1.0, 0.0, 2.5},                      /* t = 0 */
      {3.0, 1.0, -0.15, 2.5},                    /* t < 0 */
  };
  pfam_canopy c;
  size_t i;
  int k, m;
  (void)state;
  assert_status(pfam_canopy_from_span_angle(3.0, 1.0, 0.15, 0.611, NULL, NULL), PFAM_EINVAL);
  assert_status(pfam_canopy_from_span_radius(3.0, 1.0, 0.15, 2.5, NULL, NULL), PFAM_EINVAL);
  assert_status(pfam_canopy_from_span_angle(PFAMT_NAN, 1.0, 0.15, 0.611, NULL, NULL), PFAM_EINVAL);
  assert_status(pfam_canopy_from_span_radius(3.0, PFAMT_NAN, 0.15, -1.0, NULL, NULL), PFAM_EINVAL);
  for (k = 0; k < 3; ++k)
    for (m = 0; m < 4; ++m) {
      double v[4] = {3.0, 1.0, 0.15, 0.611};
      v[m] = nonfinite[k];
      pfamt_fill(&c, sizeof c);
      assert_status(pfam_canopy_from_span_angle(v[0], v[1], v[2], v[3], &c, NULL), PFAM_ENONFINITE);
      assert_untouched(&c);
      v[3] = m == 3 ? nonfinite[k] : 2.5;
      assert_status(pfam_canopy_from_span_radius(v[0], v[1], v[2], v[3], &c, NULL),
                    PFAM_ENONFINITE);
      assert_untouched(&c);
      /* before the domain: with b < t and a negative angle or radius too */
      v[0] = m == 0 ? nonfinite[k] : 0.1;
      v[3] = m == 3 ? nonfinite[k] : -1.0;
      assert_status(pfam_canopy_from_span_angle(v[0], v[1], v[2], v[3], &c, NULL), PFAM_ENONFINITE);
      assert_status(pfam_canopy_from_span_radius(v[0], v[1], v[2], v[3], &c, NULL),
                    PFAM_ENONFINITE);
      assert_untouched(&c);
    }
  for (i = 0; i < sizeof angle_edom / sizeof angle_edom[0]; ++i) {
    const double *v = angle_edom[i];
    pfamt_fill(&c, sizeof c);
    if (pfam_canopy_from_span_angle(v[0], v[1], v[2], v[3], &c, NULL) != PFAM_EDOM) {
      print_error("from_span_angle case %u: want PFAM_EDOM\n", (unsigned)i);
      fail();
    }
    assert_untouched(&c);
  }
  for (i = 0; i < sizeof radius_edom / sizeof radius_edom[0]; ++i) {
    const double *v = radius_edom[i];
    pfamt_fill(&c, sizeof c);
    if (pfam_canopy_from_span_radius(v[0], v[1], v[2], v[3], &c, NULL) != PFAM_EDOM) {
      print_error("from_span_radius case %u: want PFAM_EDOM\n", (unsigned)i);
      fail();
    }
    assert_untouched(&c);
  }
  /* the edges, from the inside: pi/2 itself, b - t = 2R, and the radius
   * 1.425e308 just below DBL_MAX */
  assert_status(pfam_canopy_from_span_angle(3.0, 1.0, 0.15, half_pi, &c, NULL), PFAM_OK);
  assert_status(pfam_canopy_from_span_angle(3.0, 1.0, 0.15, 1e-308, &c, NULL), PFAM_OK);
  assert_rel(c.arc_radius, 1.425e308, TOL_2EPS);
  assert_status(pfam_canopy_from_span_radius(3.0, 1.0, 0.15, 1.425, &c, NULL), PFAM_OK);
}

/*
 * Lengths times 2^k, k = -1000 ... 1000 (Theta fixed): the radius scales
 * exactly, R(2^k b, ...) = 2^k R, and the angle from a scaled radius is
 * the same bit for bit, up to R = 2.5 2^1000, where 2R would overflow.
 * Below the normal range, a wing of 3, 1 and 1 units of the smallest
 * subnormal (b, c, t) at Theta = pi/6 has the exact radius of 2 units (b - t
 * = 2R sin(Theta) to the unit): both constructors must find it, though b/2
 * and t/2 are not representable there.
 */
static void test_constructor_scaling(void **state)
{
  const double th[3] = {0.611, 1.0, 1.5707963267948966};
  const double unit = 4.9406564584124654e-324;
  pfam_canopy a, b;
  int n, k;
  (void)state;
  for (n = 0; n < 3; ++n) {
    pfam_canopy a0, r0;
    assert_status(pfam_canopy_from_span_angle(3.0, 1.0, 0.15, th[n], &a0, NULL), PFAM_OK);
    assert_status(pfam_canopy_from_span_radius(3.0, 1.0, 0.15, 2.5, &r0, NULL), PFAM_OK);
    for (k = -1000; k <= 1000; k += 20) {
      assert_status(pfam_canopy_from_span_angle(ldexp(3.0, k), ldexp(1.0, k), ldexp(0.15, k), th[n],
                                                &a, NULL),
                    PFAM_OK);
      assert_true(a.arc_radius == ldexp(a0.arc_radius, k));
      assert_status(pfam_canopy_from_span_radius(ldexp(3.0, k), ldexp(1.0, k), ldexp(0.15, k),
                                                 ldexp(2.5, k), &b, NULL),
                    PFAM_OK);
      assert_true(b.arc_half_angle == r0.arc_half_angle);
    }
  }
  assert_status(pfam_canopy_from_span_angle(3.0 * unit, unit, unit, 0.5235987755982988, &a, NULL),
                PFAM_OK);
  assert_true(a.arc_radius == 2.0 * unit);
  assert_status(pfam_canopy_from_span_radius(3.0 * unit, unit, unit, 2.0 * unit, &b, NULL),
                PFAM_OK);
  assert_rel(b.arc_half_angle, 0.5235987755982988, TOL_2EPS); /* asin(1/2) */
}

int main(void)
{
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_make),
      cmocka_unit_test(test_messages),
      cmocka_unit_test(test_field_names),
      cmocka_unit_test(test_flat_span),
      cmocka_unit_test(test_precedence),
      cmocka_unit_test(test_nonfinite_field_names),
      cmocka_unit_test(test_span_rule_edges),
      cmocka_unit_test(test_span_rule_flat),
      cmocka_unit_test(test_span_precedence),
      cmocka_unit_test(test_span_rule_near_dbl_max),
      cmocka_unit_test(test_from_span_angle),
      cmocka_unit_test(test_from_span_radius),
      cmocka_unit_test(test_constructor_round_trips),
      cmocka_unit_test(test_constructor_refusals),
      cmocka_unit_test(test_constructor_scaling),
  };
  return cmocka_run_group_tests_name("canopy", tests, NULL, NULL);
}
