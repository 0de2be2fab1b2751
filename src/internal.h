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
    bad |= (((u >> 52) & 0x7ffu) + 1u) >> 11; /* 1 iff exponent is 0x7ff */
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

/* Flat-wing terms for an already-validated canopy (Eqs. 34-39). */
PFAMI_HIDDEN void pfami_flat_terms(const pfam_canopy *c, pfam_terms *out);

#endif /* PFAM_INTERNAL_H */
