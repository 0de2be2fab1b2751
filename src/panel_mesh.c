/*
 * panel_mesh.c: meshes for the panel module: storage, the closed-surface
 * check, and the canopy and ellipsoid generators.
 *
 * References: Barrows (2002), Figs. 3-5 and the text before Eq. 30 (the
 * wing: elliptic sections, ellipsoidal tip caps semicircular in x = const
 * planes); Eqs. 41-43 (the arch).
 */
#include <stdlib.h>

#include "panel_internal.h"

void pfami_why(char *why, const char *fmt, ...)
{
  va_list ap;
  va_start(ap, fmt);
  if (why != NULL)
    /* clang-analyzer 14 misreads va_list (an array type on x86-64) as
     * uninitialised after va_start: a known false positive */
    (void)vsnprintf(why, PFAM_WHY_LEN, fmt, ap); /* NOLINT(clang-analyzer-valist.Uninitialized) */
  va_end(ap);
}

/* an upper bound that keeps every size computation far from overflow */
#define MAX_ITEMS ((size_t)1 << 28)

pfam_status pfam_mesh_alloc(size_t nv, size_t nf, pfam_mesh *m)
{
  pfam_mesh r;
  if (m == NULL)
    return PFAM_EINVAL;
  if (nv == 0 || nf == 0 || nv > MAX_ITEMS || nf > MAX_ITEMS)
    return PFAM_EDOM;
  r.nv = nv;
  r.nf = nf;
  r.v = calloc(nv, sizeof *r.v);
  r.f = calloc(nf, sizeof *r.f);
  if (r.v == NULL || r.f == NULL) {
    free(r.v);
    free(r.f);
    return PFAM_ENOMEM;
  }
  *m = r;
  return PFAM_OK;
}

void pfam_mesh_free(pfam_mesh *m)
{
  if (m == NULL)
    return;
  free(m->v);
  free(m->f);
  m->v = NULL;
  m->f = NULL;
  m->nv = m->nf = 0;
}

static int face_size(const long f[4])
{
  return f[3] < 0 ? 3 : 4;
}

/* Newell's normal (twice the vector area) of a polygon */
static void newell(const double (*v)[3], const long *idx, int k, double out[3])
{
  int i;
  out[0] = out[1] = out[2] = 0.0;
  for (i = 0; i < k; ++i) {
    const double *a = v[idx[i]], *b = v[idx[(i + 1) % k]];
    out[0] += (a[1] - b[1]) * (a[2] + b[2]);
    out[1] += (a[2] - b[2]) * (a[0] + b[0]);
    out[2] += (a[0] - b[0]) * (a[1] + b[1]);
  }
}

/* The unit direction t of each edge v[k] -> v[k+1] and its in-plane normal
 * u = t x n, out of the panel. Returns 0 if an edge has zero length. */
static int edge_frames(pfami_panel *p)
{
  int a, j;
  for (a = 0; a < p->nv; ++a) {
    const int nx = (a + 1) % p->nv;
    double d2 = 0.0, el;
    for (j = 0; j < 3; ++j)
      d2 += (p->v[nx][j] - p->v[a][j]) * (p->v[nx][j] - p->v[a][j]);
    el = sqrt(d2);
    if (!(el > 0.0))
      return 0;
    for (j = 0; j < 3; ++j)
      p->t[a][j] = (p->v[nx][j] - p->v[a][j]) / el;
    pfami_cross(p->t[a], p->n, p->u[a]);
  }
  return 1;
}

int pfami_panel_make(const pfam_mesh *m, size_t i, pfami_panel *p)
{
  const long *f = m->f[i];
  const int k = face_size(f);
  double nn[3], len, mean[3] = {0, 0, 0}, a2 = 0.0, cx[3] = {0, 0, 0};
  int a, b, j;

  newell((const double(*)[3])m->v, f, k, nn);
  len = sqrt(nn[0] * nn[0] + nn[1] * nn[1] + nn[2] * nn[2]);
  if (!(len > 0.0))
    return 0;
  p->nv = k;
  for (j = 0; j < 3; ++j)
    p->n[j] = nn[j] / len;
  for (a = 0; a < k; ++a)
    for (j = 0; j < 3; ++j)
      mean[j] += m->v[f[a]][j] / k;
  /* project onto the mean plane: the flat panel */
  for (a = 0; a < k; ++a) {
    const double *q = m->v[f[a]];
    const double h = (q[0] - mean[0]) * p->n[0] + (q[1] - mean[1]) * p->n[1] +
                     (q[2] - mean[2]) * p->n[2];
    for (j = 0; j < 3; ++j)
      p->v[a][j] = q[j] - h * p->n[j];
  }
  /* area and centroid by a fan of triangles from v[0] */
  for (a = 1; a + 1 < k; ++a) {
    double e1[3], e2[3], cr[3], ta;
    for (j = 0; j < 3; ++j) {
      e1[j] = p->v[a][j] - p->v[0][j];
      e2[j] = p->v[a + 1][j] - p->v[0][j];
    }
    pfami_cross(e1, e2, cr);
    ta = 0.5 * (cr[0] * p->n[0] + cr[1] * p->n[1] + cr[2] * p->n[2]);
    a2 += ta;
    for (j = 0; j < 3; ++j)
      cx[j] += ta * (p->v[0][j] + p->v[a][j] + p->v[a + 1][j]) / 3.0;
  }
  if (!(a2 > 0.0))
    return 0;
  p->area = a2;
  for (j = 0; j < 3; ++j)
    p->c[j] = cx[j] / a2;
  if (!edge_frames(p))
    return 0;
  p->diam = 0.0;
  for (a = 0; a < k; ++a)
    for (b = a + 1; b < k; ++b) {
      double dd = 0.0;
      for (j = 0; j < 3; ++j)
        dd += (p->v[b][j] - p->v[a][j]) * (p->v[b][j] - p->v[a][j]);
      if (dd > p->diam * p->diam)
        p->diam = sqrt(dd);
    }
  return 1;
}

void pfami_panel_mirror(const pfami_panel *p, pfami_panel *out)
{
  const int k = p->nv;
  int a;
  out->nv = k;
  /* reflect, and reverse the order: v'[a] = mirror(v[k-1-a]) */
  for (a = 0; a < k; ++a) {
    out->v[a][0] = p->v[k - 1 - a][0];
    out->v[a][1] = -p->v[k - 1 - a][1];
    out->v[a][2] = p->v[k - 1 - a][2];
  }
  out->n[0] = p->n[0];
  out->n[1] = -p->n[1];
  out->n[2] = p->n[2];
  out->c[0] = p->c[0];
  out->c[1] = -p->c[1];
  out->c[2] = p->c[2];
  out->area = p->area;
  out->diam = p->diam;
  (void)edge_frames(out); /* the mirror of a valid panel has no zero-length edge */
}

/* The enclosed volume (positive for outward normals), by a fan of
 * tetrahedra from the origin over each face. */
static double signed_volume(const pfam_mesh *m)
{
  double vol = 0.0;
  size_t i;
  for (i = 0; i < m->nf; ++i) {
    const long *f = m->f[i];
    const int k = face_size(f);
    int a;
    for (a = 1; a + 1 < k; ++a) {
      const double *p0 = m->v[f[0]], *p1 = m->v[f[a]], *p2 = m->v[f[a + 1]];
      vol += p0[0] * (p1[1] * p2[2] - p1[2] * p2[1]) - p0[1] * (p1[0] * p2[2] - p1[2] * p2[0]) +
             p0[2] * (p1[0] * p2[1] - p1[1] * p2[0]);
    }
  }
  return vol / 6.0;
}

typedef struct edge {
  long lo, hi; /* vertex indices, lo < hi */
  int dir;     /* +1: the face runs lo -> hi */
  size_t face;
} edge;

static int edge_cmp(const void *pa, const void *pb)
{
  const edge *a = (const edge *)pa, *b = (const edge *)pb;
  if (a->lo != b->lo)
    return a->lo < b->lo ? -1 : 1;
  if (a->hi != b->hi)
    return a->hi < b->hi ? -1 : 1;
  return (a->face > b->face) - (a->face < b->face);
}

/*
 * pfam_mesh_check: messages number faces and vertices from 1, as in an OBJ
 * file.
 */
pfam_status pfam_mesh_check(const pfam_mesh *m, char *why)
{
  edge *e;
  size_t i, ne = 0, g;
  double vol = 0.0, lo[3], hi[3], scale2;
  int j;

  if (m == NULL || m->v == NULL || m->f == NULL) {
    pfami_why(why, "no mesh");
    return PFAM_EINVAL;
  }
  if (m->nv < 4 || m->nf < 4 || m->nv > MAX_ITEMS || m->nf > MAX_ITEMS) {
    pfami_why(why, "%zu vertices and %zu faces cannot close a surface", m->nv, m->nf);
    return PFAM_EMESH;
  }
  for (i = 0; i < m->nv; ++i)
    if (!pfami_all_finite(m->v[i], 3)) {
      pfami_why(why, "vertex %zu has a NaN or infinite coordinate", i + 1);
      return PFAM_ENONFINITE;
    }
  for (j = 0; j < 3; ++j)
    lo[j] = hi[j] = m->v[0][j];
  for (i = 1; i < m->nv; ++i)
    for (j = 0; j < 3; ++j) {
      lo[j] = fmin(lo[j], m->v[i][j]);
      hi[j] = fmax(hi[j], m->v[i][j]);
    }
  scale2 = (hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
           (hi[2] - lo[2]) * (hi[2] - lo[2]);

  for (i = 0; i < m->nf; ++i) {
    const long *f = m->f[i];
    const int k = face_size(f);
    double nn[3];
    int a, b;
    for (a = 0; a < k; ++a)
      if (f[a] < 0 || (size_t)f[a] >= m->nv) {
        pfami_why(why, "face %zu refers to vertex %ld, but there are %zu", i + 1, f[a] + 1, m->nv);
        return PFAM_EMESH;
      }
    for (a = 0; a < k; ++a)
      for (b = a + 1; b < k; ++b)
        if (f[a] == f[b]) {
          pfami_why(why, "face %zu uses vertex %ld twice", i + 1, f[a] + 1);
          return PFAM_EMESH;
        }
    newell((const double(*)[3])m->v, f, k, nn);
    if (!(0.25 * (nn[0] * nn[0] + nn[1] * nn[1] + nn[2] * nn[2]) > 1e-24 * scale2 * scale2)) {
      pfami_why(why, "face %zu is degenerate (zero area)", i + 1);
      return PFAM_EMESH;
    }
    ne += (size_t)k;
  }

  e = malloc(ne * sizeof *e);
  if (e == NULL) {
    pfami_why(why, "out of memory for %zu edges", ne);
    return PFAM_ENOMEM;
  }
  ne = 0;
  for (i = 0; i < m->nf; ++i) {
    const long *f = m->f[i];
    const int k = face_size(f);
    int a;
    for (a = 0; a < k; ++a) {
      const long p = f[a], q = f[(a + 1) % k];
      e[ne].lo = p < q ? p : q;
      e[ne].hi = p < q ? q : p;
      e[ne].dir = p < q ? 1 : -1;
      e[ne].face = i;
      ++ne;
    }
  }
  qsort(e, ne, sizeof *e, edge_cmp);
  for (g = 0; g < ne;) {
    size_t h = g + 1;
    while (h < ne && e[h].lo == e[g].lo && e[h].hi == e[g].hi)
      ++h;
    if (h - g == 1) {
      pfami_why(why, "edge %ld-%ld is used by face %zu only: the mesh is not closed", e[g].lo + 1,
                e[g].hi + 1, e[g].face + 1);
      free(e);
      return PFAM_EMESH;
    }
    if (h - g > 2) {
      pfami_why(why, "edge %ld-%ld is used by %zu faces (%zu, %zu, ...): not a manifold",
                e[g].lo + 1, e[g].hi + 1, h - g, e[g].face + 1, e[g + 1].face + 1);
      free(e);
      return PFAM_EMESH;
    }
    if (e[g].dir == e[g + 1].dir) {
      pfami_why(why,
                "faces %zu and %zu run along edge %ld-%ld the same way: inconsistent orientation",
                e[g].face + 1, e[g + 1].face + 1, e[g].lo + 1, e[g].hi + 1);
      free(e);
      return PFAM_EMESH;
    }
    g = h;
  }
  free(e);
  vol = signed_volume(m);
  if (!(vol > 0.0)) {
    pfami_why(why, "the normals point inward (enclosed volume %g): reverse the face winding", vol);
    return PFAM_EMESH;
  }
  return PFAM_OK;
}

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

/* Reverses every face if the enclosed volume is negative. */
static void orient_outward(pfam_mesh *m)
{
  size_t i;
  if (!(signed_volume(m) < 0.0))
    return;
  for (i = 0; i < m->nf; ++i) {
    long *f = m->f[i];
    const int last = f[3] < 0 ? 2 : 3; /* swap f[1] with the last vertex */
    const long tmp = f[1];
    f[1] = f[last];
    f[last] = tmp;
  }
}

/* The frame of the canopy's section at arc angle th (arched) or spanwise
 * fraction q in [-1, 1] (flat): its centre C, thickness direction nr (up,
 * radially out of the arc) and spanwise direction sd. */
static void section_frame(const pfam_canopy *c, double th, double q, double C[3], double nr[3],
                          double sd[3])
{
  C[0] = nr[0] = sd[0] = 0.0;
  if (c->arc_half_angle > 0.0) {
    C[1] = c->arc_radius * sin(th);
    C[2] = -c->arc_radius * cos(th);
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

/*
 * pfam_mesh_canopy: see panel.h. The section at a station has centre C,
 * thickness direction nr (up, radially out of the arc) and spanwise
 * direction s; its points are C + (c/2) cos(phi) e_x + (t/2) sin(phi) nr.
 * A cap at a tip is the half-ellipsoid
 *   C + (c/2) cos(phi) cos(psi) e_x + (t/2) sin(phi) cos(psi) nr
 *     + (t/2) sin(psi) (+-s),   0 <= psi <= pi/2,
 * whose x = const sections are semicircles of the local half-thickness.
 */
pfam_status pfam_mesh_canopy(const pfam_canopy *c, int n_around, int n_span, int n_tip,
                             pfam_mesh *out)
{
  builder b;
  pfam_status s;
  const char *field;
  size_t nv, nf;
  long v = 0, left0, right0, pole_l, pole_r;
  int k, j, r, side;

  if (out == NULL)
    return PFAM_EINVAL;
  s = pfam_canopy_check(c, &field);
  if (s != PFAM_OK)
    return s;
  if (!even_in(n_around, 8, 4096) || !even_in(n_span, 2, 4096) || n_tip < 1 || n_tip > 256)
    return PFAM_EDOM;
  if (c->arc_half_angle == 0.0 && !(c->span > c->thickness))
    return PFAM_EDOM; /* no room for the constant part */

  nv = (size_t)(n_span + 1) * (size_t)n_around + 2 * ((size_t)(n_tip - 1) * (size_t)n_around + 1);
  nf = (size_t)n_span * (size_t)n_around + 2 * (size_t)n_tip * (size_t)n_around;
  s = pfam_mesh_alloc(nv, nf, &b.m);
  if (s != PFAM_OK)
    return s;
  b.nf = 0;

  /* stations along the constant part, cosine spaced */
  for (k = 0; k <= n_span; ++k) {
    const double q = -cos(PFAMI_PI * k / n_span);
    double C[3], nr[3], sd[3];
    section_frame(c, q * c->arc_half_angle, q, C, nr, sd);
    for (j = 0; j < n_around; ++j, ++v) {
      const double ph = 2.0 * PFAMI_PI * j / n_around;
      const double x = 0.5 * c->chord * cos(ph), h = 0.5 * c->thickness * sin(ph);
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
    section_frame(c, sgn * c->arc_half_angle, sgn, C, nr, sd);
    for (r = 1; r <= n_tip; ++r) {
      const double ps = 0.5 * PFAMI_PI * r / n_tip;
      const int n = r < n_tip ? n_around : 1;
      for (j = 0; j < n; ++j, ++v) {
        const double ph = 2.0 * PFAMI_PI * j / n_around;
        const double x = 0.5 * c->chord * cos(ph) * cos(ps);
        const double h = 0.5 * c->thickness * sin(ph) * cos(ps);
        const double o = sgn * 0.5 * c->thickness * sin(ps);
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
  orient_outward(&b.m);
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
  orient_outward(&b.m);
  *out = b.m;
  return PFAM_OK;
}
