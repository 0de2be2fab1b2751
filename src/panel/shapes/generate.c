/*
 * generate.c: the canopy and ellipsoid meshes.
 *
 * References: Barrows (2002), Figs. 3-5 and the text before Eq. 30 (the
 * wing: elliptic sections, ellipsoidal tip caps semicircular in x = const
 * planes); Eqs. 41-43 (the arch). Other sections: section.c.
 */
#include "../panel_internal.h"

/* ---- generators ------------------------------------------------------- */

/* Rings of n vertices, stored ring after ring, plus optional poles; faces
 * join ring r (lower) to ring r + 1 (higher). A pole is ring -1 (before the
 * first) or ring nr (after the last). */
typedef struct builder {
  pfam_mesh m;
  size_t nf;
} builder;

static void quad(builder *b, long a0, long a1, long b1, long b0)
{
  long *f = b->m.f[b->nf++];
  f[0] = a0;
  f[1] = a1;
  f[2] = b1;
  f[3] = b0;
}

static void tri(builder *b, long p, long q, long r)
{
  long *f = b->m.f[b->nf++];
  f[0] = p;
  f[1] = q;
  f[2] = r;
  f[3] = -1;
}

/* joins consecutive rings [first, first + nr) of n vertices each; the
 * vertex of ring r, index j, is base + r n + j */
static void band(builder *b, long base, int nr, int n)
{
  int r, j;
  for (r = 0; r + 1 < nr; ++r)
    for (j = 0; j < n; ++j) {
      const long a0 = base + (long)r * n + j, a1 = base + (long)r * n + (j + 1) % n;
      quad(b, a0, a1, a1 + n, a0 + n);
    }
}

/* a fan from ring (base, n) up to the pole vertex (pole above the ring) or
 * from the pole down to it (pole below) */
static void fan(builder *b, long base, int n, long pole, int pole_above)
{
  int j;
  for (j = 0; j < n; ++j) {
    const long a0 = base + j, a1 = base + (j + 1) % n;
    if (pole_above)
      tri(b, a0, a1, pole);
    else
      tri(b, pole, a1, a0);
  }
}

/* The radius of the meshed arc: the one that makes the mesh b wide with
 * the canopy's half-angle, (b - t)/(2 sin Theta), which is R for a canopy
 * whose span fits its arc exactly (pfam_canopy_check allows 5%). */
static double mesh_radius(const pfam_canopy *c)
{
  return (0.5 * c->span - 0.5 * c->thickness) / sin(c->arc_half_angle);
}

/* The frame of the canopy's section at arc angle th (arched, on the arc of
 * radius rad) or spanwise fraction q in [-1, 1] (flat): its centre C,
 * thickness direction nr (up, radially out of the arc) and spanwise
 * direction sd. */
static void section_frame(const pfam_canopy *c, double rad, double th, double q, double C[3],
                          double nr[3], double sd[3])
{
  C[0] = nr[0] = sd[0] = 0.0;
  if (c->arc_half_angle > 0.0) {
    C[1] = rad * sin(th);
    C[2] = -rad * cos(th);
    nr[1] = sin(th);
    nr[2] = -cos(th);
    sd[1] = cos(th);
    sd[2] = sin(th);
  } else {
    C[1] = q * 0.5 * (c->span - c->thickness);
    C[2] = -c->arc_radius;
    nr[1] = 0.0;
    nr[2] = -1.0;
    sd[1] = 1.0;
    sd[2] = 0.0;
  }
}

static int even_in(int n, int lo, int hi)
{
  return n >= lo && n <= hi && n % 2 == 0;
}

/* The point at angle ph around the section, from its centre: x along e_x
 * and h along nr. The paper's ellipse is (c/2) cos(ph), (t/2) sin(ph); any
 * other section is y_c + sign(sin ph) (t/2) T at the station sin^2(ph/2)
 * = (1 - cos ph)/2 from the leading edge (without the cancellation near
 * it), an ellipse's (t/2) |sin ph| kept exact. */
static void section_point(const pfami_section *S, const pfam_canopy *c, double ph, double *x,
                          double *h)
{
  const double half = sin(0.5 * ph);
  double mean, form;
  *x = 0.5 * c->chord * cos(ph);
  if (S->plain) {
    *h = 0.5 * c->thickness * sin(ph);
    return;
  }
  pfami_section_at(S, half * half, &mean, &form);
  if (S->kind == PFAM_SECTION_ELLIPSE)
    *h = c->chord * mean + 0.5 * c->thickness * sin(ph);
  else
    *h = c->chord * mean + (sin(ph) < 0.0 ? -0.5 : 0.5) * c->thickness * form;
}

/* Of two statuses of checks, the one the order EINVAL, ENONFINITE, EDOM
 * puts first (status.h). */
static pfam_status first_of(pfam_status a, pfam_status b)
{
  if (a == PFAM_OK)
    return b;
  if (b == PFAM_OK)
    return a;
  return a > b ? a : b; /* EINVAL -1, ENONFINITE -2, EDOM -3 */
}

pfam_status pfam_mesh_canopy(const pfam_canopy *c, int n_around, int n_span, int n_tip,
                             pfam_mesh *out)
{
  const pfam_section e = pfam_section_ellipse();
  return pfam_mesh_canopy_section(c, &e, n_around, n_span, n_tip, out);
}

/*
 * pfam_mesh_canopy_section: see panel.h. The section at a station has
 * centre C, thickness direction nr (up, radially out of the arc) and
 * spanwise direction s; its points are C + x e_x + h nr (section_point).
 * A cap at a tip is
 *   C + x cos(psi) e_x + (h_P + (h - h_P) cos(psi)) nr
 *     + (t/2) sin(psi) (+-s),   0 <= psi <= pi/2,
 * the section scaled toward P = (0, h_P), its mid-chord point on the mean
 * line; for the paper's ellipse (h_P = 0) the half-ellipsoid whose x = const
 * sections are semicircles of the local half-thickness.
 */
pfam_status pfam_mesh_canopy_section(const pfam_canopy *c, const pfam_section *sec, int n_around,
                                     int n_span, int n_tip, pfam_mesh *out)
{
  builder b;
  pfam_status s;
  const char *field;
  size_t nv, nf;
  long v = 0, left0, right0, pole_l, pole_r;
  int k, j, r, side;
  double rad = 0.0, hp, form;
  pfami_section S;

  if (out == NULL || sec == NULL)
    return PFAM_EINVAL;
  s = first_of(pfam_canopy_check(c, &field), pfami_section_check(sec));
  if (s != PFAM_OK)
    return s;
  if (!even_in(n_around, 8, 4096) || !even_in(n_span, 2, 4096) || n_tip < 1 || n_tip > 256)
    return PFAM_EDOM;
  if (!(c->span > c->thickness))
    return PFAM_EDOM; /* no room for the constant part between the caps */
  if (c->arc_half_angle > 0.0 && !isfinite(rad = mesh_radius(c)))
    return PFAM_EDOM;
  /* the inner surface is rad - t/2 from the x axis through the confluence
   * point: at or below it the sections meet or cross there, and the surface
   * is no body (b - t <= t sin(Theta), as pfam_enclosed_air_matrix refuses
   * below it) */
  if (c->arc_half_angle > 0.0 && !(rad > 0.5 * c->thickness))
    return PFAM_EDOM;

  nv = (size_t)(n_span + 1) * (size_t)n_around + 2 * ((size_t)(n_tip - 1) * (size_t)n_around + 1);
  nf = (size_t)n_span * (size_t)n_around + 2 * (size_t)n_tip * (size_t)n_around;
  s = pfam_mesh_alloc(nv, nf, &b.m);
  if (s != PFAM_OK)
    return s;
  b.nf = 0;
  pfami_section_init(sec, &S); /* checked above */
  pfami_section_at(&S, 0.5, &hp, &form);
  hp *= c->chord; /* the caps' centre: 0 for an uncambered section */

  /* stations along the constant part, cosine spaced */
  for (k = 0; k <= n_span; ++k) {
    const double q = -cos(PFAMI_PI * k / n_span);
    double C[3], nr[3], sd[3];
    section_frame(c, rad, q * c->arc_half_angle, q, C, nr, sd);
    for (j = 0; j < n_around; ++j, ++v) {
      const double ph = 2.0 * PFAMI_PI * j / n_around;
      double x, h;
      section_point(&S, c, ph, &x, &h);
      b.m.v[v][0] = C[0] + x;
      b.m.v[v][1] = C[1] + h * nr[1];
      b.m.v[v][2] = C[2] + h * nr[2];
    }
  }
  band(&b, 0, n_span + 1, n_around);

  /* the caps: rings 1..n_tip-1 and the apex, for each side */
  left0 = v;
  for (side = 0; side < 2; ++side) {
    const double sgn = side == 0 ? -1.0 : 1.0;
    double C[3], nr[3], sd[3];
    section_frame(c, rad, sgn * c->arc_half_angle, sgn, C, nr, sd);
    for (r = 1; r <= n_tip; ++r) {
      const double ps = 0.5 * PFAMI_PI * r / n_tip;
      const int n = r < n_tip ? n_around : 1;
      for (j = 0; j < n; ++j, ++v) {
        const double ph = 2.0 * PFAMI_PI * j / n_around;
        double xs, hs, x, h;
        const double o = sgn * 0.5 * c->thickness * sin(ps);
        section_point(&S, c, ph, &xs, &hs);
        x = xs * cos(ps);
        h = S.plain ? hs * cos(ps) : hp + (hs - hp) * cos(ps);
        b.m.v[v][0] = C[0] + x;
        b.m.v[v][1] = C[1] + h * nr[1] + o * sd[1];
        b.m.v[v][2] = C[2] + h * nr[2] + o * sd[2];
      }
    }
  }
  right0 = left0 + (long)(n_tip - 1) * n_around + 1;
  pole_l = right0 - 1;
  pole_r = (long)nv - 1;

  /* left cap: outward is lower s, so its rings run from the apex (lowest)
   * up to station 0 */
  if (n_tip == 1) {
    fan(&b, 0, n_around, pole_l, 0);
  } else {
    /* rings from the outermost (index n_tip-1) to station 0, lower s first */
    for (r = n_tip - 1; r >= 1; --r) {
      const long lower = left0 + (long)(r - 1) * n_around;
      const long upper = r > 1 ? left0 + (long)(r - 2) * n_around : 0;
      for (j = 0; j < n_around; ++j) {
        const long a0 = lower + j, a1 = lower + (j + 1) % n_around;
        const long b0 = upper + j, b1 = upper + (j + 1) % n_around;
        quad(&b, a0, a1, b1, b0);
      }
    }
    fan(&b, left0 + (long)(n_tip - 2) * n_around, n_around, pole_l, 0);
  }
  /* right cap: station n_span, then rings outward */
  {
    const long last = (long)n_span * n_around;
    if (n_tip == 1) {
      fan(&b, last, n_around, pole_r, 1);
    } else {
      for (j = 0; j < n_around; ++j) {
        const long a0 = last + j, a1 = last + (j + 1) % n_around;
        quad(&b, a0, a1, right0 + (j + 1) % n_around, right0 + j);
      }
      band(&b, right0, n_tip - 1, n_around);
      fan(&b, right0 + (long)(n_tip - 2) * n_around, n_around, pole_r, 1);
    }
  }
  *out = b.m;
  return PFAM_OK;
}

/* pfam_mesh_ellipsoid: see panel.h. Rings k = 1..n_along-1 at
 * psi = -pi/2 + pi k/n_along, poles at -+ the polar semi-axis; the other two
 * axes, in cyclic order after the polar one, carry cos(phi) and sin(phi). */
pfam_status pfam_mesh_ellipsoid(const double semi_axes[3], int polar_axis, int n_around,
                                int n_along, pfam_mesh *out)
{
  builder b;
  pfam_status s;
  size_t nv, nf;
  long v = 0;
  int k, j, p, a1, a2;

  if (semi_axes == NULL || out == NULL)
    return PFAM_EINVAL;
  if (polar_axis < 0 || polar_axis > 2)
    return PFAM_EINVAL;
  if (!pfami_all_finite(semi_axes, 3))
    return PFAM_ENONFINITE;
  if (!(semi_axes[0] > 0.0 && semi_axes[1] > 0.0 && semi_axes[2] > 0.0) ||
      !even_in(n_around, 8, 4096) || n_along < 2 || n_along > 4096)
    return PFAM_EDOM;
  p = polar_axis;
  a1 = (p + 1) % 3;
  a2 = (p + 2) % 3;
  nv = (size_t)(n_along - 1) * (size_t)n_around + 2;
  nf = (size_t)n_along * (size_t)n_around;
  s = pfam_mesh_alloc(nv, nf, &b.m);
  if (s != PFAM_OK)
    return s;
  b.nf = 0;
  for (k = 1; k < n_along; ++k) {
    const double ps = -0.5 * PFAMI_PI + PFAMI_PI * k / n_along;
    for (j = 0; j < n_around; ++j, ++v) {
      const double ph = 2.0 * PFAMI_PI * j / n_around;
      b.m.v[v][a1] = semi_axes[a1] * cos(ps) * cos(ph);
      b.m.v[v][p] = semi_axes[p] * sin(ps);
      b.m.v[v][a2] = semi_axes[a2] * cos(ps) * sin(ph);
    }
  }
  b.m.v[v][p] = -semi_axes[p]; /* the poles */
  b.m.v[v + 1][p] = semi_axes[p];
  fan(&b, 0, n_around, v, 0);
  band(&b, 0, n_along - 1, n_around);
  fan(&b, (long)(n_along - 2) * n_around, n_around, v + 1, 1);
  *out = b.m;
  return PFAM_OK;
}
