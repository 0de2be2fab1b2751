/*
 * fuzz_core: libFuzzer harness over every public function of the core
 * library. The input's first byte picks the function; the rest is read as
 * raw doubles (so NaN, Inf, denormals and extremes all occur) and as an int
 * for enums and flags.
 *
 * Invariants, each a trap when broken:
 * - the status is one of the core's documented codes (0 to -4);
 * - on PFAM_OK every output is finite, and the matrices that are promised
 *   symmetric (pfam_matrix, pfam_rigid_matrix, pfam_ellipsoid_matrix) are
 *   exactly symmetric, with non-negative diagonals and |A_ij| <= sqrt(A_ii
 *   A_jj) up to rounding (necessary for positive semi-definiteness);
 * - on any error every output is byte-identical to what it was;
 * - precedence (status.h): from the raw input the harness works out which
 *   kinds of badness are present, and the status must be the first that
 *   applies, in the order EINVAL, ENONFINITE, EDOM, ENOTSPD. In particular a
 *   NaN or Inf anywhere in the input, with no EINVAL, gives ENONFINITE, and
 *   OK only comes from inputs free of every kind of badness. Where the
 *   result's overflow is certain (worked out in long double, wider than
 *   double on x86-64), the status must be EDOM, also when a matrix is not
 *   symmetric or not positive definite as well;
 * - the canopy's domain includes the span rule (canopy.h): an arched wing
 *   is valid only if |b - (2 R sin(Theta) + t)| <= 5% of b, worked out here
 *   in long double; it is checked last, after every other member, and
 *   names "span". Within the rounding of the library's double evaluation of
 *   the rule, either answer is right;
 * - no false refusal: a canopy inside the domain whose terms, estimated in
 *   log2 from the inputs, are all well below DBL_MAX, gets PFAM_OK. Random
 *   bytes seldom make a span that fits its arc, so one selector fits R to
 *   b, t and Theta (within +-20%, across the 5% edge) before the check and
 *   the three models;
 * - the constructors (pfam_canopy_from_span_angle, _radius): the status
 *   order, the output untouched on error, and on success a canopy with the
 *   given members that the check accepts and whose arc fits b - t to 1e-12;
 *   a refusal only where the radius would overflow, the angle underflow,
 *   or at the subnormal end of the range.
 */
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <string.h>

#if LDBL_MAX_EXP > DBL_MAX_EXP
#  define HAVE_WIDE_LDOUBLE 1
#endif

#include <parafoil_am/parafoil_am.h>

#include "internal.h" /* pfami_carlson_rd */

#include "fuzz_support.h"

static const unsigned char FILL = 0x5A;

static void fill(void *p, size_t n)
{
  memset(p, FILL, n);
}

static int filled(const void *p, size_t n)
{
  const unsigned char *b = (const unsigned char *)p;
  size_t i;
  for (i = 0; i < n; ++i)
    if (b[i] != FILL)
      return 0;
  return 1;
}

static int finite_all(const double *x, size_t n)
{
  size_t i;
  for (i = 0; i < n; ++i)
    if (!isfinite(x[i]))
      return 0;
  return 1;
}

static void check_status(pfam_status s)
{
  CHECK(s == PFAM_OK || s == PFAM_EINVAL || s == PFAM_ENONFINITE || s == PFAM_EDOM ||
        s == PFAM_ENOTSPD);
}

/* The diag of each call, armed by dg() (fuzz_support.h), checked by check_diag. */
static pfam_diag DG;
static pfam_diag *dg(void)
{
  diag_arm(&DG);
  return &DG;
}
static void check_diag(pfam_status s)
{
  diag_after(&DG, s);
}

/* the output of a call made with dg(): finite and as promised on success,
 * untouched otherwise, and the diag as check_diag says */
static void check_out(pfam_status s, const void *out, size_t n)
{
  check_status(s);
  check_diag(s);
  if (s == PFAM_OK)
    CHECK(finite_all((const double *)out, n / sizeof(double)));
  else
    CHECK(filled(out, n));
}

/* Symmetric, non-negative diagonal, and the Cauchy-Schwarz bound
 * |A_ij| <= sqrt(A_ii) sqrt(A_jj) of a positive semi-definite matrix, to
 * rounding. The square roots are taken separately (their product would
 * underflow for tiny inputs), and pairs with a subnormal diagonal are skipped:
 * their rounding error is not bounded relatively. */
static void check_psd_shape(const pfam_mat6 *A)
{
  int i, j;
  for (i = 0; i < 6; ++i) {
    CHECK(A->m[i][i] >= 0.0);
    for (j = 0; j < 6; ++j) {
      CHECK(A->m[i][j] == A->m[j][i]);
      if (A->m[i][i] >= DBL_MIN && A->m[j][j] >= DBL_MIN)
        CHECK(fabs(A->m[i][j]) <= sqrt(A->m[i][i]) * sqrt(A->m[j][j]) * (1.0 + 1e-9));
    }
  }
}

static pfam_canopy canopy_from(const double *d, int e)
{
  pfam_canopy c;
  c.span = d[0];
  c.chord = d[1];
  c.thickness = d[2];
  c.arc_radius = d[3];
  c.arc_half_angle = d[4];
  c.k_A = d[5];
  c.k_B = d[6];
  c.hstar = (pfam_hstar)e;
  return c;
}

static int nonfinite(const double *x, size_t n)
{
  return !finite_all(x, n);
}

/* The span rule of canopy.h, |b - (2 R sin(Theta) + t)| <= 0.05 b, in long
 * double with every length halved (so that nothing overflows, even where
 * long double is double): 1 if it holds, 0 if not, and -1 when the margin
 * lies within the rounding of the library's evaluation in double (a few
 * units in the last place of b and of 2 R sin(Theta) + t, and of the
 * smallest subnormal), where either answer is right. */
static int span_fits(const pfam_canopy *c)
{
  const long double b = 0.5L * (long double)c->span, t = 0.5L * (long double)c->thickness;
  const long double L = (long double)c->arc_radius * sinl((long double)c->arc_half_angle) + t;
  const long double margin = fabsl(b - L) - 0.05L * b;
  const long double slack = 16.0L * (long double)DBL_EPSILON * (b + L) + 0x1p-1070L;
  if (margin > slack)
    return 0;
  return margin < -slack ? 1 : -1;
}

/* The status a canopy deserves, and the name of the first offending member,
 * written from canopy.h's domain, independently of canopy.c. *either is set
 * when the span rule is too close to call: then OK, or EDOM naming "span",
 * are both right (and the status returned is OK). */
static pfam_status canopy_expect(const pfam_canopy *c, const char **field, int *either)
{
  static const char *const names[7] = {"span",           "chord", "thickness", "arc_radius",
                                       "arc_half_angle", "k_A",   "k_B"};
  const double v[7] = {c->span,           c->chord, c->thickness, c->arc_radius,
                       c->arc_half_angle, c->k_A,   c->k_B};
  int i;
  *field = NULL;
  *either = 0;
  if ((int)c->hstar != 0 && (int)c->hstar != 1) {
    *field = "hstar";
    return PFAM_EINVAL;
  }
  for (i = 0; i < 7; ++i)
    if (!isfinite(v[i])) {
      *field = names[i];
      return PFAM_ENONFINITE;
    }
  if (!(c->span > 0.0))
    *field = "span";
  else if (!(c->chord > 0.0))
    *field = "chord";
  else if (!(c->thickness > 0.0 && c->thickness <= c->chord))
    *field = "thickness";
  else if (c->arc_radius < 0.0)
    *field = "arc_radius";
  else if (!(c->arc_half_angle >= 0.0 && c->arc_half_angle <= 1.5707963267948966))
    *field = "arc_half_angle";
  else if (c->arc_half_angle > 0.0 && !(c->arc_radius > 0.0))
    *field = "arc_radius";
  else if (!(c->k_A > 0.0))
    *field = "k_A";
  else if (!(c->k_B > 0.0))
    *field = "k_B";
  else if (c->arc_half_angle > 0.0) {
    const int fits = span_fits(c);
    if (fits == 0)
      *field = "span";
    *either = fits < 0;
  }
  return *field != NULL ? PFAM_EDOM : PFAM_OK;
}

/* log2(2^x + 2^y) */
static double lse2(double x, double y)
{
  const double hi = x > y ? x : y, lo = x > y ? y : x;
  return hi + log2(1.0 + exp2(lo - hi));
}

/* An upper bound, in log2 and to within a few units, of the largest term of
 * a valid canopy under each model (terms.h): when it is below 1000 no term
 * can overflow, and a refusal would be false. */
static double canopy_log2_max(const pfam_canopy *c, int model)
{
  const double lb = log2(c->span), lc = log2(c->chord), lt = log2(c->thickness);
  const double lf = lb - lse2(lb, lc); /* AR/(1+AR) */
  const double lka = log2(c->k_A), lkb = log2(c->k_B);
  double t[8], mx;
  int i, n = 6;
  t[0] = lka + 2.0 * lt + lb;      /* m11, times at most 1.1 */
  t[1] = lkb + 2.0 * lt + lc;      /* m22 (flat) */
  t[2] = lf + 2.0 * lc + lb;       /* m33 */
  t[3] = lf + 3.0 * lb + 2.0 * lc; /* I11 (flat) */
  t[4] = lf + 4.0 * lc + lb;       /* I22 */
  t[5] = 3.0 * lb + 2.0 * lt;      /* I33, times at most 1.7 */
  if (model == 2 && c->arc_half_angle > 0.0) {
    /* Eqs. 50-53 with A = R^2 m_f22, B = I_f11, a_pc >= 2R/pi */
    const double lA = 2.0 * log2(c->arc_radius) + t[1], lB = t[3] - 4.0;
    t[1] = lse2(lA, lB) - 2.0 * log2(c->arc_radius) + 2.0; /* m22 */
    t[3] = lA < lB ? lA : lB;                              /* I11 <= min(A, B) */
    t[6] = log2(c->arc_radius);                            /* a_pc */
    n = 7;
  } else if (model == 3) {
    /* Lissaman-Brown: a* <= pi/8 (a* = Theta/4 or tan(Theta/2)/2, at most
     * Theta/2); the arch factors of m22 and I22 */
    const double la = c->arc_half_angle > 0.0 ? log2(c->arc_half_angle) - 1.0 : -2000.0;
    t[1] = lse2(0.0, 1.0 + 2.0 * (la + lb - lt)) + 2.0 * lt + lc;
    t[4] =
        lse2(0.0, lse2(0.0, lb - lc) + lb - lc + 2.0 * la + 2.0 * (lt - lc)) + lf + 4.0 * lc + lb;
    t[6] = c->arc_half_angle > 0.0 || c->arc_radius > 0.0 ? log2(c->arc_radius) : -2000.0;
    n = 7;
  }
  mx = -2000.0;
  for (i = 0; i < n; ++i)
    mx = t[i] > mx ? t[i] : mx;
  return mx;
}

#ifdef HAVE_WIDE_LDOUBLE
/* |x| certainly beyond DBL_MAX: by a factor 4, so that the library's own
 * rounding cannot bring it back */
static int certainly_overflows(long double x)
{
  return fabsl(x) > 4.0L * (long double)DBL_MAX;
}

/* max |A_ij - A_ji| / max |A_kk| > 2 rtol: the library must find the matrix
 * not symmetric (it allows rtol) */
static int clearly_asymmetric(const double *a, int n)
{
  long double mx = 0.0L, d = 0.0L;
  int i, j;
  for (i = 0; i < n; ++i)
    mx = fabsl((long double)a[i * n + i]) > mx ? fabsl((long double)a[i * n + i]) : mx;
  for (i = 0; i < n; ++i)
    for (j = 0; j < n; ++j) {
      const long double e = fabsl((long double)a[i * n + j] - (long double)a[j * n + i]);
      d = e > d ? e : d;
    }
  return d > 2.0L * (long double)PFAM_SYMMETRY_RTOL * mx * (1.0L + 1e-6L);
}

/* Kirchhoff terms in long double: f = -w x p, g = -v x q - w x h with
 * [p; h] = A [v; w] and q = p, or A12 w when the Munk moment is omitted. */
static void nonlinear_ld(const pfam_mat6 *A, const long double v[3], const long double w[3],
                         int omit, long double f[3], long double g[3])
{
  long double p[3], h[3], q[3];
  int i, k;
  for (i = 0; i < 3; ++i) {
    p[i] = h[i] = q[i] = 0.0L;
    for (k = 0; k < 3; ++k) {
      p[i] += (long double)A->m[i][k] * v[k] + (long double)A->m[i][3 + k] * w[k];
      h[i] += (long double)A->m[3 + i][k] * v[k] + (long double)A->m[3 + i][3 + k] * w[k];
      q[i] += (long double)A->m[i][3 + k] * w[k];
    }
  }
  if (!omit)
    for (i = 0; i < 3; ++i)
      q[i] = p[i];
  for (i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3, k = (i + 2) % 3;
    f[i] = -(w[j] * p[k] - w[k] * p[j]);
    g[i] = -(v[j] * q[k] - v[k] * q[j]) - (w[j] * h[k] - w[k] * h[j]);
  }
}

/* The right-hand side of Eq. 69 (dynamics.h) in long double: does it
 * certainly overflow in double? */
static int rhs_overflows(const pfam_mat6 *R, const pfam_mat6 *A, const double *v, const double *w,
                         const double *wind, const double *f_ext, const double *g_ext, int omit)
{
  long double vl[3], wl[3], ul[3], fr[3], gr[3], fa[3], ga[3], c[3];
  int i;
  for (i = 0; i < 3; ++i) {
    vl[i] = v[i];
    wl[i] = w[i];
    ul[i] = (long double)v[i] - (long double)wind[i];
  }
  nonlinear_ld(R, vl, wl, 0, fr, gr);
  nonlinear_ld(A, ul, wl, omit, fa, ga);
  for (i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3, k = (i + 2) % 3;
    c[i] = wl[j] * wind[k] - wl[k] * wind[j];
  }
  for (i = 0; i < 6; ++i) {
    const long double nl = i < 3 ? f_ext[i] + fr[i] + fa[i] : g_ext[i - 3] + gr[i - 3] + ga[i - 3];
    const long double x = nl - ((long double)A->m[i][0] * c[0] + (long double)A->m[i][1] * c[1] +
                                (long double)A->m[i][2] * c[2]);
    if (certainly_overflows(x) ||
        (certainly_overflows((long double)R->m[i][i] + (long double)A->m[i][i])))
      return 1;
  }
  return 0;
}

/* Eq. 59 in long double: does some entry certainly overflow in double? */
static int rigid_overflows(double m, const double r[3], const pfam_mat3 *J)
{
  int i, k;
  for (i = 0; i < 3; ++i) {
    if (certainly_overflows((long double)m * r[i]))
      return 1;
    for (k = 0; k < 3; ++k) {
      long double x = 0.5L * ((long double)J->m[i][k] + J->m[k][i]);
      if (i == k)
        x += (long double)m * ((long double)r[(i + 1) % 3] * r[(i + 1) % 3] +
                               (long double)r[(i + 2) % 3] * r[(i + 2) % 3]);
      else
        x -= (long double)m * r[i] * r[k];
      if (certainly_overflows(x))
        return 1;
    }
  }
  return 0;
}
#endif

/* The status s against the first applicable code: exactly that code when
 * the input is bad, else one of the outcomes that only the computation can
 * tell (OK, or EDOM for an overflow, or also ENOTSPD where allowed). */
static void check_first(pfam_status s, pfam_status first, int notspd_allowed)
{
  if (first != PFAM_OK)
    CHECK(s == first);
  else
    CHECK(s == PFAM_OK || s == PFAM_EDOM || (notspd_allowed && s == PFAM_ENOTSPD));
}

/* The corrected model on c: the canopy's own status first (as
 * canopy_expect works it out), then OK, EDOM (outside the box or an
 * overflow); a result is finite and no term negative (tiny canopies
 * underflow to 0, as the other models do). */
static void run_corrected(const pfam_canopy *c)
{
  const char *want_field;
  int either;
  const pfam_status want = canopy_expect(c, &want_field, &either);
  pfam_terms t;
  pfam_diag terms_diag;
  pfam_status s, sc;
  fill(&t, sizeof t);
  s = pfam_corrected_terms(c, &t, dg());
  check_out(s, &t, sizeof t);
  terms_diag = DG;
  sc = pfam_corrected_check(c, dg());
  check_status(sc);
  check_diag(sc);
  if (!either)
    check_first(s, want, 0);
  /* the model and its check say the same, in the same words (but where
   * only the model's result overflows) */
  if (sc != PFAM_OK)
    CHECK(s == sc && strcmp(DG.field, terms_diag.field) == 0 &&
          strcmp(DG.message, terms_diag.message) == 0);
  if (s == PFAM_OK)
    CHECK(t.m[0] >= 0.0 && t.m[1] >= 0.0 && t.m[2] >= 0.0 && t.I[0] >= 0.0 && t.I[1] >= 0.0 &&
          t.I[2] >= 0.0);
}

/* The canopy check (which = 0) or one term model (1 flat, 2 arched, 3
 * Lissaman-Brown) on c, against canopy_expect. */
static void run_canopy(const pfam_canopy *c, int which)
{
  const char *want_field;
  int either;
  const pfam_status want = canopy_expect(c, &want_field, &either);
  pfam_status s;
  if (which == 0) {
    s = pfam_canopy_check(c, dg());
    check_status(s);
    check_diag(s);
    if (either) {
      CHECK(s == PFAM_OK || (s == PFAM_EDOM && strcmp(DG.field, "span") == 0));
    } else {
      CHECK(s == want);
      CHECK(s == PFAM_OK || strcmp(DG.field, want_field) == 0);
    }
  } else {
    pfam_terms t;
    fill(&t, sizeof t);
    s = which == 1   ? pfam_flat_terms(c, &t, dg())
        : which == 2 ? pfam_arched_terms(c, &t, dg())
                     : pfam_lissaman_brown_terms(c, &t, dg());
    check_out(s, &t, sizeof t);
    check_first(s, want, 0);
    if (want == PFAM_OK && !either && canopy_log2_max(c, which) < 1000.0)
      CHECK(s == PFAM_OK); /* no false refusal */
  }
}

/* A constructor's outcome against its inputs: from_angle selects
 * pfam_canopy_from_span_angle(b, ch, t, x = Theta), else
 * pfam_canopy_from_span_radius(b, ch, t, x = R). */
static void run_constructor(const double *d, int from_angle)
{
  const double b = d[0], ch = d[1], t = d[2], x = d[3];
  pfam_canopy c;
  pfam_status s, first = PFAM_OK;
  int required = 0; /* OK required, not just allowed */
  int exact = 0;    /* and the arc fits b - t to rounding */
  fill(&c, sizeof c);
  s = from_angle ? pfam_canopy_from_span_angle(b, ch, t, x, &c, dg())
                 : pfam_canopy_from_span_radius(b, ch, t, x, &c, dg());
  check_status(s);
  check_diag(s);
  if (nonfinite(d, 4)) {
    first = PFAM_ENONFINITE;
  } else if (!(b > t) || !(ch > 0.0) || !(t > 0.0 && t <= ch) ||
             (from_angle ? !(x > 0.0 && x <= 1.5707963267948966) : !(x > 0.0))) {
    first = PFAM_EDOM;
  } else if (from_angle) {
    /* R = (b - t)/(2 sin Theta) overflows, or not, by a clear margin */
    const long double R = ((long double)b - t) / (2.0L * sinl((long double)x));
    if (R > 1.000001L * (long double)DBL_MAX)
      first = PFAM_EDOM;
    else /* (an R below the smallest subnormal rounds to 0, refused) */
      exact = required = R < 0.999999L * (long double)DBL_MAX && R >= 0x1p-1072L && b >= 0x1p-1050;
  } else {
    /* q = (b - t)/2R: more than the semicircle, or an angle that underflows */
    const long double q = ((long double)b - t) / (2.0L * (long double)x);
    if (q > 1.0L + 1e-15L || q < 0x1p-1076L)
      first = PFAM_EDOM;
    else /* (a subnormal Theta of 24 bits or more still fits to 5%) */
      required = q < 1.0L - 1e-15L && q >= 0x1p-1050L && b >= 0x1p-1050;
    exact = required && q >= (long double)DBL_MIN;
  }
  if (first != PFAM_OK) {
    CHECK(s == first);
  } else {
    CHECK(s == PFAM_OK || s == PFAM_EDOM);
    if (required)
      CHECK(s == PFAM_OK); /* no false refusal */
  }
  if (s != PFAM_OK) {
    CHECK(filled(&c, sizeof c));
    return;
  }
  CHECK(c.span == b && c.chord == ch && c.thickness == t);
  CHECK(c.k_A == 0.85 && c.k_B == 1.0 && c.hstar == PFAM_HSTAR_QUARTER_THETA);
  CHECK(from_angle ? c.arc_half_angle == x : c.arc_radius == x);
  CHECK(c.arc_radius > 0.0 && isfinite(c.arc_radius));
  CHECK(c.arc_half_angle > 0.0 && c.arc_half_angle <= 1.5707963267948966);
  CHECK(pfam_canopy_check(&c, NULL) == PFAM_OK);
  if (exact) { /* the arc fits b - t to rounding, not just to 5% */
    const long double arc = 2.0L * (long double)c.arc_radius * sinl((long double)c.arc_half_angle);
    const long double bt = (long double)b - t;
    CHECK(fabsl(arc - bt) <= 1e-12L * bt + 0x1p-1070L);
  }
}

/* a canopy whose radius is fitted to its span, within +-20% */
static void run_fitted(const double *d, int e)
{
  pfam_canopy c = canopy_from(d, e);
  const double f = fabs(d[7]) < 0.2 ? d[7] : 0.0;
  int k;
  if (c.arc_half_angle > 0.0 && c.arc_half_angle <= 1.5707963267948966)
    c.arc_radius = (c.span - c.thickness) / (2.0 * sin(c.arc_half_angle)) * (1.0 + f);
  for (k = 0; k < 4; ++k)
    run_canopy(&c, k);
  run_corrected(&c);
}

/* pfam_matrix */
static void run_matrix(const double *d, int e)
{
  (void)e;
  pfam_status s;
  pfam_terms t;
  pfam_mat6 A;
  memcpy(&t, d, sizeof t);
  fill(&A, sizeof A);
  s = pfam_matrix(&t, d[8], d + 9, &A, dg());
  check_out(s, &A, sizeof A);
  if (nonfinite(d, 12))
    check_first(s, PFAM_ENONFINITE, 0);
  else if (!(t.m[0] > 0.0 && t.m[1] > 0.0 && t.m[2] > 0.0 && t.I[0] >= 0.0 && t.I[1] >= 0.0 &&
             t.I[2] >= 0.0 && d[8] > 0.0))
    check_first(s, PFAM_EDOM, 0);
  else
    check_first(s, PFAM_OK, 0);
  if (s == PFAM_OK)
    check_psd_shape(&A);
}

/* pfam_translate, also in place */
static void run_translate(const double *d, int e)
{
  (void)e;
  pfam_status s;
  pfam_mat6 A, Q, B;
  memcpy(&A, d, sizeof A);
  fill(&Q, sizeof Q);
  s = pfam_translate(&A, d + 36, &Q, dg());
  check_out(s, &Q, sizeof Q);
  check_first(s, nonfinite(d, 39) ? PFAM_ENONFINITE : PFAM_OK, 0);
  B = A;
  CHECK(pfam_translate(&B, d + 36, &B, NULL) == s);
  CHECK(s != PFAM_OK || memcmp(&B, &Q, sizeof B) == 0);
  CHECK(s == PFAM_OK || memcmp(&B, &A, sizeof B) == 0);
}

/* pfam_centres */
static void run_centres(const double *d, int e)
{
  (void)e;
  pfam_status s;
  pfam_mat6 A;
  double pr[2];
  memcpy(&A, d, sizeof A);
  fill(pr, sizeof pr);
  s = pfam_centres(&A, &pr[0], &pr[1], dg());
  check_out(s, pr, sizeof pr);
  check_first(s,
              nonfinite(d, 36)                        ? PFAM_ENONFINITE
              : !(A.m[0][0] > 0.0 && A.m[1][1] > 0.0) ? PFAM_EDOM
                                                      : PFAM_OK,
              0);
}

/* pfam_rigid_matrix */
static void run_rigid(const double *d, int e)
{
  (void)e;
  pfam_status s;
  pfam_mat3 J;
  pfam_mat6 A;
  memcpy(&J, d + 4, sizeof J);
  fill(&A, sizeof A);
  s = pfam_rigid_matrix(d[0], d + 1, &J, &A, dg());
  check_out(s, &A, sizeof A);
  if (s == PFAM_OK)
    check_psd_shape(&A);
  if (nonfinite(d, 13)) {
    check_first(s, PFAM_ENONFINITE, 1);
  } else if (!(d[0] > 0.0)) {
    check_first(s, PFAM_EDOM, 1);
  } else {
    check_first(s, PFAM_OK, 1);
#ifdef HAVE_WIDE_LDOUBLE
    if (rigid_overflows(d[0], d + 1, &J))
      CHECK(s == PFAM_EDOM); /* before ENOTSPD */
    if (clearly_asymmetric(&J.m[0][0], 3))
      CHECK(s != PFAM_OK);
#endif
  }
}

/* pfam_momentum */
static void run_momentum(const double *d, int e)
{
  (void)e;
  pfam_status s;
  pfam_mat6 A;
  double ph[6];
  memcpy(&A, d, sizeof A);
  fill(ph, sizeof ph);
  s = pfam_momentum(&A, d + 36, d + 39, ph, ph + 3, dg());
  check_out(s, ph, sizeof ph);
  check_first(s, nonfinite(d, 42) ? PFAM_ENONFINITE : PFAM_OK, 0);
}

/* pfam_nonlinear, any flags */
static void run_nonlinear(const double *d, int e)
{
  pfam_status s;
  pfam_mat6 A;
  double fg[6];
  memcpy(&A, d, sizeof A);
  fill(fg, sizeof fg);
  s = pfam_nonlinear(&A, d + 36, d + 39, (unsigned)e, fg, fg + 3, dg());
  check_out(s, fg, sizeof fg);
  check_first(s,
              ((unsigned)e & ~PFAM_OMIT_MUNK) != 0u ? PFAM_EINVAL
              : nonfinite(d, 42)                    ? PFAM_ENONFINITE
                                                    : PFAM_OK,
              0);
}

/* pfam_accelerations on arbitrary matrices */
static void run_accelerations_any(const double *d, int e)
{
  pfam_status s;
  pfam_mat6 R, A;
  double rates[6];
  memcpy(&R, d, sizeof R);
  memcpy(&A, d + 36, 28 * sizeof(double)); /* the rest of A from the vectors' bytes */
  memcpy(&A.m[4][4], d + 64, 8 * sizeof(double));
  fill(rates, sizeof rates);
  s = pfam_accelerations(&R, &A, d + 72, d + 75, d + 78, d + 81, d + 84, (unsigned)e, rates,
                         rates + 3, dg());
  check_out(s, rates, sizeof rates);
  if (((unsigned)e & ~PFAM_OMIT_MUNK) != 0u) {
    check_first(s, PFAM_EINVAL, 1);
  } else if (nonfinite(d, 87)) { /* R, A and the five vectors: d[0..86] */
    check_first(s, PFAM_ENONFINITE, 1);
  } else {
    check_first(s, PFAM_OK, 1);
#ifdef HAVE_WIDE_LDOUBLE
    if (rhs_overflows(&R, &A, d + 72, d + 75, d + 78, d + 81, d + 84, (int)((unsigned)e & 1u)))
      CHECK(s == PFAM_EDOM); /* before ENOTSPD */
    if (clearly_asymmetric(&R.m[0][0], 6) || clearly_asymmetric(&A.m[0][0], 6))
      CHECK(s != PFAM_OK);
#endif
  }
}

/* pfam_accelerations on symmetric matrices: reaches the solve */
static void run_accelerations_symmetric(const double *d, int e)
{
  pfam_status s;
  pfam_mat6 R, A;
  double rates[6];
  int i, j, k = 0;
  for (i = 0; i < 6; ++i)
    for (j = i; j < 6; ++j, ++k) {
      R.m[i][j] = R.m[j][i] = d[k];
      A.m[i][j] = A.m[j][i] = d[21 + k];
    }
  for (i = 0; i < 6; ++i) /* often positive definite */
    R.m[i][i] = fabs(R.m[i][i]) + 6.0 * (fabs(d[90]) < 1e3 ? fabs(d[90]) : 1.0);
  fill(rates, sizeof rates);
  s = pfam_accelerations(&R, &A, d + 42, d + 45, d + 48, d + 51, d + 54, (unsigned)e & 1u, rates,
                         rates + 3, dg());
  check_out(s, rates, sizeof rates);
  if (nonfinite(&R.m[0][0], 36) || nonfinite(&A.m[0][0], 36) || nonfinite(d + 42, 15)) {
    check_first(s, PFAM_ENONFINITE, 1);
  } else {
    check_first(s, PFAM_OK, 1);
#ifdef HAVE_WIDE_LDOUBLE
    if (rhs_overflows(&R, &A, d + 42, d + 45, d + 48, d + 51, d + 54, (int)((unsigned)e & 1u)))
      CHECK(s == PFAM_EDOM);
#endif
  }
}

/* pfam_ellipsoid_matrix */
static void run_ellipsoid(const double *d, int e)
{
  (void)e;
  pfam_status s;
  pfam_mat6 A;
  int i, j;
  fill(&A, sizeof A);
  s = pfam_ellipsoid_matrix(d, d[3], &A, dg());
  check_out(s, &A, sizeof A);
  check_first(s,
              nonfinite(d, 4)                                           ? PFAM_ENONFINITE
              : !(d[0] > 0.0 && d[1] > 0.0 && d[2] > 0.0 && d[3] > 0.0) ? PFAM_EDOM
                                                                        : PFAM_OK,
              0);
  if (s == PFAM_OK) {
    check_psd_shape(&A);
    for (i = 0; i < 6; ++i)
      for (j = 0; j < 6; ++j)
        CHECK(i == j || A.m[i][j] == 0.0);
  }
}

/* pfam_carlson_rd */
static void run_carlson_rd(const double *d, int e)
{
  (void)e;
  double r;
  pfam_status s;
  fill(&r, sizeof r);
  s = pfami_carlson_rd(d[0], d[1], d[2], &r); /* internal: no diag */
  check_status(s);
  CHECK(s == PFAM_OK ? isfinite(r) : filled(&r, sizeof r));
  check_first(s,
              nonfinite(d, 3) ? PFAM_ENONFINITE
              : !(d[0] >= 0.0 && d[1] >= 0.0 && d[2] > 0.0 && (d[0] > 0.0 || d[1] > 0.0))
                  ? PFAM_EDOM
                  : PFAM_OK,
              0);
  CHECK(s != PFAM_OK || r > 0.0);
}

/* strerror, status_name and version: never NULL, for any code;
   and the line of any diag, NUL-terminated or not, within its room */
static void run_texts(const double *d, int e)
{
  const char *t = pfam_strerror((pfam_status)e), *nm = pfam_status_name((pfam_status)e);
  pfam_diag any;
  char line[64];
  size_t n;
  CHECK(t != NULL && t[0] != '\0' && nm != NULL && strncmp(nm, "PFAM_", 5) == 0);
  CHECK(pfam_version() != NULL);
  memcpy(&any, d, sizeof any < sizeof(double) * 8 ? sizeof any : sizeof(double) * 8);
  memset((char *)&any + sizeof(double) * 8, 'x', sizeof any - sizeof(double) * 8);
  any.status = (pfam_status)e;
  fill(line, sizeof line);
  n = pfam_diag_format(&any, "where", line, (size_t)(e & 63));
  CHECK(n > 0);
  if ((e & 63) > 0)
    CHECK(memchr(line, '\0', (size_t)(e & 63)) != NULL &&
          filled(line + (e & 63), sizeof line - (size_t)(e & 63)));
  else
    CHECK(filled(line, sizeof line));
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
  double d[100];
  int e = 0;
  unsigned sel;
  if (size < 1)
    return 0;
  sel = data[0] % 18u;
  memset(d, 0, sizeof d);
  if (size > 1) {
    const size_t n = size - 1 < sizeof d ? size - 1 : sizeof d;
    memcpy(d, data + 1, n);
    if (size - 1 >= sizeof d + sizeof e)
      memcpy(&e, data + 1 + sizeof d, sizeof e);
    else
      e = (int)(data[size - 1] % 4u) - 1; /* -1..2: the valid enums and two bad ones */
  }
  if (sel <= 3) { /* the canopy check and the three term models */
    const pfam_canopy c = canopy_from(d, e);
    run_canopy(&c, (int)sel);
    if (sel == 2)
      run_corrected(&c);
    return 0;
  }
  if (sel == 15 || sel == 16) { /* the constructors */
    run_constructor(d, sel == 15);
    return 0;
  }
  {
    static void (*const run[18])(const double *, int) = {NULL,
                                                         NULL,
                                                         NULL,
                                                         NULL,
                                                         run_matrix,
                                                         run_translate,
                                                         run_centres,
                                                         run_rigid,
                                                         run_momentum,
                                                         run_nonlinear,
                                                         run_accelerations_any,
                                                         run_accelerations_symmetric,
                                                         run_ellipsoid,
                                                         run_carlson_rd,
                                                         run_texts,
                                                         NULL,
                                                         NULL,
                                                         run_fitted};
    run[sel](d, e);
  }
  return 0;
}
