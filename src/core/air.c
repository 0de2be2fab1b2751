/*
 * air.c: the rigid-body inertia of the air enclosed by the canopy.
 *
 * Reference: Barrows (2002), Eq. 59 (the real mass's matrix, of which the
 * enclosed air is part: Nomenclature), Figs. 3-5 and the text before Eq. 30
 * (the geometry: elliptic sections along the arc, half-ellipsoidal tips);
 * Lissaman and Brown (1993) for the enclosed ("included") air. The moments
 * are derived in docs/dynamics.md, section 2.
 *
 * Notation (a = c/2, h = t/2, l = (b - t)/2, Theta the half-angle,
 * S = sin Theta, C = cos Theta, R_m = l/S, the radius pfam_mesh_canopy
 * meshes):
 * - the section's area A = pi a h; its second moments A a^2/4 along x and
 *   A h^2/4 across the arc (s, outward); its odd moments are zero;
 * - a point of the arc's body is (x, rho sin phi, -rho cos phi) with
 *   rho = R_m + s, and dV = rho dphi dx ds (Pappus); over phi in
 *   [-Theta, Theta] the integrals
 *   T_c = int (1 - cos phi) = 2 (Theta - S),
 *   T_ss = int sin^2 phi = Theta - S C,
 *   T_cc = int (1 - cos phi)^2 = 3 Theta - 4 S + S C,
 *   and int (3 cos^2 phi - 2 cos phi) = 2 Theta - T_ss - 2 T_c + 2 T_cc;
 * - each cap, a half-ellipsoid of semi-axes a, h, h along x, across the arc
 *   and along its tangent (w >= 0): volume V_c = (2/3) pi a h^2, first
 *   moment along the tangent Q = pi a h^3/4 (centroid at 3h/8), second
 *   moments X = (2/15) pi a^3 h^2 along x and W = (2/15) pi a h^4 across
 *   and along the tangent.
 * About the arc's midpoint P0 = (0, 0, -R_m), z' = z + R_m (down from P0),
 * with a cap's point at y = l + n S + w C, z' = R_m (1 - C) - n C + w S:
 *   V      = A 2 R_m Theta + 2 V_c
 *   int z'  = A (R_m^2 T_c - (h^2/2) S) + 2 (R_m (1 - C) V_c + S Q)
 *           = A (R_m^2 T_c + (4/3) R_m (1 - C) h)       (the h^2 S cancel)
 *   int x^2 = A (a^2/4) 2 R_m Theta + 2 X = A a^2 (R_m Theta/2 + 4 h/15)
 *   int y^2 = A (R_m^3 + (3/4) R_m h^2) T_ss + 2 (l^2 V_c + W + 2 C l Q)
 *   int z'^2 = A R_m^3 T_cc + A (h^2/4) R_m int (3 cos^2 - 2 cos)
 *              + 2 (R_m^2 (1 - C)^2 V_c + W + 2 R_m (1 - C) S Q)
 * with R_m S = l and R_m (1 - C) = l tan(Theta/2). Every term is A times a
 * polynomial of degree 1 to 3 in l and h (times a^2 for int x^2), and
 * every power of R_m is l^k times a ratio of Theta (T_ss/S^3 and so on)
 * with a finite limit at Theta = 0, evaluated without cancellation (series
 * below): the flat wing is the same formulas at Theta = 0, where
 * 2 R_m Theta = 2 l = b - t and the arc's moments are the cylinder's.
 *
 * Range: the polynomials are evaluated on l and h scaled by 2^-e to
 * l + h = b 2^-(e+1) in [1/4, 1/2), where the term of highest degree in the
 * larger of the two is at least 2^-9 of its sum; a term that underflows is
 * far below a sum it joins. The factors A and a^2 and the powers of 2^e are
 * applied in extended-exponent arithmetic (internal.h). So no ratio of the
 * canopy's lengths within the domain loses precision, and scaling every
 * length by a power of two scales the result exactly (while it stays in the
 * normal range).
 */
#include "internal.h"

/* (x - sin x)/x^3 for 0 <= x <= pi: below 1 the series sum_{k>=1}
 * (-1)^(k+1) x^(2k-2)/(2k+1)! (ten terms: the next is below 2^-64 of the
 * sum); above, the closed form, whose x - sin x >= 0.159 x^3 carries a
 * relative error of at most about 6 eps. */
static double g1(double x)
{
  static const double k[10] = {0.16666666666666666,   -0.008333333333333333,
                               0.0001984126984126984, -2.7557319223985893e-06,
                               2.505210838544172e-08, -1.6059043836821613e-10,
                               7.647163731819816e-13, -2.8114572543455206e-15,
                               8.22063524662433e-18,  -1.9572941063391263e-20};
  double s = 0.0, x2 = x * x;
  int i;
  if (x >= 1.0)
    return (x - sin(x)) / (x * x2);
  for (i = 9; i >= 0; --i)
    s = s * x2 + k[i];
  return s;
}

/* T_cc / Theta^5 = int_{-Theta}^{Theta} (1 - cos phi)^2 dphi / Theta^5 for
 * 0 <= Theta <= pi/2, by its series sum_{k>=2} 2 (-1)^k (2^(2k-1) - 2)
 * Theta^(2k-4) / ((2k)! (2k+1)), whose terms fall from 0.1 without
 * cancelling the sum (0.075 at pi/2); sixteen terms, the next below 2^-80. */
static double h_cc(double th)
{
  static const double k[16] = {0.1,
                               -0.011904761904761904,
                               0.0006944444444444445,
                               -2.5553150553150554e-05,
                               6.571360738027404e-07,
                               -1.252605419272086e-08,
                               1.8424041679177067e-10,
                               -2.154957323550102e-12,
                               2.05236379567223e-14,
                               -1.6224266146676277e-16,
                               1.081618516745786e-18,
                               -6.1630695735287436e-21,
                               3.035994999526818e-23,
                               -1.30580431546525e-25,
                               4.946228481491004e-28,
                               -1.6625978100658503e-30};
  double s = 0.0, t2 = th * th;
  int i;
  for (i = 15; i >= 0; --i)
    s = s * t2 + k[i];
  return s;
}

/* The moments of the body of (scaled) lengths l, h and half-angle th, each
 * divided by A = pi a h: the volume V, the centroid's z' zb (down from P0),
 * int x^2 / a^2 (sx), and the central int y^2 (syy) and int z'^2 (szz). */
static void central(double l, double h, double th, double *V, double *zb, double *sx, double *syy,
                    double *szz)
{
  const double S = sin(th), C = cos(th), tn = tan(0.5 * th);
  const double u = th > 0.0 ? th / S : 1.0; /* Theta / sin Theta */
  const double g_1 = g1(th), g_2 = g1(2.0 * th), hc = h_cc(th), t2 = th * th;
  /* the ratios of T_c, T_ss and T_cc to powers of S: T_c = 2 Theta^3 g1(Theta),
   * T_ss = 4 Theta^3 g1(2 Theta), T_cc = Theta^5 h_cc(Theta) */
  const double tc_s2 = 2.0 * g_1 * th * u * u;                   /* T_c / S^2 */
  const double tss_s3 = 4.0 * g_2 * u * u * u;                   /* T_ss / S^3 */
  const double tcc_s3 = t2 * hc * u * u * u;                     /* T_cc / S^3 */
  const double tss_s = 4.0 * g_2 * t2 * u;                       /* T_ss / S */
  const double tc_s = 2.0 * g_1 * t2 * u;                        /* T_c / S */
  const double tcc_s = t2 * t2 * hc * u;                         /* T_cc / S */
  const double k_s = 2.0 * u - tss_s - 2.0 * tc_s + 2.0 * tcc_s; /* int (3 cos^2 - 2 cos) / S */
  const double lt = l * tn, h2 = h * h, h3 = h2 * h;             /* lt = R_m (1 - C) */
  double m_z, s_zz;

  *V = 2.0 * l * u + 4.0 / 3.0 * h;
  m_z = l * l * tc_s2 + 4.0 / 3.0 * lt * h;
  *sx = 0.5 * l * u + 4.0 / 15.0 * h;
  *syy = l * (l * l * tss_s3 + 0.75 * h2 * tss_s) +
         (4.0 / 3.0 * l * l * h + 4.0 / 15.0 * h3 + C * l * h2);
  s_zz = l * (l * l * tcc_s3 + 0.25 * h2 * k_s) +
         (4.0 / 3.0 * lt * lt * h + 4.0 / 15.0 * h3 + S * lt * h2);
  *zb = m_z / *V;
  *szz = s_zz - *V * *zb * *zb; /* about the centroid */
}

pfam_status pfam_enclosed_air_matrix(const pfam_canopy *c, double rho, const double o[3],
                                     pfam_mat6 *A_o, pfam_diag *diag)
{
  pfam_mat6 A;
  pfam_status s;
  pfami_xd ax, a2, xx, yy, zz;
  double sin_th = 0.0, o0, o1, o2, V, zb, sx, syy, szz, J[3], r[3], m, Gz;
  int e;

  if (o == NULL)
    return pfami_fail_null(diag, "o");
  if (A_o == NULL)
    return pfami_fail_null(diag, "A_o");
  /* the canopy's EDOM waits for rho's and o's finiteness (status.h's order) */
  s = pfami_canopy_check(c, diag, &sin_th);
  if (s == PFAM_EINVAL || s == PFAM_ENONFINITE)
    return s;
  if (!isfinite(rho))
    return pfami_fail_nonfinite(diag, "rho", &rho, 1);
  if (!pfami_all_finite(o, 3))
    return pfami_fail_nonfinite(diag, "o", o, 3);
  if (s != PFAM_OK)
    return s;
  if (!(rho > 0.0))
    return pfam_diag_fail(diag, PFAM_EDOM, "rho", "rho = %g is not > 0", rho);
  if (!(c->span > c->thickness))
    return pfam_diag_fail(diag, PFAM_EDOM, "span",
                          "b = %g is not more than the thickness, %g: the tip caps leave no "
                          "room for the arc",
                          c->span, c->thickness);
  /* R_m >= h, that is l >= h sin(Theta): else the sections cross the x axis
   * through the confluence point and the body overlaps itself */
  if (!(c->span - c->thickness >= c->thickness * sin_th))
    return pfam_diag_fail(
        diag, PFAM_EDOM, "span",
        "the arc's radius (b - t)/(2 sin Theta) = %.6g is below t/2 = %.6g, so the "
        "sections cross the axis through the confluence point and the body "
        "has no volume of its own",
        (c->span - c->thickness) / (2.0 * sin_th), 0.5 * c->thickness);
  o0 = o[0]; /* o may point into A_o */
  o1 = o[1];
  o2 = o[2];

  /* l and h scaled by 2^-e, b = f 2^e with f in [1/2, 1): each rounds once
   * (b - t) and is exact after it unless it leaves the normal range */
  (void)frexp(c->span, &e);
  central(pfami_xval(pfami_x2(c->span - c->thickness, -1 - e)),
          pfami_xval(pfami_x2(c->thickness, -1 - e)), c->arc_half_angle, &V, &zb, &sx, &syy, &szz);

  /* back to the canopy's units: mass rho A V 2^e, inertias rho A (...) 2^3e
   * and rho A a^2 sx 2^e, with A = pi a h */
  ax = pfami_xmul(pfami_x(rho),
                  pfami_xmul(pfami_x(PFAMI_PI),
                             pfami_xmul(pfami_x2(c->chord, -1), pfami_x2(c->thickness, -1))));
  a2 = pfami_xmul(pfami_x2(c->chord, -1), pfami_x2(c->chord, -1));
  m = pfami_xval(pfami_xmul(ax, pfami_x2(V, e)));
  xx = pfami_xmul(ax, pfami_xmul(a2, pfami_x2(sx, e)));
  yy = pfami_xmul(ax, pfami_x2(syy, 3 * e));
  zz = pfami_xmul(ax, pfami_x2(szz, 3 * e));
  J[0] = pfami_xval(pfami_xadd(yy, zz));
  J[1] = pfami_xval(pfami_xadd(xx, zz));
  J[2] = pfami_xval(pfami_xadd(xx, yy));

  /* the centroid, zb 2^e below P0 = (0, 0, -R_m), or at (0, 0, -R) for the
   * flat wing; R_m = (b - t)/(2 sin Theta) rounded once, as the mesh's */
  if (c->arc_half_angle > 0.0) {
    const pfami_xd rx = pfami_xdiv(pfami_x(c->span - c->thickness), pfami_x(2.0 * sin_th));
    Gz = pfami_xval(pfami_xadd(pfami_x2(-rx.m, rx.e), pfami_x2(zb, e)));
  } else {
    Gz = -c->arc_radius;
  }

  /* Eq. 59's form about O, r = G - O (pfami_rigid_form, as pfam_rigid_matrix) */
  r[0] = 0.0 - o0; /* G = (0, 0, Gz) */
  r[1] = 0.0 - o1;
  r[2] = Gz - o2;
  {
    const double JG[3][3] = {{J[0], 0.0, 0.0}, {0.0, J[1], 0.0}, {0.0, 0.0, J[2]}};
    pfami_rigid_form(m, r, JG, &A);
  }
  if (!isfinite(Gz) || !pfami_mat6_finite(&A))
    return pfami_fail_overflow(diag, "the enclosed air's inertia about o");
  *A_o = A;
  return PFAM_OK;
}
