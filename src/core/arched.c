/*
 * arched.c: apparent-mass terms of a wing with circular-arc spanwise camber.
 *
 * Reference: Barrows (2002), Eqs. 43-55.
 */
#include "internal.h"

/*
 * Eqs. 50, 52 and 53 in extended-exponent arithmetic (internal.h), for a
 * checked canopy with Theta > 0 outside the fast path's range: the
 * operations of pfam_arched_terms's fast path, one for one and in the same
 * order, so that no intermediate overflows or underflows: R^2 m_f22 (Eq. 45)
 * may lie far beyond DBL_MAX while every result is of moderate size (R =
 * 1e200 and Theta = 1.425e-200 give m22 = m_f22, I11 = I_f11, a_rc = a_pc =
 * R), and the ratio r2m/den of Eq. 50 keeps its product-over-sum form.
 */
static void arched_x(const pfam_canopy *c, pfam_terms *out)
{
  pfami_xterms f;
  pfami_xd hs, apc, R, r2m, den, q;
  double h;
  int k;

  pfami_flat_terms_x(c, &f);
  pfami_arch_x(c, &hs, &apc); /* Eqs. 43, 44 */
  h = pfami_xval(hs);         /* h* <= pi/8: only 1 + 8 h*^2 needs it, where it may underflow */
  R = pfami_x(c->arc_radius);
  r2m = pfami_xmul(pfami_xmul(R, R), f.m[1]); /* J_c11 = R^2 m_f22, Eq. 45 */
  den = pfami_xadd(r2m, f.I[0]);
  out->a_pc = pfami_xval(apc);
  out->a_rc = pfami_xval(pfami_xmul(apc, pfami_xdiv(r2m, den))); /* Eq. 50 */
  q = pfami_xmul(pfami_x(c->thickness), pfami_x(c->thickness));
  q = pfami_xmul(q, pfami_x(c->span));
  q.e -= 2;
  q = pfami_xmul(pfami_xmul(pfami_xmul(pfami_x(c->k_A), pfami_x(1.0 + (8.0 / 3.0) * h * h)),
                            pfami_x(PFAMI_PI)),
                 q);
  out->m[0] = pfami_xval(q);                                        /* Eq. 51 */
  out->m[1] = pfami_xval(pfami_xdiv(den, pfami_xmul(apc, apc)));    /* Eq. 52 */
  out->m[2] = pfami_xval(f.m[2]);                                   /* Eq. 36 unchanged */
  out->I[0] = pfami_xval(pfami_xmul(r2m, pfami_xdiv(f.I[0], den))); /* Eq. 53 */
  out->I[1] = pfami_xval(f.I[1]);                                   /* Eq. 54 */
  q = pfami_xmul(pfami_x(0.055), pfami_x(1.0 + 8.0 * h * h));       /* Eq. 55 */
  for (k = 0; k < 3; ++k)
    q = pfami_xmul(q, pfami_x(c->span));
  q = pfami_xmul(pfami_xmul(q, pfami_x(c->thickness)), pfami_x(c->thickness));
  out->I[2] = pfami_xval(q);
}

/*
 * pfam_arched_terms: Eqs. 43-55 (see terms.h for the list).
 *
 * Eq. 53 is evaluated as I11 = R^2 m_f22 I_f11 / (R^2 m_f22 + I_f11):
 * substituting Eq. 50 (and a_pr = a_pc - a_rc = a_pc I_f11/(R^2 m_f22 +
 * I_f11)) into (a_pr/a_pc)^2 R^2 m_f22 + (a_rc/a_pc)^2 I_f11 gives exactly
 * this product-over-sum form, with no subtraction (docs/equations.md).
 *
 * The fast path below runs in double when every input lies in [2^-64, 2^64)
 * (then no intermediate leaves the normal range); any other canopy of the
 * domain goes to arched_x() (or to the flat terms' own slow path when Theta
 * = 0), so only a result that does overflow is refused.
 */
pfam_status pfam_arched_terms(const pfam_canopy *c, pfam_terms *out, pfam_diag *diag)
{
  pfam_status s;
  double sin_th;

  if (out == NULL)
    return pfami_fail_null(diag, "out");
  s = pfami_canopy_check(c, diag, &sin_th);
  if (s != PFAM_OK)
    return s;
  return pfami_arched_terms(c, sin_th, out, diag);
}

/* pfami_arched_terms: pfam_arched_terms for a checked canopy (internal.h). */
pfam_status pfami_arched_terms(const pfam_canopy *c, double sin_th, pfam_terms *out, pfam_diag *d)
{
  pfam_terms f, r;
  double th, R, hs, apc;
  int moderate;

  th = c->arc_half_angle;
  if (th == 0.0) /* a flat wing, exactly */
    return pfam_flat_terms(c, out, d);
  R = c->arc_radius;
  {
    const double v[7] = {c->span, c->chord, c->thickness, c->k_A, c->k_B, R, th};
    moderate = pfami_all_moderate(v, 7);
  }
  if (!moderate) {
    arched_x(c, &r);
  } else {
    pfami_flat_terms(c, &f);
    pfami_arch(c, sin_th, &hs, &apc);  /* Eqs. 43, 44: the arc's centroid is the pitch centre */
    const double r2m = R * R * f.m[1]; /* J_c11 = R^2 m_f22, Eq. 45 */
    const double den = r2m + f.I[0];

    r.a_pc = apc;
    r.a_rc = apc * (r2m / den); /* Eq. 50 */
    r.m[0] = c->k_A * (1.0 + (8.0 / 3.0) * hs * hs) * PFAMI_PI *
             (c->thickness * c->thickness * c->span / 4.0); /* Eq. 51 */
    r.m[1] = den / (apc * apc);                             /* Eq. 52 */
    r.m[2] = f.m[2];                                        /* Eq. 36 unchanged */
    r.I[0] = r2m * (f.I[0] / den);                          /* Eq. 53 */
    r.I[1] = f.I[1];                                        /* Eq. 54 */
    r.I[2] = 0.055 * (1.0 + 8.0 * hs * hs) * c->span * c->span * c->span * c->thickness *
             c->thickness; /* Eq. 55 */
  }
  if (!pfami_terms_finite(&r))
    return pfami_fail_overflow(d, pfami_bad_term(&r));
  *out = r;
  return PFAM_OK;
}
