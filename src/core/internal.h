/*
 * internal.h: helpers shared by the library's source files. Not installed.
 * Visibility: pfami_ functions are hidden in the shared library.
 */
#ifndef PFAM_INTERNAL_H
#define PFAM_INTERNAL_H

#include <float.h>
#include <math.h>
#include <stdint.h>
#include <string.h>

#include "parafoil_am/parafoil_am.h"

#if defined(__GNUC__) && __GNUC__ >= 4
#  define PFAMI_HIDDEN __attribute__((visibility("hidden")))
#else
#  define PFAMI_HIDDEN
#endif

/* pi to double precision; M_PI is not ISO C. */
#define PFAMI_PI 3.14159265358979323846

/* The finiteness test below reads the IEEE 754 binary64 layout. */
typedef char pfami_assert_ieee_double
    [(sizeof(double) == 8 && DBL_MANT_DIG == 53 && DBL_MAX_EXP == 1024) ? 1 : -1];

/* All n values finite. Branch-free on the IEEE 754 exponent field (all ones
 * for Inf and NaN), so that the 36 checks of a 6x6 matrix vectorise instead of
 * costing a compare-and-branch each; the checks on every call are a large part
 * of the cost of pfam_translate otherwise. */
static inline int pfami_all_finite(const double *x, int n)
{
  uint64_t bad = 0;
  int i;
  for (i = 0; i < n; ++i) {
    uint64_t u;
    memcpy(&u, &x[i], sizeof u);
    bad |= (((u >> 52) & 0x7FFU) + 1U) >> 11U; /* 1 iff exponent is 0x7ff */
  }
  return bad == 0;
}

static inline int pfami_mat6_finite(const pfam_mat6 *A)
{
  return pfami_all_finite(&A->m[0][0], 36);
}

/* Every member of a terms struct finite: the last check before a result is
 * written, so that finite inputs whose result would overflow (or form 0/0)
 * are reported as PFAM_EDOM instead of passing on Inf or NaN. */
static inline int pfami_terms_finite(const pfam_terms *t)
{
  return pfami_all_finite(t->m, 3) && pfami_all_finite(t->I, 3) && isfinite(t->a_pc) &&
         isfinite(t->a_rc);
}

/* Symmetric to rtol: |A_ij - A_ji| <= rtol max_k |A_kk|. a is n x n,
 * row-major. The scale is the largest diagonal entry, which bounds every
 * entry of a positive semi-definite matrix (|A_ij| <= sqrt(A_ii A_jj)), as
 * every generalized inertia is; it costs n reads instead of n^2. Branch-free
 * so that it vectorises. */
static inline int pfami_symmetric(const double *a, int n, double rtol)
{
  double mx = 0.0, tol;
  int bad = 0, i, j;
  for (i = 0; i < n; ++i) {
    const double x = fabs(a[i * n + i]);
    mx = x > mx ? x : mx;
  }
  tol = rtol * mx;
  /* independent comparisons ORed together: no serial max chain */
  for (i = 0; i < n; ++i)
    for (j = i + 1; j < n; ++j)
      bad |= fabs(a[i * n + j] - a[j * n + i]) > tol;
  return !bad;
}

/* Eq. 59's form of a rigid body about O: [m I, -m r^x; m r^x, J_G - m r^x r^x]
 * with r = G - O and J_G symmetric (its upper triangle is read), no checks.
 * m r first: the coupling block uses it, and the inertia block built from the
 * same products stays consistent with it at any magnitude (r_j^2 alone can
 * underflow where m r_j r_j does not: found by fuzzing); the diagonal as m
 * times the sum of the other two squares, since |r|^2 - r_i^2 cancels when r
 * lies nearly along axis i (also found by fuzzing). The result is exactly
 * symmetric. Used by pfam_rigid_matrix, pfam_enclosed_air_matrix and
 * pfam_mesh_air_matrix. */
static inline void pfami_rigid_form(double mass, const double r[3], const double J[3][3],
                                    pfam_mat6 *A)
{
  double mr[3];
  int i, j;
  for (i = 0; i < 3; ++i)
    mr[i] = mass * r[i];
  memset(A, 0, sizeof *A);
  for (i = 0; i < 3; ++i)
    A->m[i][i] = mass;
  /* upper-right block -m r^x, lower-left its transpose m r^x */
  A->m[0][4] = mr[2];
  A->m[0][5] = -mr[1];
  A->m[1][3] = -mr[2];
  A->m[1][5] = mr[0];
  A->m[2][3] = mr[1];
  A->m[2][4] = -mr[0];
  for (i = 0; i < 3; ++i)
    for (j = i; j < 3; ++j)
      A->m[3 + i][3 + j] =
          J[i][j] + (i == j ? mr[(i + 1) % 3] * r[(i + 1) % 3] + mr[(i + 2) % 3] * r[(i + 2) % 3]
                            : -mr[i] * r[j]);
  for (i = 0; i < 6; ++i)
    for (j = 0; j < i; ++j)
      A->m[i][j] = A->m[j][i];
}

/* out = a x b; out may alias a or b */
static inline void pfami_cross(const double a[3], const double b[3], double out[3])
{
  const double x = a[1] * b[2] - a[2] * b[1];
  const double y = a[2] * b[0] - a[0] * b[2];
  const double z = a[0] * b[1] - a[1] * b[0];
  out[0] = x;
  out[1] = y;
  out[2] = z;
}

/* h* of Eq. 43 as c->hstar selects, and sin(Theta), for a checked canopy
 * with Theta > 0. For PFAM_HSTAR_ARC, (1 - cos T)/(2 sin T) is computed as
 * tan(T/2)/2 from sin(T/2) and cos(T/2), which has no cancellation at small
 * T, and sin T = 2 sin(T/2) cos(T/2) reuses them. */
static inline void pfami_arch_angle(const pfam_canopy *c, double *hstar, double *sin_th)
{
  const double th = c->arc_half_angle;
  if (c->hstar == PFAM_HSTAR_ARC) { /* Eq. 43, left */
    const double sh = sin(0.5 * th), ch = cos(0.5 * th);
    *hstar = 0.5 * sh / ch;
    *sin_th = 2.0 * sh * ch;
  } else { /* Eq. 43, right */
    *hstar = 0.25 * th;
    *sin_th = sin(th);
  }
}

/* The arch of a checked canopy with Theta > 0, shared by the models that use
 * it: h* (Eq. 43) and the height of the arc's centroid above the confluence
 * point, R sin(Theta)/Theta (Eq. 44); sin_th is sin(Theta), as
 * pfami_canopy_check gave it. */
static inline void pfami_arch(const pfam_canopy *c, double sin_th, double *hstar, double *centroid)
{
  if (c->hstar == PFAM_HSTAR_ARC)
    pfami_arch_angle(c, hstar, &sin_th);
  else
    *hstar = 0.25 * c->arc_half_angle; /* Eq. 43, right; sin(Theta) from the check */
  *centroid = c->arc_radius * sin_th / c->arc_half_angle; /* Eq. 44 */
}

/*
 * Range. The fast paths of the canopy models multiply up to six inputs; when
 * every input lies in [2^-64, 2^64) no intermediate can overflow or leave the
 * normal range (the worst, R^2 m_f22 against I_f11 in Eq. 50, stays within
 * 2^-701 and 2^580). Outside that box the models take a slow path in
 * extended-exponent arithmetic, so that a canopy inside the domain is never
 * refused, nor its result spoilt, because an intermediate value overflows or
 * underflows.
 *
 * pfami_all_moderate: 1 when every one of n positive values lies in
 * [2^-64, 2^64) (biased exponents 959 to 1086), read from the exponent
 * fields. Branch-free, since it is the fast paths' gate, run on every call.
 */
static inline int pfami_all_moderate(const double *x, int n)
{
  uint64_t any = 0;
  int i;
  for (i = 0; i < n; ++i) {
    uint64_t u;
    memcpy(&u, &x[i], sizeof u);
    any |= (u >> 52) - 959U; /* the sign bit makes a negative x fail too */
  }
  return (any & ~(uint64_t)127U) == 0;
}

/* 2^k as a double, for -1022 <= k <= 1023 (built from its bits). */
static inline double pfami_pow2(int k)
{
  const uint64_t u = (uint64_t)(k + 1023) << 52;
  double d;
  memcpy(&d, &u, sizeof d);
  return d;
}

/* x 2^k rounded once, as C99 scalbn, but without errno (scalbn and ldexp
 * set errno on overflow and underflow, and the library leaves errno alone),
 * for x = 0 or a mantissa, 0.5 <= |x| < 1. As two exact powers of two,
 * 2^h 2^(k-h) with h = k/2: the first product is exact (normal) for
 * k >= -2042, so only the second rounds. Beyond +-2046, x 2^k is Inf or 0
 * anyway, and k is clamped there. */
static inline double pfami_scale2(double x, int k)
{
  int h;
  if (k > 2046)
    k = 2046;
  else if (k < -2044)
    k = -2044;
  h = k / 2;
  return x * pfami_pow2(h) * pfami_pow2(k - h);
}

/*
 * Extended-exponent numbers m 2^e (m = 0, or 0.5 <= |m| < 1), for the slow
 * paths: products, quotients and sums of them never overflow or underflow
 * (the exponent is an int). For operands and results in the normal range of
 * double each operation rounds exactly as the same double operation, since
 * scaling by a power of two is exact; so a slow path that repeats a fast
 * path's operations in the same order returns the same bits wherever the
 * fast path stays in range (tests/core/test_arched.c checks this bit for bit).
 */
typedef struct pfami_xd {
  double m;
  int e;
} pfami_xd;

/* A zero carries the exponent PFAMI_XD_ZERO_E, far below any other, so that
 * sums need no special case: aligned to any other number it contributes
 * nothing. */
#define PFAMI_XD_ZERO_E (-(1 << 20))

static inline pfami_xd pfami_x(double v)
{
  pfami_xd r;
  r.m = frexp(v, &r.e);
  if (v == 0.0)
    r.e = PFAMI_XD_ZERO_E;
  return r;
}

/* v 2^k, exactly */
static inline pfami_xd pfami_x2(double v, int k)
{
  pfami_xd r = pfami_x(v);
  r.e += k;
  return r;
}

static inline pfami_xd pfami_xmul(pfami_xd a, pfami_xd b)
{
  return pfami_x2(a.m * b.m, a.e + b.e);
}

static inline pfami_xd pfami_xdiv(pfami_xd a, pfami_xd b)
{
  return pfami_x2(a.m / b.m, a.e - b.e);
}

/* a + b: the smaller is aligned to the larger's exponent; bits it loses
 * below 2^-1074 of the larger's mantissa cannot change the rounded sum. */
static inline pfami_xd pfami_xadd(pfami_xd a, pfami_xd b)
{
  if (a.e < b.e) {
    const pfami_xd t = a;
    a = b;
    b = t;
  }
  return pfami_x2(a.m + pfami_scale2(b.m, b.e - a.e), a.e);
}

/* the double nearest m 2^e: Inf on overflow, 0 or a subnormal on underflow */
static inline double pfami_xval(pfami_xd a)
{
  return pfami_scale2(a.m, a.e);
}

/* The arch in extended-exponent form, for the slow paths (Eqs. 43, 44):
 * h* and R sin(Theta)/Theta, Theta > 0. From 2^-64 up the same operations as
 * pfami_arch; below, sin(Theta)/Theta and tan(Theta/2)/(2 Theta) round to 1
 * and 1/4 (their relative departures are Theta^2/6 and Theta^2/12 < 2^-129),
 * so h* = Theta/4 and the centroid is R, exactly, also for a subnormal Theta
 * whose halving would round. */
static inline void pfami_arch_x(const pfam_canopy *c, pfami_xd *hstar, pfami_xd *centroid)
{
  const double th = c->arc_half_angle;
  if (th >= 0x1p-64) {
    double hs, sin_th;
    pfami_arch_angle(c, &hs, &sin_th);
    *hstar = pfami_x(hs);
    *centroid = pfami_xdiv(pfami_xmul(pfami_x(c->arc_radius), pfami_x(sin_th)), pfami_x(th));
  } else {
    *hstar = pfami_x2(th, -2);
    *centroid = pfami_x(c->arc_radius);
  }
}

/* The flat-wing terms of a checked canopy in extended-exponent form (the
 * slow path of Eqs. 34-39). */
typedef struct pfami_xterms {
  pfami_xd m[3], I[3];
} pfami_xterms;
PFAMI_HIDDEN void pfami_flat_terms_x(const pfam_canopy *c, pfami_xterms *out);

/* 1 when the flat-wing fast path is exact of range trouble for c: b, c, t,
 * k_A and k_B in [2^-64, 2^64) (R is only copied, Theta is not used). */
static inline int pfami_flat_moderate(const pfam_canopy *c)
{
  const double v[5] = {c->span, c->chord, c->thickness, c->k_A, c->k_B};
  return pfami_all_moderate(v, 5);
}

/* ---- failures (pfam_diag_fail, diag.c) ---------------------------------- */

/* PFAM_EINVAL for the NULL pointer argument `name` */
static inline pfam_status pfami_fail_null(pfam_diag *d, const char *name)
{
  return pfam_diag_fail(d, PFAM_EINVAL, name, "a NULL pointer");
}

/* PFAM_ENONFINITE for the first of x[0, n) that is NaN or infinite, named
 * name[i] (n > 1) or name (n == 1); PFAM_OK when all are finite. */
static inline pfam_status pfami_fail_nonfinite(pfam_diag *d, const char *name, const double *x,
                                               int n)
{
  int i;
  for (i = 0; i < n; ++i)
    if (!isfinite(x[i])) {
      if (n == 1)
        return pfam_diag_fail(d, PFAM_ENONFINITE, name, "%s = %g", name, x[i]);
      return pfam_diag_fail(d, PFAM_ENONFINITE, name, "%s[%d] = %g", name, i, x[i]);
    }
  return PFAM_OK;
}

/* As pfami_fail_nonfinite, for a 6x6 matrix (named A[i][j]) */
static inline pfam_status pfami_fail_nonfinite6(pfam_diag *d, const char *name, const pfam_mat6 *A)
{
  int i, j;
  for (i = 0; i < 6; ++i)
    for (j = 0; j < 6; ++j)
      if (!isfinite(A->m[i][j]))
        return pfam_diag_fail(d, PFAM_ENONFINITE, name, "%s[%d][%d] = %g", name, i, j, A->m[i][j]);
  return PFAM_OK;
}

/* PFAM_ENOTSPD for an n x n matrix a (named name) that pfami_symmetric
 * refused to rtol: the first pair that is out */
static inline pfam_status pfami_fail_asymmetric(pfam_diag *d, const char *name, const double *a,
                                                int n, double rtol)
{
  double mx = 0.0;
  int i, j, bi = 0, bj = 1, found = 0;
  for (i = 0; i < n; ++i)
    mx = fabs(a[i * n + i]) > mx ? fabs(a[i * n + i]) : mx;
  for (i = 0; i < n && !found; ++i)
    for (j = i + 1; j < n && !found; ++j)
      if (fabs(a[i * n + j] - a[j * n + i]) > rtol * mx) {
        bi = i;
        bj = j;
        found = 1;
      }
  return pfam_diag_fail(d, PFAM_ENOTSPD, name,
                        "%s is not symmetric: %s[%d][%d] = %g but %s[%d][%d] = %g, more than %g "
                        "of the largest diagonal entry apart",
                        name, name, bi, bj, a[bi * n + bj], name, bj, bi, a[bj * n + bi], rtol);
}

/* PFAM_EDOM for a result beyond double precision (finite inputs whose
 * product overflows): no one argument is at fault */
static inline pfam_status pfami_fail_overflow(pfam_diag *d, const char *what)
{
  return pfam_diag_fail(d, PFAM_EDOM, "",
                        "%s overflows double precision (the inputs are finite, but too large "
                        "or too far apart in size for it)",
                        what);
}

/* The first term of r that is not finite, for pfami_fail_overflow */
static inline const char *pfami_bad_term(const pfam_terms *r)
{
  static const char names[8][8] = {"m11", "m22", "m33", "I11", "I22", "I33", "a_pc", "a_rc"};
  const double v[8] = {r->m[0], r->m[1], r->m[2], r->I[0], r->I[1], r->I[2], r->a_pc, r->a_rc};
  int i;
  for (i = 0; i < 7; ++i)
    if (!isfinite(v[i]))
      break;
  return names[i];
}

/* Carlson's symmetric elliptic integral of the second kind (ellipsoid.c),
 * R_D(x, y, z) = (3/2) int_0^inf dt / ((t+z) sqrt((t+x)(t+y)(t+z))), by
 * the duplication algorithm (B. C. Carlson, "Numerical computation of real
 * or complex elliptic integrals", Numer. Algorithms 10, 1995), to a few
 * ulps: x, y >= 0, not both 0, z > 0. PFAM_EINVAL (out NULL),
 * PFAM_ENONFINITE, PFAM_EDOM (outside the domain, or a value that
 * overflows or underflows to 0), *out untouched. pfam_ellipsoid_matrix's
 * yardstick; tested directly through the objects. */
PFAMI_HIDDEN pfam_status pfami_carlson_rd(double x, double y, double z, double *out);

/* pfam_canopy_check, also giving sin(Theta) (0 for a flat wing), which the
 * check needs for the span (b = 2 R sin(Theta) + t) and the models reuse. */
PFAMI_HIDDEN pfam_status pfami_canopy_check(const pfam_canopy *c, pfam_diag *d, double *sin_th);

/* pfam_arched_terms for a canopy pfami_canopy_check accepted, with the
 * sin(Theta) it gave: PFAM_OK, or PFAM_EDOM on overflow. */
PFAMI_HIDDEN pfam_status pfami_arched_terms(const pfam_canopy *c, double sin_th, pfam_terms *out,
                                            pfam_diag *d);

/* Flat-wing terms for an already-validated canopy (Eqs. 34-39). */
PFAMI_HIDDEN void pfami_flat_terms(const pfam_canopy *c, pfam_terms *out);

#endif /* PFAM_INTERNAL_H */
