/*
 * expansion.c: Cartesian Taylor expansions of the Laplace kernel 1/|x - y|,
 * the far field of the fast method (fast.c).
 *
 * Multi-indices k = (k1, k2, k3), |k| = k1 + k2 + k3, k! = k1! k2! k3!,
 * h^k = h1^k1 h2^k2 h3^k3. With a_k(R) = (1/k!) d^k/dy^k 1/|x - y| at
 * R = x - y, the potential at x of point sources q_j and point dipoles m_j
 * (potential m.(x - y)/|x - y|^3 = m . grad_y 1/|x - y|) at y_j near a
 * centre z is
 *   phi(x) = sum_k a_k(x - z) M_k,
 *   M_k = sum_j [ q_j (y_j - z)^k + sum_d k_d m_j,d (y_j - z)^(k - e_d) ]
 * (the multipole moments: P2M), and near a second centre w,
 *   phi(x) = sum_n L_n (x - w)^n,
 *   L_n = (-1)^|n| sum_k C(k + n, n) a_(k+n)(w - z) M_k
 * (M2L; C(k, l) = prod_d C(k_d, l_d), from d^n a_k = (-1)^|n| (k+n)!/k! a_(k+n)).
 * Moving the centres is exact for polynomials:
 *   M2M  M_k(z') = sum_(l <= k) C(k, l) (z - z')^(k - l) M_l(z),
 *   L2L  L_l(w') = sum_(n >= l) C(n, l) (w' - w)^(n - l) L_n(w).
 * The a_k follow from the recurrence of J. K. Lindsay and R. Krasny, "A
 * particle method and adaptive treecode for vortex sheet motion in
 * three-dimensional flow", J. Comput. Phys. 172, 2001, eq. (25):
 *   |k| |R|^2 a_k - (2|k| - 1) sum_i R_i a_(k - e_i) + (|k| - 1) sum_i a_(k - 2 e_i) = 0,
 * a_0 = 1/|R|. Truncated at order p in M and L, the error of an interaction
 * between clusters of radii r1, r2 at distance d falls as ((r1 + r2)/d)^(p+1)
 * (docs/panel.md, "The fast method").
 *
 * Coefficient arrays hold PFAMI_LANES interleaved vectors, c[k * LANES + v]:
 * the six unit motions at once, with a fixed count so that the inner loops
 * vectorise.
 */
#include "fmm_internal.h"

#define LANES PFAMI_LANES

/* binomial coefficients up to 2 PFAMI_MAX_ORDER */
static double binom(int n, int k)
{
  double c = 1.0;
  int i;
  for (i = 1; i <= k; ++i)
    c = c * (double)(n - k + i) / (double)i;
  return c;
}

static int count_upto(int q)
{
  return (q + 1) * (q + 2) * (q + 3) / 6;
}

/* the multi-indices in order of degree, then k1 descending, then k2 */
static void enumerate(pfami_expansion *e)
{
  int s, a, b, m = 0;
  for (s = 0; s <= 2 * e->p; ++s)
    for (a = s; a >= 0; --a)
      for (b = s - a; b >= 0; --b) {
        e->k[m][0] = a;
        e->k[m][1] = b;
        e->k[m][2] = s - a - b;
        e->index[a][b][s - a - b] = m++;
      }
}

static int idx_of(const pfami_expansion *e, int a, int b, int c)
{
  return (a < 0 || b < 0 || c < 0) ? -1 : e->index[a][b][c];
}

pfam_status pfami_expansion_make(pfami_arena *ar, int p, pfami_expansion *out)
{
  pfami_expansion e;
  int m, n, q, d, cnt;
  memset(&e, 0, sizeof e);
  e.p = p;
  e.nc = count_upto(p);
  e.nc2 = count_upto(2 * p);
  e.k = pfami_take(ar, (size_t)e.nc2, sizeof *e.k);
  e.rec = pfami_take(ar, (size_t)e.nc2, sizeof *e.rec);
  e.m2l = pfami_take(ar, (size_t)e.nc * (size_t)e.nc, sizeof *e.m2l);
  e.shift = pfami_take(ar, (size_t)e.nc * (size_t)e.nc, sizeof *e.shift);
  if (e.k == NULL || e.rec == NULL || e.m2l == NULL || e.shift == NULL) {
    pfami_expansion_free(ar, &e);
    return PFAM_ENOMEM;
  }
  enumerate(&e);
  /* the recurrence's terms for each a_m, m != 0 */
  for (m = 1; m < e.nc2; ++m) {
    const int *k = e.k[m];
    const double s = (double)(k[0] + k[1] + k[2]);
    for (d = 0; d < 3; ++d) {
      int k1[3] = {k[0], k[1], k[2]}, k2[3] = {k[0], k[1], k[2]};
      k1[d] -= 1;
      k2[d] -= 2;
      e.rec[m].one[d] = idx_of(&e, k1[0], k1[1], k1[2]);
      e.rec[m].two[d] = idx_of(&e, k2[0], k2[1], k2[2]);
    }
    e.rec[m].c1 = (2.0 * s - 1.0) / s;
    e.rec[m].c2 = (s - 1.0) / s;
  }
  /* M2L: every (n, k) of order <= p, n by n, so that each L_n is summed in
   * registers and stored once */
  cnt = 0;
  for (n = 0; n < e.nc; ++n)
    for (q = 0; q < e.nc; ++q) {
      const int *kn = e.k[n], *kk = e.k[q];
      const double sign = ((kn[0] + kn[1] + kn[2]) & 1) ? -1.0 : 1.0;
      e.m2l[cnt].out = n;
      e.m2l[cnt].in = q;
      e.m2l[cnt].a = e.index[kn[0] + kk[0]][kn[1] + kk[1]][kn[2] + kk[2]];
      e.m2l[cnt].c = sign * binom(kn[0] + kk[0], kn[0]) * binom(kn[1] + kk[1], kn[1]) *
                     binom(kn[2] + kk[2], kn[2]);
      ++cnt;
    }
  e.n_m2l = cnt;
  /* M2M and L2L: pairs l <= k, as (big k, small l, power k - l, C(k, l)) */
  cnt = 0;
  for (n = 0; n < e.nc; ++n)
    for (q = 0; q < e.nc; ++q) {
      const int *kb = e.k[n], *ks = e.k[q];
      if (ks[0] > kb[0] || ks[1] > kb[1] || ks[2] > kb[2])
        continue;
      e.shift[cnt].out = n;
      e.shift[cnt].in = q;
      e.shift[cnt].a = e.index[kb[0] - ks[0]][kb[1] - ks[1]][kb[2] - ks[2]];
      e.shift[cnt].c = binom(kb[0], ks[0]) * binom(kb[1], ks[1]) * binom(kb[2], ks[2]);
      ++cnt;
    }
  e.n_shift = cnt;
  *out = e;
  return PFAM_OK;
}

void pfami_expansion_free(pfami_arena *ar, pfami_expansion *e)
{
  pfami_give(ar, e->k, (size_t)e->nc2, sizeof *e->k);
  pfami_give(ar, e->rec, (size_t)e->nc2, sizeof *e->rec);
  pfami_give(ar, e->m2l, (size_t)e->nc * (size_t)e->nc, sizeof *e->m2l);
  pfami_give(ar, e->shift, (size_t)e->nc * (size_t)e->nc, sizeof *e->shift);
  memset(e, 0, sizeof *e);
}

/* h^k for the first nc multi-indices: each from one of lower degree */
void pfami_expansion_powers(const pfami_expansion *e, const double h[3], int nc, double *pw)
{
  int m;
  pw[0] = 1.0;
  for (m = 1; m < nc; ++m) {
    const int *k = e->k[m];
    const int d = k[0] > 0 ? 0 : k[1] > 0 ? 1 : 2;
    const int lower = e->index[k[0] - (d == 0)][k[1] - (d == 1)][k[2] - (d == 2)];
    pw[m] = pw[lower] * h[d];
  }
}

/* a_m(R), |m| <= 2p, by the recurrence */
static void taylor(const pfami_expansion *e, const double R[3], double *a)
{
  const double r2 = R[0] * R[0] + R[1] * R[1] + R[2] * R[2], ir2 = 1.0 / r2;
  int m, d;
  a[0] = sqrt(ir2);
  for (m = 1; m < e->nc2; ++m) {
    const pfami_recurrence *t = &e->rec[m];
    double s1 = 0.0, s2 = 0.0;
    for (d = 0; d < 3; ++d) {
      if (t->one[d] >= 0)
        s1 += R[d] * a[t->one[d]];
      if (t->two[d] >= 0)
        s2 += a[t->two[d]];
    }
    a[m] = (t->c1 * s1 - t->c2 * s2) * ir2;
  }
}

void pfami_p2m(const pfami_expansion *e, const double h[3], double area, const double *nrm,
               const double *w, double *M)
{
  double pw[PFAMI_MAX_COEF];
  int m, v, d;
  pfami_expansion_powers(e, h, e->nc, pw);
  for (m = 0; m < e->nc; ++m) {
    double g;
    if (nrm == NULL) { /* sources */
      g = area * pw[m];
    } else { /* normal dipoles: sum_d k_d n_d h^(k - e_d) */
      const int *k = e->k[m];
      g = 0.0;
      for (d = 0; d < 3; ++d)
        if (k[d] > 0)
          g += (double)k[d] * nrm[d] *
               pw[e->index[k[0] - (d == 0)][k[1] - (d == 1)][k[2] - (d == 2)]];
      g *= area;
    }
    for (v = 0; v < LANES; ++v)
      M[m * LANES + v] += g * w[v];
  }
}

void pfami_shift(const pfami_expansion *e, const double d[3], int up, const double *in, double *out)
{
  double pw[PFAMI_MAX_COEF];
  int t, v;
  pfami_expansion_powers(e, d, e->nc, pw);
  for (t = 0; t < e->n_shift; ++t) {
    const pfami_term *s = &e->shift[t];
    /* M2M: out[big] += C (d)^(big - small) in[small]; L2L: the transpose */
    const int o = up ? s->out : s->in, i = up ? s->in : s->out;
    const double c = s->c * pw[s->a];
    for (v = 0; v < LANES; ++v)
      out[o * LANES + v] += c * in[i * LANES + v];
  }
}

void pfami_m2l(const pfami_expansion *e, const double R[3], const double *M, double *L)
{
  double a[PFAMI_MAX_COEF2];
  const pfami_term *t = e->m2l;
  int n, k, v;
  taylor(e, R, a);
  /* the terms are n by n, all k for each: L_n summed in registers */
  for (n = 0; n < e->nc; ++n) {
    double acc[LANES] = {0, 0, 0, 0, 0, 0};
    for (k = 0; k < e->nc; ++k, ++t) {
      const double c = t->c * a[t->a];
      const double *mi = M + (size_t)k * LANES;
      for (v = 0; v < LANES; ++v)
        acc[v] += c * mi[v];
    }
    for (v = 0; v < LANES; ++v)
      L[n * LANES + v] += acc[v];
  }
}

void pfami_l2p(const pfami_expansion *e, const double h[3], const double *L, double *phi)
{
  double pw[PFAMI_MAX_COEF];
  int m, v;
  pfami_expansion_powers(e, h, e->nc, pw);
  for (m = 0; m < e->nc; ++m)
    for (v = 0; v < LANES; ++v)
      phi[v] += pw[m] * L[m * LANES + v];
}
