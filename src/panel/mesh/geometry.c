/*
 * geometry.c: flat panels made from the faces of a mesh, and the face
 * normals and enclosed volumes that the checks use.
 *
 * Every quantity here is formed from differences of vertex coordinates, so
 * that it is as accurate for a mesh far from the origin as for one about it.
 */
#include "mesh_internal.h"

/* Newell's formula (twice the vector area) with the vertices taken relative
 * to the face's first one. */
void pfami_newell(const pfam_mesh *m, const int32_t f[4], double out[3])
{
  const int k = pfami_face_size(f);
  const double *o = m->v[f[0]];
  int i;
  out[0] = out[1] = out[2] = 0.0;
  for (i = 1; i + 1 < k; ++i) {
    const double *a = m->v[f[i]], *b = m->v[f[i + 1]];
    const double e1[3] = {a[0] - o[0], a[1] - o[1], a[2] - o[2]};
    const double e2[3] = {b[0] - o[0], b[1] - o[1], b[2] - o[2]};
    double cr[3];
    pfami_cross(e1, e2, cr);
    out[0] += cr[0];
    out[1] += cr[1];
    out[2] += cr[2];
  }
}

/* The unit direction t of each edge v[k] -> v[k+1] and its in-plane normal
 * u = t x n, out of the panel (every edge has a length: pfam_mesh_check). */
static void edge_frames(pfami_panel *p)
{
  int a, j;
  for (a = 0; a < p->nv; ++a) {
    const int nx = (a + 1) % p->nv;
    double d2 = 0.0, el;
    for (j = 0; j < 3; ++j)
      d2 += (p->v[nx][j] - p->v[a][j]) * (p->v[nx][j] - p->v[a][j]);
    el = sqrt(d2);
    for (j = 0; j < 3; ++j)
      p->t[a][j] = (p->v[nx][j] - p->v[a][j]) / el;
    pfami_cross(p->t[a], p->n, p->u[a]);
  }
}

void pfami_panel_make(const pfam_mesh *m, size_t i, pfami_panel *p)
{
  const int32_t *f = m->f[i];
  const int k = pfami_face_size(f);
  double nn[3], len, mean[3] = {0, 0, 0}, a2 = 0.0, cx[3] = {0, 0, 0};
  int a, b, j;

  pfami_newell(m, f, nn);
  len = sqrt(nn[0] * nn[0] + nn[1] * nn[1] + nn[2] * nn[2]);
  p->nv = k;
  for (j = 0; j < 3; ++j)
    p->n[j] = nn[j] / len;
  for (a = 0; a < k; ++a)
    for (j = 0; j < 3; ++j)
      mean[j] += m->v[f[a]][j] / k;
  /* project onto the mean plane: the flat panel */
  for (a = 0; a < k; ++a) {
    const double *q = m->v[f[a]];
    const double h =
        (q[0] - mean[0]) * p->n[0] + (q[1] - mean[1]) * p->n[1] + (q[2] - mean[2]) * p->n[2];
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
  p->area = a2;
  for (j = 0; j < 3; ++j)
    p->c[j] = cx[j] / a2;
  edge_frames(p);
  p->diam = 0.0;
  for (a = 0; a < k; ++a)
    for (b = a + 1; b < k; ++b) {
      double dd = 0.0;
      for (j = 0; j < 3; ++j)
        dd += (p->v[b][j] - p->v[a][j]) * (p->v[b][j] - p->v[a][j]);
      if (dd > p->diam * p->diam)
        p->diam = sqrt(dd);
    }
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
  edge_frames(out);
}

static double dist2(const double *a, const double *b)
{
  const double d[3] = {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
  return d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
}

int pfami_face_triangles(const pfam_mesh *m, const int32_t f[4], int32_t tri[2][3])
{
  double d02, d13;
  int s;
  if (f[3] < 0) {
    tri[0][0] = f[0];
    tri[0][1] = f[1];
    tri[0][2] = f[2];
    return 1;
  }
  d02 = dist2(m->v[f[0]], m->v[f[2]]);
  d13 = dist2(m->v[f[1]], m->v[f[3]]);
  s = d13 < d02 || (d13 == d02 && (f[1] < f[3] ? f[1] : f[3]) < (f[0] < f[2] ? f[0] : f[2]));
  tri[0][0] = f[s];
  tri[0][1] = f[s + 1];
  tri[0][2] = f[s + 2];
  tri[1][0] = f[s];
  tri[1][1] = f[s + 2];
  tri[1][2] = f[(s + 3) % 4];
  return 2;
}

double pfami_volume6(const pfam_mesh *m, const size_t *idx, size_t nf, const double o[3])
{
  double vol = 0.0;
  size_t i;
  for (i = 0; i < nf; ++i) {
    int32_t tri[2][3];
    const int nt = pfami_face_triangles(m, m->f[idx != NULL ? idx[i] : i], tri);
    int t;
    for (t = 0; t < nt; ++t) {
      const double *v0 = m->v[tri[t][0]], *v1 = m->v[tri[t][1]], *v2 = m->v[tri[t][2]];
      const double p0[3] = {v0[0] - o[0], v0[1] - o[1], v0[2] - o[2]};
      const double p1[3] = {v1[0] - o[0], v1[1] - o[1], v1[2] - o[2]};
      const double p2[3] = {v2[0] - o[0], v2[1] - o[1], v2[2] - o[2]};
      double cr[3];
      pfami_cross(p1, p2, cr);
      vol += p0[0] * cr[0] + p0[1] * cr[1] + p0[2] * cr[2];
    }
  }
  return vol;
}

/* The centre of the bounding box of the vertices that faces use (its y set
 * to 0 when the plane y = 0 must stay where it is), and the power of two
 * 2^e between two and four times the box's largest half-side. */
void pfami_unit_frame(const pfam_mesh *m, int keep_y, double c[3], int *e)
{
  double lo[3], hi[3], side = 0.0;
  size_t i;
  int j, a;
  for (j = 0; j < 3; ++j)
    lo[j] = hi[j] = m->v[m->f[0][0]][j];
  for (i = 0; i < m->nf; ++i)
    for (a = 0; a < pfami_face_size(m->f[i]); ++a)
      for (j = 0; j < 3; ++j) {
        lo[j] = fmin(lo[j], m->v[m->f[i][a]][j]);
        hi[j] = fmax(hi[j], m->v[m->f[i][a]][j]);
      }
  for (j = 0; j < 3; ++j) {
    c[j] = 0.5 * lo[j] + 0.5 * hi[j]; /* halves first: no overflow near DBL_MAX */
    side = fmax(side, 0.5 * hi[j] - 0.5 * lo[j]);
  }
  if (keep_y)
    c[1] = 0.0;
  (void)frexp(side, e); /* side = f 2^e, f in [0.5, 1) */
  *e += 1;
}

void pfami_unit_copy(const pfam_mesh *m, const double c[3], int e, double (*v)[3])
{
  size_t i;
  int j;
  for (i = 0; i < m->nv; ++i)
    for (j = 0; j < 3; ++j)
      v[i][j] = ldexp(m->v[i][j] - c[j], -e);
}
