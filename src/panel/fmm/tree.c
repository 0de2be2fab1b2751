/*
 * tree.c: the k-d tree that clusters the panels of the fast method.
 *
 * A binary tree, built breadth first, so that a node's children come after
 * it and the nodes of one depth are contiguous: the upward pass of the far
 * field runs depth by depth from the bottom, the downward one from the top,
 * each depth in parallel. Each node splits its points at the median along
 * the longest side of their bounding box (a balanced tree whatever the
 * mesh: refined patches get deeper branches of their own).
 */
#include "fmm_internal.h"

/* Reorders p[0..n) so that p[k] has the k-th smallest coordinate ax, those
 * before it no larger and those after no smaller (Hoare's selection with
 * the middle element as pivot; ties are broken by point index, so that the
 * tree does not depend on how qsort or the input order happen to fall). */
static void select_kth(size_t *p, size_t n, size_t k, const double (*x)[3], int ax)
{
  size_t lo = 0, hi = n - 1;
  while (lo < hi) {
    const size_t mid = lo + (hi - lo) / 2;
    const double pv = x[p[mid]][ax];
    const size_t pi = p[mid];
    size_t i = lo, j = hi;
    while (i <= j) {
      while (x[p[i]][ax] < pv || (x[p[i]][ax] == pv && p[i] < pi))
        ++i;
      while (x[p[j]][ax] > pv || (x[p[j]][ax] == pv && p[j] > pi))
        --j;
      if (i <= j) {
        const size_t t = p[i];
        p[i] = p[j];
        p[j] = t;
        ++i;
        if (j == 0)
          break;
        --j;
      }
    }
    if (k <= j)
      hi = j;
    else if (k >= i)
      lo = i;
    else
      break;
  }
}

/* bounding-box centre, radius and largest diameter of a node's points */
static void measure(pfami_node *nd, const size_t *perm, const double (*x)[3], const double *diam,
                    int *axis)
{
  double lo[3], hi[3], r2 = 0.0, side = -1.0;
  size_t i;
  int j;
  for (j = 0; j < 3; ++j)
    lo[j] = hi[j] = x[perm[nd->lo]][j];
  nd->diam = 0.0;
  for (i = nd->lo; i < nd->hi; ++i) {
    for (j = 0; j < 3; ++j) {
      lo[j] = fmin(lo[j], x[perm[i]][j]);
      hi[j] = fmax(hi[j], x[perm[i]][j]);
    }
    if (diam != NULL)
      nd->diam = fmax(nd->diam, diam[perm[i]]);
  }
  for (j = 0; j < 3; ++j) {
    nd->c[j] = 0.5 * (lo[j] + hi[j]);
    if (hi[j] - lo[j] > side) {
      side = hi[j] - lo[j];
      *axis = j;
    }
  }
  for (i = nd->lo; i < nd->hi; ++i) {
    const double *q = x[perm[i]];
    const double d[3] = {q[0] - nd->c[0], q[1] - nd->c[1], q[2] - nd->c[2]};
    r2 = fmax(r2, d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  }
  nd->r = sqrt(r2);
}

pfam_status pfami_tree_build(pfami_arena *ar, const double (*x)[3], const double *diam, size_t n,
                             size_t leaf, pfami_tree *out)
{
  pfami_tree t;
  const size_t half = leaf + 1 < 4 ? 1 : (leaf + 1) / 2;
  /* every leaf but a lone root holds at least `half` points */
  const size_t cap = 2 * (n / half + 1);
  size_t i, at;
  int c;
  memset(&t, 0, sizeof t);
  t.n = n;
  t.cap = cap;
  t.perm = pfami_take(ar, n, sizeof *t.perm);
  t.pos = pfami_take(ar, n, sizeof *t.pos);
  t.node = pfami_take(ar, cap, sizeof *t.node);
  if (t.perm == NULL || t.pos == NULL || t.node == NULL) {
    pfami_tree_free(ar, &t);
    return PFAM_ENOMEM;
  }
  for (i = 0; i < n; ++i)
    t.perm[i] = i;
  t.node[0].lo = 0;
  t.node[0].hi = n;
  t.node[0].parent = -1;
  t.nn = 1;
  for (at = 0; at < t.nn; ++at) {
    pfami_node *nd = &t.node[at];
    const size_t cnt = nd->hi - nd->lo;
    int axis = 0, ch2;
    measure(nd, t.perm, x, diam, &axis);
    nd->child[0] = nd->child[1] = -1;
    if (nd->depth > t.depth)
      t.depth = nd->depth;
    if (cnt <= leaf)
      continue;
    select_kth(t.perm + nd->lo, cnt, cnt / 2, x, axis);
    for (ch2 = 0; ch2 < 2; ++ch2) {
      pfami_node *ch = &t.node[t.nn];
      ch->lo = ch2 == 0 ? nd->lo : nd->lo + cnt / 2;
      ch->hi = ch2 == 0 ? nd->lo + cnt / 2 : nd->hi;
      ch->parent = (long)at;
      ch->depth = nd->depth + 1;
      nd->child[ch2] = (long)t.nn++;
    }
  }
  for (i = 0; i < n; ++i)
    t.pos[t.perm[i]] = i;
  /* breadth first: the nodes of each depth are contiguous */
  for (i = 0; i < t.nn; ++i)
    ++t.at[t.node[i].depth + 1];
  for (c = 0; c <= t.depth; ++c)
    t.at[c + 1] += t.at[c];
  *out = t;
  return PFAM_OK;
}

void pfami_tree_free(pfami_arena *ar, pfami_tree *t)
{
  pfami_give(ar, t->perm, t->n, sizeof *t->perm);
  pfami_give(ar, t->pos, t->n, sizeof *t->pos);
  pfami_give(ar, t->node, t->cap, sizeof *t->node);
  memset(t, 0, sizeof *t);
}
