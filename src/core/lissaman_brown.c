/*
 * lissaman_brown.c: the earlier ellipsoid-based model, for comparison.
 *
 * Reference: P. B. S. Lissaman and G. J. Brown, "Apparent Mass Effects on
 * Parafoil Dynamics", AIAA 93-1236, 1993, as summarised by Barrows (2002),
 * Eqs. 34-39 and 51, 55 and the text around them. The formulas, per unit
 * density, with a* = h* (Eq. 43), t* = t/c and AR = b/c:
 *   m11 = 0.666 (1 + 8/3 a*^2) t^2 b
 *   m22 = 0.267 [1 + 2 (a* / t*)^2 AR^2 (1 - t*^2)] t^2 c
 *   m33 = 0.785 sqrt(1 + 2 a*^2 (1 - t*^2)) AR/(1+AR) b c^2
 *   I11 = 0.055 AR/(1+AR) b^3 c^2
 *   I22 = 0.0308 AR/(1+AR) [1 + (pi/6)(1+AR) AR a*^2 t*^2] c^4 b
 *   I33 = 0.0555 (1 + 8 a*^2) t^2 b^3
 */
#include "internal.h"

/* a b c and a b c d, extended-exponent products in that order */
static pfami_xd mul3(pfami_xd a, pfami_xd b, pfami_xd c)
{
  return pfami_xmul(pfami_xmul(a, b), c);
}

static pfami_xd mul4(pfami_xd a, pfami_xd b, pfami_xd c, pfami_xd d)
{
  return pfami_xmul(mul3(a, b, c), d);
}

/*
 * pfam_lissaman_brown_terms: the table above. The model has a single
 * centre; it is put at the arc centroid, a_pc = a_rc = R sin(Theta)/Theta
 * (Eq. 44), and at height R for Theta = 0 (as pfam_flat_terms).
 * (a* / t*)^2 AR^2 is evaluated as (a* b / t)^2, the same number.
 *
 * The model is not timed, so it has one path only, in extended-exponent
 * arithmetic (internal.h): no intermediate overflows or underflows, e.g.
 * (1 + AR) AR for AR = 1e200, or a* b / t for Theta = 1e-300 and b/t =
 * 1e300; only a result that does overflow is refused. Each product is taken
 * left to right, as the formulas above are written, so that a canopy of
 * moderate size gives the bits that the same formulas give in double.
 */
pfam_status pfam_lissaman_brown_terms(const pfam_canopy *c, pfam_terms *out, pfam_diag *diag)
{
  pfam_terms r;
  pfam_status s;
  pfami_xd as, centre, b, ch, t, ts, AR, f, one, q;
  double a, tsd;

  if (out == NULL)
    return pfami_fail_null(diag, "out");
  s = pfam_canopy_check(c, diag);
  if (s != PFAM_OK)
    return s;
  b = pfami_x(c->span);
  ch = pfami_x(c->chord);
  t = pfami_x(c->thickness);
  if (c->arc_half_angle == 0.0) {
    as = pfami_x(0.0);
    centre = pfami_x(c->arc_radius);
  } else {
    pfami_arch_x(c, &as, &centre); /* Eqs. 43, 44 */
  }
  a = pfami_xval(as); /* a* <= pi/8; where squared and added to 1 it may underflow */
  ts = pfami_xdiv(t, ch);
  tsd = pfami_xval(ts); /* t* <= 1, likewise */
  AR = pfami_xdiv(b, ch);
  f = pfami_xdiv(b, pfami_xadd(b, ch)); /* AR/(1+AR) */
  one = pfami_x(1.0);

  r.m[0] = pfami_xval(mul4(pfami_x(0.666 * (1.0 + (8.0 / 3.0) * a * a)), t, t, b));
  q = pfami_xdiv(pfami_xmul(as, b), t); /* a* b / t */
  q = pfami_xmul(pfami_xmul(pfami_xmul(pfami_x(2.0), q), q), pfami_x(1.0 - tsd * tsd));
  r.m[1] = pfami_xval(mul4(pfami_xmul(pfami_x(0.267), pfami_xadd(one, q)), t, t, ch));
  q = pfami_x(0.785 * sqrt(1.0 + 2.0 * a * a * (1.0 - tsd * tsd)));
  r.m[2] = pfami_xval(mul4(mul3(q, f, b), ch, ch, one));
  r.I[0] = pfami_xval(mul4(mul4(pfami_x(0.055), f, b, b), b, ch, ch));
  q = mul4(pfami_x(PFAMI_PI / 6.0), pfami_xadd(one, AR), AR, as);
  q = mul4(q, as, ts, ts);
  q = mul3(pfami_x(0.0308), f, pfami_xadd(one, q));
  r.I[1] = pfami_xval(mul4(mul4(q, ch, ch, ch), ch, b, one));
  r.I[2] = pfami_xval(mul4(mul4(pfami_x(0.0555 * (1.0 + 8.0 * a * a)), t, t, b), b, b, one));
  r.a_pc = pfami_xval(centre);
  r.a_rc = r.a_pc;
  if (!pfami_terms_finite(&r))
    return pfami_fail_overflow(diag, pfami_bad_term(&r));
  *out = r;
  return PFAM_OK;
}
