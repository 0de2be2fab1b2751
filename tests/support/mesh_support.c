/*
 * mesh_support.c: see mesh_support.h.
 */
#include "mesh_support.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "pfam_test.h"

static int32_t cube_vertex(int32_t *idx, int n, int i, int j, int k)
{
  return idx[((size_t)i * (size_t)(n + 1) + (size_t)j) * (size_t)(n + 1) + (size_t)k];
}

pfam_mesh pfamt_cube(int n, double side)
{
  const size_t n1 = (size_t)n + 1;
  int32_t *idx = malloc(n1 * n1 * n1 * sizeof *idx);
  size_t nv = n1 * n1 * n1 - (n1 - 2) * (n1 - 2) * (n1 - 2), v = 0, f = 0;
  pfam_mesh m;
  int i, j, k, a, b;
  assert_non_null(idx);
  assert_status(pfam_mesh_alloc(nv, 6 * (size_t)n * (size_t)n, &m, NULL), PFAM_OK);
  for (i = 0; i <= n; ++i)
    for (j = 0; j <= n; ++j)
      for (k = 0; k <= n; ++k) {
        int32_t *p = &idx[((size_t)i * n1 + (size_t)j) * n1 + (size_t)k];
        if (i == 0 || i == n || j == 0 || j == n || k == 0 || k == n) {
          m.v[v][0] = side * ((double)i / n - 0.5);
          m.v[v][1] = side * ((double)j / n - 0.5);
          m.v[v][2] = side * ((double)k / n - 0.5);
          *p = (int32_t)v++;
        } else {
          *p = -1;
        }
      }
  /* face (axis, side): the grid (a, b) of the other two axes in cyclic
   * order, wound so that the normal points along +-axis */
  for (i = 0; i < 3; ++i)
    for (k = 0; k < 2; ++k)
      for (a = 0; a < n; ++a)
        for (b = 0; b < n; ++b) {
          int c[4][3], q;
          const int da[4] = {0, 1, 1, 0}, db[4] = {0, 0, 1, 1};
          for (q = 0; q < 4; ++q) {
            c[q][i] = k * n;
            c[q][(i + 1) % 3] = a + da[q];
            c[q][(i + 2) % 3] = b + db[q];
          }
          for (q = 0; q < 4; ++q) {
            const int s = k == 1 ? q : (4 - q) % 4; /* reversed on the low side */
            m.f[f][q] = cube_vertex(idx, n, c[s][0], c[s][1], c[s][2]);
          }
          ++f;
        }
  free(idx);
  assert_int_equal(v, nv);
  assert_status(pfam_mesh_check(&m, NULL), PFAM_OK);
  return m;
}

pfam_mesh pfamt_ellipsoid(double a, double b, double c, int polar, int n_around, int n_along)
{
  const double s[3] = {a, b, c};
  pfam_mesh m;
  assert_status(pfam_mesh_ellipsoid(s, polar, (size_t)n_around, (size_t)n_along, &m, NULL),
                PFAM_OK);
  return m;
}

pfam_mesh pfamt_merge(const pfam_mesh *a, const pfam_mesh *b)
{
  pfam_mesh m;
  size_t i;
  int k;
  assert_status(pfam_mesh_alloc(a->nv + b->nv, a->nf + b->nf, &m, NULL), PFAM_OK);
  memcpy(m.v, a->v, a->nv * sizeof *m.v);
  memcpy(m.v + a->nv, b->v, b->nv * sizeof *m.v);
  memcpy(m.f, a->f, a->nf * sizeof *m.f);
  for (i = 0; i < b->nf; ++i)
    for (k = 0; k < 4; ++k)
      m.f[a->nf + i][k] = b->f[i][k] < 0 ? -1 : b->f[i][k] + (int32_t)a->nv;
  return m;
}

void pfamt_affine(pfam_mesh *m, double scale, const double shift[3])
{
  size_t i;
  int j;
  for (i = 0; i < m->nv; ++i)
    for (j = 0; j < 3; ++j)
      m->v[i][j] = scale * m->v[i][j] + shift[j];
}

void pfamt_reverse(pfam_mesh *m, size_t f0, size_t f1)
{
  size_t i;
  for (i = f0; i < f1; ++i) {
    int32_t *f = m->f[i];
    const int last = f[3] < 0 ? 2 : 3;
    const int32_t t = f[1];
    f[1] = f[last];
    f[last] = t;
  }
}

void pfamt_check_says(const pfam_mesh *m, pfam_status want, const char *needle1,
                      const char *needle2, const char *file, int line)
{
  pfam_diag d;
  pfam_status got;
  memset(&d, 0, sizeof d);
  d.index_base = 1; /* numbered as the OBJ files the needles were written for */
  got = pfam_mesh_check(m, &d);
  if (got == PFAM_OK)
    d.message[0] = '\0'; /* untouched: never set */
  if (got != want || (got != PFAM_OK && (d.status != got || strcmp(d.field, "mesh") != 0)) ||
      (needle1 != NULL && strstr(d.message, needle1) == NULL) ||
      (needle2 != NULL && strstr(d.message, needle2) == NULL)) {
    print_error("pfam_mesh_check: want %d ('%s', '%s'), got %d: %s: '%s'\n", (int)want,
                needle1 ? needle1 : "", needle2 ? needle2 : "", (int)got, d.field, d.message);
    _fail(file, line);
  }
}

const pfam_mesh_read_options pfamt_as_obj = {sizeof(pfam_mesh_read_options), PFAM_MESH_OBJ, 1.0};
const pfam_mesh_read_options pfamt_as_stl = {sizeof(pfam_mesh_read_options), PFAM_MESH_STL, 1.0};

pfam_panel_options pfamt_panel_defaults(void)
{
  pfam_panel_options o;
  assert_status(pfam_panel_options_init(&o, sizeof o, NULL), PFAM_OK);
  return o;
}

pfam_panel_result pfamt_result(void)
{
  pfam_panel_result r;
  assert_status(pfam_panel_result_init(&r, sizeof r, NULL), PFAM_OK);
  return r;
}

pfam_status pfamt_mesh_canopy(const pfam_canopy *c, const pfam_section *s, int n_around, int n_span,
                              int n_tip, pfam_mesh *out)
{
  pfam_canopy_mesh_options o;
  assert_status(pfam_canopy_mesh_options_init(&o, sizeof o, NULL), PFAM_OK);
  if (s != NULL)
    o.section = *s;
  o.panels = 0;
  /* negative counts as the huge size_t they become: refused as out of range */
  o.n_around = (size_t)n_around;
  o.n_span = (size_t)n_span;
  o.n_tip = (size_t)n_tip;
  return pfam_mesh_canopy(c, &o, out, NULL);
}
