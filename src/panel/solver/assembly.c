/*
 * assembly.c: the dense panel systems of the six unit motions, and the
 * apparent mass from their solutions.
 *
 * For each unit motion k the exterior Neumann problem with dphi/dn = b_k
 * (b = n for the translations, (r - ref) x n for the rotations) is solved in
 * the direct, Morino-type form of Green's identity, collocated at the panel
 * centroids (docs/panel.md):
 *   1/2 phi_i - (1/4pi) sum_{j != i} D_ij phi_j = -(1/4pi) sum_j S_ij b_j
 * and A_kl = -rho sum_i phi_k,i b_l,i area_i (Lamb, Hydrodynamics,
 * sec. 121: T = -(rho/2) int phi dphi/dn dS).
 *
 * With the plane y = 0 the motions u, w, q (0, 2, 4) are symmetric in y and
 * v, p, r (1, 3, 5) antisymmetric, so phi at a panel's mirror image is +-phi
 * at the panel, and the mirror's influence folds into the same matrix with
 * a + or a - sign: two systems over the half at y > 0, with no coupling
 * between the two sets of motions.
 */
#include "solver_internal.h"

/* 1/(4 pi), multiplied: a division in the inner loops costs more than the
 * influence integrals' own arithmetic spares */
#define INV_4PI (1.0 / PFAMI_FOUR_PI)

/* the motion of each right-hand-side column: in order for the whole body;
 * the symmetric motions, then the antisymmetric ones, for the half */
const int pfami_motion_of[2][6] = {{0, 1, 2, 3, 4, 5}, {0, 2, 4, 1, 3, 5}};

pfam_status pfami_problem_alloc(pfami_arena *a, size_t n, int half, pfami_problem *pb)
{
  pfami_problem p;
  memset(&p, 0, sizeof p);
  p.n = n;
  p.half = half != 0;
  p.nsys = p.half ? 2 : 1;
  p.nrhs = p.half ? 3 : 6;
  p.M[0] = pfami_take(a, n * n, sizeof(double));
  p.M[1] = p.half ? pfami_take(a, n * n, sizeof(double)) : NULL;
  p.B = pfami_take(a, 6 * n, sizeof(double));
  p.X = pfami_take(a, 6 * n, sizeof(double));
  p.bd = pfami_take(a, 6 * n, sizeof(double));
  if (p.M[0] == NULL || (p.half && p.M[1] == NULL) || p.B == NULL || p.X == NULL || p.bd == NULL) {
    pfami_problem_free(a, &p);
    return PFAM_ENOMEM;
  }
  *pb = p;
  return PFAM_OK;
}

void pfami_problem_free(pfami_arena *a, pfami_problem *pb)
{
  const size_t n = pb->n;
  pfami_give(a, pb->M[0], n * n, sizeof(double));
  pfami_give(a, pb->M[1], n * n, sizeof(double));
  pfami_give(a, pb->B, 6 * n, sizeof(double));
  pfami_give(a, pb->X, 6 * n, sizeof(double));
  pfami_give(a, pb->bd, 6 * n, sizeof(double));
}

void pfami_motions(const pfami_panel *p, const double ref[3], double b[6])
{
  const double r[3] = {p->c[0] - ref[0], p->c[1] - ref[1], p->c[2] - ref[2]};
  b[0] = p->n[0];
  b[1] = p->n[1];
  b[2] = p->n[2];
  b[3] = r[1] * p->n[2] - r[2] * p->n[1];
  b[4] = r[2] * p->n[0] - r[0] * p->n[2];
  b[5] = r[0] * p->n[1] - r[1] * p->n[0];
}

/* The whole body: row by row, the influence of every panel j at the
 * collocation point of panel i. */
static void assemble_full(const pfami_panel *P, double far2, const pfam_panel_options *o,
                          pfami_problem *pb)
{
  const size_t n = pb->n;
  size_t i, j;
  int k;
  for (i = 0; i < n; ++i) {
    double *row = pb->M[0] + i * n;
    double b[6] = {0, 0, 0, 0, 0, 0};
    for (j = 0; j < n; ++j) {
      const double *bj = pb->bd + 6 * j;
      double S, D;
      pfami_influence(&P[j], P[i].c, far2, &S, &D);
      if (j == i)
        D = 0.0; /* a flat panel does not see itself */
      row[j] = (i == j ? 0.5 : 0.0) - D * INV_4PI;
      for (k = 0; k < 6; ++k)
        b[k] -= S * bj[k];
    }
    for (k = 0; k < 6; ++k)
      pb->B[(size_t)k * n + i] = b[k] * INV_4PI;
    if ((i & 63) == 0)
      pfami_progress(o, "assembly", (double)i / (double)n);
  }
}

/* The half: column by column, so that each panel and its mirror image are
 * made once and stay in cache while every collocation point sees them
 * (row by row, the panels and their images would stream through the cache
 * once per row: 5% slower at 7680 panels). */
static void assemble_half(const pfami_panel *P, double far2, const pfam_panel_options *o,
                          pfami_problem *pb)
{
  const size_t n = pb->n;
  const int *mo = pfami_motion_of[1];
  size_t i, j;
  int k;
  for (j = 0; j < n; ++j) {
    const double *bj = pb->bd + 6 * j;
    pfami_panel mirror;
    pfami_panel_mirror(&P[j], &mirror);
    for (i = 0; i < n; ++i) {
      const double self = i == j ? 0.5 : 0.0;
      double S, D, Sm, Dm;
      pfami_influence(&P[j], P[i].c, far2, &S, &D);
      pfami_influence(&mirror, P[i].c, far2, &Sm, &Dm);
      if (j == i)
        D = 0.0;
      pb->M[0][i * n + j] = self - (D + Dm) * INV_4PI;
      pb->M[1][i * n + j] = self - (D - Dm) * INV_4PI;
      for (k = 0; k < 3; ++k) {
        pb->B[(size_t)k * n + i] -= (S + Sm) * INV_4PI * bj[mo[k]];
        pb->B[(size_t)(3 + k) * n + i] -= (S - Sm) * INV_4PI * bj[mo[3 + k]];
      }
    }
    if ((j & 63) == 0)
      pfami_progress(o, "assembly", (double)j / (double)n);
  }
}

void pfami_assemble(const pfami_panel *P, const double ref[3], const pfam_panel_options *o,
                    pfami_problem *pb)
{
  const double far2 = o->exact_diameters * o->exact_diameters;
  size_t j;
  for (j = 0; j < pb->n; ++j)
    pfami_motions(&P[j], ref, pb->bd + 6 * j);
  if (pb->half)
    assemble_half(P, far2, o, pb);
  else
    assemble_full(P, far2, o, pb);
}

void pfami_added_mass(const pfami_problem *pb, const pfami_panel *P, double rho, pfam_mat6 *A)
{
  const size_t n = pb->n;
  const int *mo = pfami_motion_of[pb->half];
  /* each panel of the half stands for itself and its mirror image */
  const double w = pb->half ? -2.0 * rho : -rho;
  int c, k, l;
  memset(A, 0, sizeof *A);
  for (c = 0; c < pb->nsys; ++c)
    for (k = 0; k < pb->nrhs; ++k)
      for (l = 0; l < pb->nrhs; ++l) {
        const int ck = c * pb->nrhs + k, ml = mo[c * pb->nrhs + l];
        const double *x = pb->X + (size_t)ck * n;
        double s = 0.0;
        size_t i;
        for (i = 0; i < n; ++i)
          s += x[i] * pb->bd[6 * i + (size_t)ml] * P[i].area;
        A->m[mo[ck]][ml] = w * s + 0.0; /* + 0.0: no negative zeros */
      }
}
