/*
 * test_arched.c: pfam_arched_terms, Eqs. 43-55, against Table 2 of Barrows
 * (2002), the paper's claims, limits and properties.
 */
#include <math.h>

#include "pfam_test.h"
#include "ref_barrows2002.h"

static const double PI = 3.14159265358979323846;

static pfam_terms arched(const pfam_canopy *c)
{
  pfam_terms t;
  assert_status(pfam_arched_terms(c, &t), PFAM_OK);
  return t;
}

static pfam_terms flat(const pfam_canopy *c)
{
  pfam_terms t;
  assert_status(pfam_flat_terms(c, &t), PFAM_OK);
  return t;
}

/* Table 2, "Approximation" column: the entries that the printed inputs
 * reproduce to half a unit in the last printed digit. */
static void test_table2(void **state)
{
  pfam_canopy c = pfamt_paper_arched();
  pfam_terms t = arched(&c);
  (void)state;
  assert_abs(t.m[2], ref_table2[REF_M33].approx, ref_table2[REF_M33].half_unit);
  assert_abs(t.I[0], ref_table2[REF_I11].approx, ref_table2[REF_I11].half_unit);
  assert_abs(t.I[1], ref_table2[REF_I22].approx, ref_table2[REF_I22].half_unit);
  assert_abs(t.a_pc, ref_table2[REF_APC].approx, ref_table2[REF_APC].half_unit);
}

/*
 * Exceptions in Table 2. Each states the paper's value, ours, the tolerance
 * that separates them and, where found, the inputs that do reproduce the
 * printed number. No constant is tuned.
 */
static void test_table2_exceptions(void **state)
{
  pfam_canopy c = pfamt_paper_arched();
  pfam_terms t = arched(&c);
  const double hs = 0.611 / 4.0;
  (void)state;

  /* m11, Eq. 51: paper 0.0478, ours 0.047866 (1.3 half-units off).
   * Tolerance one unit, 1e-4. */
  assert_rel(t.m[0], 0.85 * (1.0 + 8.0 / 3.0 * hs * hs) * PI * 0.15 * 0.15 * 3.0 / 4.0, TOL_16EPS);
  assert_abs(t.m[0], ref_table2[REF_M11].approx, 1e-4);

  /* m22, Eq. 52: paper 0.221, ours 0.22218. The paper evaluated Eq. 52 with
   * its rounded table entries m_f22 = 0.0177, I_f11 = 1.11, a_pc = 2.35,
   * which give 0.22103 and reproduce the print. Tolerance 2 units, 2e-3. */
  assert_abs(t.m[1], 0.2221794211039674, 1e-15);
  assert_abs((2.5 * 2.5 * 0.0177 + 1.11) / (2.35 * 2.35), ref_table2[REF_M22].approx,
             ref_table2[REF_M22].half_unit);
  assert_abs(t.m[1], ref_table2[REF_M22].approx, 2e-3);

  /* I33, Eq. 55: paper 0.0395, ours 0.039649 (3 half-units off); no
   * combination of printed or rounded inputs found reaches 0.0395.
   * Tolerance 2 units, 2e-4. */
  assert_rel(t.I[2], 0.055 * (1.0 + 8.0 * hs * hs) * 27.0 * 0.0225, TOL_16EPS);
  assert_abs(t.I[2], ref_table2[REF_I33].approx, 2e-4);

  /* a_rc, Eq. 50: paper 0.215, ours 0.21178. The paper used the VSAERO pitch
   * centre a_pc = 2.38 in Eq. 50 instead of Eq. 44's 2.347; that gives
   * 0.21472 and reproduces the print. Tolerance 4e-3 (8 half-units). */
  assert_abs(t.a_rc, 0.21177510899310475, 1e-15);
  {
    const pfam_terms f = flat(&c);
    const double apc_vsaero = ref_table2[REF_APC].vsaero;
    assert_abs(apc_vsaero * f.m[1] / (f.m[1] + f.I[0] / (2.5 * 2.5)), ref_table2[REF_ARC].approx,
               ref_table2[REF_ARC].half_unit);
  }
  assert_abs(t.a_rc, ref_table2[REF_ARC].approx, 4e-3);
}

/* Eq. 52 fed with Table 1's VSAERO values (and Table 2's VSAERO a_pc)
 * agrees with Table 2's VSAERO m22 within 2% (text after Eq. 52). */
static void test_eq52_with_vsaero(void **state)
{
  const double R = 2.5;
  const double m22 = (R * R * ref_table1[REF_M22].vsaero + ref_table1[REF_I11].vsaero) /
                     (ref_table2[REF_APC].vsaero * ref_table2[REF_APC].vsaero);
  (void)state;
  assert_rel(m22, ref_table2[REF_M22].vsaero, 0.02);
}

/* Eq. 45 in the VSAERO data: J_c11 = I11 + m22 a_rc^2 (Eq. 28 at O = c)
 * equals R^2 m_f22 "to three decimal places" (text after Eq. 45). */
static void test_eq45_in_vsaero_data(void **state)
{
  const double J_c11 = ref_table2[REF_I11].vsaero +
                       ref_table2[REF_M22].vsaero * ref_table2[REF_ARC].vsaero *
                           ref_table2[REF_ARC].vsaero;
  (void)state;
  assert_abs(J_c11, 2.5 * 2.5 * ref_table1[REF_M22].vsaero, 5e-4);
}

/* Eq. 53 as printed, evaluated literally, equals our product-over-sum form;
 * Eq. 48 is minimal at z = a_rc/a_pc (Eq. 49) and equals I11 there. */
static void test_eq48_to_53(void **state)
{
  pfam_canopy c = pfam_canopy_make(4.0, 1.3, 0.2, 3.1, 0.7);
  pfam_terms t = arched(&c), f = flat(&c);
  const double R = 3.1, apc = R * sin(0.7) / 0.7;
  const double arc = apc * f.m[1] / (f.m[1] + f.I[0] / (R * R)); /* Eq. 50 */
  const double apr = apc - arc;
  const double eq53 = apr * apr / (apc * apc) * R * R * f.m[1] + arc * arc / (apc * apc) * f.I[0];
  const double zmin = R * R * f.m[1] / (R * R * f.m[1] + f.I[0]); /* Eq. 49 */
  double J48_min, J48_lo, J48_hi;
  (void)state;
  assert_rel(t.a_pc, apc, TOL_2EPS);
  assert_rel(t.a_rc, arc, TOL_16EPS);
  assert_rel(t.I[0], eq53, TOL_16EPS);
  assert_rel(t.a_rc / t.a_pc, zmin, TOL_16EPS);
  J48_min = (zmin - 1) * (zmin - 1) * R * R * f.m[1] + zmin * zmin * f.I[0];
  J48_lo = (zmin - 1e-3 - 1) * (zmin - 1e-3 - 1) * R * R * f.m[1] + (zmin - 1e-3) * (zmin - 1e-3) * f.I[0];
  J48_hi = (zmin + 1e-3 - 1) * (zmin + 1e-3 - 1) * R * R * f.m[1] + (zmin + 1e-3) * (zmin + 1e-3) * f.I[0];
  assert_rel(t.I[0], J48_min, TOL_16EPS);
  assert_true(J48_lo > J48_min && J48_hi > J48_min);
  /* Eq. 52 */
  assert_rel(t.m[1], (R * R * f.m[1] + f.I[0]) / (apc * apc), TOL_16EPS);
  /* unchanged terms, Eqs. 36 and 54 */
  assert_true(t.m[2] == f.m[2] && t.I[1] == f.I[1]);
}

/* Theta = 0 returns exactly the flat terms, for both h* options. */
static void test_theta_zero_is_flat(void **state)
{
  const double radii[3] = {0.0, 2.5, 1e3};
  int i, h;
  (void)state;
  for (h = 0; h < 2; ++h)
    for (i = 0; i < 3; ++i) {
      pfam_canopy c = pfam_canopy_make(3.0, 1.0, 0.15, radii[i], 0.0);
      pfam_terms ta, tf;
      c.hstar = (pfam_hstar)h;
      ta = arched(&c);
      tf = flat(&c);
      assert_memory_equal(&ta, &tf, sizeof ta);
    }
}

/* Theta = 0 follows the flat terms' overflow rule too. */
static void test_theta_zero_overflow(void **state)
{
  pfam_canopy c = pfam_canopy_make(1e120, 1e100, 1e100, 1e120, 0.0);
  pfam_terms t;
  (void)state;
  pfamt_fill(&t, sizeof t);
  assert_status(pfam_arched_terms(&c, &t), PFAM_EDOM);
  assert_untouched(&t);
}

/* R -> infinity with the span fixed, Theta = asin(b/2R): the arched terms
 * converge to the flat ones (centres at height R), with an error of order
 * (b/R)^2. Each tenfold R must cut the error about a hundredfold. */
static void test_large_radius_limit(void **state)
{
  const double b = 3.0;
  double prev[8] = {0};
  int n, k;
  (void)state;
  for (n = 0; n < 4; ++n) {
    const double R = 10.0 * pow(10.0, n);
    pfam_canopy c = pfam_canopy_make(b, 1.0, 0.15, R, asin(b / (2.0 * R)));
    pfam_terms t = arched(&c), f = flat(&c);
    const double got[8] = {t.m[0], t.m[1], t.m[2], t.I[0], t.I[1], t.I[2], t.a_pc / R, t.a_rc / R};
    const double want[8] = {f.m[0], f.m[1], f.m[2], f.I[0], f.I[1], f.I[2], 1.0, 1.0};
    for (k = 0; k < 8; ++k) {
      const double err = fabs(got[k] / want[k] - 1.0);
      /* bounded by a constant times (b/R)^2 ... */
      assert_true(err <= 40.0 * (b / R) * (b / R));
      /* ... and actually falling like it (ignoring terms that are exact) */
      if (n > 0 && prev[k] > 1e-13)
        assert_true(err < prev[k] / 50.0);
      prev[k] = err;
    }
  }
}

/* The exact arc h* (Eq. 43, left) changes only m11 and I33, by about 0.4%
 * and 1% on the paper's wing (docs/validation.md, "h*, exact arc"). */
static void test_hstar_arc(void **state)
{
  pfam_canopy q = pfamt_paper_arched(), a = pfamt_paper_arched();
  pfam_terms tq, ta;
  const double th = 0.611, hs = (1.0 - cos(th)) / (2.0 * sin(th));
  (void)state;
  a.hstar = PFAM_HSTAR_ARC;
  tq = arched(&q);
  ta = arched(&a);
  assert_rel(ta.m[0], 0.85 * (1.0 + 8.0 / 3.0 * hs * hs) * PI * 0.15 * 0.15 * 3.0 / 4.0, TOL_16EPS);
  assert_rel(ta.I[2], 0.055 * (1.0 + 8.0 * hs * hs) * 27.0 * 0.0225, TOL_16EPS);
  assert_rel(ta.m[0] / tq.m[0] - 1.0, 0.0038, 0.05);
  assert_rel(ta.I[2] / tq.I[2] - 1.0, 0.0103, 0.05);
  assert_rel(ta.m[1], tq.m[1], TOL_2EPS);
  assert_rel(ta.I[0], tq.I[0], TOL_2EPS);
  assert_rel(ta.a_pc, tq.a_pc, TOL_2EPS);
  assert_rel(ta.a_rc, tq.a_rc, TOL_2EPS);
}

/* The semicircle, the end of Fig. 6 (R/b = 1/2, Theta = pi/2). */
static void test_semicircle(void **state)
{
  pfam_canopy c = pfam_canopy_make(3.0, 1.0, 0.15, 1.5, PI / 2.0);
  pfam_terms t = arched(&c);
  (void)state;
  assert_rel(t.a_pc, 1.5 * 2.0 / PI, TOL_2EPS);
  assert_true(t.a_rc > 0.0 && t.a_rc < t.a_pc && t.I[0] > 0.0);
}

/* Every length times s (angles fixed): masses s^3, inertias s^5, centres s. */
static void test_scaling(void **state)
{
  const double s = 0.37;
  pfam_canopy a = pfamt_paper_arched();
  pfam_canopy b = pfam_canopy_make(3.0 * s, s, 0.15 * s, 2.5 * s, 0.611);
  pfam_terms ta, tb;
  int k;
  (void)state;
  ta = arched(&a);
  tb = arched(&b);
  for (k = 0; k < 3; ++k) {
    assert_rel(tb.m[k], ta.m[k] * s * s * s, TOL_16EPS);
    assert_rel(tb.I[k], ta.I[k] * s * s * s * s * s, TOL_16EPS);
  }
  assert_rel(tb.a_pc, ta.a_pc * s, TOL_16EPS);
  assert_rel(tb.a_rc, ta.a_rc * s, TOL_16EPS);
}

/* Every length times 2^k: masses 2^3k, inertias 2^5k, centres 2^k, bit for
 * bit. Beyond 2^64 the inputs leave the fast path, so this pins the
 * extended-exponent path (src/arched.c, arched_x) to the double one: both
 * run the same operations, and scaling by a power of two is exact. From
 * 2^-300 to 2^200 every result is a normal number; at 2^-325 and 2^-350 the
 * masses are subnormal or zero, and must be rounded once, as ldexp rounds
 * them. */
static void test_power_of_two_scaling(void **state)
{
  const pfam_canopy base[3] = {pfam_canopy_make(3.0, 1.0, 0.15, 2.5, 0.611),
                               pfam_canopy_make(4.0, 1.3, 0.2, 3.1, 0.7),
                               pfam_canopy_make(7.0, 0.9, 0.3, 3.6, 1.5)};
  int n, h, k, i;
  (void)state;
  for (n = 0; n < 3; ++n)
    for (h = 0; h < 2; ++h)
      for (k = -350; k <= 200; k += 25) {
        pfam_canopy a = base[n], b;
        pfam_terms ta, tb;
        a.hstar = (pfam_hstar)h;
        a.k_A = 0.9 - 0.1 * n;
        a.k_B = 0.339 + 0.3 * n;
        b = a;
        b.span = ldexp(a.span, k);
        b.chord = ldexp(a.chord, k);
        b.thickness = ldexp(a.thickness, k);
        b.arc_radius = ldexp(a.arc_radius, k);
        ta = arched(&a);
        tb = arched(&b);
        for (i = 0; i < 3; ++i) {
          assert_true(tb.m[i] == ldexp(ta.m[i], 3 * k));
          assert_true(tb.I[i] == ldexp(ta.I[i], 5 * k));
        }
        assert_true(tb.a_pc == ldexp(ta.a_pc, k));
        assert_true(tb.a_rc == ldexp(ta.a_rc, k));
        /* k_A alone: m11 is linear in it, and nothing else depends on it */
        b = a;
        b.k_A = ldexp(a.k_A, k);
        tb = arched(&b);
        assert_true(tb.m[0] == ldexp(ta.m[0], k));
        assert_true(tb.m[1] == ta.m[1] && tb.I[0] == ta.I[0] && tb.a_rc == ta.a_rc);
      }
}

/*
 * No false refusal. b = 3, t = 0.15, c = 1 with R = 1e200 and Theta =
 * 1.425e-200 is a consistent wing (b = 2R sin(Theta) + t) whose terms are
 * finite, but R^2 m_f22 (Eq. 45) is 1.8e398. In Eqs. 50, 52, 53 the ratio
 * I_f11/(R^2 m_f22) is then 6e-399, so exactly (to double precision):
 * m22 = m_f22, I11 = I_f11, a_pc = R and a_rc = a_pc. The same for Theta =
 * 1e-300 with the consistent R = 1.425/sin(1e-300). Tolerance 16 eps: a
 * short chain of roundings.
 */
static void test_huge_radius(void **state)
{
  const double th[2] = {1.425e-200, 1e-300};
  int n, h;
  (void)state;
  for (n = 0; n < 2; ++n)
    for (h = 0; h < 2; ++h) {
      const double R = 1.425 / sin(th[n]);
      pfam_canopy c = pfam_canopy_make(3.0, 1.0, 0.15, R, th[n]);
      pfam_terms t, f;
      c.hstar = (pfam_hstar)h;
      t = arched(&c);
      f = flat(&c);
      assert_rel(2.0 * R * sin(th[n]) + 0.15, 3.0, TOL_2EPS); /* consistent */
      assert_rel(t.m[0], f.m[0], TOL_16EPS); /* h* = Theta/4 is negligible */
      assert_rel(t.m[1], f.m[1], TOL_16EPS);
      assert_rel(t.m[2], f.m[2], TOL_16EPS);
      assert_rel(t.I[0], f.I[0], TOL_16EPS);
      assert_rel(t.I[1], f.I[1], TOL_16EPS);
      assert_rel(t.I[2], f.I[2], TOL_16EPS);
      assert_rel(t.a_pc, R, TOL_16EPS);
      assert_rel(t.a_rc, R, TOL_16EPS);
    }
}

/*
 * Theta below the fast path's 2^-64, down to the smallest subnormal, where
 * halving Theta (h* of the exact arc) would round: sin(Theta)/Theta = 1 and
 * h* = Theta/4 exactly, so the terms are those at Theta = 1e-15 (fast path:
 * sin(Theta)/Theta and 1 + 8 h*^2 are 1 there too) to a rounding or two of
 * R sin(Theta)/Theta.
 */
static void test_tiny_angle(void **state)
{
  const double th[3] = {1e-30, 1e-300, 4.9406564584124654e-324};
  int n, h, k;
  (void)state;
  for (h = 0; h < 2; ++h) {
    pfam_canopy ref = pfam_canopy_make(3.0, 1.0, 0.15, 2.5, 1e-15);
    pfam_terms tr;
    ref.hstar = (pfam_hstar)h;
    tr = arched(&ref);
    for (n = 0; n < 3; ++n) {
      pfam_canopy c = ref;
      pfam_terms t;
      c.arc_half_angle = th[n];
      t = arched(&c);
      for (k = 0; k < 3; ++k) {
        assert_rel(t.m[k], tr.m[k], TOL_2EPS);
        assert_rel(t.I[k], tr.I[k], TOL_2EPS);
      }
      assert_true(t.a_pc == 2.5);
      assert_rel(t.a_pc, tr.a_pc, TOL_2EPS);
      assert_rel(t.a_rc, tr.a_rc, TOL_2EPS);
    }
  }
}

/*
 * A wing whose magnitudes are far apart: b = R = 1e200, c = 1, t = 1e-150,
 * Theta = 0.5. I_f11 = 0.055 b^3 c^2 = 5.5e598 overflows, yet every arched
 * term is finite, because I_f11/(R^2 m_f22) = 7e498 makes Eqs. 50, 52, 53
 * tend to I11 = R^2 m_f22, m22 = I_f11/a_pc^2 and a_rc = a_pc R^2
 * m_f22/I_f11 (relative corrections of 1e-499). The references are those
 * limits, written in an order that stays in range. Tolerance 16 eps.
 */
static void test_far_apart_magnitudes(void **state)
{
  const double b = 1e200, ch = 1.0, t = 1e-150, R = 1e200, th = 0.5;
  pfam_canopy c = pfam_canopy_make(b, ch, t, R, th);
  const double f = b / (b + ch), apc = R * sin(th) / th;
  pfam_terms r;
  (void)state;
  r = arched(&c);
  assert_rel(r.a_pc, apc, TOL_2EPS);
  assert_rel(r.I[0], PI / 4.0 * (R * t) * (R * t) * ch, TOL_16EPS);
  assert_rel(r.m[1], 0.055 * f * b * (b / apc) * (b / apc) * ch * ch, TOL_16EPS);
  assert_rel(r.a_rc, PI / (4.0 * 0.055 * f) * (t * apc / b) * (t / ch) * (R / b) * (R / b),
             TOL_16EPS);
  assert_rel(r.m[0], 0.85 * (1.0 + 8.0 / 3.0 * 0.125 * 0.125) * PI / 4.0 * (t * b) * t, TOL_16EPS);
  assert_rel(r.I[2], 0.055 * (1.0 + 8.0 * 0.125 * 0.125) * (b * t) * (b * t) * b, TOL_16EPS);
  /* the flat terms of the same canopy overflow (I_f11): they are refused */
  {
    pfam_terms ft;
    pfamt_fill(&ft, sizeof ft);
    assert_status(pfam_flat_terms(&c, &ft), PFAM_EDOM);
    assert_untouched(&ft);
  }
}

/*
 * Each term is checked for overflow on its own, at the edge of the range:
 * - b = R = 1.7e308, c = 1, t = 1e-320 (subnormal), Theta = 0.001: every
 *   term is finite, m33 = pi/4 b = 1.34e308 lies in [2^1023, DBL_MAX], and
 *   m22 = I_f11/a_pc^2 = 0.055 b (Theta/sin Theta)^2 c^2 although I_f11 =
 *   5e923; with c = 1.5 only m33 (3e308) overflows: refused;
 * - b = 1.3e103, c = t = 1, R = 10: with Theta = 0.1 every term is finite,
 *   I33 = 1.2e308; with Theta = 1.5 only I33 (2.6e308) overflows: refused.
 * References: Eq. 36, and Eq. 52's limit when I_f11 >> R^2 m_f22. 16 eps.
 */
static void test_each_term_at_the_edge(void **state)
{
  pfam_canopy c = pfam_canopy_make(1.7e308, 1.0, 1e-320, 1.7e308, 0.001);
  const double r = 0.001 / sin(0.001);
  pfam_terms t;
  (void)state;
  t = arched(&c);
  assert_rel(t.m[2], PI / 4.0 * 1.7e308, TOL_16EPS);
  assert_true(t.m[2] > 0x1p1023);
  assert_rel(t.m[1], 0.055 * 1.7e308 * r * r, TOL_16EPS);
  assert_rel(t.I[1], 0.0308 * 1.7e308, TOL_16EPS);
  c.chord = 1.5;
  pfamt_fill(&t, sizeof t);
  assert_status(pfam_arched_terms(&c, &t), PFAM_EDOM);
  assert_untouched(&t);
  c = pfam_canopy_make(1.3e103, 1.0, 1.0, 10.0, 0.1);
  t = arched(&c);
  assert_rel(t.I[2], 0.055 * (1.0 + 8.0 * 0.025 * 0.025) * (1.3e103 * 1.3e103) * 1.3e103,
             TOL_16EPS);
  c.arc_half_angle = 1.5;
  pfamt_fill(&t, sizeof t);
  assert_status(pfam_arched_terms(&c, &t), PFAM_EDOM);
  assert_untouched(&t);
}

/* Every input below 2^-64 (b = c = t = 2^-100, R = 2^-600, Theta = k_A =
 * k_B = 2^-70): a_pc^2 = 2^-1200 underflows in double, yet m22 =
 * (R^2 m_f22 + I_f11)/a_pc^2 = I_f11/R^2 = 0.0275 2^700 to double precision
 * (R^2 m_f22 is 2^-1570 of it). Tolerance 16 eps. */
static void test_all_inputs_tiny(void **state)
{
  pfam_canopy c = pfam_canopy_make(0x1p-100, 0x1p-100, 0x1p-100, 0x1p-600, 0x1p-70);
  pfam_terms t;
  (void)state;
  c.k_A = c.k_B = 0x1p-70;
  t = arched(&c);
  assert_rel(t.m[1], 0.055 * 0.5 * 0x1p700, TOL_16EPS);
  assert_rel(t.a_pc, 0x1p-600, TOL_2EPS);
  assert_rel(t.m[2], 0.5 * PI / 4.0 * 0x1p-300, TOL_16EPS);
  /* all near 2^-500: every term underflows, a_pc^2 = 2^-1080 too, and the
   * canopy is not refused (0/0 must not arise from a_pc^2 in double) */
  c = pfam_canopy_make(0x1p-500, 0x1p-500, 0x1p-500, 0x1p-540, 0x1p-500);
  c.k_A = c.k_B = 0x1p-500;
  t = arched(&c);
  assert_true(t.m[0] == 0.0 && t.m[1] == 0.0 && t.I[0] == 0.0);
  assert_rel(t.a_pc, 0x1p-540, TOL_2EPS);
}

static void test_bad_input(void **state)
{
  (void)state;
  pfamt_check_bad_canopies(pfam_arched_terms);
}

int main(void)
{
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_table2),
      cmocka_unit_test(test_table2_exceptions),
      cmocka_unit_test(test_eq52_with_vsaero),
      cmocka_unit_test(test_eq45_in_vsaero_data),
      cmocka_unit_test(test_eq48_to_53),
      cmocka_unit_test(test_theta_zero_is_flat),
      cmocka_unit_test(test_theta_zero_overflow),
      cmocka_unit_test(test_large_radius_limit),
      cmocka_unit_test(test_hstar_arc),
      cmocka_unit_test(test_semicircle),
      cmocka_unit_test(test_scaling),
      cmocka_unit_test(test_power_of_two_scaling),
      cmocka_unit_test(test_huge_radius),
      cmocka_unit_test(test_tiny_angle),
      cmocka_unit_test(test_far_apart_magnitudes),
      cmocka_unit_test(test_each_term_at_the_edge),
      cmocka_unit_test(test_all_inputs_tiny),
      cmocka_unit_test(test_bad_input),
  };
  return cmocka_run_group_tests_name("arched", tests, NULL, NULL);
}
