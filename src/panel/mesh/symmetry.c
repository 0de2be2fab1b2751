/*
 * symmetry.c: the check behind the symmetry option of pfam_panel_solve: the
 * mesh must be its own mirror image in the plane y = 0, vertex by vertex
 * and face by face, and no face may cross or lie in the plane.
 *
 * Tolerance: a vertex's mirror partner must lie within PFAMI_MIRROR_RTOL
 * times the mesh's size (its bounding-box diagonal), so that the check is
 * the same wherever the mesh lies along x and z and whatever its units.
 */
#include <stdint.h>
#include <stdlib.h>

#include "mesh_internal.h"

#define PFAMI_MIRROR_RTOL 1e-6

/* A uniform grid of cells of side h over the vertices, hashed into nb
 * buckets (a power of two), for the nearest vertex to a point. */
typedef struct grid {
  const pfam_mesh *m;
  double lo[3], h;
  size_t nb, *head, *next; /* chains of vertex indices; (size_t)-1 ends one */
} grid;

#define NONE ((size_t)-1)

static void cell_of(const grid *g, const double p[3], int64_t c[3])
{
  int j;
  for (j = 0; j < 3; ++j)
    c[j] = (int64_t)floor((p[j] - g->lo[j]) / g->h);
}

static size_t bucket(const grid *g, const int64_t c[3])
{
  const uint64_t k =
      (uint64_t)c[0] * 73856093U ^ (uint64_t)c[1] * 19349663U ^ (uint64_t)c[2] * 83492791U;
  return (size_t)(k & (uint64_t)(g->nb - 1));
}

static void grid_free(grid *g)
{
  free(g->head);
  free(g->next);
  g->head = g->next = NULL;
}

/* the grid over the vertices marked in used */
static int grid_build(grid *g, const pfam_mesh *m, const unsigned char *used, const double lo[3],
                      double h)
{
  size_t i;
  int64_t c[3];
  g->m = m;
  memcpy(g->lo, lo, sizeof g->lo);
  g->h = h;
  g->nb = 1;
  while (g->nb < 2 * m->nv)
    g->nb *= 2;
  g->head = malloc(g->nb * sizeof *g->head);
  g->next = malloc(m->nv * sizeof *g->next);
  if (g->head == NULL || g->next == NULL) {
    grid_free(g);
    return 0;
  }
  for (i = 0; i < g->nb; ++i)
    g->head[i] = NONE;
  for (i = 0; i < m->nv; ++i) {
    size_t b;
    if (!used[i])
      continue;
    cell_of(g, m->v[i], c);
    b = bucket(g, c);
    g->next[i] = g->head[b];
    g->head[b] = i;
  }
  return 1;
}

/* The vertex nearest to q within tol in every coordinate, or NONE. */
static size_t grid_nearest(const grid *g, const double q[3], double tol)
{
  int64_t c[3], d[3];
  size_t best = NONE;
  double best_d = HUGE_VAL;
  int a, b, e;
  cell_of(g, q, c);
  for (a = -1; a <= 1; ++a)
    for (b = -1; b <= 1; ++b)
      for (e = -1; e <= 1; ++e) {
        size_t i;
        d[0] = c[0] + a;
        d[1] = c[1] + b;
        d[2] = c[2] + e;
        for (i = g->head[bucket(g, d)]; i != NONE; i = g->next[i]) {
          const double *p = g->m->v[i];
          const double dist = fmax(fabs(p[0] - q[0]), fmax(fabs(p[1] - q[1]), fabs(p[2] - q[2])));
          if (dist <= tol && dist < best_d) {
            best = i;
            best_d = dist;
          }
        }
      }
  return best;
}

/* A face as its vertex indices rotated so that the smallest comes first
 * (the cyclic order, and so the orientation, is kept). */
typedef struct key {
  int32_t v[4];
} key;

static key canonical(const int32_t *f, int k)
{
  key r = {{-1, -1, -1, -1}};
  int a, s = 0;
  for (a = 1; a < k; ++a)
    if (f[a] < f[s])
      s = a;
  for (a = 0; a < k; ++a)
    r.v[a] = f[(s + a) % k];
  return r;
}

static int key_cmp(const void *pa, const void *pb)
{
  const key *a = (const key *)pa, *b = (const key *)pb;
  int j;
  for (j = 0; j < 4; ++j)
    if (a->v[j] != b->v[j])
      return a->v[j] < b->v[j] ? -1 : 1;
  return 0;
}

/* The faces' own checks: none across the plane or in it. */
static pfam_status faces_off_plane(const pfam_mesh *m, double tol, pfam_diag *diag)
{
  const size_t base = (size_t)pfami_base(diag);
  size_t i;
  for (i = 0; i < m->nf; ++i) {
    const int32_t *f = m->f[i];
    const int k = pfami_face_size(f);
    double ylo = HUGE_VAL, yhi = -HUGE_VAL;
    int a;
    for (a = 0; a < k; ++a) {
      ylo = fmin(ylo, m->v[f[a]][1]);
      yhi = fmax(yhi, m->v[f[a]][1]);
    }
    if (ylo < -tol && yhi > tol)
      return pfam_diag_fail(
          diag, PFAM_EMESH, "mesh",
          "face %zu crosses the symmetry plane y = 0 (its vertices reach y = %.6g "
          "and y = %.6g)",
          i + base, ylo, yhi);
    if (!(ylo < -tol) && !(yhi > tol))
      return pfam_diag_fail(diag, PFAM_EMESH, "mesh", "face %zu lies in the symmetry plane y = 0",
                            i + base);
  }
  return PFAM_OK;
}

pfam_status pfami_half_of(const pfam_mesh *m, const pfami_panel *P, size_t n, pfami_panel *H,
                          size_t *nh, pfam_diag *diag)
{
  double lo[3] = {HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi[3] = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL}, tol;
  size_t i, np = 0, *mir = NULL;
  unsigned char *used = NULL;
  key *keys = NULL;
  grid g = {NULL, {0, 0, 0}, 0.0, 0, NULL, NULL};
  pfam_status st = PFAM_OK;
  const size_t base = (size_t)pfami_base(diag);
  int j, a;

  /* the size of the mesh: the box of the vertices its faces use */
  used = calloc(m->nv, 1);
  mir = malloc(m->nv * sizeof *mir);
  keys = malloc(m->nf * sizeof *keys);
  if (used == NULL || mir == NULL || keys == NULL) {
    st = pfam_diag_fail(diag, PFAM_ENOMEM, "", "out of memory for the symmetry check");
    goto out;
  }
  for (i = 0; i < m->nf; ++i)
    for (a = 0; a < pfami_face_size(m->f[i]); ++a) {
      const size_t v = (size_t)m->f[i][a];
      used[v] = 1;
      for (j = 0; j < 3; ++j) {
        lo[j] = fmin(lo[j], m->v[v][j]);
        hi[j] = fmax(hi[j], m->v[v][j]);
      }
    }
  tol = PFAMI_MIRROR_RTOL *
        sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
             (hi[2] - lo[2]) * (hi[2] - lo[2]));
  if ((st = faces_off_plane(m, tol, diag)) != PFAM_OK)
    goto out;

  /* the mirror partner of every vertex that a face uses */
  if (!grid_build(&g, m, used, lo, 2.0 * tol)) {
    st = pfam_diag_fail(diag, PFAM_ENOMEM, "", "out of memory for the symmetry check");
    goto out;
  }
  for (i = 0; i < m->nv && st == PFAM_OK; ++i) {
    const double q[3] = {m->v[i][0], -m->v[i][1], m->v[i][2]};
    mir[i] = NONE;
    if (!used[i])
      continue;
    mir[i] = grid_nearest(&g, q, tol);
    if (mir[i] == NONE)
      st = pfam_diag_fail(
          diag, PFAM_EMESH, "mesh",
          "the mesh is not mirror-symmetric about y = 0: vertex %zu (%.6g, %.6g, %.6g) has "
          "no vertex at its mirror image (within %.6g of the mesh's size)",
          i + base, m->v[i][0], m->v[i][1], m->v[i][2], PFAMI_MIRROR_RTOL);
  }
  if (st != PFAM_OK)
    goto out;

  /* the mirror image of every face, wound the other way, is a face */
  for (i = 0; i < m->nf; ++i)
    keys[i] = canonical(m->f[i], pfami_face_size(m->f[i]));
  qsort(keys, m->nf, sizeof *keys, key_cmp);
  for (i = 0; i < m->nf; ++i) {
    const int32_t *f = m->f[i];
    const int k = pfami_face_size(f);
    int32_t r[4];
    key want;
    for (a = 0; a < k; ++a)
      r[a] = (int32_t)mir[f[(k - a) % k]];
    want = canonical(r, k);
    if (bsearch(&want, keys, m->nf, sizeof *keys, key_cmp) == NULL) {
      st = pfam_diag_fail(diag, PFAM_EMESH, "mesh",
                          "the mesh is not mirror-symmetric about y = 0: face %zu has no mirror "
                          "image among the faces",
                          i + base);
      goto out;
    }
  }

  for (i = 0; i < n; ++i)
    if (P[i].c[1] > 0.0)
      H[np++] = P[i];
  *nh = np;
out:
  grid_free(&g);
  free(used);
  free(mir);
  free(keys);
  return st;
}
