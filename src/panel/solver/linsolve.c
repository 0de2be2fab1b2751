/*
 * linsolve.c: the linear solvers of the dense panel systems: restarted
 * GMRES for several right-hand sides in lockstep, and a blocked LU.
 */
#include "solver_internal.h"

#define RESTART 40

/* ---- GMRES ---------------------------------------------------------------- */

/* y_r = M x_r for nr vectors at once: one pass over M (it dominates the
 * memory traffic); the operator of a dense system */
static void matvec(void *ctx, int nr, const int *cols, double *const *x, double *const *y)
{
  const pfami_dense *d = ctx;
  const double *M = d->M;
  const size_t n = d->n;
  size_t i, j;
  int r;
  (void)cols;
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
 * Iterative Methods for Sparse Linear Systems, Alg. 6.9; with a right
 * preconditioner P, Alg. 9.5: the Krylov space of A P^-1, x = x0 + P^-1 V y,
 * so that the residual it monitors is the true one), run for nr right-hand
 * sides in lockstep so that each step's products share one pass over the
 * operator. B and X are nr columns of n.
 */
static pfam_status gmres(pfami_arena *ar, const pfami_operator *op, int nr, const double *B,
                         double *X, double tol, int *iters, const pfam_panel_options *o)
{
  const size_t m = RESTART, n = op->n;
  /* the Krylov vectors are taken as the basis grows: a solve that converges
   * in k < RESTART steps holds k + 1 of them, not RESTART + 1 */
  double *V[6][RESTART + 1];
  double *H[6], *g[6], *cs[6], *sn[6], *W[6], *Z[6], *xs[6], *ws[6], *zs[6], bnorm[6];
  int active[6], k_used[6], col[6], r, total = 0;
  pfam_status st = PFAM_OK;
  size_t j;

  for (r = 0; r < nr; ++r) {
    memset(V[r], 0, sizeof V[r]);
    V[r][0] = pfami_take(ar, n, sizeof(double));
    H[r] = pfami_take(ar, (m + 1) * m, sizeof(double));
    g[r] = pfami_take(ar, m + 1, sizeof(double));
    cs[r] = pfami_take(ar, m, sizeof(double));
    sn[r] = pfami_take(ar, m, sizeof(double));
    W[r] = pfami_take(ar, n, sizeof(double));
    Z[r] = op->precond != NULL ? pfami_take(ar, n, sizeof(double)) : NULL;
    if (!V[r][0] || !H[r] || !g[r] || !cs[r] || !sn[r] || !W[r] || (op->precond != NULL && !Z[r])) {
      nr = r + 1;
      st = PFAM_ENOMEM;
      goto done;
    }
    bnorm[r] = sqrt(dot(B + (size_t)r * n, B + (size_t)r * n, n));
    k_used[r] = 0;
    memset(X + (size_t)r * n, 0, n * sizeof(double));
    active[r] = bnorm[r] > 0.0;
  }

  for (;;) {
    int any = 0, na = 0, idx[6];
    /* residuals r0 = b - A x of the active systems */
    for (r = 0; r < nr; ++r)
      if (active[r]) {
        xs[na] = X + (size_t)r * n;
        ws[na] = W[r];
        col[na] = r;
        idx[na++] = r;
      }
    if (na == 0)
      break;
    op->apply(op->ctx, na, col, xs, ws);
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
        V[r][0][i] = W[r][i] / beta;
      memset(g[r], 0, (m + 1) * sizeof(double));
      g[r][0] = beta;
      k_used[r] = 0;
      any = 1;
    }
    if (!any)
      break;
    if (total >= o->max_iterations) {
      st = PFAM_ECONVERGE;
      goto done;
    }

    for (j = 0; j < m && total < o->max_iterations; ++j) {
      int growing = 0;
      na = 0;
      for (r = 0; r < nr; ++r)
        if (active[r] && k_used[r] == (int)j) {
          if (V[r][j + 1] == NULL && (V[r][j + 1] = pfami_take(ar, n, sizeof(double))) == NULL) {
            st = PFAM_ENOMEM;
            goto done;
          }
          xs[na] = V[r][j];
          ws[na] = V[r][j + 1];
          zs[na] = Z[r];
          col[na] = r;
          idx[na++] = r;
        }
      /* na > 0: a system still growing has k_used == j */
      if (op->precond != NULL) {
        op->precond(op->ctx, na, col, xs, zs);
        op->apply(op->ctx, na, col, zs, ws);
      } else {
        op->apply(op->ctx, na, col, xs, ws);
      }
      ++total;
      for (r = 0; r < na; ++r) {
        const int q = idx[r];
        double *w = V[q][j + 1], *h = H[q] + j * (m + 1), nw, t;
        size_t i, l;
        for (i = 0; i <= j; ++i) { /* modified Gram-Schmidt */
          h[i] = dot(w, V[q][i], n);
          for (l = 0; l < n; ++l)
            w[l] -= h[i] * V[q][i][l];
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
      pfami_progress(o, "solve", fmin(1.0, (double)total / (0.1 * (double)o->max_iterations)));
      if (!growing)
        break;
    }
    /* x += P^-1 V y, with H y = g (upper triangular) */
    na = 0;
    for (r = 0; r < nr; ++r) {
      const int k = k_used[r] < 0 ? -k_used[r] : k_used[r];
      double y[RESTART];
      int i, l;
      size_t e;
      double *u = op->precond != NULL ? W[r] : X + (size_t)r * n;
      if (!active[r] || k == 0)
        continue;
      for (i = k - 1; i >= 0; --i) {
        double s = g[r][i];
        for (l = i + 1; l < k; ++l)
          s -= H[r][(size_t)l * (m + 1) + (size_t)i] * y[l];
        y[i] = s / H[r][(size_t)i * (m + 1) + (size_t)i];
      }
      if (op->precond != NULL)
        memset(u, 0, n * sizeof(double));
      for (i = 0; i < k; ++i)
        for (e = 0; e < n; ++e)
          u[e] += y[i] * V[r][i][e];
      xs[na] = W[r];
      zs[na] = Z[r];
      col[na] = r;
      idx[na++] = r;
    }
    if (op->precond != NULL && na > 0) {
      op->precond(op->ctx, na, col, xs, zs);
      for (r = 0; r < na; ++r) {
        size_t e;
        for (e = 0; e < n; ++e)
          X[(size_t)idx[r] * n + e] += zs[r][e];
      }
    }
  }
done:
  for (r = 0; r < nr; ++r) {
    for (j = 0; j <= m; ++j)
      pfami_give(ar, V[r][j], n, sizeof(double));
    pfami_give(ar, H[r], (m + 1) * m, sizeof(double));
    pfami_give(ar, g[r], m + 1, sizeof(double));
    pfami_give(ar, cs[r], m, sizeof(double));
    pfami_give(ar, sn[r], m, sizeof(double));
    pfami_give(ar, W[r], n, sizeof(double));
    pfami_give(ar, Z[r], n, sizeof(double));
  }
  *iters += total;
  return st;
}

/* ---- LU ------------------------------------------------------------------- */

/*
 * Blocked right-looking LU with partial pivoting, in place (Golub and Van
 * Loan, Alg. 3.4.2), then nr solves. The trailing update is a sequence of
 * row axpys, which vectorise. Returns 0 for a singular matrix.
 */
static int lu_solve(pfami_arena *ar, double *M, size_t n, int nr, double *BX,
                    const pfam_panel_options *o)
{
  const size_t nb = 48;
  size_t *piv = pfami_take(ar, n, sizeof *piv), k0, k, i, j;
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
        pfami_give(ar, piv, n, sizeof *piv);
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
    pfami_progress(o, "solve", (double)k1 / (double)n);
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
  pfami_give(ar, piv, n, sizeof *piv);
  return 1;
}

pfam_status pfami_linsolve(pfami_arena *a, double *M, size_t n, int nr, double *B, double *X,
                           const pfam_panel_options *o, int *iters, pfam_diag *diag)
{
  pfami_dense dense;
  pfami_operator op;
  if (o->engine == PFAM_ENGINE_DENSE_LU) {
    const int ok = lu_solve(a, M, n, nr, B, o);
    if (ok < 0)
      return pfam_diag_fail(diag, PFAM_ENOMEM, "",
                            "out of memory for the LU pivots of %zu unknowns", n);
    if (ok == 0)
      return pfam_diag_fail(
          diag, PFAM_EMESH, "",
          "the panel system is singular: the surface is not the boundary of a body");
    memcpy(X, B, (size_t)nr * n * sizeof(double));
    return PFAM_OK;
  }
  dense.M = M;
  dense.n = n;
  op.n = n;
  op.apply = matvec;
  op.precond = NULL;
  op.ctx = &dense;
  return pfami_gmres(a, &op, nr, B, X, o, iters, diag);
}

pfam_status pfami_gmres(pfami_arena *a, const pfami_operator *op, int nr, const double *B,
                        double *X, const pfam_panel_options *o, int *iters, pfam_diag *diag)
{
  const size_t n = op->n;
  const pfam_status st = gmres(a, op, nr, B, X, o->tolerance, iters, o);
  if (st == PFAM_ENOMEM)
    return pfam_diag_fail(diag, st, "", "out of memory for the GMRES basis of %zu unknowns", n);
  if (st == PFAM_ECONVERGE)
    return pfam_diag_fail(
        diag, st, "",
        "GMRES did not reach the tolerance %.6g in %d iterations (raise the iteration "
        "limit, or use the dense method's LU solver)",
        o->tolerance, o->max_iterations);
  return st;
}

/* ---- small blocks --------------------------------------------------------- */

void pfami_block_lu(double *a, size_t m, size_t *piv)
{
  size_t k, i, j;
  for (k = 0; k < m; ++k) {
    size_t p = k;
    for (i = k + 1; i < m; ++i)
      if (fabs(a[i * m + k]) > fabs(a[p * m + k]))
        p = i;
    piv[k] = p;
    if (!(a[p * m + k] != 0.0)) {
      piv[0] = m; /* singular: the block's inverse is taken as the identity */
      return;
    }
    if (p != k)
      for (j = 0; j < m; ++j) {
        const double t = a[k * m + j];
        a[k * m + j] = a[p * m + j];
        a[p * m + j] = t;
      }
    for (i = k + 1; i < m; ++i) {
      const double l = (a[i * m + k] /= a[k * m + k]);
      for (j = k + 1; j < m; ++j)
        a[i * m + j] -= l * a[k * m + j];
    }
  }
}

void pfami_block_solve(const double *a, size_t m, const size_t *piv, double *b)
{
  size_t i, j;
  if (m == 0 || piv[0] == m)
    return;
  for (i = 0; i < m; ++i) {
    const double t = b[i];
    b[i] = b[piv[i]];
    b[piv[i]] = t;
  }
  for (i = 1; i < m; ++i)
    for (j = 0; j < i; ++j)
      b[i] -= a[i * m + j] * b[j];
  for (i = m; i-- > 0;) {
    for (j = i + 1; j < m; ++j)
      b[i] -= a[i * m + j] * b[j];
    b[i] /= a[i * m + i];
  }
}
