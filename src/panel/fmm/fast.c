/*
 * fast.c: the fast method, the panel systems of assembly.c solved without
 * forming their matrices, in memory and time that grow as N.
 *
 * The operator is the dense one, entry for entry, but for the far field:
 *   - the panels are clustered by a k-d tree (tree.c), and every pair of
 *     clusters is visited once by a dual traversal (W. Dehnen, "A
 *     hierarchical O(N) force calculation algorithm", J. Comput. Phys. 179,
 *     2002). A pair is far when (r1 + r2) < theta d, for radii r1, r2 and
 *     distance d between centres, and when every panel of the source
 *     cluster is beyond the exact zone of every target (d - r1 - r2 more
 *     than exact_diameters times its largest panel diameter). Far pairs
 *     interact through Cartesian multipole and local expansions of order p
 *     (expansion.c) of the very point sources and dipoles that the dense
 *     method uses beyond the exact zone, so that the only difference from
 *     dense is the truncation of the expansions.
 *   - the pairs of leaves that are not far (the near field) are computed
 *     once, with the dense method's integrals, and kept as dense blocks of
 *     doublet integrals: a target leaf's sources are whole source leaves,
 *     contiguous in tree order, so the blocks need no indices. They are
 *     kept in single precision, which halves the memory that dominates the
 *     method's: a relative change of 6e-8 in each entry, which moves the
 *     matrix by about as much, far below the far field's tolerance and the
 *     method's own error; the source integrals, the right-hand sides and
 *     every sum stay in double precision.
 *   - GMRES runs matrix-free over this operator, right-preconditioned by
 *     the exact inverse of the diagonal blocks of the source leaves (block
 *     Jacobi: the strongest couplings, between neighbouring panels).
 * With the plane y = 0 the targets are the collocation points and their
 * mirror images, and the field at a mirror image is that of the mirror
 * panels at the point (pfami_half_of): the symmetric system adds the two,
 * the antisymmetric one subtracts.
 *
 * Every parallel step writes only what belongs to its own node or leaf, in
 * a fixed order: the result does not depend on the number of threads.
 */
#include "fmm_internal.h"

#define INV_4PI (1.0 / PFAMI_FOUR_PI)
#define LANES ((size_t)PFAMI_LANES)

typedef struct pairs {
  size_t (*p)[2];
  size_t n, cap;
} pairs;

typedef struct fast {
  const pfami_panel *P;
  size_t n, nt; /* panels, targets (n, or 2n with the mirror images) */
  int half, threads;
  double far2, theta;
  pfami_expansion e;
  pfami_tree s, t;      /* sources; targets (with half only) */
  const pfami_tree *tt; /* the target tree: &t, or &s */
  double (*xt)[3];      /* target points */
  double (*xc)[3];      /* panel centroids */
  double *dm;           /* panel diameters */
  size_t *m2l_at, *m2l; /* far pairs by target node: m2l[m2l_at[t] .. m2l_at[t+1]) */
  size_t *p2p_at, *p2p; /* near pairs by target leaf */
  size_t nm2l, np2p;
  size_t *blk, *cols;  /* per target node: offset of its near block, its columns */
  float *D;            /* the near blocks, in single precision (below), */
  double *Dw;          /* or in double for a thin body: one of the two */
  int wide;            /* 1: Dw */
  unsigned char *thin; /* per target leaf: a thin body seen there */
  size_t nD;
  size_t *leaves_s, *leaves_t; /* the leaves of each tree */
  size_t nls, nlt;
  double *M, *L;        /* node coefficients, nc LANES each */
  double *xs;           /* strengths in source order, LANES each */
  double *F;            /* fields at the targets, in target order, LANES each */
  double *G;            /* the near-field sources at the targets (right-hand sides) */
  double *bs;           /* boundary data in source order, LANES each */
  double *pre;          /* preconditioner blocks, LU-factored, nsys per source leaf */
  size_t *pre_at;       /* offset of each source leaf's blocks */
  size_t *piv;          /* their pivots */
  int dipoles;          /* the strengths of this pass: 1 dipoles, 0 sources */
  int split_s, split_t; /* the depths below which whole subtrees go to threads */
} fast;

/* ---- interaction lists ---------------------------------------------------- */

static int push(pfami_arena *ar, pairs *q, size_t a, size_t b)
{
  if (q->n == q->cap) {
    const size_t cap = q->cap == 0 ? 1024 : 2 * q->cap;
    size_t(*np)[2] = pfami_take(ar, cap, sizeof *np);
    if (np == NULL)
      return -1;
    if (q->n > 0)
      memcpy(np, q->p, q->n * sizeof *np);
    pfami_give(ar, q->p, q->cap, sizeof *q->p);
    q->p = np;
    q->cap = cap;
  }
  q->p[q->n][0] = a;
  q->p[q->n][1] = b;
  ++q->n;
  return 0;
}

static double dist(const double a[3], const double b[3])
{
  const double d[3] = {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
  return sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
}

/* The dual traversal: far pairs into fp, near leaf pairs into np. */
static int traverse(pfami_arena *ar, const fast *f, pairs *fp, pairs *np)
{
  pairs stack = {NULL, 0, 0};
  int bad = push(ar, &stack, 0, 0);
  const double ex = sqrt(f->far2);
  while (bad == 0 && stack.n > 0) {
    const size_t a = stack.p[stack.n - 1][0], b = stack.p[stack.n - 1][1];
    const pfami_node *T = &f->tt->node[a], *S = &f->s.node[b];
    const double d = dist(T->c, S->c);
    --stack.n;
    if (T->r + S->r < f->theta * d && d - T->r - S->r > ex * S->diam) {
      bad = push(ar, fp, a, b);
    } else if (T->child[0] < 0 && S->child[0] < 0) {
      bad = push(ar, np, a, b);
    } else if (S->child[0] < 0 || (T->child[0] >= 0 && T->r >= S->r)) {
      bad = push(ar, &stack, (size_t)T->child[1], b) | push(ar, &stack, (size_t)T->child[0], b);
    } else {
      bad = push(ar, &stack, a, (size_t)S->child[1]) | push(ar, &stack, a, (size_t)S->child[0]);
    }
  }
  pfami_give(ar, stack.p, stack.cap, sizeof *stack.p);
  return bad;
}

/* The pairs grouped by target node, in the order found: at[nn + 1], list. */
static int group(pfami_arena *ar, const pairs *q, size_t nn, size_t **at, size_t **list)
{
  size_t i, *fill;
  *at = pfami_take(ar, nn + 1, sizeof **at);
  *list = pfami_take(ar, q->n > 0 ? q->n : 1, sizeof **list);
  fill = pfami_take(ar, nn + 1, sizeof *fill);
  if (*at == NULL || *list == NULL || fill == NULL) {
    pfami_give(ar, fill, nn + 1, sizeof *fill);
    return -1;
  }
  for (i = 0; i < q->n; ++i)
    ++(*at)[q->p[i][0] + 1];
  for (i = 0; i < nn; ++i)
    (*at)[i + 1] += (*at)[i];
  memcpy(fill, *at, (nn + 1) * sizeof *fill);
  for (i = 0; i < q->n; ++i)
    (*list)[fill[q->p[i][0]]++] = q->p[i][1];
  pfami_give(ar, fill, nn + 1, sizeof *fill);
  return 0;
}

/* ---- the near field ------------------------------------------------------- */

/* One target leaf's block of doublet integrals, and the source integrals'
 * part of the right-hand sides at its targets. */
static void near_setup(void *ctx, size_t k)
{
  fast *f = ctx;
  const size_t tn = f->leaves_t[k];
  const pfami_node *T = &f->tt->node[tn];
  const size_t nc = f->cols[tn];
  size_t a;
  for (a = T->lo; a < T->hi; ++a) {
    const size_t it = f->tt->perm[a], r0 = f->blk[tn] + (a - T->lo) * nc;
    double g[LANES] = {0, 0, 0, 0, 0, 0};
    size_t q, c = 0;
    size_t v;
    for (q = f->p2p_at[tn]; q < f->p2p_at[tn + 1]; ++q) {
      const pfami_node *S = &f->s.node[f->p2p[q]];
      size_t sp;
      for (sp = S->lo; sp < S->hi; ++sp) {
        const size_t j = f->s.perm[sp];
        double Sv, Dv;
        pfami_influence(&f->P[j], f->xt[it], f->far2, &Sv, &Dv);
        if (!f->half && it == j)
          Dv = 0.0; /* a flat panel does not see itself */
        if (f->wide)
          f->Dw[r0 + c++] = Dv;
        else
          f->D[r0 + c++] = (float)Dv;
        for (v = 0; v < LANES; ++v)
          g[v] += Sv * f->bs[sp * LANES + v];
      }
    }
    memcpy(f->G + a * LANES, g, sizeof g);
  }
}

/* acc += the row's blocks times the strengths, for either precision */
#define NEAR_ROW(row)                                                                              \
  for (q = f->p2p_at[tn]; q < f->p2p_at[tn + 1]; ++q) {                                            \
    const pfami_node *S = &f->s.node[f->p2p[q]];                                                   \
    const double *x = f->xs + S->lo * LANES;                                                       \
    const size_t m = S->hi - S->lo;                                                                \
    size_t b;                                                                                      \
    for (b = 0; b < m; ++b) {                                                                      \
      const double d = (double)(row)[c + b];                                                       \
      for (v = 0; v < LANES; ++v)                                                                  \
        acc[v] += d * x[b * LANES + v];                                                            \
    }                                                                                              \
    c += m;                                                                                        \
  }

/* F = (near blocks) x at the targets of target leaf tn */
static void near_rows(fast *f, size_t tn)
{
  const pfami_node *T = &f->tt->node[tn];
  const size_t nc = f->cols[tn];
  size_t a;
  for (a = T->lo; a < T->hi; ++a) {
    const size_t r0 = f->blk[tn] + (a - T->lo) * nc;
    double acc[LANES] = {0, 0, 0, 0, 0, 0};
    size_t q, c = 0;
    size_t v;
    if (f->wide) {
      NEAR_ROW(f->Dw + r0)
    } else {
      NEAR_ROW(f->D + r0)
    }
    memcpy(f->F + a * LANES, acc, sizeof acc);
  }
}

/*
 * A thin body: a target within a quarter of a panel's diameter of a panel
 * that faces it (normals more than 120 degrees apart), as across a plate
 * much thinner than its panels (not at a canopy's rounded edges, whose
 * facing panels are about their own size apart). There the system's conditioning grows as the span
 * over the thickness, and single-precision blocks would leave an error of 6e-8 times that (1.5e-4
 * for a plate 2e4 times wider than thick): such a body's blocks are kept in double. One flag per
 * target leaf.
 */
static void thin_leaf(void *ctx, size_t k)
{
  fast *f = ctx;
  const size_t tn = f->leaves_t[k];
  const pfami_node *T = &f->tt->node[tn];
  size_t a, q;
  for (a = T->lo; a < T->hi && !f->thin[k]; ++a) {
    const size_t it = f->tt->perm[a], i = it < f->n ? it : it - f->n;
    const double *x = f->xt[it], *ni = f->P[i].n;
    const double nt[3] = {ni[0], it < f->n ? ni[1] : -ni[1], ni[2]};
    for (q = f->p2p_at[tn]; q < f->p2p_at[tn + 1]; ++q) {
      const pfami_node *S = &f->s.node[f->p2p[q]];
      size_t sp;
      for (sp = S->lo; sp < S->hi; ++sp) {
        const pfami_panel *p = &f->P[f->s.perm[sp]];
        const double d[3] = {x[0] - p->c[0], x[1] - p->c[1], x[2] - p->c[2]};
        if (nt[0] * p->n[0] + nt[1] * p->n[1] + nt[2] * p->n[2] < -0.5 &&
            d[0] * d[0] + d[1] * d[1] + d[2] * d[2] < 0.0625 * p->diam * p->diam)
          f->thin[k] = 1;
      }
    }
  }
}

/* ---- the far field -------------------------------------------------------- */

/*
 * Each pass runs the top of a tree on the calling thread and hands whole
 * subtrees, those below the first depth with enough nodes for the threads,
 * to the parallel loop: two synchronisations per product instead of one per
 * depth, which on a busy machine costs a time slice each.
 */

/* The moments of source node sn: from its panels at a leaf, else from its
 * children's */
static void up_one(fast *f, size_t sn)
{
  const pfami_node *S = &f->s.node[sn];
  const size_t w = (size_t)f->e.nc * LANES;
  double *M = f->M + sn * w;
  memset(M, 0, w * sizeof *M);
  if (S->child[0] < 0) {
    size_t sp;
    for (sp = S->lo; sp < S->hi; ++sp) {
      const pfami_panel *p = &f->P[f->s.perm[sp]];
      const double h[3] = {p->c[0] - S->c[0], p->c[1] - S->c[1], p->c[2] - S->c[2]};
      pfami_p2m(&f->e, h, p->area, f->dipoles ? p->n : NULL, f->xs + sp * LANES, M);
    }
  } else {
    int c;
    for (c = 0; c < 2; ++c) {
      const pfami_node *C = &f->s.node[S->child[c]];
      const double d[3] = {C->c[0] - S->c[0], C->c[1] - S->c[1], C->c[2] - S->c[2]};
      pfami_shift(&f->e, d, 1, f->M + (size_t)S->child[c] * w, M);
    }
  }
}

/* the subtree of sn, children before parents: a node is popped once to
 * push its children and once, after them, to be done (the stack holds at
 * most two entries a depth) */
static void up_subtree(fast *f, size_t sn)
{
  size_t stack[2 * PFAMI_MAX_DEPTH + 4];
  int top = 0;
  stack[top++] = 2 * sn;
  while (top > 0) {
    const size_t e = stack[--top], k = e / 2;
    const pfami_node *S = &f->s.node[k];
    if ((e & 1) != 0 || S->child[0] < 0) {
      up_one(f, k);
      continue;
    }
    stack[top++] = e | 1;
    stack[top++] = 2 * (size_t)S->child[1];
    stack[top++] = 2 * (size_t)S->child[0];
  }
}

static void up_task(void *ctx, size_t i)
{
  fast *f = ctx;
  up_subtree(f, f->s.at[f->split_s] + i);
}

/* L of target node tn: its parent's, moved, and its far pairs; at a leaf,
 * the field at its targets (with the near field first, for a product) */
static void down_one(fast *f, size_t tn)
{
  const pfami_node *T = &f->tt->node[tn];
  const size_t w = (size_t)f->e.nc * LANES;
  double *L = f->L + tn * w;
  size_t q, a;
  memset(L, 0, w * sizeof *L);
  if (T->parent >= 0) {
    const pfami_node *U = &f->tt->node[T->parent];
    const double d[3] = {T->c[0] - U->c[0], T->c[1] - U->c[1], T->c[2] - U->c[2]};
    pfami_shift(&f->e, d, 0, f->L + (size_t)T->parent * w, L);
  }
  for (q = f->m2l_at[tn]; q < f->m2l_at[tn + 1]; ++q) {
    const size_t sn = f->m2l[q];
    const pfami_node *S = &f->s.node[sn];
    const double R[3] = {T->c[0] - S->c[0], T->c[1] - S->c[1], T->c[2] - S->c[2]};
    pfami_m2l(&f->e, R, f->M + sn * w, L);
  }
  if (T->child[0] >= 0)
    return;
  if (f->dipoles)
    near_rows(f, tn);
  for (a = T->lo; a < T->hi; ++a) {
    const double *x = f->xt[f->tt->perm[a]];
    const double h[3] = {x[0] - T->c[0], x[1] - T->c[1], x[2] - T->c[2]};
    pfami_l2p(&f->e, h, L, f->F + a * LANES);
  }
}

/* the subtree of tn, parents before children */
static void down_subtree(fast *f, size_t tn)
{
  size_t stack[PFAMI_MAX_DEPTH + 4];
  int top = 0;
  stack[top++] = tn;
  while (top > 0) {
    const size_t k = stack[--top];
    const pfami_node *T = &f->tt->node[k];
    down_one(f, k);
    if (T->child[0] >= 0) {
      stack[top++] = (size_t)T->child[1];
      stack[top++] = (size_t)T->child[0];
    }
  }
}

static void down_task(void *ctx, size_t i)
{
  fast *f = ctx;
  down_subtree(f, f->tt->at[f->split_t] + i);
}

/* the first depth of tree tr with 4 nodes per thread, or its deepest */
static int split_depth(const pfami_tree *tr, int threads)
{
  int d;
  for (d = 0; d < tr->depth; ++d)
    if (tr->at[d + 1] - tr->at[d] >= 4 * (size_t)threads)
      return d;
  return tr->depth;
}

/* F = the near field (for dipoles; for sources F holds it already) plus the
 * far field of the strengths xs, at the targets */
static void field(fast *f)
{
  size_t i;
  int d;
  pfami_parallel(f->threads, f->s.at[f->split_s + 1] - f->s.at[f->split_s], up_task, f);
  for (d = f->split_s - 1; d >= 0; --d)
    for (i = f->s.at[d]; i < f->s.at[d + 1]; ++i)
      up_one(f, i);
  for (d = 0; d < f->split_t; ++d)
    for (i = f->tt->at[d]; i < f->tt->at[d + 1]; ++i)
      down_one(f, i);
  pfami_parallel(f->threads, f->tt->at[f->split_t + 1] - f->tt->at[f->split_t], down_task, f);
}

/* ---- the operator --------------------------------------------------------- */

static void gather(fast *f, int na, double *const *x)
{
  size_t sp, r;
  for (sp = 0; sp < f->n; ++sp) {
    const size_t j = f->s.perm[sp];
    for (r = 0; r < LANES; ++r)
      f->xs[sp * LANES + r] = r < (size_t)na ? x[r][j] : 0.0;
  }
}

static void op_apply(void *ctx, int na, const int *cols, double *const *x, double *const *y)
{
  fast *f = ctx;
  size_t i;
  int r;
  gather(f, na, x);
  f->dipoles = 1;
  field(f);
  for (r = 0; r < na; ++r) {
    const double sg = cols[r] < 3 ? 1.0 : -1.0;
    for (i = 0; i < f->n; ++i) {
      double phi = f->F[f->tt->pos[i] * LANES + (size_t)r];
      if (f->half)
        phi += sg * f->F[f->tt->pos[f->n + i] * LANES + (size_t)r];
      y[r][i] = 0.5 * x[r][i] - INV_4PI * phi;
    }
  }
}

/* ---- the preconditioner --------------------------------------------------- */

static void pre_setup(void *ctx, size_t k)
{
  fast *f = ctx;
  const pfami_node *S = &f->s.node[f->leaves_s[k]];
  const size_t m = S->hi - S->lo;
  int sys;
  for (sys = 0; sys < 1 + f->half; ++sys) {
    double *a = f->pre + f->pre_at[k] + (size_t)sys * m * m;
    const double sg = sys == 0 ? 1.0 : -1.0;
    size_t r, c;
    for (r = 0; r < m; ++r) {
      const size_t i = f->s.perm[S->lo + r];
      for (c = 0; c < m; ++c) {
        const size_t j = f->s.perm[S->lo + c];
        double Sv, Dv, Dm = 0.0;
        pfami_influence(&f->P[j], f->xt[i], f->far2, &Sv, &Dv);
        if (i == j)
          Dv = 0.0;
        if (f->half)
          pfami_influence(&f->P[j], f->xt[f->n + i], f->far2, &Sv, &Dm);
        a[r * m + c] = (r == c ? 0.5 : 0.0) - INV_4PI * (Dv + sg * Dm);
      }
    }
    pfami_block_lu(a, m, f->piv + S->lo + (size_t)sys * f->n);
  }
}

typedef struct pre_pass {
  fast *f;
  int na;
  const int *cols;
  double *const *x, *const *y;
} pre_pass;

static void pre_leaf(void *ctx, size_t k)
{
  const pre_pass *pp = ctx;
  fast *f = pp->f;
  const pfami_node *S = &f->s.node[f->leaves_s[k]];
  const size_t m = S->hi - S->lo;
  int r;
  for (r = 0; r < pp->na; ++r) {
    const int sys = f->half && pp->cols[r] >= 3;
    const double *a = f->pre + f->pre_at[k] + (size_t)sys * m * m;
    const size_t *piv = f->piv + S->lo + (size_t)sys * f->n;
    double b[PFAMI_FAST_LEAF];
    size_t i;
    for (i = 0; i < m; ++i)
      b[i] = pp->x[r][f->s.perm[S->lo + i]];
    pfami_block_solve(a, m, piv, b);
    for (i = 0; i < m; ++i)
      pp->y[r][f->s.perm[S->lo + i]] = b[i];
  }
}

static void op_precond(void *ctx, int na, const int *cols, double *const *x, double *const *y)
{
  fast *f = ctx;
  pre_pass pp;
  pp.f = f;
  pp.na = na;
  pp.cols = cols;
  pp.x = x;
  pp.y = y;
  pfami_parallel(f->threads, f->nls, pre_leaf, &pp);
}

/* ---- the solve ------------------------------------------------------------ */

/* Everything fast_solve allocates, given back (NULL members are skipped). */
static void fast_free(pfami_arena *ar, fast *f)
{
  const size_t w = (size_t)f->e.nc * LANES;
  pfami_give(ar, f->pre, f->pre_at != NULL ? f->pre_at[f->nls] : 0, sizeof *f->pre);
  pfami_give(ar, f->pre_at, f->nls + 1, sizeof *f->pre_at);
  pfami_give(ar, f->piv, 2 * f->n, sizeof *f->piv);
  pfami_give(ar, f->bs, f->n * LANES, sizeof *f->bs);
  pfami_give(ar, f->G, f->nt * LANES, sizeof *f->G);
  pfami_give(ar, f->F, f->nt * LANES, sizeof *f->F);
  pfami_give(ar, f->xs, f->n * LANES, sizeof *f->xs);
  pfami_give(ar, f->M, f->s.nn * w, sizeof *f->M);
  pfami_give(ar, f->L, f->tt != NULL ? f->tt->nn * w : 0, sizeof *f->L);
  pfami_give(ar, f->D, f->nD, sizeof *f->D);
  pfami_give(ar, f->Dw, f->nD, sizeof *f->Dw);
  pfami_give(ar, f->blk, f->tt != NULL ? f->tt->nn : 0, sizeof *f->blk);
  pfami_give(ar, f->cols, f->tt != NULL ? f->tt->nn : 0, sizeof *f->cols);
  pfami_give(ar, f->leaves_s, f->s.nn, sizeof *f->leaves_s);
  pfami_give(ar, f->leaves_t, f->tt != NULL ? f->tt->nn : 0, sizeof *f->leaves_t);
  pfami_give(ar, f->m2l_at, f->tt != NULL ? f->tt->nn + 1 : 0, sizeof *f->m2l_at);
  pfami_give(ar, f->m2l, f->nm2l > 0 ? f->nm2l : 1, sizeof *f->m2l);
  pfami_give(ar, f->p2p_at, f->tt != NULL ? f->tt->nn + 1 : 0, sizeof *f->p2p_at);
  pfami_give(ar, f->p2p, f->np2p > 0 ? f->np2p : 1, sizeof *f->p2p);
  if (f->half)
    pfami_tree_free(ar, &f->t);
  pfami_tree_free(ar, &f->s);
  pfami_expansion_free(ar, &f->e);
  if (f->half)
    pfami_give(ar, f->xt, f->nt, sizeof *f->xt);
  pfami_give(ar, f->xc, f->n, sizeof *f->xc);
  pfami_give(ar, f->dm, f->n, sizeof *f->dm);
}

static size_t leaves_of(const pfami_tree *tr, size_t *out)
{
  size_t i, k = 0;
  for (i = 0; i < tr->nn; ++i)
    if (tr->node[i].child[0] < 0)
      out[k++] = i;
  return k;
}

/* Trees, interaction lists, near blocks, boundary data. */
static pfam_status setup(pfami_arena *ar, fast *f)
{
  const size_t n = f->n, leaf = PFAMI_FAST_LEAF;
  pairs fp = {NULL, 0, 0}, np = {NULL, 0, 0};
  size_t i, k, total = 0;
  int bad;
  f->xc = pfami_take(ar, n, sizeof *f->xc);
  f->dm = pfami_take(ar, n, sizeof *f->dm);
  if (f->xc == NULL || f->dm == NULL)
    return PFAM_ENOMEM;
  for (i = 0; i < n; ++i) {
    memcpy(f->xc[i], f->P[i].c, sizeof f->xc[i]);
    f->dm[i] = f->P[i].diam;
  }
  f->xt = f->xc;
  if (f->half) {
    if ((f->xt = pfami_take(ar, f->nt, sizeof *f->xt)) == NULL)
      return PFAM_ENOMEM;
    for (i = 0; i < n; ++i) {
      memcpy(f->xt[i], f->xc[i], sizeof f->xt[i]);
      f->xt[n + i][0] = f->xc[i][0];
      f->xt[n + i][1] = -f->xc[i][1];
      f->xt[n + i][2] = f->xc[i][2];
    }
  }
  if (pfami_tree_build(ar, (const double(*)[3])f->xc, f->dm, n, leaf, &f->s) != PFAM_OK)
    return PFAM_ENOMEM;
  f->tt = &f->s;
  if (f->half) {
    if (pfami_tree_build(ar, (const double(*)[3])f->xt, NULL, f->nt, leaf, &f->t) != PFAM_OK)
      return PFAM_ENOMEM;
    f->tt = &f->t;
  }
  bad = traverse(ar, f, &fp, &np);
  if (bad == 0)
    bad = group(ar, &fp, f->tt->nn, &f->m2l_at, &f->m2l);
  f->nm2l = fp.n;
  if (bad == 0)
    bad = group(ar, &np, f->tt->nn, &f->p2p_at, &f->p2p);
  f->np2p = np.n;
  pfami_give(ar, fp.p, fp.cap, sizeof *fp.p);
  pfami_give(ar, np.p, np.cap, sizeof *np.p);
  if (bad != 0)
    return PFAM_ENOMEM;
  f->leaves_s = pfami_take(ar, f->s.nn, sizeof *f->leaves_s);
  f->leaves_t = pfami_take(ar, f->tt->nn, sizeof *f->leaves_t);
  f->blk = pfami_take(ar, f->tt->nn, sizeof *f->blk);
  f->cols = pfami_take(ar, f->tt->nn, sizeof *f->cols);
  if (f->leaves_s == NULL || f->leaves_t == NULL || f->blk == NULL || f->cols == NULL)
    return PFAM_ENOMEM;
  f->nls = leaves_of(&f->s, f->leaves_s);
  f->nlt = leaves_of(f->tt, f->leaves_t);
  f->split_s = split_depth(&f->s, f->threads);
  f->split_t = split_depth(f->tt, f->threads);
  for (k = 0; k < f->nlt; ++k) {
    const size_t tn = f->leaves_t[k];
    const pfami_node *T = &f->tt->node[tn];
    size_t q, c = 0;
    for (q = f->p2p_at[tn]; q < f->p2p_at[tn + 1]; ++q)
      c += f->s.node[f->p2p[q]].hi - f->s.node[f->p2p[q]].lo;
    f->cols[tn] = c;
    f->blk[tn] = total;
    total += (T->hi - T->lo) * c;
  }
  f->nD = total > 0 ? total : 1;
  if ((f->thin = pfami_take(ar, f->nlt, 1)) == NULL)
    return PFAM_ENOMEM;
  pfami_parallel(f->threads, f->nlt, thin_leaf, f);
  for (k = 0; k < f->nlt; ++k)
    f->wide |= f->thin[k];
  pfami_give(ar, f->thin, f->nlt, 1);
  f->thin = NULL;
  if (f->wide)
    f->Dw = pfami_take(ar, f->nD, sizeof *f->Dw);
  else
    f->D = pfami_take(ar, f->nD, sizeof *f->D);
  f->M = pfami_take(ar, f->s.nn * (size_t)f->e.nc * LANES, sizeof *f->M);
  f->L = pfami_take(ar, f->tt->nn * (size_t)f->e.nc * LANES, sizeof *f->L);
  f->xs = pfami_take(ar, n * LANES, sizeof *f->xs);
  f->F = pfami_take(ar, f->nt * LANES, sizeof *f->F);
  f->G = pfami_take(ar, f->nt * LANES, sizeof *f->G);
  f->bs = pfami_take(ar, n * LANES, sizeof *f->bs);
  if ((f->D == NULL && f->Dw == NULL) || f->M == NULL || f->L == NULL || f->xs == NULL ||
      f->F == NULL || f->G == NULL || f->bs == NULL)
    return PFAM_ENOMEM;
  return PFAM_OK;
}

static pfam_status precond_setup(pfami_arena *ar, fast *f)
{
  size_t k, total = 0;
  f->pre_at = pfami_take(ar, f->nls + 1, sizeof *f->pre_at);
  f->piv = pfami_take(ar, 2 * f->n, sizeof *f->piv);
  if (f->pre_at == NULL || f->piv == NULL)
    return PFAM_ENOMEM;
  for (k = 0; k < f->nls; ++k) {
    const pfami_node *S = &f->s.node[f->leaves_s[k]];
    f->pre_at[k] = total;
    total += (size_t)(1 + f->half) * (S->hi - S->lo) * (S->hi - S->lo);
  }
  f->pre_at[f->nls] = total;
  if ((f->pre = pfami_take(ar, total, sizeof *f->pre)) == NULL)
    return PFAM_ENOMEM;
  pfami_parallel(f->threads, f->nls, pre_setup, f);
  return PFAM_OK;
}

/* B = -(1/4pi) (S b) over all panels, and (with half) the mirror images */
static void right_hand_sides(fast *f, double *B)
{
  const int *mo = pfami_motion_of[f->half];
  size_t i, sp, c;
  for (sp = 0; sp < f->n; ++sp) {
    double b[6];
    pfami_motions(&f->P[f->s.perm[sp]], (const double[3]){0.0, 0.0, 0.0}, b);
    for (c = 0; c < LANES; ++c)
      f->bs[sp * LANES + c] = b[mo[c]];
  }
  pfami_parallel(f->threads, f->nlt, near_setup, f);
  memcpy(f->xs, f->bs, f->n * LANES * sizeof *f->xs);
  memcpy(f->F, f->G, f->nt * LANES * sizeof *f->F);
  f->dipoles = 0;
  field(f);
  for (c = 0; c < LANES; ++c) {
    const double sg = c < 3 ? 1.0 : -1.0;
    for (i = 0; i < f->n; ++i) {
      double s = f->F[f->tt->pos[i] * LANES + c];
      if (f->half)
        s += sg * f->F[f->tt->pos[f->n + i] * LANES + c];
      B[c * f->n + i] = -INV_4PI * s;
    }
  }
}

void pfami_fast_params(double tol, int *p, double *theta)
{
  /* The error of the fast matrix against the dense one, relative to its
   * largest entry, measured on an ellipsoid of 8192 panels and the canopy of
   * 7680 (docs/panel.md, "The fast method"), is below each rung's tolerance
   * by a factor of 2 to 10. The angle matters less than the order: the exact
   * zone keeps far pairs well apart already. */
  static const struct {
    double tol, theta;
    int p;
  } ladder[] = {{5e-3, 0.45, 2}, {1e-3, 0.55, 3}, {2e-4, 0.55, 4}, {1e-5, 0.45, 5},
                {3e-6, 0.45, 6}, {1e-6, 0.35, 6}, {3e-7, 0.45, 7}, {1e-7, 0.35, 7}};
  size_t i = 0;
  while (i + 1 < sizeof ladder / sizeof ladder[0] && tol < ladder[i].tol)
    ++i;
  *p = ladder[i].p;
  *theta = ladder[i].theta;
}

pfam_status pfami_fast_solve(pfami_arena *ar, const pfami_panel *P, size_t n, int half,
                             const pfam_panel_options *o, int p, double theta, pfam_mat6 *A,
                             pfam_panel_result *res, pfam_diag *diag)
{
  fast f;
  pfami_problem pb;
  pfami_operator op;
  pfam_status st;
  double *B = NULL;
  const double t0 = pfami_now();
  double t1;
  memset(&f, 0, sizeof f);
  memset(&pb, 0, sizeof pb);
  f.P = P;
  f.n = n;
  f.nt = half ? 2 * n : n;
  f.half = half != 0;
  f.threads = o->threads > 0 ? o->threads : pfami_processors();
  f.far2 = o->exact_diameters * o->exact_diameters;
  f.theta = theta;
  if (pfami_expansion_make(ar, p, &f.e) != PFAM_OK || setup(ar, &f) != PFAM_OK) {
    st = pfam_diag_fail(diag, PFAM_ENOMEM, "",
                        "out of memory for the fast method's tree of %zu panels", n);
    goto out;
  }
  B = pfami_take(ar, 6 * n, sizeof *B);
  pb.X = pfami_take(ar, 6 * n, sizeof *pb.X);
  pb.bd = pfami_take(ar, 6 * n, sizeof *pb.bd);
  if (B == NULL || pb.X == NULL || pb.bd == NULL || precond_setup(ar, &f) != PFAM_OK) {
    st = pfam_diag_fail(diag, PFAM_ENOMEM, "",
                        "out of memory for the near field of %zu panels (%.3g GB of blocks)", n,
                        (f.wide ? 8e-9 : 4e-9) * (double)f.nD);
    goto out;
  }
  pfami_progress(o, "near field", 0.0);
  right_hand_sides(&f, B);
  /* what only the right-hand sides needed goes before the solve's peak */
  pfami_give(ar, f.G, f.nt * LANES, sizeof *f.G);
  pfami_give(ar, f.bs, f.n * LANES, sizeof *f.bs);
  f.G = f.bs = NULL;
  res->seconds_assembly = (t1 = pfami_now()) - t0;
  op.n = n;
  op.apply = op_apply;
  op.precond = op_precond;
  op.ctx = &f;
  st = pfami_gmres(ar, &op, 6, B, pb.X, o, &res->iterations, diag);
  res->seconds_solve = pfami_now() - t1;
  if (st == PFAM_OK) {
    size_t j;
    pb.n = n;
    pb.half = f.half;
    pb.nsys = 1 + f.half;
    pb.nrhs = f.half ? 3 : 6;
    for (j = 0; j < n; ++j)
      pfami_motions(&P[j], (const double[3]){0.0, 0.0, 0.0}, pb.bd + 6 * j);
    pfami_added_mass(&pb, P, 1.0, A);
    res->unknowns = n;
    res->far_order = p;
    res->opening_angle = theta;
  }
out:
  pfami_give(ar, B, 6 * n, sizeof *B);
  pfami_give(ar, pb.X, 6 * n, sizeof *pb.X);
  pfami_give(ar, pb.bd, 6 * n, sizeof *pb.bd);
  fast_free(ar, &f);
  return st;
}
