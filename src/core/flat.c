/*
 * flat.c: apparent-mass terms of a wing without spanwise camber.
 *
 * Reference: Barrows (2002), Eqs. 34-39 (after Lissaman and Brown, 1993),
 * with k_A and k_B from the canopy (Eqs. 34, 35, 40).
 */
#include "internal.h"

/*
 * pfami_flat_terms: Eqs. 34-39 for a canopy already checked, in double.
 * AR/(1+AR) is evaluated as b/(b+c), which is the same number without the
 * intermediate AR. Exact of range trouble when pfami_flat_moderate(c).
 */
void pfami_flat_terms(const pfam_canopy *c, pfam_terms *out)
{
  const double b = c->span, ch = c->chord, t = c->thickness;
  const double f = b / (b + ch); /* AR/(1+AR) */
  const double S = b * ch;       /* planform area */

  out->m[0] = c->k_A * PFAMI_PI * (t * t * b / 4.0);  /* Eq. 34 */
  out->m[1] = c->k_B * PFAMI_PI * (t * t * ch / 4.0); /* Eq. 35 */
  out->m[2] = f * PFAMI_PI * (ch * ch * b / 4.0);     /* Eq. 36 */
  out->I[0] = 0.055 * f * b * S * S;                  /* Eq. 37 */
  out->I[1] = 0.0308 * f * ch * ch * ch * S;          /* Eq. 38 */
  out->I[2] = 0.055 * b * b * b * t * t;              /* Eq. 39 */
  /* One centre, the centroid, at height R (docs/equations.md, "Choices
   * where the paper is silent"; R = 0 allowed). */
  out->a_pc = c->arc_radius;
  out->a_rc = c->arc_radius;
}

/*
 * pfami_flat_terms_x: Eqs. 34-39 again, for any checked canopy, in
 * extended-exponent arithmetic (internal.h): the operations of
 * pfami_flat_terms one for one and in the same order, so that within the
 * fast path's range the two agree bit for bit. Division by 4 is an exponent
 * shift, as it is exact in double.
 */
void pfami_flat_terms_x(const pfam_canopy *c, pfami_xterms *out)
{
  const pfami_xd b = pfami_x(c->span), ch = pfami_x(c->chord), t = pfami_x(c->thickness);
  const pfami_xd pi = pfami_x(PFAMI_PI);
  const pfami_xd f = pfami_xdiv(b, pfami_xadd(b, ch));
  const pfami_xd S = pfami_xmul(b, ch);
  const pfami_xd tt = pfami_xmul(t, t), cc = pfami_xmul(ch, ch);
  pfami_xd q;

  q = pfami_xmul(tt, b); /* Eq. 34 */
  q.e -= 2;
  out->m[0] = pfami_xmul(pfami_xmul(pfami_x(c->k_A), pi), q);
  q = pfami_xmul(tt, ch); /* Eq. 35 */
  q.e -= 2;
  out->m[1] = pfami_xmul(pfami_xmul(pfami_x(c->k_B), pi), q);
  q = pfami_xmul(cc, b); /* Eq. 36 */
  q.e -= 2;
  out->m[2] = pfami_xmul(pfami_xmul(f, pi), q);
  q = pfami_xmul(pfami_xmul(pfami_x(0.055), f), b); /* Eq. 37 */
  out->I[0] = pfami_xmul(pfami_xmul(q, S), S);
  q = pfami_xmul(pfami_xmul(pfami_x(0.0308), f), ch); /* Eq. 38 */
  out->I[1] = pfami_xmul(pfami_xmul(pfami_xmul(q, ch), ch), S);
  q = pfami_xmul(pfami_xmul(pfami_xmul(pfami_x(0.055), b), b), b); /* Eq. 39 */
  out->I[2] = pfami_xmul(pfami_xmul(q, t), t);
}

/*
 * pfam_flat_terms: public, checked form of Eqs. 34-39. Inputs outside the
 * fast path's range take the extended-exponent path, so only a result that
 * does overflow is refused.
 */
pfam_status pfam_flat_terms(const pfam_canopy *c, pfam_terms *out, pfam_diag *diag)
{
  pfam_terms r;
  pfam_status s;

  if (out == NULL)
    return pfami_fail_null(diag, "out");
  s = pfam_canopy_check(c, diag);
  if (s != PFAM_OK)
    return s;
  if (pfami_flat_moderate(c)) {
    pfami_flat_terms(c, &r);
  } else {
    pfami_xterms x;
    int k;
    pfami_flat_terms_x(c, &x);
    for (k = 0; k < 3; ++k) {
      r.m[k] = pfami_xval(x.m[k]);
      r.I[k] = pfami_xval(x.I[k]);
    }
    r.a_pc = c->arc_radius;
    r.a_rc = c->arc_radius;
  }
  if (!pfami_terms_finite(&r)) /* overflow of b^3 t^2 or b S^2 */
    return pfami_fail_overflow(diag, pfami_bad_term(&r));
  *out = r;
  return PFAM_OK;
}
