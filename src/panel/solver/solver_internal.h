/*
 * solver/solver_internal.h: the solver's internal functions (the
 * integrals, the dense systems, GMRES and LU, the checks of a result).
 * Not installed.
 */
#ifndef PFAM_PANEL_SOLVER_INTERNAL_H
#define PFAM_PANEL_SOLVER_INTERNAL_H

#include "../panel_internal.h"
#include "../mesh/mesh_internal.h" /* pfami_panel */

/* ---- influence.c ---------------------------------------------------------- */

/* Exact source and doublet integrals of panel p at x (docs/panel.md):
 * *S = int dS/|x - x'|, *D = int n.(x - x')/|x - x'|^3 dS (the solid angle). */
PFAMI_HIDDEN void pfami_panel_influence(const pfami_panel *p, const double x[3], double *S,
                                        double *D);

/* S and D of panel p at x as both methods use them: exact within
 * sqrt(far2) panel diameters; beyond, those of a source and a normal dipole
 * of the panel's area at its centroid (the first terms of their multipole
 * expansions, in error by about (diameter / distance)^2 relative). Inline:
 * the dense assembly calls it N^2 times. */
static inline void pfami_influence(const pfami_panel *p, const double x[3], double far2, double *S,
                                   double *D)
{
  const double dx = x[0] - p->c[0], dy = x[1] - p->c[1], dz = x[2] - p->c[2];
  const double r2 = dx * dx + dy * dy + dz * dz;
  if (r2 > far2 * p->diam * p->diam) {
    const double r = sqrt(r2);
    *S = p->area / r;
    *D = p->area * (dx * p->n[0] + dy * p->n[1] + dz * p->n[2]) / (r2 * r);
  } else {
    pfami_panel_influence(p, x, S, D);
  }
}

/* ---- assembly.c ----------------------------------------------------------- */

/*
 * The dense linear systems of the six unit motions. Whole body: one system
 * of n unknowns with six right-hand sides. With the plane y = 0: two
 * systems of n (half the panels) unknowns, the symmetric motions u, w, q
 * and the antisymmetric v, p, r, three right-hand sides each.
 */
typedef struct pfami_problem {
  size_t n;     /* unknowns per system */
  int half;     /* 0: the whole body, 1: half of it with the plane y = 0 */
  int nsys;     /* systems: 1 or 2 */
  int nrhs;     /* right-hand sides per system: 6 or 3 */
  double *M[2]; /* the matrices, n x n, row-major */
  double *B;    /* right-hand sides, 6 columns of n */
  double *X;    /* solutions, 6 columns of n */
  double *bd;   /* the boundary data of the six motions, 6 per panel */
} pfami_problem;

PFAMI_HIDDEN pfam_status pfami_problem_alloc(pfami_arena *a, size_t n, int half, pfami_problem *pb);
PFAMI_HIDDEN void pfami_problem_free(pfami_arena *a, pfami_problem *pb);

/* Fills the matrices and right-hand sides for the panels P about ref
 * (which must lie in the plane y = 0 for a half problem). */
PFAMI_HIDDEN void pfami_assemble(const pfami_panel *P, const double ref[3],
                                 const pfam_panel_options *o, pfami_problem *pb);

/* The boundary data dphi/dn of the six unit motions at panel p, about ref. */
PFAMI_HIDDEN void pfami_motions(const pfami_panel *p, const double ref[3], double b[6]);

/* The right-hand-side columns in the order of the motions: in order for
 * the whole body; u, w, q then v, p, r for the half (the symmetric system,
 * then the antisymmetric one). */
PFAMI_HIDDEN extern const int pfami_motion_of[2][6];

/* A_kl = -rho sum_i phi_k,i b_l,i area_i from the solutions (not yet
 * symmetrised). */
PFAMI_HIDDEN void pfami_added_mass(const pfami_problem *pb, const pfami_panel *P, double rho,
                                   pfam_mat6 *A);

/* ---- linsolve.c ----------------------------------------------------------- */

/* A linear operator for GMRES: y_r = A x_r for the na vectors x[r] of
 * length n, of the right-hand-side columns cols[r] (an operator may treat
 * columns differently: the symmetric and antisymmetric systems); precond,
 * if not NULL, applies the inverse of a right preconditioner the same way. */
typedef struct pfami_operator {
  size_t n;
  void (*apply)(void *ctx, int na, const int *cols, double *const *x, double *const *y);
  void (*precond)(void *ctx, int na, const int *cols, double *const *x, double *const *y);
  void *ctx;
} pfami_operator;

/* a dense n x n row-major matrix as an operator */
typedef struct pfami_dense {
  const double *M;
  size_t n;
} pfami_dense;

/* Solves A X = B for nr <= 6 right-hand sides (columns of op->n) by GMRES
 * to the tolerance of o, adding the iterations to *iters. */
PFAMI_HIDDEN pfam_status pfami_gmres(pfami_arena *a, const pfami_operator *op, int nr,
                                     const double *B, double *X, const pfam_panel_options *o,
                                     int *iters, pfam_diag *diag);

/* Solves M X = B for nr right-hand sides (columns of n) by LU for the
 * engine PFAM_ENGINE_DENSE_LU, else GMRES; LU overwrites M and B. Adds GMRES iterations to *iters.
 */
PFAMI_HIDDEN pfam_status pfami_linsolve(pfami_arena *a, double *M, size_t n, int nr, double *B,
                                        double *X, const pfam_panel_options *o, int *iters,
                                        pfam_diag *diag);

/* LU with partial pivoting of the m x m row-major block a, in place (Golub
 * and Van Loan, Alg. 3.4.1), pivots in piv[m]; a singular block is marked
 * (piv[0] = m) and block_solve then leaves b as it is: the identity, for a
 * preconditioner. */
PFAMI_HIDDEN void pfami_block_lu(double *a, size_t m, size_t *piv);
/* b = A^-1 b with the factors of pfami_block_lu */
PFAMI_HIDDEN void pfami_block_solve(const double *a, size_t m, const size_t *piv, double *b);

/* ---- solve.c -------------------------------------------------------------- */

/* Monotonic wall-clock seconds. */
PFAMI_HIDDEN double pfami_now(void);

/* PFAM_OK if the symmetric matrix A of a solve over `panels` panels at GMRES
 * tolerance tol is positive semi-definite within the method's own error;
 * else PFAM_ENOTSPD with the eigenvalues in the diag. */
PFAMI_HIDDEN pfam_status pfami_check_psd(const pfam_mat6 *A, size_t panels, double tol,
                                         pfam_diag *diag);

/* The progress callback, if there is one. */
static inline void pfami_progress(const pfam_panel_options *o, const char *stage, double f)
{
  if (o->progress != NULL)
    o->progress(o->progress_ctx, stage, f);
}

#endif /* PFAM_PANEL_SOLVER_INTERNAL_H */
