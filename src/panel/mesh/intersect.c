/*
 * intersect.c: the last checks of pfam_mesh_check, on the unit-size copy
 * of a mesh that is already closed and wound outward, component by
 * component:
 * - no two faces cross or overlap. The faces are split into triangles
 *   (pfami_face_triangles), held in a bounding-volume
 *   hierarchy, so that each triangle is tested only against those whose
 *   boxes meet its own: O(N log N) for a mesh of N faces.
 * - no component lies inside another: the winding number of a point of
 *   each component about every other component whose box holds the point
 *   (the solid angles of its triangles, over 4 pi) is 0 outside it and 1
 *   inside.
 *
 * Triangles that share an edge (neighbours, or the two halves of one
 * quadrilateral) are not tested; triangles that share one vertex are tested
 * for an edge of one crossing the other, or for overlap in a common plane.
 * Distances under EPS times the pair's longest edge count as contact, so
 * that a small part of a mesh is judged as a large one is.
 */
#include <stdlib.h>

#include "mesh_internal.h"

#define EPS 1e-10
#define LEAF 4

typedef struct tri {
  int32_t v[3];
  size_t face;
} tri;

typedef struct node {
  double lo[3], hi[3];
  size_t a, b; /* leaf: triangles order[a..b); inner: children a and b */
  int leaf;
} node;

typedef struct bvh {
  const pfam_mesh *m;
  const tri *t;
  size_t *order, nn;
  node *nodes;
  double (*cen)[3];
  double (*box)[2][3]; /* each triangle's box: lo, hi */
} bvh;

/* max and min of two finite numbers, without fmax's NaN rules (a call) */
static double maxd(double a, double b)
{
  return a > b ? a : b;
}

static double mind(double a, double b)
{
  return a < b ? a : b;
}

static const double *vtx(const bvh *h, size_t t, int k)
{
  return h->m->v[h->t[t].v[k]];
}

static void box_of(const bvh *h, size_t a, size_t b, double lo[3], double hi[3])
{
  size_t i;
  int j;
  for (j = 0; j < 3; ++j) { /* nodes has room: nt >= 4 for a checked mesh */
    lo[j] = HUGE_VAL;       /* NOLINT(clang-analyzer-unix.Malloc) */
    hi[j] = -HUGE_VAL;
  }
  for (i = a; i < b; ++i) {
    const double *blo = h->box[h->order[i]][0], *bhi = h->box[h->order[i]][1];
    for (j = 0; j < 3; ++j) {
      lo[j] = mind(lo[j], blo[j]);
      hi[j] = maxd(hi[j], bhi[j]);
    }
  }
}

/* order[a..b) partitioned about its median k along axis ax (Hoare's
 * selection) */
static void select_median(bvh *h, size_t a, size_t b, size_t k, int ax)
{
  size_t *o = h->order;
  while (b - a > 1) {
    /* the lower middle as pivot: then j < b - 1, and the range shrinks */
    const double pv = h->cen[o[a + (b - 1 - a) / 2]][ax];
    size_t i = a, j = b - 1;
    for (;;) {
      while (h->cen[o[i]][ax] < pv)
        ++i;
      while (h->cen[o[j]][ax] > pv)
        --j;
      if (i >= j)
        break;
      {
        const size_t s = o[i];
        o[i] = o[j];
        o[j] = s;
      }
      ++i;
      --j;
    }
    /* [a, j] <= pv <= [j+1, b) */
    if (k <= j)
      b = j + 1;
    else
      a = j + 1;
  }
}

/* Builds the tree over order[0..nt) into nodes, the root at 0; each inner
 * node splits its triangles at the median of its box's longest side, so
 * that the depth is about log2(nt / LEAF). */
static void build(bvh *h, size_t nt)
{
  struct {
    size_t at, a, b;
  } stack[2 * 64];
  size_t top = 0, next = 1;
  stack[top].at = 0;
  stack[top].a = 0;
  stack[top++].b = nt;
  while (top > 0) {
    const size_t at = stack[--top].at, a = stack[top].a, b = stack[top].b;
    node *n = &h->nodes[at];
    box_of(h, a, b, n->lo, n->hi);
    n->leaf = b - a <= LEAF;
    if (n->leaf) {
      n->a = a;
      n->b = b;
    } else {
      const size_t mid = a + (b - a) / 2;
      double ext = -1.0;
      int ax = 0, j;
      for (j = 0; j < 3; ++j)
        if (n->hi[j] - n->lo[j] > ext) {
          ext = n->hi[j] - n->lo[j];
          ax = j;
        }
      select_median(h, a, b, mid, ax);
      n->a = next++;
      n->b = next++;
      stack[top].at = n->b;
      stack[top].a = mid;
      stack[top++].b = b;
      stack[top].at = n->a;
      stack[top].a = a;
      stack[top++].b = mid;
    }
  }
  h->nn = next;
}

/* ---- geometric predicates, with a contact tolerance eps ------------------ */

static void sub(const double a[3], const double b[3], double out[3])
{
  out[0] = a[0] - b[0];
  out[1] = a[1] - b[1];
  out[2] = a[2] - b[2];
}

static double dot3(const double a[3], const double b[3])
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/* the unit normal of triangle (a, b, c) */
static void unit_normal(const double *a, const double *b, const double *c, double n[3])
{
  double e1[3], e2[3], len;
  sub(b, a, e1);
  sub(c, a, e2);
  pfami_cross(e1, e2, n);
  len = sqrt(dot3(n, n));
  n[0] /= len;
  n[1] /= len;
  n[2] /= len;
}

/* x inside triangle (a, b, c) of unit normal n, x in its plane: on the
 * inner side of every edge, within tol (a negative tol asks for strictly
 * inside) */
static int inside(const double *a, const double *b, const double *c, const double n[3],
                  const double x[3], double tol)
{
  const double *p[3] = {a, b, c};
  int k;
  for (k = 0; k < 3; ++k) {
    double e[3], d[3], cr[3];
    sub(p[(k + 1) % 3], p[k], e);
    sub(x, p[k], d);
    pfami_cross(e, d, cr);
    if (dot3(cr, n) < -tol * sqrt(dot3(e, e)))
      return 0;
  }
  return 1;
}

/* Segment pq meets triangle (a, b, c) at a point off its plane's
 * tolerance band on at least one side: the segment is not in the plane. */
static int segment_crosses(const double *p, const double *q, const double *a, const double *b,
                           const double *c, const double n[3], double eps)
{
  double dp, dq, ap[3], aq[3], x[3], s;
  int j;
  sub(p, a, ap);
  sub(q, a, aq);
  dp = dot3(ap, n);
  dq = dot3(aq, n);
  if ((dp > eps && dq > eps) || (dp < -eps && dq < -eps))
    return 0; /* both on one side */
  if (fabs(dp) <= eps && fabs(dq) <= eps)
    return 0; /* in the plane: the coplanar test's case */
  s = fabs(dp - dq) > 0.0 ? dp / (dp - dq) : 0.0;
  s = mind(1.0, maxd(0.0, s));
  for (j = 0; j < 3; ++j)
    x[j] = p[j] + s * (q[j] - p[j]);
  return inside(a, b, c, n, x, eps);
}

/* every vertex of (p0, p1, p2) within eps of the plane of (a, b, c) */
static int coplanar(const double *p0, const double *p1, const double *p2, const double *a,
                    const double n[3], double eps)
{
  const double *p[3] = {p0, p1, p2};
  int k;
  for (k = 0; k < 3; ++k) {
    double d[3];
    sub(p[k], a, d);
    if (fabs(dot3(d, n)) > eps)
      return 0;
  }
  return 1;
}

/* Two triangles in one plane overlap over an area: a vertex or the centroid
 * of one strictly inside the other, or two edges crossing strictly. Shared
 * vertices (same index) do not count as inside. */
static int coplanar_overlap(const double *const s[3], const int32_t is[3], const double *const t[3],
                            const int32_t it[3], const double n[3], double eps)
{
  const double *const *tt[2] = {s, t};
  const int32_t *ii[2] = {is, it};
  /* the products below are of (distance x length)^2: eps^2 times a length^4 */
  double eps2 = 0.0;
  int w, k, l;
  for (w = 0; w < 2; ++w) {
    const double *const *me = tt[w], *const *other = tt[1 - w];
    double g[3] = {0, 0, 0};
    for (k = 0; k < 3; ++k) {
      int shared = 0;
      for (l = 0; l < 3; ++l)
        shared |= ii[w][k] == ii[1 - w][l];
      if (!shared && inside(other[0], other[1], other[2], n, me[k], -eps))
        return 1;
      for (l = 0; l < 3; ++l)
        g[l] += me[k][l] / 3.0;
    }
    if (inside(other[0], other[1], other[2], n, g, -eps))
      return 1;
  }
  for (k = 0; k < 3; ++k)
    for (l = 0; l < 3; ++l) {
      double e[3];
      sub(s[(k + 1) % 3], s[k], e);
      eps2 = maxd(eps2, dot3(e, e));
      sub(t[(l + 1) % 3], t[l], e);
      eps2 = maxd(eps2, dot3(e, e));
    }
  eps2 *= eps * eps;
  for (k = 0; k < 3; ++k) /* strict edge crossings, in the plane */
    for (l = 0; l < 3; ++l) {
      const double *p = s[k], *q = s[(k + 1) % 3], *r = t[l], *u = t[(l + 1) % 3];
      double e[3], f[3], d1[3], d2[3], c1[3], c2[3], c3[3], c4[3];
      sub(q, p, e);
      sub(u, r, f);
      sub(r, p, d1);
      sub(u, p, d2);
      pfami_cross(e, d1, c1);
      pfami_cross(e, d2, c2);
      sub(p, r, d1);
      sub(q, r, d2);
      pfami_cross(f, d1, c3);
      pfami_cross(f, d2, c4);
      if (dot3(c1, n) * dot3(c2, n) < -eps2 && dot3(c3, n) * dot3(c4, n) < -eps2)
        return 1;
    }
  return 0;
}

int pfami_triangles_meet(const double *const s[3], const int32_t is[3], const double *const t[3],
                         const int32_t it[3])
{
  double ns[3], nt[3], eps = 0.0;
  int32_t shared = -1;
  int k, l, nshared = 0;
  for (k = 0; k < 3; ++k)
    for (l = 0; l < 3; ++l)
      if (is[k] == it[l]) {
        ++nshared;
        shared = is[k];
      }
  if (nshared >= 2)
    return 0; /* neighbours across an edge */
  /* contact: within EPS of the larger triangle's longest edge */
  for (k = 0; k < 3; ++k) {
    double e[3];
    sub(s[(k + 1) % 3], s[k], e);
    eps = maxd(eps, dot3(e, e));
    sub(t[(k + 1) % 3], t[k], e);
    eps = maxd(eps, dot3(e, e));
  }
  eps = EPS * sqrt(eps);
  unit_normal(s[0], s[1], s[2], ns);
  unit_normal(t[0], t[1], t[2], nt);
  if (coplanar(t[0], t[1], t[2], s[0], ns, eps) && coplanar(s[0], s[1], s[2], t[0], nt, eps))
    return coplanar_overlap(s, is, t, it, ns, eps);
  for (k = 0; k < 3; ++k) {
    const int k1 = (k + 1) % 3;
    /* with a shared vertex, only the edges away from it can cross */
    if ((nshared == 0 || (is[k] != shared && is[k1] != shared)) &&
        segment_crosses(s[k], s[k1], t[0], t[1], t[2], nt, eps))
      return 1;
    if ((nshared == 0 || (it[k] != shared && it[k1] != shared)) &&
        segment_crosses(t[k], t[k1], s[0], s[1], s[2], ns, eps))
      return 1;
  }
  return 0;
}

static int boxes_meet(const double *alo, const double *ahi, const double *blo, const double *bhi)
{
  int j;
  for (j = 0; j < 3; ++j)
    if (alo[j] > bhi[j] + EPS || blo[j] > ahi[j] + EPS)
      return 0;
  return 1;
}

/* The pair of triangles of leaves a and b (a <= b) to test: each pair of
 * distinct triangles from different faces once. Records in *best the
 * crossing pair of smallest faces, so that the message does not depend on
 * the order of the search. */
typedef struct crossing {
  size_t fa, fb; /* faces, fa < fb; fa = (size_t)-1: none */
} crossing;

static void leaf_pairs(const bvh *h, const node *A, const node *B, int same, crossing *best)
{
  size_t i, j;
  int k;
  for (i = A->a; i < A->b; ++i)
    for (j = same ? i + 1 : B->a; j < B->b; ++j) {
      const size_t s = h->order[i], u = h->order[j];
      const size_t fs = h->t[s].face, fu = h->t[u].face;
      const size_t lo = fs < fu ? fs : fu, hi = fs < fu ? fu : fs;
      const double *ps[3], *pu[3];
      if (fs == fu || !boxes_meet(h->box[s][0], h->box[s][1], h->box[u][0], h->box[u][1]))
        continue;
      if (best->fa != (size_t)-1 && (lo > best->fa || (lo == best->fa && hi >= best->fb)))
        continue; /* cannot improve on the crossing found */
      for (k = 0; k < 3; ++k) {
        ps[k] = vtx(h, s, k);
        pu[k] = vtx(h, u, k);
      }
      if (pfami_triangles_meet(ps, h->t[s].v, pu, h->t[u].v)) {
        best->fa = lo;
        best->fb = hi;
      }
    }
}

/* Every pair of leaves whose boxes meet, by a traversal of the tree
 * against itself: each pair of nodes is visited once (O(N) pairs for a
 * mesh whose faces are apart, against O(N log N) for one query per
 * triangle). The stack grows as needed; 0 out of memory. */
static int find_crossing(const bvh *h, crossing *best)
{
  size_t(*st)[2], cap = 16, top = 0;
  st = malloc(cap * sizeof *st);
  if (st == NULL)
    return 0;
  best->fa = best->fb = (size_t)-1;
  st[top][0] = st[top][1] = 0;
  ++top;
  while (top > 0) {
    const size_t a = st[top - 1][0], b = st[top - 1][1];
    const node *A = &h->nodes[a], *B = &h->nodes[b];
    --top;
    if (!boxes_meet(A->lo, A->hi, B->lo, B->hi))
      continue;
    if (A->leaf && B->leaf) {
      leaf_pairs(h, A, B, a == b, best);
      continue;
    }
    if (top + 3 > cap) {
      size_t(*q)[2] = realloc(st, 2 * cap * sizeof *st);
      if (q == NULL) {
        free(st);
        return 0;
      }
      st = q;
      cap *= 2;
    }
    if (a == b) { /* a node against itself: its children, and them against each other */
      st[top][0] = st[top][1] = A->a;
      st[top + 1][0] = st[top + 1][1] = A->b;
      st[top + 2][0] = A->a;
      st[top + 2][1] = A->b;
      top += 3;
    } else if (!A->leaf && (B->leaf || A->b - A->a >= B->b - B->a)) {
      st[top][0] = A->a;
      st[top][1] = b;
      st[top + 1][0] = A->b;
      st[top + 1][1] = b;
      top += 2;
    } else {
      st[top][0] = a;
      st[top][1] = B->a;
      st[top + 1][0] = a;
      st[top + 1][1] = B->b;
      top += 2;
    }
  }
  free(st);
  return 1;
}

/* The solid angle of triangle (a, b, c) seen from x (Van Oosterom and
 * Strackee, IEEE Trans. Biomed. Eng. 30, 1983). */
static double solid_angle(const double *a, const double *b, const double *c, const double x[3])
{
  double r1[3], r2[3], r3[3], cr[3], l1, l2, l3, num, den;
  sub(a, x, r1);
  sub(b, x, r2);
  sub(c, x, r3);
  l1 = sqrt(dot3(r1, r1));
  l2 = sqrt(dot3(r2, r2));
  l3 = sqrt(dot3(r3, r3));
  pfami_cross(r2, r3, cr);
  num = dot3(r1, cr);
  den = l1 * l2 * l3 + dot3(r1, r2) * l3 + dot3(r1, r3) * l2 + dot3(r2, r3) * l1;
  return 2.0 * atan2(num, den);
}

/* No component inside another. */
static pfam_status check_nesting(const bvh *h, size_t nt, const pfami_components *cs,
                                 pfam_diag *diag)
{
  const size_t base = (size_t)pfami_base(diag);
  double(*lo)[3] = malloc(cs->n * sizeof *lo), (*hi)[3] = malloc(cs->n * sizeof *hi);
  double *w = calloc(cs->n, sizeof *w);
  pfam_status st = PFAM_OK;
  size_t a, i;
  int j;
  if (lo == NULL || hi == NULL || w == NULL) {
    st = pfam_diag_fail(diag, PFAM_ENOMEM, "", "out of memory for %zu components", cs->n);
    goto out;
  }
  for (a = 0; a < cs->n; ++a)
    for (j = 0; j < 3; ++j) {
      lo[a][j] = HUGE_VAL;
      hi[a][j] = -HUGE_VAL;
    }
  for (i = 0; i < nt; ++i) {
    const size_t c = cs->comp[h->t[i].face];
    int k;
    for (k = 0; k < 3; ++k)
      for (j = 0; j < 3; ++j) {
        lo[c][j] = mind(lo[c][j], vtx(h, i, k)[j]);
        hi[c][j] = maxd(hi[c][j], vtx(h, i, k)[j]);
      }
  }
  for (a = 0; a < cs->n && st == PFAM_OK; ++a) {
    /* a point of component a: the centroid of its first face's first
     * triangle */
    const int32_t *f = h->m->f[cs->first[a]];
    double x[3];
    size_t b;
    for (j = 0; j < 3; ++j)
      x[j] = (h->m->v[f[0]][j] + h->m->v[f[1]][j] + h->m->v[f[2]][j]) / 3.0;
    memset(w, 0, cs->n * sizeof *w);
    for (i = 0; i < nt; ++i) {
      const size_t c = cs->comp[h->t[i].face];
      if (c == a || !boxes_meet(x, x, lo[c], hi[c]))
        continue;
      w[c] += solid_angle(vtx(h, i, 0), vtx(h, i, 1), vtx(h, i, 2), x);
    }
    for (b = 0; b < cs->n; ++b)
      if (w[b] > 2.0 * PFAMI_PI) /* a winding number above 1/2 */
        st = pfam_diag_fail(diag, PFAM_EMESH, "mesh",
                            "component %zu (from face %zu) lies inside component %zu (from face "
                            "%zu): nested surfaces do not bound a body",
                            a + base, cs->first[a] + base, b + base, cs->first[b] + base);
  }
out:
  free(lo);
  free(hi);
  free(w);
  return st;
}

pfam_status pfami_check_crossings(const pfam_mesh *mn, const pfami_components *cs, pfam_diag *diag)
{
  const size_t base = (size_t)pfami_base(diag);
  bvh h;
  tri *t = NULL;
  size_t nt = 0, i;
  pfam_status st = PFAM_OK;

  memset(&h, 0, sizeof h);
  for (i = 0; i < mn->nf; ++i)
    nt += pfami_face_size(mn->f[i]) == 3 ? 1 : 2;
  t = malloc(nt * sizeof *t);
  h.order = malloc(nt * sizeof *h.order);
  h.cen = malloc(nt * sizeof *h.cen);
  h.box = malloc(nt * sizeof *h.box);
  h.nodes = malloc(2 * nt * sizeof *h.nodes);
  if (t == NULL || h.order == NULL || h.cen == NULL || h.box == NULL || h.nodes == NULL) {
    st = pfam_diag_fail(diag, PFAM_ENOMEM, "",
                        "out of memory for the crossing test of %zu triangles", nt);
    goto out;
  }
  nt = 0;
  for (i = 0; i < mn->nf; ++i) {
    int32_t parts[2][3];
    const int n = pfami_face_triangles(mn, mn->f[i], parts);
    int k;
    for (k = 0; k < n; ++k, ++nt) {
      memcpy(t[nt].v, parts[k], sizeof t[nt].v);
      t[nt].face = i;
    }
  }
  h.m = mn;
  h.t = t;
  for (i = 0; i < nt; ++i) {
    int j;
    h.order[i] = i;
    for (j = 0; j < 3; ++j) {
      const double a = mn->v[t[i].v[0]][j], b = mn->v[t[i].v[1]][j], c = mn->v[t[i].v[2]][j];
      h.cen[i][j] = (a + b + c) / 3.0;
      h.box[i][0][j] = mind(a, mind(b, c));
      h.box[i][1][j] = maxd(a, maxd(b, c));
    }
  }
  build(&h, nt);
  {
    crossing c;
    if (!find_crossing(&h, &c)) {
      st = pfam_diag_fail(diag, PFAM_ENOMEM, "", "out of memory for the crossing test");
      goto out;
    }
    if (c.fa != (size_t)-1) {
      const size_t fa = c.fa, fb = c.fb;
      if (cs->comp[fa] == cs->comp[fb])
        st = pfam_diag_fail(diag, PFAM_EMESH, "mesh",
                            "faces %zu and %zu cross: the surface intersects itself", fa + base,
                            fb + base);
      else
        st = pfam_diag_fail(diag, PFAM_EMESH, "mesh",
                            "faces %zu and %zu cross: components %zu and %zu overlap (several "
                            "bodies must be apart)",
                            fa + base, fb + base, cs->comp[fa] + base, cs->comp[fb] + base);
      goto out;
    }
  }
  if (cs->n > 1)
    st = check_nesting(&h, nt, cs, diag);
out:
  free(t);
  free(h.order);
  free(h.cen);
  free(h.box);
  free(h.nodes);
  return st;
}
