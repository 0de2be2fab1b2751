/*
 * check.c: pfam_mesh_check, the closed-surface checks.
 */
#include <stdlib.h>

#include "panel_internal.h"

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
  pfam_status st = PFAM_OK;
  edge *e;
  size_t i, ne = 0, g;
  double vol = 0.0, lo[3], hi[3], scale2;
  int j;

  if (m == NULL || m->v == NULL || m->f == NULL) {
    return pfami_fail(why, PFAM_EINVAL, "no mesh");
  }
  if (m->nv < 4 || m->nf < 4 || m->nv > PFAMI_MAX_ITEMS || m->nf > PFAMI_MAX_ITEMS) {
    return pfami_fail(why, PFAM_EMESH, "%zu vertices and %zu faces cannot close a surface", m->nv, m->nf);
  }
  for (i = 0; i < m->nv; ++i)
    if (!pfami_all_finite(m->v[i], 3)) {
      return pfami_fail(why, PFAM_ENONFINITE, "vertex %zu has a NaN or infinite coordinate", i + 1);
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
    const int k = pfami_face_size(f);
    double nn[3];
    int a, b;
    for (a = 0; a < k; ++a)
      if (f[a] < 0 || (size_t)f[a] >= m->nv) {
        return pfami_fail(why, PFAM_EMESH, "face %zu refers to vertex %ld, but there are %zu", i + 1, f[a] + 1, m->nv);
      }
    for (a = 0; a < k; ++a)
      for (b = a + 1; b < k; ++b)
        if (f[a] == f[b]) {
          return pfami_fail(why, PFAM_EMESH, "face %zu uses vertex %ld twice", i + 1, f[a] + 1);
        }
    pfami_newell(m, f, nn);
    if (!(0.25 * (nn[0] * nn[0] + nn[1] * nn[1] + nn[2] * nn[2]) > 1e-24 * scale2 * scale2)) {
      return pfami_fail(why, PFAM_EMESH, "face %zu is degenerate (zero area)", i + 1);
    }
    ne += (size_t)k;
  }

  e = malloc(ne * sizeof *e);
  if (e == NULL) {
    return pfami_fail(why, PFAM_ENOMEM, "out of memory for %zu edges", ne);
  }
  ne = 0;
  for (i = 0; i < m->nf; ++i) {
    const long *f = m->f[i];
    const int k = pfami_face_size(f);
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
  for (g = 0; g < ne && st == PFAM_OK;) {
    size_t h = g + 1;
    while (h < ne && e[h].lo == e[g].lo && e[h].hi == e[g].hi)
      ++h;
    if (h - g == 1)
      st = pfami_fail(why, PFAM_EMESH,
                      "edge %ld-%ld is used by face %zu only: the mesh is not closed",
                      e[g].lo + 1, e[g].hi + 1, e[g].face + 1);
    else if (h - g > 2)
      st = pfami_fail(why, PFAM_EMESH,
                      "edge %ld-%ld is used by %zu faces (%zu, %zu, ...): not a manifold",
                      e[g].lo + 1, e[g].hi + 1, h - g, e[g].face + 1, e[g + 1].face + 1);
    else if (e[g].dir == e[g + 1].dir)
      st = pfami_fail(
          why, PFAM_EMESH,
          "faces %zu and %zu run along edge %ld-%ld the same way: inconsistent orientation",
          e[g].face + 1, e[g + 1].face + 1, e[g].lo + 1, e[g].hi + 1);
    g = h;
  }
  free(e);
  if (st != PFAM_OK)
    return st;
  {
    const double o[3] = {0, 0, 0};
    vol = pfami_volume6(m, NULL, m->nf, o) / 6.0;
  }
  if (!(vol > 0.0)) {
    return pfami_fail(why, PFAM_EMESH, "the normals point inward (enclosed volume %g): reverse the face winding", vol);
  }
  return PFAM_OK;
}

