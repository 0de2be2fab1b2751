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
typedef char pfami_assert_ieee_double[(sizeof(double) == 8 && DBL_MANT_DIG == 53 &&
                                       DBL_MAX_EXP == 1024)
                                          ? 1
                                          : -1];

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

/* The arch of a checked canopy with Theta > 0, shared by the models that use
 * it: h* of Eq. 43 as c->hstar selects, and the height of the arc's
 * centroid above the confluence point, R sin(Theta)/Theta (Eq. 44). For
 * PFAM_HSTAR_ARC, (1 - cos T)/(2 sin T) is computed as tan(T/2)/2 from
 * sin(T/2) and cos(T/2), which has no cancellation at small T, and
 * sin T = 2 sin(T/2) cos(T/2) reuses them. */
static inline void pfami_arch(const pfam_canopy *c, double *hstar, double *centroid)
{
  const double th = c->arc_half_angle;
  double sin_th;
  if (c->hstar == PFAM_HSTAR_ARC) { /* Eq. 43, left */
    const double sh = sin(0.5 * th), ch = cos(0.5 * th);
    *hstar = 0.5 * sh / ch;
    sin_th = 2.0 * sh * ch;
  } else { /* Eq. 43, right */
    *hstar = 0.25 * th;
    sin_th = sin(th);
  }
  *centroid = c->arc_radius * sin_th / th; /* Eq. 44 */
}

/* Flat-wing terms for an already-validated canopy (Eqs. 34-39). */
PFAMI_HIDDEN void pfami_flat_terms(const pfam_canopy *c, pfam_terms *out);

#endif /* PFAM_INTERNAL_H */
