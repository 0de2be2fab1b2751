/*
 * panel_solve.c: the apparent-mass matrix of a closed body by a panel
 * method: assembly, the linear solves, and Richardson extrapolation.
 *
 * Method (docs/panel.md; ../shared/reference/potential-flow.md, sec. 2):
 * for each unit motion k the exterior Neumann problem with dphi/dn = b_k
 * (b = n for translations, (r - ref) x n for rotations) is solved in the
 * direct, Morino-type form of Green's identity, collocated at the panel
 * centroids:
 *   1/2 phi_i - (1/4pi) sum_{j != i} D_ij phi_j = -(1/4pi) sum_j S_ij b_j
 * and A_kl = -rho sum_i phi_k,i b_l,i area_i (Lamb, Hydrodynamics,
 * sec. 121: T = -(rho/2) int phi dphi/dn dS).
 */
#include <stdlib.h>
#include <time.h>

#include "panel_internal.h"

#define FOUR_PI (4.0 * PFAMI_PI)
#define RESTART 40
#define MAX_ITER 600

pfam_panel_options pfam_panel_defaults(void)
{
  pfam_panel_options o;
  o.solver = PFAM_PANEL_GMRES;
  o.symmetry = 0;
  o.exact_diameters = 10.0;
  o.tolerance = 1e-10;
  o.progress = NULL;
  o.progress_ctx = NULL;
  return o;
}

static double now(void)
{
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* allocation with a running total, for the peak-memory diagnostic */
typedef struct arena {
  size_t bytes, peak;
} arena;

static void *take(arena *a, size_t count, size_t size)
{
  void *p;
  if (count == 0 || count > ((size_t)-1) / 2 / size)
    return NULL;
  p = calloc(count, size);
  if (p != NULL) {
    a->bytes += count * size;
    if (a->bytes > a->peak)
      a->peak = a->bytes;
  }
  return p;
}

static void give(arena *a, void *p, size_t count, size_t size)
{
  if (p != NULL) {
    free(p);
    a->bytes -= count * size;
  }
}

static void report(const pfam_panel_options *o, const char *stage, double f)
{
  if (o->progress != NULL)
    o->progress(o->progress_ctx, stage, f);
}

/* S and D of panel p at x: exact within the chosen number of diameters,
 * the one-point (monopole, and dipole for D) approximation beyond */
static void influence(const pfami_panel *p, const double x[3], double far2, double *S, double *D)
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

/* boundary data of the six unit motions at panel p, about ref */
static void motions(const pfami_panel *p, const double ref[3], double b[6])
{
  const double r[3] = {p->c[0] - ref[0], p->c[1] - ref[1], p->c[2] - ref[2]};
  b[0] = p->n[0];
  b[1] = p->n[1];
  b[2] = p->n[2];
  b[3] = r[1] * p->n[2] - r[2] * p->n[1];
  b[4] = r[2] * p->n[0] - r[0] * p->n[2];
  b[5] = r[0] * p->n[1] - r[1] * p->n[0];
}

/* ---- linear solvers --------------------------------------------------- */

/* y_r = M x_r for nr vectors at once: one pass over M (it dominates the
 * memory traffic) */
static void matvec(const double *M, size_t n, int nr, double *const *x, double *const *y)
{
  size_t i, j;
  int r;
  for (i = 0; i < n; ++i) {
    const double *row = M + i * n;
    double s[6] = {0, 0, 0, 0, 0, 0};
    for (j = 0; j < n; ++j) {
      const double m = row[j];
      for (r = 0; r < nr; ++r)
        s[r] += m * x[r][j];
    }
    for (r = 0; r < nr; ++r)
      y[r][i] = s[r];
  }
}

static double dot(const double *a, const double *b, size_t n)
{
  double s0 = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0;
  size_t i = 0;
  for (; i + 4 <= n; i += 4) {
    s0 += a[i] * b[i];
    s1 += a[i + 1] * b[i + 1];
    s2 += a[i + 2] * b[i + 2];
    s3 += a[i + 3] * b[i + 3];
  }
  for (; i < n; ++i)
    s0 += a[i] * b[i];
  return (s0 + s1) + (s2 + s3);
}

/*
 * GMRES(RESTART) with modified Gram-Schmidt and Givens rotations (Saad,
 * Iterative Methods for Sparse Linear Systems, Alg. 6.9), run for nr
 * right-hand sides in lockstep so that each step's matrix-vector products
 * share one pass over M. B and X are nr columns of n.
 */
static pfam_status gmres(arena *ar, const double *M, size_t n, int nr, const double *B, double *X,
                         double tol, int *iters, const pfam_panel_options *o)
{
  const size_t m = RESTART;
  double *V[6], *H[6], *g[6], *cs[6], *sn[6], *W[6], *xs[6], *ws[6], bnorm[6];
  int active[6], k_used[6], r, total = 0;
  pfam_status st = PFAM_OK;
  size_t j;

  for (r = 0; r < nr; ++r) {
    V[r] = take(ar, (m + 1) * n, sizeof(double));
    H[r] = take(ar, (m + 1) * m, sizeof(double));
    g[r] = take(ar, m + 1, sizeof(double));
    cs[r] = take(ar, m, sizeof(double));
    sn[r] = take(ar, m, sizeof(double));
    W[r] = take(ar, n, sizeof(double));
    if (!V[r] || !H[r] || !g[r] || !cs[r] || !sn[r] || !W[r]) {
      nr = r + 1;
      st = PFAM_ENOMEM;
      goto done;
    }
    bnorm[r] = sqrt(dot(B + (size_t)r * n, B + (size_t)r * n, n));
    memset(X + (size_t)r * n, 0, n * sizeof(double));
    active[r] = bnorm[r] > 0.0;
  }

  for (;;) {
    int any = 0, na = 0, idx[6];
    /* residuals r0 = b - M x of the active systems */
    for (r = 0; r < nr; ++r)
      if (active[r]) {
        xs[na] = X + (size_t)r * n;
        ws[na] = W[r];
        idx[na++] = r;
      }
    if (na == 0)
      break;
    matvec(M, n, na, xs, ws);
    for (r = 0; r < nr; ++r) {
      double beta;
      size_t i;
      if (!active[r])
        continue;
      for (i = 0; i < n; ++i)
        W[r][i] = B[(size_t)r * n + i] - W[r][i];
      beta = sqrt(dot(W[r], W[r], n));
      if (beta <= tol * bnorm[r]) {
        active[r] = 0;
        continue;
      }
      for (i = 0; i < n; ++i)
        V[r][i] = W[r][i] / beta;
      memset(g[r], 0, (m + 1) * sizeof(double));
      g[r][0] = beta;
      k_used[r] = 0;
      any = 1;
    }
    if (!any)
      break;
    if (total >= MAX_ITER) {
      st = PFAM_ECONVERGE;
      goto done;
    }

    for (j = 0; j < m; ++j) {
      int growing = 0;
      na = 0;
      for (r = 0; r < nr; ++r)
        if (active[r] && k_used[r] == (int)j) {
          xs[na] = V[r] + j * n;
          ws[na] = V[r] + (j + 1) * n;
          idx[na++] = r;
        }
      if (na == 0)
        break;
      matvec(M, n, na, xs, ws);
      ++total;
      for (r = 0; r < na; ++r) {
        const int q = idx[r];
        double *w = V[q] + (j + 1) * n, *h = H[q] + j * (m + 1), nw, t;
        size_t i, l;
        for (i = 0; i <= j; ++i) { /* modified Gram-Schmidt */
          h[i] = dot(w, V[q] + i * n, n);
          for (l = 0; l < n; ++l)
            w[l] -= h[i] * V[q][i * n + l];
        }
        nw = sqrt(dot(w, w, n));
        h[j + 1] = nw;
        if (nw > 0.0)
          for (l = 0; l < n; ++l)
            w[l] /= nw;
        for (i = 0; i < j; ++i) { /* the earlier rotations */
          t = cs[q][i] * h[i] + sn[q][i] * h[i + 1];
          h[i + 1] = -sn[q][i] * h[i] + cs[q][i] * h[i + 1];
          h[i] = t;
        }
        t = sqrt(h[j] * h[j] + h[j + 1] * h[j + 1]);
        cs[q][j] = t > 0.0 ? h[j] / t : 1.0;
        sn[q][j] = t > 0.0 ? h[j + 1] / t : 0.0;
        h[j] = t;
        h[j + 1] = 0.0;
        g[q][j + 1] = -sn[q][j] * g[q][j];
        g[q][j] = cs[q][j] * g[q][j];
        k_used[q] = (int)j + 1;
        if (fabs(g[q][j + 1]) > tol * bnorm[q] && nw > 0.0)
          growing = 1;
        else
          k_used[q] = -(int)j - 1; /* converged within this cycle: stop growing */
      }
      if (o->progress != NULL)
        report(o, "solve", fmin(1.0, (double)total / (0.1 * MAX_ITER)));
      if (!growing)
        break;
    }
    /* x += V y, with H y = g (upper triangular) */
    for (r = 0; r < nr; ++r) {
      const int k = k_used[r] < 0 ? -k_used[r] : k_used[r];
      double y[RESTART];
      int i, l;
      size_t e;
      if (!active[r] || k == 0)
        continue;
      for (i = k - 1; i >= 0; --i) {
        double s = g[r][i];
        for (l = i + 1; l < k; ++l)
          s -= H[r][(size_t)l * (m + 1) + (size_t)i] * y[l];
        y[i] = s / H[r][(size_t)i * (m + 1) + (size_t)i];
      }
      for (i = 0; i < k; ++i)
        for (e = 0; e < n; ++e)
          X[(size_t)r * n + e] += y[i] * V[r][(size_t)i * n + e];
    }
  }
done:
  for (r = 0; r < nr; ++r) {
    give(ar, V[r], (m + 1) * n, sizeof(double));
    give(ar, H[r], (m + 1) * m, sizeof(double));
    give(ar, g[r], m + 1, sizeof(double));
    give(ar, cs[r], m, sizeof(double));
    give(ar, sn[r], m, sizeof(double));
    give(ar, W[r], n, sizeof(double));
  }
  *iters += total;
  return st;
}

/*
 * Blocked right-looking LU with partial pivoting, in place (Golub and Van
 * Loan, Alg. 3.4.2), then nr solves. The trailing update is a sequence of
 * row axpys, which vectorise. Returns 0 for a singular matrix.
 */
static int lu_solve(double *M, size_t n, int nr, double *BX, const pfam_panel_options *o)
{
  const size_t nb = 48;
  size_t *piv = malloc(n * sizeof *piv), k0, k, i, j;
  int r;
  if (piv == NULL)
    return -1;
  for (k0 = 0; k0 < n; k0 += nb) {
    const size_t k1 = k0 + nb < n ? k0 + nb : n;
    for (k = k0; k < k1; ++k) { /* the panel of columns k0..k1-1 */
      size_t p = k;
      double best = fabs(M[k * n + k]);
      for (i = k + 1; i < n; ++i)
        if (fabs(M[i * n + k]) > best) {
          best = fabs(M[i * n + k]);
          p = i;
        }
      piv[k] = p;
      if (!(best > 0.0)) {
        free(piv);
        return 0;
      }
      if (p != k)
        for (j = 0; j < n; ++j) {
          const double t = M[k * n + j];
          M[k * n + j] = M[p * n + j];
          M[p * n + j] = t;
        }
      for (i = k + 1; i < n; ++i) {
        const double l = (M[i * n + k] /= M[k * n + k]);
        double *ri = M + i * n;
        const double *rk = M + k * n;
        for (j = k + 1; j < k1; ++j)
          ri[j] -= l * rk[j];
      }
    }
    /* U12 = L11^-1 A12 */
    for (k = k0; k < k1; ++k)
      for (i = k + 1; i < k1; ++i) {
        const double l = M[i * n + k];
        double *ri = M + i * n;
        const double *rk = M + k * n;
        for (j = k1; j < n; ++j)
          ri[j] -= l * rk[j];
      }
    /* A22 -= L21 U12 */
    for (i = k1; i < n; ++i) {
      double *ri = M + i * n;
      for (k = k0; k < k1; ++k) {
        const double l = ri[k];
        const double *rk = M + k * n;
        for (j = k1; j < n; ++j)
          ri[j] -= l * rk[j];
      }
    }
    report(o, "solve", (double)k1 / (double)n);
  }
  for (r = 0; r < nr; ++r) {
    double *b = BX + (size_t)r * n;
    for (k = 0; k < n; ++k) {
      const double t = b[k];
      b[k] = b[piv[k]];
      b[piv[k]] = t;
    }
    for (i = 0; i < n; ++i) {
      double s = b[i];
      for (j = 0; j < i; ++j)
        s -= M[i * n + j] * b[j];
      b[i] = s;
    }
    for (i = n; i-- > 0;) {
      double s = b[i];
      for (j = i + 1; j < n; ++j)
        s -= M[i * n + j] * b[j];
      b[i] = s / M[i * n + i];
    }
  }
  free(piv);
  return 1;
}

static pfam_status solve_system(arena *ar, double *M, size_t n, int nr, double *B, double *X,
                                const pfam_panel_options *o, pfam_panel_result *res)
{
  if (o->solver == PFAM_PANEL_LU) {
    const int ok = lu_solve(M, n, nr, B, o);
    if (ok < 0)
      return PFAM_ENOMEM;
    if (ok == 0)
      return PFAM_EMESH; /* a singular system: a self-intersecting surface */
    memcpy(X, B, (size_t)nr * n * sizeof(double));
    return PFAM_OK;
  }
  return gmres(ar, M, n, nr, B, X, o->tolerance, &res->iterations, o);
}

/* ---- the two problems: whole body, or half with the plane y = 0 ------- */

static pfam_status check_options(const pfam_panel_options *o)
{
  if (o->solver != PFAM_PANEL_GMRES && o->solver != PFAM_PANEL_LU)
    return PFAM_EINVAL;
  if (isnan(o->exact_diameters) || isnan(o->tolerance) || !isfinite(o->tolerance))
    return PFAM_ENONFINITE;
  if (!(o->exact_diameters >= 7.0) || !(o->tolerance > 0.0 && o->tolerance <= 1e-3))
    return PFAM_EDOM;
  return PFAM_OK;
}

/* the whole body: one system of N unknowns and six right-hand sides */
static pfam_status solve_full(arena *ar, const pfami_panel *P, size_t n, const double ref[3],
                              double rho, const pfam_panel_options *o, pfam_panel_result *res)
{
  const double far2 = o->exact_diameters * o->exact_diameters;
  double *M = take(ar, n * n, sizeof(double)), *B = take(ar, 6 * n, sizeof(double));
  double *X = take(ar, 6 * n, sizeof(double)), *bd = take(ar, 6 * n, sizeof(double)), t0;
  pfam_status st = PFAM_OK;
  size_t i, j;
  int k, l;

  if (!M || !B || !X || !bd) {
    st = PFAM_ENOMEM;
    goto out;
  }
  t0 = now();
  for (j = 0; j < n; ++j)
    motions(&P[j], ref, bd + 6 * j);
  for (i = 0; i < n; ++i) {
    double *row = M + i * n;
    for (j = 0; j < n; ++j) {
      double S, D;
      influence(&P[j], P[i].c, far2, &S, &D);
      if (j == i)
        D = 0.0; /* a flat panel does not see itself */
      row[j] = (i == j ? 0.5 : 0.0) - D / FOUR_PI;
      for (k = 0; k < 6; ++k)
        B[(size_t)k * n + i] -= S * bd[6 * j + (size_t)k] / FOUR_PI;
    }
    if ((i & 63) == 0)
      report(o, "assembly", (double)i / (double)n);
  }
  res->seconds_assembly = now() - t0;
  t0 = now();
  st = solve_system(ar, M, n, 6, B, X, o, res);
  res->seconds_solve = now() - t0;
  if (st != PFAM_OK)
    goto out;
  for (k = 0; k < 6; ++k)
    for (l = 0; l < 6; ++l) {
      double s = 0.0;
      for (i = 0; i < n; ++i)
        s += X[(size_t)k * n + i] * bd[6 * i + (size_t)l] * P[i].area;
      res->A.m[k][l] = -rho * s;
    }
  res->unknowns = n;
out:
  give(ar, M, n * n, sizeof(double));
  give(ar, B, 6 * n, sizeof(double));
  give(ar, X, 6 * n, sizeof(double));
  give(ar, bd, 6 * n, sizeof(double));
  return st;
}

/*
 * Half the body, using the plane y = 0. The motions u, w, q (0, 2, 4) are
 * symmetric in y and v, p, r (1, 3, 5) antisymmetric, so phi at a panel's
 * mirror image is +-phi at the panel, and the mirror's influence folds into
 * the same matrix with a + or a - sign: two systems of N/2 unknowns and
 * three right-hand sides each, and zero coupling between the two sets.
 * ref must lie in the plane (the caller moves the result off it).
 */
static pfam_status solve_half(arena *ar, const pfami_panel *P, size_t n, const double ref[3],
                              double rho, const pfam_panel_options *o, pfam_panel_result *res)
{
  static const int cls[2][3] = {{0, 2, 4}, {1, 3, 5}};
  const double far2 = o->exact_diameters * o->exact_diameters;
  double *Ms = take(ar, n * n, sizeof(double)), *Ma = take(ar, n * n, sizeof(double));
  double *B = take(ar, 6 * n, sizeof(double)), *X = take(ar, 6 * n, sizeof(double));
  double *bd = take(ar, 6 * n, sizeof(double)), t0;
  pfam_status st = PFAM_OK;
  size_t i, j;
  int c, k, l;

  if (!Ms || !Ma || !B || !X || !bd) {
    st = PFAM_ENOMEM;
    goto out;
  }
  t0 = now();
  for (j = 0; j < n; ++j)
    motions(&P[j], ref, bd + 6 * j);
  for (j = 0; j < n; ++j) {
    pfami_panel pm;
    pfami_panel_mirror(&P[j], &pm);
    for (i = 0; i < n; ++i) {
      double S, D, Sm, Dm;
      influence(&P[j], P[i].c, far2, &S, &D);
      influence(&pm, P[i].c, far2, &Sm, &Dm);
      if (j == i)
        D = 0.0;
      Ms[i * n + j] = (i == j ? 0.5 : 0.0) - (D + Dm) / FOUR_PI;
      Ma[i * n + j] = (i == j ? 0.5 : 0.0) - (D - Dm) / FOUR_PI;
      for (k = 0; k < 3; ++k) {
        B[(size_t)k * n + i] -= (S + Sm) * bd[6 * j + (size_t)cls[0][k]] / FOUR_PI;
        B[(size_t)(3 + k) * n + i] -= (S - Sm) * bd[6 * j + (size_t)cls[1][k]] / FOUR_PI;
      }
    }
    if ((j & 63) == 0)
      report(o, "assembly", (double)j / (double)n);
  }
  res->seconds_assembly = now() - t0;
  t0 = now();
  st = solve_system(ar, Ms, n, 3, B, X, o, res);
  if (st == PFAM_OK)
    st = solve_system(ar, Ma, n, 3, B + 3 * n, X + 3 * n, o, res);
  res->seconds_solve = now() - t0;
  if (st != PFAM_OK)
    goto out;
  memset(&res->A, 0, sizeof res->A);
  for (c = 0; c < 2; ++c)
    for (k = 0; k < 3; ++k)
      for (l = 0; l < 3; ++l) {
        double s = 0.0;
        for (i = 0; i < n; ++i)
          s += X[(size_t)(3 * c + k) * n + i] * bd[6 * i + (size_t)cls[c][l]] * P[i].area;
        res->A.m[cls[c][k]][cls[c][l]] = -2.0 * rho * s;
      }
  res->unknowns = n;
out:
  give(ar, Ms, n * n, sizeof(double));
  give(ar, Ma, n * n, sizeof(double));
  give(ar, B, 6 * n, sizeof(double));
  give(ar, X, 6 * n, sizeof(double));
  give(ar, bd, 6 * n, sizeof(double));
  return st;
}

/* The panels with centroid at y > 0, after checking that the rest mirror
 * them: same count, area and first moments, and none across the plane. */
static pfam_status half_of(const pfami_panel *P, size_t n, pfami_panel *H, size_t *nh, char *why)
{
  double scale = 0.0, a_pos = 0.0, a_neg = 0.0, mx[2] = {0, 0}, mz[2] = {0, 0}, my[2] = {0, 0};
  size_t i, np = 0, nn = 0;
  for (i = 0; i < n; ++i)
    scale = fmax(scale, fabs(P[i].c[0]) + fabs(P[i].c[1]) + fabs(P[i].c[2]) + P[i].diam);
  for (i = 0; i < n; ++i) {
    const double y = P[i].c[1];
    if (fabs(y) <= 1e-9 * scale) {
      pfami_why(why, "face %zu lies across the symmetry plane y = 0", i + 1);
      return PFAM_EMESH;
    }
    if (y > 0.0) {
      H[np++] = P[i];
      a_pos += P[i].area;
      mx[0] += P[i].area * P[i].c[0];
      my[0] += P[i].area * P[i].c[1];
      mz[0] += P[i].area * P[i].c[2];
    } else {
      ++nn;
      a_neg += P[i].area;
      mx[1] += P[i].area * P[i].c[0];
      my[1] -= P[i].area * P[i].c[1];
      mz[1] += P[i].area * P[i].c[2];
    }
  }
  if (np != nn || fabs(a_pos - a_neg) > 1e-9 * a_pos || fabs(mx[0] - mx[1]) > 1e-9 * a_pos * scale ||
      fabs(my[0] - my[1]) > 1e-9 * a_pos * scale || fabs(mz[0] - mz[1]) > 1e-9 * a_pos * scale) {
    pfami_why(why, "the mesh is not mirror-symmetric about y = 0 (%zu faces at y > 0, %zu at y < 0)",
              np, nn);
    return PFAM_EMESH;
  }
  *nh = np;
  return PFAM_OK;
}

pfam_status pfam_panel_solve(const pfam_mesh *m, const double ref[3], double rho,
                             const pfam_panel_options *opt, pfam_panel_result *out, char *why)
{
  pfam_panel_options o = opt != NULL ? *opt : pfam_panel_defaults();
  pfam_panel_result res;
  arena ar = {0, 0};
  pfami_panel *P = NULL, *H = NULL;
  pfam_status st;
  double t0 = now(), amax = 0.0, asym = 0.0;
  size_t i, n;
  int k, l;

  if (m == NULL || ref == NULL || out == NULL)
    return PFAM_EINVAL;
  if ((st = check_options(&o)) != PFAM_OK)
    return st;
  if (!pfami_all_finite(ref, 3) || !isfinite(rho))
    return PFAM_ENONFINITE;
  if (!(rho > 0.0))
    return PFAM_EDOM;
  if ((st = pfam_mesh_check(m, why)) != PFAM_OK)
    return st;

  memset(&res, 0, sizeof res);
  n = m->nf;
  P = take(&ar, n, sizeof *P);
  if (P == NULL)
    return PFAM_ENOMEM;
  for (i = 0; i < n; ++i)
    if (!pfami_panel_make(m, i, &P[i])) {
      pfami_why(why, "face %zu is degenerate (zero area)", i + 1);
      give(&ar, P, n, sizeof *P);
      return PFAM_EMESH;
    }
  res.panels = n;

  if (o.symmetry) {
    const double in_plane[3] = {ref[0], 0.0, ref[2]};
    size_t nh = 0;
    H = take(&ar, n, sizeof *H);
    if (H == NULL) {
      st = PFAM_ENOMEM;
      goto out;
    }
    if ((st = half_of(P, n, H, &nh, why)) != PFAM_OK)
      goto out;
    st = solve_half(&ar, H, nh, in_plane, rho, &o, &res);
    if (st == PFAM_OK && ref[1] != 0.0) {
      const double d[3] = {0.0, ref[1], 0.0};
      st = pfam_translate(&res.A, d, &res.A);
    }
  } else {
    st = solve_full(&ar, P, n, ref, rho, &o, &res);
  }
  if (st != PFAM_OK)
    goto out;

  for (k = 0; k < 6; ++k)
    for (l = 0; l < 6; ++l) {
      amax = fmax(amax, fabs(res.A.m[k][l]));
      asym = fmax(asym, fabs(res.A.m[k][l] - res.A.m[l][k]));
    }
  res.asymmetry = amax > 0.0 ? asym / amax : 0.0;
  for (k = 0; k < 6; ++k)
    for (l = 0; l < k; ++l)
      res.A.m[k][l] = res.A.m[l][k] = 0.5 * (res.A.m[k][l] + res.A.m[l][k]);
  if (!pfami_mat6_finite(&res.A)) {
    st = PFAM_EDOM;
    goto out;
  }
  res.bytes = ar.peak;
  res.seconds = now() - t0;
  report(&o, "done", 1.0);
  *out = res;
out:
  give(&ar, H, n, sizeof *H);
  give(&ar, P, n, sizeof *P);
  return st;
}

pfam_status pfam_panel_richardson(const pfam_mat6 *A1, double n1, const pfam_mat6 *A2, double n2,
                                  double p, pfam_mat6 *out)
{
  pfam_mat6 R;
  double w1, w2;
  int i, j;
  if (A1 == NULL || A2 == NULL || out == NULL)
    return PFAM_EINVAL;
  if (!pfami_mat6_finite(A1) || !pfami_mat6_finite(A2) || !isfinite(n1) || !isfinite(n2) ||
      !isfinite(p))
    return PFAM_ENONFINITE;
  if (!(n1 > 0.0 && n2 > 0.0 && p > 0.0) || n1 == n2)
    return PFAM_EDOM;
  w2 = pow(n2, p);
  w1 = pow(n1, p);
  for (i = 0; i < 6; ++i)
    for (j = 0; j < 6; ++j)
      R.m[i][j] = (w2 * A2->m[i][j] - w1 * A1->m[i][j]) / (w2 - w1);
  if (!pfami_mat6_finite(&R))
    return PFAM_EDOM;
  *out = R;
  return PFAM_OK;
}
