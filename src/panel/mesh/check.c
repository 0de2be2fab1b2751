/*
 * check.c: pfam_mesh_check, the checks that a mesh bounds bodies the panel
 * method can solve.
 *
 * In order: vertex indices; finite coordinates; faces of nonzero area;
 * every edge shared by exactly two faces that run along it in opposite
 * directions (closed, manifold, consistently wound); then each connected
 * component on its own: it must enclose a positive volume (wound outward);
 * then no two faces may cross (intersect.c), and no component may lie
 * inside another.
 *
 * Every geometric test works on the unit-size copy of the mesh
 * (pfami_unit_copy), with tolerances relative to that size, so that a mesh
 * gets the same verdict wherever it lies and whatever its units. Messages
 * number faces, vertices and components from the diag's index_base (0 as
 * C arrays have them, 1 as an OBJ file does).
 */
#include <stdlib.h>

#include "mesh_internal.h"

/* A face smaller than this, against the mesh's size, cannot be told from
 * a point; an edge shorter than this against its face's longest edge, or a
 * face of less area than this times the square of its longest edge, is a
 * degenerate face. */
#define TINY_FACE 1e-10
#define DEGENERATE 1e-12
/* A quadrilateral whose vertices lie further than this, against its size,
 * from their mean plane is not the flat panel the solver makes of it. */
#define MAX_WARP 0.02
/* A component whose volume is this small against its area^(3/2) encloses
 * nothing (a sheet, or two faces back to back). */
#define FLAT_VOLUME 1e-9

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

/* Indices in range, no vertex twice in a face, finite coordinates. */
static pfam_status check_faces(const pfam_mesh *m, pfam_diag *diag)
{
  const long base = pfami_base(diag);
  size_t i;
  for (i = 0; i < m->nv; ++i)
    if (!pfami_all_finite(m->v[i], 3))
      return pfam_diag_fail(diag, PFAM_ENONFINITE, "mesh",
                            "vertex %zu has a NaN or infinite coordinate", i + (size_t)base);
  for (i = 0; i < m->nf; ++i) {
    const int32_t *f = m->f[i];
    const int k = pfami_face_size(f);
    int a, b;
    for (a = 0; a < k; ++a)
      if (f[a] < 0 || (size_t)f[a] >= m->nv)
        return pfam_diag_fail(diag, PFAM_EMESH, "mesh",
                              "face %zu refers to vertex %ld, but there are %zu", i + (size_t)base,
                              f[a] + base, m->nv);
    for (a = 0; a < k; ++a)
      for (b = a + 1; b < k; ++b)
        if (f[a] == f[b])
          return pfam_diag_fail(diag, PFAM_EMESH, "mesh", "face %zu uses vertex %ld twice",
                                i + (size_t)base, f[a] + base);
  }
  return PFAM_OK;
}

/* Every face the flat panel the solver makes of it, on the unit-size
 * copy: not too small to resolve, no edge of zero length, some area, and
 * for a quadrilateral, nearly planar and convex. */
static pfam_status check_shapes(const pfam_mesh *mn, pfam_diag *diag)
{
  const long base = pfami_base(diag);
  char name[PFAMI_FACE_NAME];
  size_t i;
  for (i = 0; i < mn->nf; ++i) {
    const int32_t *f = mn->f[i];
    const int k = pfami_face_size(f);
    double nn[3], len, longest = 0.0, mean[3] = {0, 0, 0}, warp = 0.0;
    int a, j;
    for (a = 0; a < k; ++a)
      for (j = a + 1; j < k; ++j) {
        const double *p = mn->v[f[a]], *q = mn->v[f[j]];
        longest = fmax(longest, sqrt((q[0] - p[0]) * (q[0] - p[0]) + (q[1] - p[1]) * (q[1] - p[1]) +
                                     (q[2] - p[2]) * (q[2] - p[2])));
      }
    if (!(longest > TINY_FACE))
      return pfam_diag_fail(diag, PFAM_EMESH, "mesh",
                            "%s is degenerate: %.6g of the mesh's size, below what its coordinates "
                            "resolve",
                            pfami_face_name(mn, i, base, name), longest);
    for (a = 0; a < k; ++a) {
      const double *p = mn->v[f[a]], *q = mn->v[f[(a + 1) % k]];
      const double d[3] = {q[0] - p[0], q[1] - p[1], q[2] - p[2]};
      if (!(sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]) > DEGENERATE * longest))
        return pfam_diag_fail(
            diag, PFAM_EMESH, "mesh", "%s is degenerate: its vertices %ld and %ld coincide",
            pfami_face_name(mn, i, base, name), f[a] + base, f[(a + 1) % k] + base);
    }
    pfami_newell(mn, f, nn);
    len = sqrt(nn[0] * nn[0] + nn[1] * nn[1] + nn[2] * nn[2]);
    if (!(0.5 * len > DEGENERATE * longest * longest))
      return pfam_diag_fail(diag, PFAM_EMESH, "mesh", "%s is degenerate: its area is zero",
                            pfami_face_name(mn, i, base, name));
    if (k == 3)
      continue;
    for (j = 0; j < 3; ++j) {
      nn[j] /= len;
      for (a = 0; a < 4; ++a)
        mean[j] += 0.25 * mn->v[f[a]][j];
    }
    for (a = 0; a < 4; ++a) {
      const double *p = mn->v[f[a]], *prev = mn->v[f[(a + 3) % 4]], *next = mn->v[f[(a + 1) % 4]];
      const double e1[3] = {p[0] - prev[0], p[1] - prev[1], p[2] - prev[2]};
      const double e2[3] = {next[0] - p[0], next[1] - p[1], next[2] - p[2]};
      double cr[3];
      warp = fmax(warp, fabs((p[0] - mean[0]) * nn[0] + (p[1] - mean[1]) * nn[1] +
                             (p[2] - mean[2]) * nn[2]));
      pfami_cross(e1, e2, cr);
      if (cr[0] * nn[0] + cr[1] * nn[1] + cr[2] * nn[2] < -DEGENERATE * longest * longest)
        return pfam_diag_fail(diag, PFAM_EMESH, "mesh",
                              "%s is a non-convex quadrilateral (reflex at vertex %ld): split it "
                              "into triangles",
                              pfami_face_name(mn, i, base, name), f[a] + base);
    }
    if (warp > MAX_WARP * longest)
      return pfam_diag_fail(diag, PFAM_EMESH, "mesh",
                            "%s is not planar: a vertex lies %.2g of its size off its mean plane "
                            "(at most %.6g); split it into triangles",
                            pfami_face_name(mn, i, base, name), warp / longest, MAX_WARP);
  }
  return PFAM_OK;
}

/* Two vertices that faces use at the same point, if any: the usual reason
 * for an open edge (an unwelded mesh, as STL files are). */
typedef struct point {
  double x[3];
  int32_t i;
} point;

static int point_cmp(const void *pa, const void *pb)
{
  const point *a = (const point *)pa, *b = (const point *)pb;
  int j;
  for (j = 0; j < 3; ++j)
    if (a->x[j] != b->x[j])
      return a->x[j] < b->x[j] ? -1 : 1;
  return (a->i > b->i) - (a->i < b->i);
}

static int coincident_pair(const pfam_mesh *m, int32_t *a, int32_t *b)
{
  point *p = malloc(m->nv * sizeof *p);
  size_t i, n = 0;
  int found = 0;
  unsigned char *used = calloc(m->nv, 1);
  if (p == NULL || used == NULL) {
    free(p);
    free(used);
    return 0; /* only a hint: without memory, none */
  }
  for (i = 0; i < m->nf; ++i) {
    int k;
    for (k = 0; k < pfami_face_size(m->f[i]); ++k)
      used[m->f[i][k]] = 1;
  }
  for (i = 0; i < m->nv; ++i)
    if (used[i]) {
      memcpy(p[n].x, m->v[i], sizeof p[n].x);
      p[n++].i = (int32_t)i;
    }
  qsort(p, n, sizeof *p, point_cmp);
  for (i = 0; i + 1 < n && !found; ++i)
    if (pfami_same_point(p[i].x, p[i + 1].x)) {
      *a = p[i].i;
      *b = p[i + 1].i;
      found = 1;
    }
  free(p);
  free(used);
  return found;
}

/* Every edge used by two faces in opposite directions; the faces across
 * each edge are joined in parent, so that each set is one component. */
static pfam_status check_edges(const pfam_mesh *m, size_t *parent, pfam_diag *diag)
{
  const long base = pfami_base(diag);
  pfam_status st = PFAM_OK;
  size_t i, ne = 0, g;
  edge *e;
  for (i = 0; i < m->nf; ++i)
    ne += (size_t)pfami_face_size(m->f[i]);
  e = malloc(ne * sizeof *e);
  if (e == NULL)
    return pfam_diag_fail(diag, PFAM_ENOMEM, "", "out of memory for %zu edges", ne);
  ne = 0;
  for (i = 0; i < m->nf; ++i) {
    const int32_t *f = m->f[i];
    const int k = pfami_face_size(f);
    int a;
    for (a = 0; a < k; ++a) {
      const int32_t p = f[a], q = f[(a + 1) % k];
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
    if (h - g == 1) {
      int32_t va, vb;
      if (coincident_pair(m, &va, &vb))
        st = pfam_diag_fail(diag, PFAM_EMESH, "mesh",
                            "edge %ld-%ld is used by face %zu only: the mesh is not closed "
                            "(vertices %ld and %ld are at the same point: weld duplicate vertices)",
                            e[g].lo + base, e[g].hi + base, e[g].face + (size_t)base, va + base,
                            vb + base);
      else
        st = pfam_diag_fail(diag, PFAM_EMESH, "mesh",
                            "edge %ld-%ld is used by face %zu only: the mesh is not closed",
                            e[g].lo + base, e[g].hi + base, e[g].face + (size_t)base);
    } else if (h - g > 2)
      st = pfam_diag_fail(diag, PFAM_EMESH, "mesh",
                          "edge %ld-%ld is used by %zu faces (%zu, %zu, ...): not a manifold",
                          e[g].lo + base, e[g].hi + base, h - g, e[g].face + (size_t)base,
                          e[g + 1].face + (size_t)base);
    else if (e[g].dir == e[g + 1].dir)
      st = pfam_diag_fail(
          diag, PFAM_EMESH, "mesh",
          "faces %zu and %zu run along edge %ld-%ld the same way: inconsistent orientation",
          e[g].face + (size_t)base, e[g + 1].face + (size_t)base, e[g].lo + base, e[g].hi + base);
    else
      pfami_unite(parent, e[g].face, e[g + 1].face);
    g = h;
  }
  free(e);
  return st;
}

/*
 * The components: comp[i] is the 0-based component of face i, numbered in
 * the order of their first faces; first[c] is the first face of component
 * c. Each must enclose a positive volume, taken about its own centroid.
 */
static pfam_status check_components(const pfam_mesh *mn, size_t *parent, pfami_components *cs,
                                    pfam_diag *diag)
{
  const size_t base = (size_t)pfami_base(diag);
  size_t i, nc = 0, *count = NULL;
  double *vol = NULL, *area = NULL, (*cen)[3] = NULL;
  pfam_status st = PFAM_OK;

  for (i = 0; i < mn->nf; ++i) /* roots first, then labels in order of first face */
    parent[i] = pfami_find(parent, i);
  cs->comp = malloc(mn->nf * sizeof *cs->comp);
  if (cs->comp == NULL)
    return pfam_diag_fail(diag, PFAM_ENOMEM, "", "out of memory for the components");
  for (i = 0; i < mn->nf; ++i)
    if (parent[i] == i)
      cs->comp[i] = nc++;
  for (i = 0; i < mn->nf; ++i)
    cs->comp[i] = cs->comp[parent[i]];
  cs->n = nc;
  cs->first = malloc(nc * sizeof *cs->first);
  count = calloc(nc, sizeof *count);
  vol = calloc(nc, sizeof *vol);
  area = calloc(nc, sizeof *area);
  cen = calloc(nc, sizeof *cen);
  if (cs->first == NULL || count == NULL || vol == NULL || area == NULL || cen == NULL) {
    st = pfam_diag_fail(diag, PFAM_ENOMEM, "", "out of memory for %zu components", nc);
    goto out;
  }
  for (i = mn->nf; i-- > 0;)
    cs->first[cs->comp[i]] = i;
  /* each component's vertex-average centre (of its faces' first vertices),
   * then its volume about it */
  for (i = 0; i < mn->nf; ++i) {
    const double *p = mn->v[mn->f[i][0]];
    const size_t c = cs->comp[i];
    int j;
    for (j = 0; j < 3; ++j) /* nc >= 1: every face has a component */
      cen[c][j] += p[j];    /* NOLINT(clang-analyzer-unix.Malloc) */
    ++count[c];
  }
  for (i = 0; i < nc; ++i) {
    int j;
    for (j = 0; j < 3; ++j)
      cen[i][j] /= (double)count[i];
  }
  for (i = 0; i < mn->nf; ++i) {
    const size_t c = cs->comp[i];
    double nn[3];
    vol[c] += pfami_volume6(mn, &i, 1, cen[c]) / 6.0;
    pfami_newell(mn, mn->f[i], nn);
    area[c] += 0.5 * sqrt(nn[0] * nn[0] + nn[1] * nn[1] + nn[2] * nn[2]);
  }
  for (i = 0; i < nc && st == PFAM_OK; ++i) {
    const double flat = FLAT_VOLUME * area[i] * sqrt(area[i]);
    if (fabs(vol[i]) <= flat)
      st = pfam_diag_fail(diag, PFAM_EMESH, "mesh",
                          "component %zu (%zu faces from face %zu) encloses no volume: a sheet, or "
                          "faces back to back",
                          i + base, count[i], cs->first[i] + base);
    else if (vol[i] < 0.0)
      st = pfam_diag_fail(
          diag, PFAM_EMESH, "mesh",
          "component %zu (%zu faces from face %zu) is wound inward: its normals point "
          "into the body; reverse its faces",
          i + base, count[i], cs->first[i] + base);
  }
  /* bodies that touch at a vertex they share are not apart */
  if (st == PFAM_OK && nc > 1) {
    size_t *vc = malloc(mn->nv * sizeof *vc);
    if (vc == NULL) {
      st = pfam_diag_fail(diag, PFAM_ENOMEM, "", "out of memory for %zu vertices", mn->nv);
      goto out;
    }
    for (i = 0; i < mn->nv; ++i)
      vc[i] = nc;
    for (i = 0; i < mn->nf && st == PFAM_OK; ++i) {
      int k;
      for (k = 0; k < pfami_face_size(mn->f[i]) && st == PFAM_OK; ++k) {
        size_t *c = &vc[mn->f[i][k]];
        if (*c == nc)
          *c = cs->comp[i];
        else if (*c != cs->comp[i])
          st = pfam_diag_fail(diag, PFAM_EMESH, "mesh",
                              "vertex %ld is shared by components %zu and %zu: bodies that touch "
                              "are not apart",
                              (long)mn->f[i][k] + (long)base, *c + base, cs->comp[i] + base);
      }
    }
    free(vc);
  }
out:
  free(count);
  free(vol);
  free(area);
  free(cen);
  return st;
}

void pfami_components_free(pfami_components *cs)
{
  free(cs->comp);
  free(cs->first);
}

pfam_status pfam_mesh_check(const pfam_mesh *m, pfam_diag *diag)
{
  pfami_components cs = {0, NULL, NULL};
  pfam_mesh mn;
  size_t *parent = NULL, i;
  pfam_status st;
  double c[3];
  int e;

  if (m == NULL)
    return pfam_diag_fail(diag, PFAM_EINVAL, "mesh", "no mesh");
  if (m->v == NULL || m->f == NULL)
    return pfam_diag_fail(diag, PFAM_EINVAL, "mesh", "the mesh has no %s array",
                          m->v == NULL ? "vertex" : "face");
  if (m->nv < 4 || m->nf < 4 || m->nv > PFAMI_MAX_ITEMS || m->nf > PFAMI_MAX_ITEMS)
    return pfam_diag_fail(diag, PFAM_EMESH, "mesh",
                          "%zu vertices and %zu faces cannot close a surface", m->nv, m->nf);
  if ((st = check_faces(m, diag)) != PFAM_OK)
    return st;

  mn.nv = m->nv;
  mn.nf = m->nf;
  mn.f = m->f;
  mn.v = malloc(m->nv * sizeof *mn.v);
  parent = malloc(m->nf * sizeof *parent);
  if (mn.v == NULL || parent == NULL) {
    st = pfam_diag_fail(diag, PFAM_ENOMEM, "", "out of memory for a mesh of %zu vertices", m->nv);
    goto out;
  }
  pfami_unit_frame(m, 0, c, &e);
  pfami_unit_copy(m, c, e, mn.v);
  for (i = 0; i < m->nf; ++i)
    parent[i] = i;
  if ((st = check_shapes(&mn, diag)) != PFAM_OK ||
      (st = check_edges(&mn, parent, diag)) != PFAM_OK ||
      (st = check_components(&mn, parent, &cs, diag)) != PFAM_OK)
    goto out;
  st = pfami_check_crossings(&mn, &cs, diag);
out:
  pfami_components_free(&cs);
  free(parent);
  free(mn.v);
  return st;
}
