/*
 * generate.c: the canopy and ellipsoid meshes.
 *
 * References: Barrows (2002), Figs. 3-5 and the text before Eq. 30 (the
 * wing: elliptic sections, ellipsoidal tip caps semicircular in x = const
 * planes); Eqs. 41-43 (the arch). Other sections: section.c.
 */
#include "shapes_internal.h"

/* ---- generators ------------------------------------------------------- */

/* Rings of n vertices, stored ring after ring, plus optional poles; faces
 * join ring r (lower) to ring r + 1 (higher). A pole is ring -1 (before the
 * first) or ring nr (after the last). */
typedef struct builder {
  pfam_mesh m;
  size_t nf;
} builder;

/* (the meshes have at most 2^25 vertices: the indices fit int32_t) */
static void quad(builder *b, long a0, long a1, long b1, long b0)
{
  int32_t *f = b->m.f[b->nf++];
  f[0] = (int32_t)a0;
  f[1] = (int32_t)a1;
  f[2] = (int32_t)b1;
  f[3] = (int32_t)b0;
}

static void tri(builder *b, long p, long q, long r)
{
  int32_t *f = b->m.f[b->nf++];
  f[0] = (int32_t)p;
  f[1] = (int32_t)q;
  f[2] = (int32_t)r;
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

static int even_in(size_t n, size_t lo, size_t hi)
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
 * puts first (status.h); a when they are equal. */
static int second_first(pfam_status a, pfam_status b)
{
  if (b == PFAM_OK)
    return 0;
  if (a == PFAM_OK)
    return 1;
  return b > a; /* EINVAL -1, ENONFINITE -2, EDOM -3 */
}

pfam_status pfam_canopy_mesh_options_init(pfam_canopy_mesh_options *o, size_t size, pfam_diag *diag)
{
  const pfam_status s = pfami_versioned_init(o, size, sizeof *o, "o", diag);
  if (s != PFAM_OK)
    return s;
  o->section = pfam_section_ellipse();
  o->panels = 1920;
  o->n_around = 40;
  o->n_span = 40;
  o->n_tip = 4;
  return PFAM_OK;
}

/* The resolutions of the options: for panels > 0, n_around = n_span =
 * 2 round(sqrt(panels / 1.2) / 2), at least 8, and n_tip = n_around / 10,
 * at least 1, so that a mesh of about 1.2 n_around^2 panels has the
 * paper's proportions (1920: 40, 40, 4); checked. */
static pfam_status resolution(const pfam_canopy_mesh_options *o, int *na, int *ns, int *nt,
                              pfam_diag *diag)
{
  size_t a = o->n_around, sp = o->n_span, tp = o->n_tip;
  if (o->panels > 0) {
    if (o->panels > PFAMI_MAX_ITEMS)
      return pfam_diag_fail(diag, PFAM_EDOM, "options.panels", "panels = %zu is above %zu",
                            o->panels, PFAMI_MAX_ITEMS);
    a = 2 * (size_t)floor(0.5 * sqrt((double)o->panels / 1.2) + 0.5);
    if (a < 8)
      a = 8;
    sp = a;
    tp = a / 10 > 0 ? a / 10 : 1;
    if (a > 4096 || tp > 256)
      return pfam_diag_fail(diag, PFAM_EDOM, "options.panels",
                            "panels = %zu asks for %zu faces around and along and %zu rings on "
                            "each cap, beyond 4096 and 256",
                            o->panels, a, tp);
  } else {
    if (!even_in(a, 8, 4096))
      return pfam_diag_fail(diag, PFAM_EDOM, "options.n_around",
                            "n_around = %zu is not even in [8, 4096]", a);
    if (!even_in(sp, 2, 4096))
      return pfam_diag_fail(diag, PFAM_EDOM, "options.n_span",
                            "n_span = %zu is not even in [2, 4096]", sp);
    if (tp < 1 || tp > 256)
      return pfam_diag_fail(diag, PFAM_EDOM, "options.n_tip", "n_tip = %zu is not in [1, 256]", tp);
  }
  *na = (int)a;
  *ns = (int)sp;
  *nt = (int)tp;
  return PFAM_OK;
}

/*
 * pfam_mesh_canopy: see mesh_shapes.h. The section at a station has
 * centre C, thickness direction nr (up, radially out of the arc) and
 * spanwise direction s; its points are C + x e_x + h nr (section_point).
 * A cap at a tip is
 *   C + x cos(psi) e_x + (h_P + (h - h_P) cos(psi)) nr
 *     + (t/2) sin(psi) (+-s),   0 <= psi <= pi/2,
 * the section scaled toward P = (0, h_P), its mid-chord point on the mean
 * line; for the paper's ellipse (h_P = 0) the half-ellipsoid whose x = const
 * sections are semicircles of the local half-thickness.
 */
pfam_status pfam_mesh_canopy(const pfam_canopy *c, const pfam_canopy_mesh_options *opt,
                             pfam_mesh *out, pfam_diag *diag)
{
  builder b;
  pfam_status s, ss;
  pfam_canopy_mesh_options opts;
  const pfam_section *sec;
  pfam_diag dc, ds;
  size_t nv, nf;
  long v = 0, left0, right0, pole_l, pole_r;
  int k, j, r, side, n_around = 0, n_span = 0, n_tip = 0;
  double rad = 0.0, hp, form;
  pfami_section S;

  if (c == NULL)
    return pfami_fail_null(diag, "c");
  if (out == NULL)
    return pfami_fail_null(diag, "out");
  if (opt != NULL &&
      (s = pfami_check_size(opt, opt->size, sizeof *opt, "options.size", diag)) != PFAM_OK)
    return s;
  if (opt != NULL)
    opts = *opt;
  else if ((s = pfam_canopy_mesh_options_init(&opts, sizeof opts, diag)) != PFAM_OK)
    return s;
  sec = &opts.section;
  /* the canopy's and the section's failures in the order of status.h */
  memset(&dc, 0, sizeof dc);
  memset(&ds, 0, sizeof ds);
  dc.index_base = ds.index_base = diag != NULL ? diag->index_base : 0;
  s = pfam_canopy_check(c, &dc);
  ss = pfami_section_check(sec, "section", &ds);
  if (s != PFAM_OK || ss != PFAM_OK) {
    const int second = second_first(s, ss);
    if (diag != NULL)
      *diag = second ? ds : dc;
    return second ? ss : s;
  }
  if ((s = resolution(&opts, &n_around, &n_span, &n_tip, diag)) != PFAM_OK)
    return s;
  if (!(c->span > c->thickness)) /* no room for the constant part between the caps */
    return pfam_diag_fail(diag, PFAM_EDOM, "span",
                          "b = %g is not above t = %g: no room between the tip caps", c->span,
                          c->thickness);
  if (c->arc_half_angle > 0.0 && !isfinite(rad = mesh_radius(c)))
    return pfam_diag_fail(diag, PFAM_EDOM, "span",
                          "the arc's radius (b - t)/(2 sin Theta) overflows double precision");
  /* the inner surface is rad - t/2 from the x axis through the confluence
   * point: at or below it the sections meet or cross there, and the surface
   * is no body (b - t <= t sin(Theta), as pfam_enclosed_air_matrix refuses
   * below it) */
  if (c->arc_half_angle > 0.0 && !(rad > 0.5 * c->thickness))
    return pfam_diag_fail(diag, PFAM_EDOM, "span",
                          "the arc's radius (b - t)/(2 sin Theta) = %g is not above t/2 = %g: "
                          "the sections would meet on the x axis through the confluence point",
                          rad, 0.5 * c->thickness);

  nv = (size_t)(n_span + 1) * (size_t)n_around + 2 * ((size_t)(n_tip - 1) * (size_t)n_around + 1);
  nf = (size_t)n_span * (size_t)n_around + 2 * (size_t)n_tip * (size_t)n_around;
  s = pfam_mesh_alloc(nv, nf, &b.m, diag);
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

/* pfam_mesh_ellipsoid: see mesh_shapes.h. Rings k = 1..n_along-1 at
 * psi = -pi/2 + pi k/n_along, poles at -+ the polar semi-axis; the other two
 * axes, in cyclic order after the polar one, carry cos(phi) and sin(phi). */
pfam_status pfam_mesh_ellipsoid(const double semi_axes[3], int polar_axis, size_t na, size_t nl,
                                pfam_mesh *out, pfam_diag *diag)
{
  builder b;
  pfam_status s;
  size_t nv, nf;
  long v = 0;
  int k, j, p, a1, a2, n_around, n_along;

  if (semi_axes == NULL)
    return pfami_fail_null(diag, "semi_axes");
  if (out == NULL)
    return pfami_fail_null(diag, "out");
  if (polar_axis < 0 || polar_axis > 2)
    return pfam_diag_fail(diag, PFAM_EINVAL, "polar_axis", "polar_axis = %d is not 0, 1 or 2",
                          polar_axis);
  if ((s = pfami_fail_nonfinite(diag, "semi_axes", semi_axes, 3)) != PFAM_OK)
    return s;
  for (j = 0; j < 3; ++j)
    if (!(semi_axes[j] > 0.0))
      return pfam_diag_fail(diag, PFAM_EDOM, "semi_axes", "semi_axes[%d] = %g is not positive", j,
                            semi_axes[j]);
  if (!even_in(na, 8, 4096))
    return pfam_diag_fail(diag, PFAM_EDOM, "n_around", "n_around = %zu is not even in [8, 4096]",
                          na);
  if (nl < 2 || nl > 4096)
    return pfam_diag_fail(diag, PFAM_EDOM, "n_along", "n_along = %zu is not in [2, 4096]", nl);
  n_around = (int)na;
  n_along = (int)nl;
  p = polar_axis;
  a1 = (p + 1) % 3;
  a2 = (p + 2) % 3;
  nv = (size_t)(n_along - 1) * (size_t)n_around + 2;
  nf = (size_t)n_along * (size_t)n_around;
  s = pfam_mesh_alloc(nv, nf, &b.m, diag);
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
