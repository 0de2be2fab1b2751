/*
 * polygon.c: a face of more than three vertices, as a mesh file may give
 * it, made into the faces the panels need.
 *
 * A convex quadrilateral stays one face. Any other polygon is split into
 * triangles by ear clipping in its own plane (the plane of its Newell
 * normal): repeatedly cut off a convex corner whose triangle holds no other
 * vertex. Unlike a fan from the first vertex this works for non-convex
 * polygons, makes no triangle of zero area from collinear vertices, and
 * gives the same surface whichever vertex the face is written from
 * (Eberly, "Triangulation by ear clipping", 2002, describes the method).
 */
#include <stdlib.h>

#include "mesh_internal.h"

/* A corner whose turn is below this, against the product of its two edge
 * lengths, is straight. */
#define STRAIGHT 1e-12

typedef struct poly {
  double (*p)[2];      /* the vertices in the polygon's plane */
  size_t *prev, *next; /* the remaining vertices, as a ring */
  signed char *turn;   /* +1 convex, -1 reflex, 0 straight */
  size_t reflex;       /* how many are reflex */
} poly;

/* two points of the plane at the same place, by value */
static int same2(const double a[2], const double b[2])
{
  return a[0] == b[0] && a[1] == b[1];
}

static double cross2(const double a[2], const double b[2], const double c[2])
{
  return (b[0] - a[0]) * (c[1] - b[1]) - (b[1] - a[1]) * (c[0] - b[0]);
}

static int turn_at(const poly *g, size_t i)
{
  const double *a = g->p[g->prev[i]], *b = g->p[i], *c = g->p[g->next[i]];
  const double l1 = hypot(b[0] - a[0], b[1] - a[1]), l2 = hypot(c[0] - b[0], c[1] - b[1]);
  const double t = cross2(a, b, c);
  return t > STRAIGHT * l1 * l2 ? 1 : t < -STRAIGHT * l1 * l2 ? -1 : 0;
}

static void set_turn(poly *g, size_t i)
{
  const int t = turn_at(g, i);
  g->reflex -= g->turn[i] < 0;
  g->turn[i] = (signed char)t;
  g->reflex += t < 0;
}

/* x in the closed triangle (a, b, c), counter-clockwise */
static int in_triangle(const double a[2], const double b[2], const double c[2], const double x[2])
{
  return cross2(a, b, x) >= 0.0 && cross2(b, c, x) >= 0.0 && cross2(c, a, x) >= 0.0;
}

/* i is an ear: a convex corner whose triangle holds no vertex that is not
 * convex (only those can be inside it), other than its own corners */
static int is_ear(const poly *g, size_t i)
{
  const size_t a = g->prev[i], c = g->next[i];
  size_t j;
  if (g->turn[i] <= 0)
    return 0;
  if (g->reflex == 0)
    return 1;
  for (j = g->next[c]; j != a; j = g->next[j]) {
    const double *x = g->p[j];
    if (g->turn[j] > 0 || same2(x, g->p[a]) || same2(x, g->p[i]) || same2(x, g->p[c]))
      continue;
    if (in_triangle(g->p[a], g->p[i], g->p[c], x))
      return 0;
  }
  return 1;
}

pfam_status pfami_polygon_split(const double (*v)[3], const int32_t *ix, size_t k,
                                int32_t (*out)[4], size_t *nout, const char **reason)
{
  double n[3] = {0, 0, 0}, u[3], w[3], len;
  poly g;
  size_t i, left = k, cur, misses = 0, nf = 0;
  pfam_status st = PFAM_OK;
  int j;

  /* the plane: Newell's normal, from the first vertex */
  for (i = 1; i + 1 < k; ++i) {
    const double *o = v[ix[0]], *a = v[ix[i]], *b = v[ix[i + 1]];
    const double e1[3] = {a[0] - o[0], a[1] - o[1], a[2] - o[2]};
    const double e2[3] = {b[0] - o[0], b[1] - o[1], b[2] - o[2]};
    double cr[3];
    pfami_cross(e1, e2, cr);
    for (j = 0; j < 3; ++j)
      n[j] += cr[j];
  }
  len = sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  if (!(len > 0.0)) {
    *reason = "it has no area";
    return PFAM_EMESH;
  }
  for (j = 0; j < 3; ++j)
    n[j] /= len;
  /* u, w: axes of the plane, with u x w = n */
  {
    const double seed[3] = {fabs(n[0]) < 0.6 ? 1.0 : 0.0, fabs(n[0]) < 0.6 ? 0.0 : 1.0, 0.0};
    double lu;
    pfami_cross(seed, n, u);
    lu = sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
    for (j = 0; j < 3; ++j)
      u[j] /= lu;
    pfami_cross(n, u, w);
  }

  g.p = malloc(k * sizeof *g.p);
  g.prev = malloc(k * sizeof *g.prev);
  g.next = malloc(k * sizeof *g.next);
  g.turn = malloc(k);
  if (g.p == NULL || g.prev == NULL || g.next == NULL || g.turn == NULL) {
    st = PFAM_ENOMEM;
    goto out;
  }
  for (i = 0; i < k; ++i) {
    const double *q = v[ix[i]], *o = v[ix[0]];
    const double d[3] = {q[0] - o[0], q[1] - o[1], q[2] - o[2]};
    g.p[i][0] = d[0] * u[0] + d[1] * u[1] + d[2] * u[2];
    g.p[i][1] = d[0] * w[0] + d[1] * w[1] + d[2] * w[2];
    g.prev[i] = (i + k - 1) % k;
    g.next[i] = (i + 1) % k;
    g.turn[i] = 0;
  }
  g.reflex = 0;
  {
    /* a simple polygon turns once around: a star (a pentagram) turns more,
     * with every corner convex */
    double total = 0.0;
    for (i = 0; i < k; ++i) {
      const double *a = g.p[g.prev[i]], *b = g.p[i], *c = g.p[g.next[i]];
      total +=
          atan2(cross2(a, b, c), (b[0] - a[0]) * (c[0] - b[0]) + (b[1] - a[1]) * (c[1] - b[1]));
      set_turn(&g, i);
    }
    if (!(fabs(total - 2.0 * PFAMI_PI) < 1e-6)) {
      *reason = "it is not a simple polygon (it winds around more than once, or its edges cross)";
      st = PFAM_EMESH;
      goto out;
    }
  }

  if (k == 4 && g.reflex == 0) { /* a convex quadrilateral: one panel */
    memcpy(out[0], ix, 4 * sizeof *ix);
    *nout = 1;
    goto out;
  }
  if (g.reflex > 0 && k > PFAMI_MAX_NONCONVEX) {
    *reason = "it is not convex, and has more vertices than can be split (10000)";
    st = PFAM_EMESH;
    goto out;
  }
  cur = 0;
  while (left > 3) {
    if (is_ear(&g, cur)) {
      const size_t a = g.prev[cur], c = g.next[cur];
      out[nf][0] = ix[a];
      out[nf][1] = ix[cur];
      out[nf][2] = ix[c];
      out[nf][3] = -1;
      ++nf;
      g.next[a] = c;
      g.prev[c] = a;
      g.reflex -= g.turn[cur] < 0;
      --left;
      set_turn(&g, a);
      set_turn(&g, c);
      cur = a;
      misses = 0;
    } else if (++misses > left) {
      *reason = "it is not a simple polygon (its edges cross, or it folds onto itself)";
      st = PFAM_EMESH;
      goto out;
    } else {
      cur = g.next[cur];
    }
  }
  /* the last three: each corner of a triangle turns as the triangle does,
   * so one corner tells whether it has area and the polygon's orientation
   * (a polygon whose edges cross can leave one wound backwards) */
  if (g.turn[cur] <= 0) {
    *reason = "it is not a simple polygon (its edges cross)";
    st = PFAM_EMESH;
    goto out;
  }
  out[nf][0] = ix[g.prev[cur]];
  out[nf][1] = ix[cur];
  out[nf][2] = ix[g.next[cur]];
  out[nf][3] = -1;
  *nout = nf + 1;
out:
  free(g.p);
  free(g.prev);
  free(g.next);
  free(g.turn);
  return st;
}
