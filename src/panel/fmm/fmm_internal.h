/*
 * fmm/fmm_internal.h: the fast method's internal functions (multipole
 * expansions, the tree, threads, the solve). Not installed.
 */
#ifndef PFAM_PANEL_FMM_INTERNAL_H
#define PFAM_PANEL_FMM_INTERNAL_H

#include "../panel_internal.h"
#include "../solver/solver_internal.h" /* panels, problems, GMRES */

/* ---- expansion.c ---------------------------------------------------------- */

#define PFAMI_MAX_ORDER 8
#define PFAMI_MAX_COEF 165  /* multi-indices of order <= PFAMI_MAX_ORDER */
#define PFAMI_MAX_COEF2 969 /* ... of order <= 2 PFAMI_MAX_ORDER */
#define PFAMI_LANES 6       /* vectors carried by every expansion */

typedef struct pfami_recurrence {
  int one[3], two[3]; /* indices of a_(m - e_d), a_(m - 2 e_d), or -1 */
  double c1, c2;      /* (2|m| - 1)/|m| and (|m| - 1)/|m| */
} pfami_recurrence;

typedef struct pfami_term {
  int out, in, a; /* coefficient indices, and the index of the factor */
  double c;       /* the constant factor */
} pfami_term;

/* The tables of the expansions of order p (expansion.c). */
typedef struct pfami_expansion {
  int p, nc, nc2; /* order, coefficients of order <= p and <= 2p */
  int (*k)[3];    /* the multi-indices, nc2 of them */
  int index[2 * PFAMI_MAX_ORDER + 1][2 * PFAMI_MAX_ORDER + 1][2 * PFAMI_MAX_ORDER + 1];
  pfami_recurrence *rec;
  pfami_term *m2l, *shift;
  int n_m2l, n_shift;
} pfami_expansion;

PFAMI_HIDDEN pfam_status pfami_expansion_make(pfami_arena *ar, int p, pfami_expansion *out);
PFAMI_HIDDEN void pfami_expansion_free(pfami_arena *ar, pfami_expansion *e);
/* h^k for the first nc multi-indices */
PFAMI_HIDDEN void pfami_expansion_powers(const pfami_expansion *e, const double h[3], int nc,
                                         double *pw);
/* Adds to the moments M a panel at h from the centre, of area `area`
 * with strengths w[PFAMI_LANES]: sources if nrm is NULL, else normal
 * dipoles of unit normal nrm. */
PFAMI_HIDDEN void pfami_p2m(const pfami_expansion *e, const double h[3], double area,
                            const double *nrm, const double *w, double *M);
/* M2M (up != 0; d = old centre - new centre) or L2L (up == 0; d = new
 * centre - old centre), added to out */
PFAMI_HIDDEN void pfami_shift(const pfami_expansion *e, const double d[3], int up, const double *in,
                              double *out);
/* Adds to L (about w) the field of M (about z), R = w - z */
PFAMI_HIDDEN void pfami_m2l(const pfami_expansion *e, const double R[3], const double *M,
                            double *L);
/* Adds to phi[PFAMI_LANES] the local expansion L at h from its centre */
PFAMI_HIDDEN void pfami_l2p(const pfami_expansion *e, const double h[3], const double *L,
                            double *phi);

/* ---- tree.c --------------------------------------------------------------- */

/* Median splits halve the points: a tree of PFAMI_MAX_ITEMS points is at
 * most 29 deep. */
#define PFAMI_MAX_DEPTH 40
/* The most points in a leaf of the fast method's trees. */
#define PFAMI_FAST_LEAF 64

typedef struct pfami_node {
  size_t lo, hi; /* the points perm[lo..hi) */
  long child[2]; /* -1 for a leaf */
  long parent;   /* -1 for the root */
  int depth;
  double c[3]; /* centre of the bounding box */
  double r;    /* largest distance of a point from c */
  double diam; /* largest panel diameter below (sources), else 0 */
} pfami_node;

typedef struct pfami_tree {
  size_t n, nn, cap;              /* points, nodes, room for nodes */
  size_t *perm;                   /* tree order -> point */
  size_t *pos;                    /* point -> tree order */
  pfami_node *node;               /* node 0 is the root; children after parents */
  int depth;                      /* the deepest node's depth */
  size_t at[PFAMI_MAX_DEPTH + 2]; /* the nodes of depth d: [at[d], at[d + 1]) */
} pfami_tree;

/* The k-d tree of points x[n] (n >= 1): split at the median of the longest
 * side of the bounding box until at most `leaf` points remain; diam[n]
 * (may be NULL) the panel diameters. */
PFAMI_HIDDEN pfam_status pfami_tree_build(pfami_arena *ar, const double (*x)[3], const double *diam,
                                          size_t n, size_t leaf, pfami_tree *t);
PFAMI_HIDDEN void pfami_tree_free(pfami_arena *ar, pfami_tree *t);

/* ---- threads.c ------------------------------------------------------------ */

/* Calls fn(ctx, i) for every i in [0, n) on up to `threads` threads (the
 * caller's among them), each i exactly once; the order is not fixed, so fn
 * must write only what belongs to i. Runs on the calling thread alone when
 * threads <= 1 or a thread cannot be started. */
PFAMI_HIDDEN void pfami_parallel(int threads, size_t n, void (*fn)(void *ctx, size_t i), void *ctx);
/* The processors online (at least 1, at most 64). */
PFAMI_HIDDEN int pfami_processors(void);

/* ---- fast.c --------------------------------------------------------------- */

/* The expansion order p and opening angle theta that keep the far field's
 * error in the matrix below tol (relative to its largest entry). */
PFAMI_HIDDEN void pfami_fast_params(double tol, int *p, double *theta);

/* The fast method's solve of the problem of panels P (n of them; with
 * half, the half at y > 0 of a symmetric body) about the origin, with
 * expansions of order p (<= PFAMI_MAX_ORDER) and opening angle theta: A as
 * pfami_added_mass gives it, and the diagnostics in res (iterations,
 * unknowns, times, far_order, opening_angle). */
PFAMI_HIDDEN pfam_status pfami_fast_solve(pfami_arena *ar, const pfami_panel *P, size_t n, int half,
                                          const pfam_panel_options *o, int p, double theta,
                                          pfam_mat6 *A, pfam_panel_result *res, pfam_diag *diag);

#endif /* PFAM_PANEL_FMM_INTERNAL_H */
