/*
 * fuzz_stl: libFuzzer harness over the panel module's STL reader and the
 * format detection of pfam_mesh_read_memory, then its mesh check.
 *
 * Invariants, each a trap when broken:
 * - documented statuses only, and on error the output untouched and the
 *   reason a terminated string;
 * - pfam_mesh_read_memory by content gives exactly what it gives with the
 *   format forced to STL or OBJ (status, reason and mesh); every diag on
 *   failure has its status and a non-empty message, and is untouched on
 *   success;
 * - a read mesh is what the reader promises: triangles of three distinct
 *   vertices in range, finite vertices all used and no two at the same
 *   point, every edge used by two triangles at least (watertight);
 * - it is deterministic, and for a binary file the same points whatever
 *   the order of the triangles and the corner each starts from (the file
 *   written again reversed, each triangle turned);
 * - the mesh check gives a documented status.
 * ASan and UBSan watch everything else, LeakSanitizer the frees.
 */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <parafoil_am/panel.h>

#include "fuzz_support.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static int same_mesh(const pfam_mesh *a, const pfam_mesh *b)
{
  return a->nv == b->nv && a->nf == b->nf && memcmp(a->v, b->v, a->nv * sizeof a->v[0]) == 0 &&
         memcmp(a->f, b->f, a->nf * sizeof a->f[0]) == 0;
}

static int point_cmp(const void *pa, const void *pb)
{
  const double *a = (const double *)pa, *b = (const double *)pb;
  int j;
  for (j = 0; j < 3; ++j)
    if (a[j] != b[j])
      return a[j] < b[j] ? -1 : 1;
  return 0;
}

static int pair_cmp(const void *pa, const void *pb)
{
  const long *a = (const long *)pa, *b = (const long *)pb;
  if (a[0] != b[0])
    return a[0] < b[0] ? -1 : 1;
  return (a[1] > b[1]) - (a[1] < b[1]);
}

/* the vertices, sorted (a copy to free) */
static double (*sorted_points(const pfam_mesh *m))[3]
{
  double(*p)[3] = malloc(m->nv * sizeof *p);
  CHECK(p != NULL);
  memcpy(p, m->v, m->nv * sizeof *p);
  qsort(p, m->nv, sizeof *p, point_cmp);
  return p;
}

static void promises(const pfam_mesh *m)
{
  unsigned char *used = calloc(m->nv, 1);
  long(*e)[2] = malloc(3 * m->nf * sizeof *e);
  double(*p)[3];
  size_t i, g;
  CHECK(m->nv > 0 && m->nf > 0 && used != NULL && e != NULL);
  for (i = 0; i < m->nf; ++i) {
    const int32_t *f = m->f[i];
    int k;
    CHECK(f[3] == -1);
    for (k = 0; k < 3; ++k) {
      const long a = f[k], b = f[(k + 1) % 3];
      CHECK(a >= 0 && (size_t)a < m->nv && a != b);
      used[a] = 1;
      e[3 * i + (size_t)k][0] = a < b ? a : b;
      e[3 * i + (size_t)k][1] = a < b ? b : a;
    }
  }
  for (i = 0; i < m->nv; ++i)
    CHECK(used[i] && isfinite(m->v[i][0]) && isfinite(m->v[i][1]) && isfinite(m->v[i][2]));
  qsort(e, 3 * m->nf, sizeof *e, pair_cmp);
  for (g = 0; g < 3 * m->nf;) {
    size_t h = g + 1;
    while (h < 3 * m->nf && pair_cmp(e[h], e[g]) == 0)
      ++h;
    CHECK(h - g >= 2);
    g = h;
  }
  p = sorted_points(m);
  for (i = 1; i < m->nv; ++i)
    CHECK(point_cmp(p[i - 1], p[i]) != 0);
  free(p);
  free(e);
  free(used);
}

/* A binary file of size bytes (its size fits its count): written again with
 * its triangles in reverse order, each starting from its second corner. */
/* one reader's format forced, as before the readers were one */
static const pfam_mesh_read_options as_stl = {sizeof(pfam_mesh_read_options), PFAM_MESH_STL, 1.0};
static const pfam_mesh_read_options as_obj = {sizeof(pfam_mesh_read_options), PFAM_MESH_OBJ, 1.0};

static void reordered(const uint8_t *data, size_t size, const pfam_mesh *m)
{
  const size_t n = (size - 84) / 50;
  uint8_t *b = malloc(size);
  pfam_mesh r;
  size_t t;
  CHECK(b != NULL);
  memcpy(b, data, 84);
  for (t = 0; t < n; ++t) {
    const uint8_t *src = data + 84 + 50 * t;
    uint8_t *dst = b + 84 + 50 * (n - 1 - t);
    memcpy(dst, src, 12);           /* the normal */
    memcpy(dst + 12, src + 24, 24); /* corners 2 and 3 */
    memcpy(dst + 36, src + 12, 12); /* corner 1 */
    memcpy(dst + 48, src + 48, 2);
  }
  CHECK(pfam_mesh_read_memory(b, size, NULL, &as_stl, &r, NULL, NULL) == PFAM_OK);
  CHECK(r.nv == m->nv && r.nf == m->nf);
  {
    double(*p)[3] = sorted_points(m), (*q)[3] = sorted_points(&r);
    CHECK(memcmp(p, q, m->nv * sizeof *p) == 0);
    free(p);
    free(q);
  }
  pfam_mesh_free(&r);
  free(b);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
  const char *d = (const char *)data;
  pfam_mesh m, a, before;
  pfam_diag why, why2;
  pfam_status s, t;
  memset(&m, 0x5A, sizeof m);
  before = m;
  diag_arm(&why);
  s = pfam_mesh_read_memory(d, size, NULL, &as_stl, &m, NULL, &why);
  CHECK(s == PFAM_OK || s == PFAM_EMESH || s == PFAM_ENONFINITE || s == PFAM_ENOMEM);
  diag_after(&why, s);
  if (s != PFAM_OK)
    CHECK(memcmp(&m, &before, sizeof m) == 0);

  /* by content: the STL reader's result, or the OBJ reader's */
  memset(&a, 0x5A, sizeof a);
  diag_arm(&why2);
  t = pfam_mesh_read_memory(d, size, NULL, NULL, &a, NULL, &why2);
  diag_after(&why2, t);
  if (t == s && (s != PFAM_OK ? strcmp(why.message, why2.message) == 0 : same_mesh(&a, &m))) {
    /* as STL */
  } else {
    pfam_mesh o;
    pfam_diag why3;
    memset(&o, 0x5A, sizeof o);
    diag_arm(&why3);
    CHECK(pfam_mesh_read_memory(d, size, NULL, &as_obj, &o, NULL, &why3) == t);
    diag_after(&why3, t);
    if (t == PFAM_OK) {
      CHECK(same_mesh(&a, &o));
      pfam_mesh_free(&o);
    } else {
      CHECK(strcmp(why2.message, why3.message) == 0);
    }
  }
  if (t == PFAM_OK)
    pfam_mesh_free(&a);
  else
    CHECK(memcmp(&a, &before, sizeof a) == 0);

  if (s != PFAM_OK)
    return 0;
  promises(&m);
  CHECK(pfam_mesh_read_memory(d, size, NULL, &as_stl, &a, NULL, NULL) ==
        PFAM_OK); /* deterministic */
  CHECK(same_mesh(&a, &m));
  pfam_mesh_free(&a);
  if (size >= 84 && (size - 84) % 50 == 0 &&
      (size - 84) / 50 == ((size_t)data[80] | (size_t)data[81] << 8 | (size_t)data[82] << 16 |
                           (size_t)data[83] << 24))
    reordered(data, size, &m);
  if (m.nf <= 2000) {
    diag_arm(&why);
    s = pfam_mesh_check(&m, &why);
    CHECK(s == PFAM_OK || s == PFAM_EMESH || s == PFAM_ENOMEM);
    diag_after(&why, s);
  }
  pfam_mesh_free(&m);
  return 0;
}
