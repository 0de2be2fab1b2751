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
  assert_status(pfam_arched_terms(c, &t, NULL), PFAM_OK);
  return t;
}

static pfam_terms flat(const pfam_canopy *c)
{
  pfam_terms t;
  assert_status(pfam_flat_terms(c, &t, NULL), PFAM_OK);
  return t;
}

/* The arched wing of span b, chord ch, thickness t and half-angle th, with
 * the radius that fits: R = (b - t)/(2 sin th) (canopy.h). */
static pfam_canopy fitted(double b, double ch, double t, double th)
{
  pfam_canopy c;
  assert_status(pfam_canopy_from_span_angle(b, ch, t, th, &c, NULL), PFAM_OK);
  return c;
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
  const double J_c11 = ref_table2[REF_I11].vsaero + ref_table2[REF_M22].vsaero *
                                                        ref_table2[REF_ARC].vsaero *
                                                        ref_table2[REF_ARC].vsaero;
  (void)state;
  assert_abs(J_c11, 2.5 * 2.5 * ref_table1[REF_M22].vsaero, 5e-4);
}

/* Eq. 53 as printed, evaluated literally, equals our product-over-sum form;
 * Eq. 48 is minimal at z = a_rc/a_pc (Eq. 49) and equals I11 there. */
static void test_eq48_to_53(void **state)
{
  pfam_canopy c = fitted(4.0, 1.3, 0.2, 0.7); /* R = 2.949 */
  pfam_terms t = arched(&c), f = flat(&c);
  const double R = c.arc_radius, apc = R * sin(0.7) / 0.7;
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
  J48_lo = (zmin - 1e-3 - 1) * (zmin - 1e-3 - 1) * R * R * f.m[1] +
           (zmin - 1e-3) * (zmin - 1e-3) * f.I[0];
  J48_hi = (zmin + 1e-3 - 1) * (zmin + 1e-3 - 1) * R * R * f.m[1] +
           (zmin + 1e-3) * (zmin + 1e-3) * f.I[0];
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
      pfam_canopy c = pfamt_canopy(3.0, 1.0, 0.15, radii[i], 0.0);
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
  pfam_canopy c = pfamt_canopy(1e120, 1e100, 1e100, 1e120, 0.0);
  pfam_terms t;
  (void)state;
  pfamt_fill(&t, sizeof t);
  assert_status(pfam_arched_terms(&c, &t, NULL), PFAM_EDOM);
  assert_untouched(&t);
}

/*
 * The flat limit. With the span fixed and the radius that fits it, R =
 * (b - t)/(2 sin Theta), the arch vanishes as Theta -> 0 (R -> infinity),
 * and the arched terms tend to the flat wing's with errors of order
 * Theta^2. Expanding Eqs. 44 and 50-55, with K = 4 I_f11/((b - t)^2 m_f22)
 * (31.04 on the paper's wing, whose b, c, t are used):
 *   m11/m_f11 = 1 + Theta^2/6,     m22/m_f22 = 1 + (K + 1/3) Theta^2,
 *   I11/I_f11 = 1 - K Theta^2,     I33/I_f33 = 1 + Theta^2/2,
 *   m33 = m_f33, I22 = I_f22 exactly, and the centres grow like R:
 *   a_pc/R = 1 - Theta^2/6,        a_rc/R = 1 - (K + 1/6) Theta^2,
 * each + O(Theta^4), for both h* (tan(Theta/2)/2 = Theta/4 + O(Theta^3)).
 * Asserted for Theta = 0.01/2^n, n = 0 ... 8 (down to 3.9e-5, R = 3.6e4):
 * each error over Theta^2 within 1% of its coefficient (the Theta^4 terms
 * make up 0.3% at Theta = 0.01), and each error falling by a factor
 * 4 +- 0.05 per halving of Theta (measured 3.99 to 4.00: order 2). The
 * errors stay far above rounding (the smallest, Theta^2/6 = 2.5e-10).
 */
static void test_flat_limit(void **state)
{
  const double b = 3.0, ch = 1.0, t = 0.15;
  int n, k, h;
  (void)state;
  for (h = 0; h < 2; ++h) {
    double prev[6] = {0};
    for (n = 0; n <= 8; ++n) {
      const double th = ldexp(0.01, -n);
      pfam_canopy c = fitted(b, ch, t, th);
      pfam_terms a, f;
      double K;
      c.hstar = (pfam_hstar)h;
      a = arched(&c);
      f = flat(&c);
      K = 4.0 * f.I[0] / ((b - t) * (b - t) * f.m[1]);
      assert_true(a.m[2] == f.m[2] && a.I[1] == f.I[1]);
      {
        const double err[6] = {a.m[0] / f.m[0] - 1.0,       a.m[1] / f.m[1] - 1.0,
                               a.I[0] / f.I[0] - 1.0,       a.I[2] / f.I[2] - 1.0,
                               a.a_pc / c.arc_radius - 1.0, a.a_rc / c.arc_radius - 1.0};
        const double coef[6] = {1.0 / 6.0, K + 1.0 / 3.0, -K, 0.5, -1.0 / 6.0, -(K + 1.0 / 6.0)};
        for (k = 0; k < 6; ++k) {
          assert_rel(err[k] / (th * th), coef[k], 0.01);
          if (n > 0)
            assert_rel(prev[k] / err[k], 4.0, 0.0125);
          prev[k] = err[k];
        }
      }
    }
  }
}

/* R -> infinity with the span fixed, the other way round: the angle that
 * fits, Theta = asin((b - t)/2R) (pfam_canopy_from_span_radius), for R = 10
 * ... 10^4. Each error is within 8 (b/R)^2 (the largest, m22's, is (K +
 * 1/3) (b - t)^2/(4R^2) = 7.08 (b/R)^2; 7.13 measured at R = 10) and falls
 * at least 50-fold per decade of R (measured: 61.7 for I11 and a_rc from R =
 * 10 to 100, where K sin^2(Theta) = 0.63 is not yet small; 99.4 to 101
 * otherwise). */
static void test_large_radius_limit(void **state)
{
  const double b = 3.0;
  double prev[8] = {0};
  int n, k;
  (void)state;
  for (n = 0; n < 4; ++n) {
    const double R = 10.0 * pow(10.0, n);
    pfam_canopy c;
    pfam_terms t, f;
    assert_status(pfam_canopy_from_span_radius(b, 1.0, 0.15, R, &c, NULL), PFAM_OK);
    t = arched(&c);
    f = flat(&c);
    {
      const double got[8] = {t.m[0], t.m[1], t.m[2],     t.I[0],
                             t.I[1], t.I[2], t.a_pc / R, t.a_rc / R};
      const double want[8] = {f.m[0], f.m[1], f.m[2], f.I[0], f.I[1], f.I[2], 1.0, 1.0};
      for (k = 0; k < 8; ++k) {
        const double err = fabs(got[k] / want[k] - 1.0);
        assert_true(err <= 8.0 * (b / R) * (b / R));
        if (n > 0 && prev[k] > 0.0)
          assert_true(err < prev[k] / 50.0);
        prev[k] = err;
      }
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

/* The semicircle, the end of Fig. 6 (Theta = pi/2; R/b = 1/2 less the tip
 * caps: R = (b - t)/2 = 1.425). */
static void test_semicircle(void **state)
{
  pfam_canopy c = pfamt_canopy(3.0, 1.0, 0.15, 1.425, PI / 2.0);
  pfam_terms t = arched(&c);
  (void)state;
  assert_rel(t.a_pc, 1.425 * 2.0 / PI, TOL_2EPS);
  assert_true(t.a_rc > 0.0 && t.a_rc < t.a_pc && t.I[0] > 0.0);
}

/* Every length times s (angles fixed): masses s^3, inertias s^5, centres s. */
static void test_scaling(void **state)
{
  const double s = 0.37;
  pfam_canopy a = pfamt_paper_arched();
  pfam_canopy b = pfamt_canopy(3.0 * s, s, 0.15 * s, 2.5 * s, 0.611);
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
 * extended-exponent path (src/core/arched.c, arched_x) to the double one: both
 * run the same operations, and scaling by a power of two is exact. From
 * 2^-300 to 2^200 every result is a normal number; at 2^-325 and 2^-350 the
 * masses are subnormal or zero, and must be rounded once, as ldexp rounds
 * them. */
static void test_power_of_two_scaling(void **state)
{
  /* the paper's wing, and two with the radius that fits (R = 2.949, 3.358);
   * scaling by 2^k keeps the span rule exactly */
  const pfam_canopy base[3] = {pfamt_canopy(3.0, 1.0, 0.15, 2.5, 0.611), fitted(4.0, 1.3, 0.2, 0.7),
                               fitted(7.0, 0.9, 0.3, 1.5)};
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
      pfam_canopy c = pfamt_canopy(3.0, 1.0, 0.15, R, th[n]);
      pfam_terms t, f;
      c.hstar = (pfam_hstar)h;
      t = arched(&c);
      f = flat(&c);
      assert_rel(2.0 * R * sin(th[n]) + 0.15, 3.0, TOL_2EPS); /* consistent */
      assert_rel(t.m[0], f.m[0], TOL_16EPS);                  /* h* = Theta/4 is negligible */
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
 * halving Theta (h* of the exact arc) would round, each with the radius
 * that fits the span, R = (b - t)/(2 sin Theta). The wing is the paper's
 * scaled by 2^-60 (b = 2.6e-18), so that R = 2.5e305 is finite at the
 * smallest Theta. There sin(Theta)/Theta = 1 and h* = Theta/4 exactly, and
 * the arch's effects, of order Theta^2 (test_flat_limit), are below
 * rounding from Theta = 1e-15 down: the terms equal those at Theta = 1e-15,
 * on the fast path (every input in [2^-64, 2^64)), and the centres sit at
 * the same fraction of R, a_pc = R exactly. Tolerance 4 eps: each side
 * rounds R^2, its product with m_f22, a_pc^2 and the quotient (Eq. 52).
 */
static void test_tiny_angle(void **state)
{
  const double th[3] = {1e-30, 1e-300, 4.9406564584124654e-324};
  const double s = 0x1p-60;
  int n, h, k;
  (void)state;
  for (h = 0; h < 2; ++h) {
    pfam_canopy ref = fitted(3.0 * s, s, 0.15 * s, 1e-15);
    pfam_terms tr;
    ref.hstar = (pfam_hstar)h;
    tr = arched(&ref);
    assert_rel(tr.a_pc, ref.arc_radius, TOL_2EPS);
    for (n = 0; n < 3; ++n) {
      pfam_canopy c = fitted(3.0 * s, s, 0.15 * s, th[n]);
      pfam_terms t;
      c.hstar = (pfam_hstar)h;
      t = arched(&c);
      for (k = 0; k < 3; ++k) {
        assert_rel(t.m[k], tr.m[k], 4.0 * DBL_EPSILON);
        assert_rel(t.I[k], tr.I[k], 4.0 * DBL_EPSILON);
      }
      assert_true(t.a_pc == c.arc_radius);
      assert_rel(t.a_rc / t.a_pc, tr.a_rc / tr.a_pc, TOL_2EPS);
      /* nor do the other models refuse it */
      assert_status(pfam_flat_terms(&c, &t, NULL), PFAM_OK);
      assert_status(pfam_lissaman_brown_terms(&c, &t, NULL), PFAM_OK);
    }
  }
}

/*
 * A wing whose magnitudes are far apart: b = 1e200, c = 1, t = 1e-150,
 * Theta = 0.5 and the radius that fits, R = b/(2 sin 0.5) = 1.04e200 (t is
 * below b's rounding). I_f11 = 0.055 b^3 c^2 = 5.5e598 overflows, yet every arched
 * term is finite, because I_f11/(R^2 m_f22) = 7e498 makes Eqs. 50, 52, 53
 * tend to I11 = R^2 m_f22, m22 = I_f11/a_pc^2 and a_rc = a_pc R^2
 * m_f22/I_f11 (relative corrections of 1e-499). The references are those
 * limits, written in an order that stays in range. Tolerance 16 eps.
 */
static void test_far_apart_magnitudes(void **state)
{
  const double b = 1e200, ch = 1.0, t = 1e-150, th = 0.5;
  const pfam_canopy c = fitted(b, ch, t, th);
  const double R = c.arc_radius, f = b / (b + ch), apc = R * sin(th) / th;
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
    assert_status(pfam_flat_terms(&c, &ft, NULL), PFAM_EDOM);
    assert_untouched(&ft);
  }
}

/*
 * Each term is checked for overflow on its own, at the edge of the range,
 * on wings with the radius that fits their span:
 * - b = 1.7e308, c = 1, t = 1e-320 (subnormal) at the semicircle, R = (b -
 *   t)/2 = 8.5e307 (a smaller Theta needs an R beyond DBL_MAX): every term
 *   is finite, m33 = pi/4 b = 1.34e308 lies in [2^1023, DBL_MAX], and m22 =
 *   I_f11/a_pc^2 = 0.055 (2 Theta)^2 b c^2 = 9.2e307 although I_f11 =
 *   2.7e923; with c = 1.3 only m33 (2.26e308) overflows, not m22 (1.56e308):
 *   refused;
 * - b = 1.3e103, c = t = 1, R = (b - t)/(2 sin Theta): with Theta = 0.1
 *   every term is finite, I33 = 1.2e308; with Theta = 1.5 only I33
 *   (2.6e308) overflows: refused.
 * References: Eq. 36, Eq. 52's limit when I_f11 >> R^2 m_f22 (R^2 m_f22 is
 * 1e-1000 of it), Eq. 54 and Eq. 55. 16 eps.
 */
static void test_each_term_at_the_edge(void **state)
{
  const double half_pi = 1.5707963267948966;
  pfam_canopy c = fitted(1.7e308, 1.0, 1e-320, half_pi);
  pfam_terms t;
  (void)state;
  t = arched(&c);
  assert_rel(c.arc_radius, 0.85e308, TOL_2EPS);
  assert_rel(t.m[2], PI / 4.0 * 1.7e308, TOL_16EPS);
  assert_true(t.m[2] > 0x1p1023);
  assert_rel(t.m[1], 0.055 * 1.7e308 * (1.7e308 / t.a_pc) * (1.7e308 / t.a_pc), TOL_16EPS);
  assert_rel(t.m[1], 0.055 * 4.0 * half_pi * half_pi * 1.7e308, TOL_16EPS);
  assert_rel(t.I[1], 0.0308 * 1.7e308, TOL_16EPS);
  c = fitted(1.7e308, 1.3, 1e-320, half_pi);
  pfamt_fill(&t, sizeof t);
  assert_status(pfam_arched_terms(&c, &t, NULL), PFAM_EDOM);
  assert_untouched(&t);
  c = fitted(1.3e103, 1.0, 1.0, 0.1);
  t = arched(&c);
  assert_rel(t.I[2], 0.055 * (1.0 + 8.0 * 0.025 * 0.025) * (1.3e103 * 1.3e103) * 1.3e103,
             TOL_16EPS);
  c = fitted(1.3e103, 1.0, 1.0, 1.5);
  pfamt_fill(&t, sizeof t);
  assert_status(pfam_arched_terms(&c, &t, NULL), PFAM_EDOM);
  assert_untouched(&t);
}

/*
 * A span near DBL_MAX whose arc-and-caps span overflows in double: b = 0.99
 * DBL_MAX, c = 1, t = 1e-310, R = 0.51 DBL_MAX at the semicircle, so that
 * 2R + t = 1.02 DBL_MAX, 3% from b. The wing is valid (the check halves such
 * a span), and its arched terms are finite: m33 = pi/4 b, a_pc = R/Theta,
 * m22 = I_f11/a_pc^2 = 0.055 b (b/a_pc)^2 = 0.51 DBL_MAX. Its flat terms
 * are not (I_f11 = 0.055 b^3): refused. 16 eps.
 */
static void test_span_near_dbl_max(void **state)
{
  const double b = 0.99 * DBL_MAX, R = 0.51 * DBL_MAX, half_pi = 1.5707963267948966;
  pfam_canopy c = pfamt_canopy(b, 1.0, 1e-310, R, half_pi);
  pfam_terms t;
  (void)state;
  t = arched(&c);
  assert_rel(t.a_pc, R / half_pi, TOL_2EPS);
  assert_rel(t.m[2], PI / 4.0 * b, TOL_16EPS);
  assert_rel(t.m[1], 0.055 * b * (b / t.a_pc) * (b / t.a_pc), TOL_16EPS);
  assert_rel(t.I[1], 0.0308 * b, TOL_16EPS);
  pfamt_fill(&t, sizeof t);
  assert_status(pfam_flat_terms(&c, &t, NULL), PFAM_EDOM);
  assert_untouched(&t);
}

/* Every input below 2^-64 (b = c = t = 2^-100, R = 2^-600, Theta = k_A =
 * k_B = 2^-70): a_pc^2 = 2^-1200 underflows in double, yet m22 =
 * (R^2 m_f22 + I_f11)/a_pc^2 = I_f11/R^2 = 0.0275 2^700 to double precision
 * (R^2 m_f22 is 2^-1570 of it). Tolerance 16 eps. */
static void test_all_inputs_tiny(void **state)
{
  pfam_canopy c = pfamt_canopy(0x1p-100, 0x1p-100, 0x1p-100, 0x1p-600, 0x1p-70);
  pfam_terms t;
  (void)state;
  c.k_A = c.k_B = 0x1p-70;
  t = arched(&c);
  assert_rel(t.m[1], 0.055 * 0.5 * 0x1p700, TOL_16EPS);
  assert_rel(t.a_pc, 0x1p-600, TOL_2EPS);
  assert_rel(t.m[2], 0.5 * PI / 4.0 * 0x1p-300, TOL_16EPS);
  /* all near 2^-500: every term underflows, a_pc^2 = 2^-1080 too, and the
   * canopy is not refused (0/0 must not arise from a_pc^2 in double) */
  c = pfamt_canopy(0x1p-500, 0x1p-500, 0x1p-500, 0x1p-540, 0x1p-500);
  c.k_A = c.k_B = 0x1p-500;
  t = arched(&c);
  assert_true(t.m[0] == 0.0 && t.m[1] == 0.0 && t.I[0] == 0.0);
  assert_rel(t.a_pc, 0x1p-540, TOL_2EPS);
}

/*
 * The two wings above fit the span rule only because b = t (all tip cap,
 * 2R sin(Theta) is 2^-670 and 2^-1039 of it). A wing with an arc whose
 * every length is near 2^-540: b = c = 2^-540, t = 2^-543, k_A = k_B =
 * 2^-500, and the radius that fits, at Theta = pi/2 and 0.5 (an angle is
 * not a length: a tiny Theta would need R ~ b/Theta). a_pc = (b - t)/(2
 * Theta) is near 2^-541, so a_pc^2 underflows to 0 in double, and R^2 m_f22
 * + I_f11 too: 0/0 must not arise in Eq. 52. Every mass and inertia
 * underflows to 0; a_pc is R sin(Theta)/Theta, and a_rc = a_pc R^2 m_f22/
 * (R^2 m_f22 + I_f11) is near 2^-1040, a subnormal of 33 bits, against the
 * same expression on the wing scaled by 2^540 (with k_B = 2^-500 kept),
 * rescaled: tolerance 2^-30.
 */
static void test_tiny_arched_wing(void **state)
{
  const double th[2] = {1.5707963267948966, 0.5};
  int n, k;
  (void)state;
  for (n = 0; n < 2; ++n) {
    pfam_canopy c = fitted(0x1p-540, 0x1p-540, 0x1p-543, th[n]), u = fitted(1.0, 1.0, 0.125, th[n]);
    pfam_terms t, fu;
    double r2m, ratio;
    c.k_A = c.k_B = 0x1p-500;
    t = arched(&c);
    for (k = 0; k < 3; ++k)
      assert_true(t.m[k] == 0.0 && t.I[k] == 0.0);
    assert_rel(t.a_pc, c.arc_radius * sin(th[n]) / th[n], TOL_2EPS);
    assert_true(t.a_pc * t.a_pc == 0.0);
    /* the unit wing's flat terms, k_B = 1: r2m/I_f11 there, times 2^-500 */
    fu = flat(&u);
    r2m = u.arc_radius * u.arc_radius * fu.m[1];
    ratio = ldexp(r2m, -500) / (ldexp(r2m, -500) + fu.I[0]);
    assert_rel(t.a_rc, ldexp(u.arc_radius * sin(th[n]) / th[n] * ratio, -540), 0x1p-30);
    assert_true(t.a_rc < 0x1p-1022 && t.a_rc > 0.0);
  }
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
      cmocka_unit_test(test_flat_limit),
      cmocka_unit_test(test_large_radius_limit),
      cmocka_unit_test(test_hstar_arc),
      cmocka_unit_test(test_semicircle),
      cmocka_unit_test(test_scaling),
      cmocka_unit_test(test_power_of_two_scaling),
      cmocka_unit_test(test_huge_radius),
      cmocka_unit_test(test_tiny_angle),
      cmocka_unit_test(test_far_apart_magnitudes),
      cmocka_unit_test(test_each_term_at_the_edge),
      cmocka_unit_test(test_span_near_dbl_max),
      cmocka_unit_test(test_all_inputs_tiny),
      cmocka_unit_test(test_tiny_arched_wing),
      cmocka_unit_test(test_bad_input),
  };
  return cmocka_run_group_tests_name("arched", tests, NULL, NULL);
}
