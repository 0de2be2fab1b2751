/*
 * test_corrected.c: pfam_corrected_terms and pfam_corrected_check, the
 * corrected model, against the panel method's map of the design space
 * (the CSV files of docs/sweep, written by pfam-sweep), against the fit that made it
 * (docs/sweep/corrected.csv, written by src/core/corrected_fit.py with numpy),
 * against the VSAERO column of Barrows (2002), Table 2, and for its
 * properties: the flat-wing limit, continuity, scaling, the box.
 *
 * argv[1]: the folder docs/sweep.
 */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "pfam_test.h"

static const double DEG = 3.14159265358979323846 / 180.0;
static const char *sweep_dir = "docs/sweep";

/* ---- a small CSV reader: a table of numbers (text fields read as NaN) ---- */

#define MAXCOLS 64
#define MAXROWS 400

typedef struct table {
  char names[MAXCOLS][32];
  char set[MAXROWS][8]; /* corrected.csv's first column */
  double v[MAXROWS][MAXCOLS];
  int ncols, nrows;
} table;

static table *read_table(const char *file)
{
  char path[1024], line[8192];
  table *t = calloc(1, sizeof *t);
  FILE *f;
  assert_non_null(t);
  snprintf(path, sizeof path, "%s/%s", sweep_dir, file);
  f = fopen(path, "r");
  if (f == NULL)
    fail_msg("cannot open %s", path);
  assert_non_null(fgets(line, sizeof line, f));
  {
    char *tok = strtok(line, ",\r\n");
    while (tok != NULL && t->ncols < MAXCOLS) {
      snprintf(t->names[t->ncols++], sizeof t->names[0], "%s", tok);
      tok = strtok(NULL, ",\r\n");
    }
  }
  while (fgets(line, sizeof line, f) != NULL && t->nrows < MAXROWS) {
    char *s = line;
    int k;
    for (k = 0; k < t->ncols; ++k) {
      char *end;
      const size_t len = strcspn(s, ",\r\n");
      t->v[t->nrows][k] = strtod(s, &end);
      if (end == s) {
        t->v[t->nrows][k] = PFAMT_NAN;
        if (k == 0)
          snprintf(t->set[t->nrows], sizeof t->set[0], "%.*s", (int)len, s);
      }
      s += len + (s[len] == ',');
    }
    ++t->nrows;
  }
  fclose(f);
  return t;
}

static int col(const table *t, const char *name)
{
  int k;
  for (k = 0; k < t->ncols; ++k)
    if (strcmp(t->names[k], name) == 0)
      return k;
  fail_msg("no column %s", name);
  return -1;
}

static int terms_finite(const pfam_terms *t)
{
  int i;
  for (i = 0; i < 3; ++i)
    if (!isfinite(t->m[i]) || !isfinite(t->I[i]))
      return 0;
  return isfinite(t->a_pc) && isfinite(t->a_rc);
}

static const char *const TERMS[8] = {"m11", "m22", "m33", "I11", "I22", "I33", "a_pc", "a_rc"};

static void as_array(const pfam_terms *t, double v[8])
{
  int i;
  for (i = 0; i < 3; ++i) {
    v[i] = t->m[i];
    v[3 + i] = t->I[i];
  }
  v[6] = t->a_pc;
  v[7] = t->a_rc;
}

/* the canopy of a row as pfam-sweep made it (c = 1) */
static pfam_canopy row_canopy(const table *t, int r)
{
  const double ar = t->v[r][col(t, "ar")], tc = t->v[r][col(t, "tc")];
  const double th = t->v[r][col(t, "theta_deg")] * DEG;
  pfam_canopy c = pfamt_canopy(ar, 1.0, tc, 2.5, 0.0);
  if (th > 0.0)
    assert_status(pfam_canopy_from_span_angle(ar, 1.0, tc, th, &c, NULL), PFAM_OK);
  assert_rel(c.arc_radius, t->v[r][col(t, "arc_radius")], 1e-15);
  return c;
}

/* The model's error against the panel method on a row: relative for the
 * masses and inertias, in units of R for the centres. */
static void errors(const table *t, int r, double e[8])
{
  const pfam_canopy c = row_canopy(t, r);
  pfam_terms m;
  double v[8];
  char name[32];
  int k;
  assert_status(pfam_corrected_terms(&c, &m, NULL), PFAM_OK);
  as_array(&m, v);
  for (k = 0; k < 8; ++k) {
    double p;
    snprintf(name, sizeof name, "panel_%s", TERMS[k]);
    p = t->v[r][col(t, name)];
    e[k] = k < 6 ? v[k] / p - 1.0 : (v[k] - p) / c.arc_radius;
  }
}

/*
 * The fit, recomputed in C: on every canopy of the map and of the held-out
 * set, the error against the panel method is the one src/core/corrected_fit.py
 * computed with numpy (corrected.csv, to 1e-9: tolerance 1e-8).
 * This pins corrected.c and its table to the script.
 */
static void test_same_as_the_fit(void **state)
{
  table *grid = read_table("grid.csv"), *hold = read_table("holdout.csv");
  table *fit = read_table("corrected.csv");
  int r, k, ng = 0, nh = 0;
  (void)state;
  for (r = 0; r < fit->nrows; ++r) {
    const int is_grid = strcmp(fit->set[r], "grid") == 0;
    const table *t = is_grid ? grid : hold;
    const int i = is_grid ? ng++ : nh++;
    double e[8];
    char name[32];
    assert_true(i < t->nrows);
    assert_abs(fit->v[r][col(fit, "ar")], t->v[i][col(t, "ar")], 1e-12);
    assert_abs(fit->v[r][col(fit, "theta_deg")], t->v[i][col(t, "theta_deg")], 1e-12);
    errors(t, i, e);
    for (k = 0; k < 8; ++k) {
      snprintf(name, sizeof name, "fitted_%s", TERMS[k]);
      assert_abs(e[k], fit->v[r][col(fit, name)], 1e-8);
    }
  }
  assert_int_equal(ng, grid->nrows);
  assert_int_equal(nh, hold->nrows);
  free(grid);
  free(hold);
  free(fit);
}

/*
 * Against the panel method (Richardson-extrapolated; its own error is about
 * 0.1%) on canopies drawn at random in the box and never fitted
 * (holdout.csv): every mass and inertia within 1% (the model's claim; 0.75%
 * measured) and both centres within 0.2% of R (the claim; 0.07% measured);
 * on the fitted grid within 1% and 0.2% as well.
 */
static void test_against_the_panel_method(void **state)
{
  static const char *const files[2] = {"holdout.csv", "grid.csv"};
  int f;
  (void)state;
  for (f = 0; f < 2; ++f) {
    table *t = read_table(files[f]);
    double worst[8] = {0};
    int r, k;
    assert_true(t->nrows >= 40);
    for (r = 0; r < t->nrows; ++r) {
      double e[8];
      errors(t, r, e);
      for (k = 0; k < 8; ++k)
        worst[k] = fmax(worst[k], fabs(e[k]));
    }
    for (k = 0; k < 8; ++k) {
      if (!(worst[k] <= (k < 6 ? 0.01 : 0.002)))
        fail_msg("%s: %s off by %.3g", files[f], TERMS[k], worst[k]);
    }
    free(t);
  }
}

/*
 * The paper's arched wing as VSAERO meshed it (R = 2.5, Theta = 0.611,
 * b = 2 R sin(Theta) + t): Barrows (2002), Table 2, VSAERO column. Our
 * panel method is within 0.7% of that column (docs/validation.md), the
 * model within 1% of ours: tolerance 2% on each term, 1% of R on the
 * centres.
 */
static void test_vsaero_table2(void **state)
{
  static const double vs[8] = {0.0503, 0.206, 1.90, 0.104, 0.0624, 0.0379, 2.38, 0.172};
  const pfam_canopy c = pfamt_canopy(2.0 * 2.5 * sin(0.611) + 0.15, 1.0, 0.15, 2.5, 0.611);
  pfam_terms m;
  double v[8];
  int k;
  (void)state;
  assert_status(pfam_corrected_terms(&c, &m, NULL), PFAM_OK);
  as_array(&m, v);
  for (k = 0; k < 6; ++k)
    assert_rel(v[k], vs[k], 0.02);
  assert_abs(v[6], vs[6], 0.01 * 2.5);
  assert_abs(v[7], vs[7], 0.01 * 2.5);
}

/*
 * Theta -> 0 at a fixed span: the terms tend to those of the flat wing
 * (Theta = 0), which are the flat-wing terms of Eqs. 34-39 times the
 * factors at z = 0, and the centres stay at R (so R - a stays near 0 as R
 * grows as 1/Theta).
 */
static void test_flat_limit(void **state)
{
  const pfam_canopy flat = pfamt_canopy(3.5, 1.2, 0.18, 2.0, 0.0);
  pfam_terms f, a, bf;
  double vf[8], va[8];
  int k;
  (void)state;
  assert_status(pfam_corrected_terms(&flat, &f, NULL), PFAM_OK);
  assert_true(f.a_pc == 2.0 && f.a_rc == 2.0);
  assert_status(pfam_flat_terms(&flat, &bf, NULL), PFAM_OK);
  /* corrected, but not far from Barrows' flat wing (the panel method's
   * flat wing is within 20% of Eqs. 34-39 over the box) */
  for (k = 0; k < 3; ++k) {
    assert_rel(f.m[k], bf.m[k], 0.25);
    assert_rel(f.I[k], bf.I[k], 0.35);
  }
  as_array(&f, vf);
  {
    const double th[3] = {1e-3, 1e-5, 1e-8};
    /* w, the arch's share of the side mass, goes as 4 Theta^2 I_f11 /
     * (b^2 m_f22), about 80 Theta^2 here: the terms converge as Theta^2 with
     * that constant */
    const double tol[3] = {3e-4, 3e-8, 1e-12};
    int i;
    for (i = 0; i < 3; ++i) {
      pfam_canopy c;
      assert_status(pfam_canopy_from_span_angle(3.5, 1.2, 0.18, th[i], &c, NULL), PFAM_OK);
      assert_status(pfam_corrected_terms(&c, &a, NULL), PFAM_OK);
      as_array(&a, va);
      for (k = 0; k < 6; ++k)
        assert_rel(va[k], vf[k], tol[i]);
      /* the centres approach R: R - a_rc is about R w = 50 Theta here */
      assert_true(fabs(a.a_pc - c.arc_radius) < 100.0 * th[i]);
      assert_true(fabs(a.a_rc - c.arc_radius) < 100.0 * th[i]);
    }
  }
}

/* Continuous: no step where the series for s(Theta) hands over (0.1 rad:
 * 1e-12 either side agree to 1e-10), and none along Theta, AR or t/c:
 * steps of 1e-7 rad move a term by less than 1e-5 of itself (the centres
 * follow R, which moves as R/Theta), steps of 1/2000 of the box by less
 * than 5e-3 (I11 goes about as b^5: 0.3% per step in AR). */
static void test_continuous(void **state)
{
  int i, k;
  (void)state;
  {
    pfam_canopy c1, c2;
    pfam_terms t1, t2;
    double v1[8], v2[8];
    assert_status(pfam_canopy_from_span_angle(3.0, 1.0, 0.15, 0.1 - 1e-12, &c1, NULL), PFAM_OK);
    assert_status(pfam_canopy_from_span_angle(3.0, 1.0, 0.15, 0.1 + 1e-12, &c2, NULL), PFAM_OK);
    assert_status(pfam_corrected_terms(&c1, &t1, NULL), PFAM_OK);
    assert_status(pfam_corrected_terms(&c2, &t2, NULL), PFAM_OK);
    as_array(&t1, v1);
    as_array(&t2, v2);
    for (k = 0; k < 8; ++k)
      assert_rel(v2[k], v1[k], 1e-10);
  }
  for (i = 0; i < 3; ++i) {
    double prev[8] = {0};
    int n;
    for (n = 0; n <= 2000; ++n) {
      pfam_canopy c;
      pfam_terms m;
      double v[8];
      double ar = 3.0, tc = 0.15, th = 0.3;
      const double u = n / 2000.0;
      if (i == 0)
        th = 0.0999 + 0.0002 * u; /* across the series' hand-over */
      else if (i == 1)
        ar = 2.0 + 4.0 * u;
      else
        tc = 0.08 + 0.17 * u;
      assert_status(pfam_canopy_from_span_angle(ar, 1.0, tc, th, &c, NULL), PFAM_OK);
      assert_status(pfam_corrected_terms(&c, &m, NULL), PFAM_OK);
      as_array(&m, v);
      if (n > 0)
        for (k = 0; k < 8; ++k) {
          if (i == 0)
            assert_rel(v[k], prev[k], 1e-5);
          else if (k < 6)
            assert_rel(v[k], prev[k], 5e-3);
          else
            assert_abs(v[k], prev[k], 3e-3 * c.arc_radius); /* R itself moves 0.1% */
        }
      memcpy(prev, v, sizeof v);
    }
  }
}

/* Dimensions: lengths times L give masses times L^3, inertias L^5, centres
 * L, to rounding (L a power of two: exactly). */
static void test_scaling(void **state)
{
  pfam_canopy c, s;
  pfam_terms a, b;
  const double L = 0.37;
  int k;
  (void)state;
  assert_status(pfam_canopy_from_span_angle(4.2, 1.0, 0.13, 40.0 * DEG, &c, NULL), PFAM_OK);
  s = c;
  s.span *= L;
  s.chord *= L;
  s.thickness *= L;
  s.arc_radius *= L;
  assert_status(pfam_corrected_terms(&c, &a, NULL), PFAM_OK);
  assert_status(pfam_corrected_terms(&s, &b, NULL), PFAM_OK);
  for (k = 0; k < 3; ++k) {
    assert_rel(b.m[k], a.m[k] * L * L * L, TOL_256EPS);
    assert_rel(b.I[k], a.I[k] * L * L * L * L * L, TOL_256EPS);
  }
  assert_rel(b.a_pc, a.a_pc * L, TOL_256EPS);
  assert_rel(b.a_rc, a.a_rc * L, TOL_256EPS);
}

/* k_A, k_B and h* are replaced by the fit: bit-identical results. */
static void test_constants_unused(void **state)
{
  pfam_canopy c, d;
  pfam_terms a, b;
  (void)state;
  assert_status(pfam_canopy_from_span_angle(5.0, 1.0, 0.2, 25.0 * DEG, &c, NULL), PFAM_OK);
  d = c;
  d.k_A = 0.6;
  d.k_B = 2.0;
  d.hstar = PFAM_HSTAR_ARC;
  assert_status(pfam_corrected_terms(&c, &a, NULL), PFAM_OK);
  assert_status(pfam_corrected_terms(&d, &b, NULL), PFAM_OK);
  assert_memory_equal(&a, &b, sizeof a);
}

/* The box and the canopy's domain: documented statuses and fields, the
 * output untouched. */
static void test_box(void **state)
{
  struct {
    double ar, tc, th_deg;
    pfam_status s;
    const char *field;
  } cases[] = {
      {2.0, 0.08, 0.0, PFAM_OK, NULL}, /* corners are inside */
      {6.0, 0.25, 60.0, PFAM_OK, NULL},
      {6.0 * (1.0 + 1e-10), 0.25, 60.0, PFAM_OK, NULL}, /* within the slack */
      {1.99, 0.15, 30.0, PFAM_EDOM, "span"},
      {6.01, 0.15, 30.0, PFAM_EDOM, "span"},
      {3.0, 0.079, 30.0, PFAM_EDOM, "thickness"},
      {3.0, 0.251, 30.0, PFAM_EDOM, "thickness"},
      {3.0, 0.15, 60.01, PFAM_EDOM, "arc_half_angle"},
      {3.0, 0.15, 90.0, PFAM_EDOM, "arc_half_angle"},
  };
  size_t i;
  (void)state;
  for (i = 0; i < sizeof cases / sizeof cases[0]; ++i) {
    pfam_canopy c = pfamt_canopy(cases[i].ar, 1.0, cases[i].tc, 2.5, 0.0);
    pfam_terms t;
    pfam_diag field, tdiag = {0};
    pfamt_fill(&field, sizeof field);
    if (cases[i].th_deg > 0.0)
      assert_status(pfam_canopy_from_span_angle(cases[i].ar, 1.0, cases[i].tc,
                                                cases[i].th_deg * DEG, &c, NULL),
                    PFAM_OK);
    memset(&t, PFAMT_SENTINEL, sizeof t);
    assert_status(pfam_corrected_terms(&c, &t, &tdiag), cases[i].s);
    assert_status(pfam_corrected_check(&c, &field), cases[i].s);
    assert_status(pfam_corrected_check(&c, NULL), cases[i].s);
    if (cases[i].s == PFAM_OK) {
      assert_true(terms_finite(&t));
      assert_untouched(&field);
    } else {
      assert_untouched(&t);
      assert_diag(&field, PFAM_EDOM, cases[i].field,
                  "is outside the corrected model's fitted box, b/c in [2, 6], t/c in [0.08, "
                  "0.25] and Theta in [0, 60 deg]");
      /* the model says what its check says */
      assert_string_equal(tdiag.field, field.field);
      assert_string_equal(tdiag.message, field.message);
    }
  }
}

/* The slack's edges themselves: b/c and t/c equal to bound (1 -+ 1e-9), as
 * the check forms them (chord 1, so the ratio is the length), are inside;
 * the next double outward is outside. Flat wings, so only the ratio moves. */
static void test_box_edges(void **state)
{
  const double edge[4] = {
      PFAM_CORRECTED_AR_MIN * (1.0 - 1e-9), PFAM_CORRECTED_AR_MAX * (1.0 + 1e-9),
      PFAM_CORRECTED_TC_MIN * (1.0 - 1e-9), PFAM_CORRECTED_TC_MAX * (1.0 + 1e-9)};
  const double out[4] = {0.0, 100.0, 0.0, 1.0};
  int i;
  (void)state;
  for (i = 0; i < 4; ++i) {
    const int is_ar = i < 2;
    const double beyond = nextafter(edge[i], out[i]);
    pfam_canopy c = pfamt_canopy(is_ar ? edge[i] : 3.0, 1.0, is_ar ? 0.15 : edge[i], 2.5, 0.0);
    pfam_diag field;
    pfam_terms t;
    pfamt_fill(&field, sizeof field);
    assert_status(pfam_corrected_check(&c, &field), PFAM_OK);
    assert_status(pfam_corrected_terms(&c, &t, NULL), PFAM_OK);
    assert_untouched(&field);
    if (is_ar)
      c.span = beyond;
    else
      c.thickness = beyond;
    assert_status(pfam_corrected_check(&c, &field), PFAM_EDOM);
    assert_string_equal(field.field, is_ar ? "span" : "thickness");
  }
}

/* The words of the box's refusal: the quantity in full (a ratio just past
 * a bound does not print as the bound), Theta in radians and degrees */
static void test_box_messages(void **state)
{
  pfam_canopy c = pfamt_canopy(7.2, 1.0, 0.15, 2.5, 0.0);
  pfam_diag d = {0};
  (void)state;
  assert_status(pfam_corrected_check(&c, &d), PFAM_EDOM);
  assert_string_equal(d.field, "span");
  assert_string_equal(d.message, "b/c = 7.2 is outside the corrected model's fitted box, b/c in "
                                 "[2, 6], t/c in [0.08, 0.25] and Theta in [0, 60 deg]");
  c.span = 6.0000001;
  assert_status(pfam_corrected_check(&c, &d), PFAM_EDOM);
  assert_diag(&d, PFAM_EDOM, "span", "b/c = 6.0000001 is outside");
  c = pfamt_canopy(3.0, 1.0, 0.3, 2.5, 0.0);
  assert_status(pfam_corrected_check(&c, &d), PFAM_EDOM);
  assert_diag(&d, PFAM_EDOM, "thickness", "t/c = 0.3 is outside");
  assert_status(pfam_canopy_from_span_angle(3.0, 1.0, 0.15, 1.2, &c, NULL), PFAM_OK);
  assert_status(pfam_corrected_check(&c, &d), PFAM_EDOM);
  assert_diag(&d, PFAM_EDOM, "arc_half_angle", "Theta = 1.2 rad (68.7549354157 deg) is outside");
}

static void test_bad_input(void **state)
{
  pfam_canopy c = pfamt_canopy(3.0, 1.0, 0.15, 0.0, 0.0);
  pfam_terms t;
  pfam_diag field = {0};
  (void)state;
  memset(&t, PFAMT_SENTINEL, sizeof t);
  assert_status(pfam_corrected_terms(NULL, &t, NULL), PFAM_EINVAL);
  assert_status(pfam_corrected_terms(&c, NULL, NULL), PFAM_EINVAL);
  assert_status(pfam_corrected_check(NULL, &field), PFAM_EINVAL);
  assert_string_equal(field.field, "canopy");
  c.span = PFAMT_NAN;
  assert_status(pfam_corrected_terms(&c, &t, NULL), PFAM_ENONFINITE);
  assert_status(pfam_corrected_check(&c, &field), PFAM_ENONFINITE);
  assert_string_equal(field.field, "span");
  c = pfamt_canopy(3.0, 1.0, 0.15, 0.0, 0.0);
  c.hstar = (pfam_hstar)7;
  assert_status(pfam_corrected_terms(&c, &t, NULL), PFAM_EINVAL);
  /* the canopy's own domain first: a span that does not fit its arc */
  c = pfamt_canopy(3.0, 1.0, 0.15, 1.0, 0.5);
  assert_status(pfam_corrected_terms(&c, &t, NULL), PFAM_EDOM);
  assert_status(pfam_corrected_check(&c, &field), PFAM_EDOM);
  assert_string_equal(field.field, "span");
  /* a flat wing with R = 0: centres at the origin, no 0/0 */
  c = pfamt_canopy(3.0, 1.0, 0.15, 0.0, 0.0);
  assert_untouched(&t);
  assert_status(pfam_corrected_terms(&c, &t, NULL), PFAM_OK);
  assert_true(t.a_pc == 0.0 && t.a_rc == 0.0 && terms_finite(&t));
  /* the largest lengths: an overflow is refused, not passed on */
  c = pfamt_canopy(3e100, 1e100, 1.5e99, 0.0, 0.0);
  memset(&t, PFAMT_SENTINEL, sizeof t);
  assert_status(pfam_corrected_terms(&c, &t, NULL), PFAM_EDOM);
  assert_untouched(&t);
  /* a result that only the factor makes overflow: the flat wing AR 6,
   * t/c 0.08 has I11 6.3% above Eq. 37 (docs/sweep/grid.csv); scaled so
   * that Eq. 37 gives DBL_MAX / 1.03 */
  {
    const double L = pow(DBL_MAX / 1.03 / (0.055 * 6.0 / 7.0 * 6.0 * 36.0), 0.2);
    pfam_terms f;
    c = pfamt_canopy(6.0 * L, L, 0.08 * L, 0.0, 0.0);
    assert_status(pfam_flat_terms(&c, &f, NULL), PFAM_OK);
    assert_true(f.I[0] > DBL_MAX / 1.04);
    memset(&t, PFAMT_SENTINEL, sizeof t);
    assert_status(pfam_corrected_terms(&c, &t, NULL), PFAM_EDOM);
    assert_untouched(&t);
  }
  /* small ones are fine */
  c = pfamt_canopy(3e-60, 1e-60, 1.5e-61, 0.0, 0.0);
  assert_status(pfam_corrected_terms(&c, &t, NULL), PFAM_OK);
  assert_true(terms_finite(&t) && t.m[0] > 0.0);
}

int main(int argc, char **argv)
{
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_same_as_the_fit),  cmocka_unit_test(test_against_the_panel_method),
      cmocka_unit_test(test_vsaero_table2),    cmocka_unit_test(test_flat_limit),
      cmocka_unit_test(test_continuous),       cmocka_unit_test(test_scaling),
      cmocka_unit_test(test_constants_unused), cmocka_unit_test(test_box),
      cmocka_unit_test(test_box_edges),        cmocka_unit_test(test_box_messages),
      cmocka_unit_test(test_bad_input),
  };
  if (argc > 1)
    sweep_dir = argv[1];
  return cmocka_run_group_tests(tests, NULL, NULL);
}
