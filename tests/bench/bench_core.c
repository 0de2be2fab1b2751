/*
 * pfam-bench: median nanoseconds per call of the core functions.
 *
 * Each function is timed over REPS batches of N calls; the figure reported
 * is the median batch, divided by N. Inputs change on every call so that the
 * compiler cannot hoist the work, and results feed a volatile sink.
 *
 * usage: pfam-bench [calls-per-batch [batches]]
 */
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include <parafoil_am/parafoil_am.h>

static volatile double sink;

static double now_ns(void)
{
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec * 1e9 + (double)ts.tv_nsec;
}

static int cmp(const void *a, const void *b)
{
  const double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

static double median(double *v, int n)
{
  qsort(v, (size_t)n, sizeof *v, cmp);
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

#define MAXREPS 1001

static double bench_arched(long n, int reps)
{
  static double t[MAXREPS];
  pfam_canopy c = pfam_canopy_make(3.0, 1.0, 0.15, 2.5, 0.611);
  pfam_terms out;
  int r;
  for (r = 0; r < reps; ++r) {
    double t0 = now_ns(), acc = 0.0;
    long i;
    for (i = 0; i < n; ++i) {
      c.arc_half_angle = 0.5 + 1e-9 * (double)(i & 1023);
      if (pfam_arched_terms(&c, &out) == PFAM_OK)
        acc += out.I[0];
    }
    t[r] = (now_ns() - t0) / (double)n;
    sink = acc;
  }
  return median(t, reps);
}

static double bench_matrix(long n, int reps)
{
  static double t[MAXREPS];
  pfam_canopy c = pfam_canopy_make(3.0, 1.0, 0.15, 2.5, 0.611);
  pfam_terms terms;
  pfam_mat6 A;
  double o[3] = {0.1, 0.0, -0.5};
  int r;
  if (pfam_arched_terms(&c, &terms) != PFAM_OK)
    return -1.0;
  for (r = 0; r < reps; ++r) {
    double t0 = now_ns(), acc = 0.0;
    long i;
    for (i = 0; i < n; ++i) {
      o[2] = -0.5 + 1e-9 * (double)(i & 1023);
      if (pfam_matrix(&terms, 1.225, o, &A) == PFAM_OK)
        acc += A.m[4][4];
    }
    t[r] = (now_ns() - t0) / (double)n;
    sink = acc;
  }
  return median(t, reps);
}

static double bench_translate(long n, int reps)
{
  static double t[MAXREPS];
  pfam_canopy c = pfam_canopy_make(3.0, 1.0, 0.15, 2.5, 0.611);
  pfam_terms terms;
  pfam_mat6 A, B;
  const double o[3] = {0.0, 0.0, 0.0};
  double d[3] = {0.3, -0.2, 1.5};
  int r;
  if (pfam_arched_terms(&c, &terms) != PFAM_OK || pfam_matrix(&terms, 1.0, o, &A) != PFAM_OK)
    return -1.0;
  for (r = 0; r < reps; ++r) {
    double t0 = now_ns(), acc = 0.0;
    long i;
    for (i = 0; i < n; ++i) {
      d[2] = 1.5 + 1e-9 * (double)(i & 1023);
      if (pfam_translate(&A, d, &B) == PFAM_OK)
        acc += B.m[3][3];
    }
    t[r] = (now_ns() - t0) / (double)n;
    sink = acc;
  }
  return median(t, reps);
}

static double bench_nonlinear(long n, int reps)
{
  static double t[MAXREPS];
  pfam_canopy c = pfam_canopy_make(3.0, 1.0, 0.15, 2.5, 0.611);
  pfam_terms terms;
  pfam_mat6 A;
  const double o[3] = {0.0, 0.0, 0.0};
  double v[3] = {10.0, 0.5, 3.0}, w[3] = {0.1, -0.2, 0.3}, f[3], g[3];
  int r;
  if (pfam_arched_terms(&c, &terms) != PFAM_OK || pfam_matrix(&terms, 1.225, o, &A) != PFAM_OK)
    return -1.0;
  for (r = 0; r < reps; ++r) {
    double t0 = now_ns(), acc = 0.0;
    long i;
    for (i = 0; i < n; ++i) {
      v[0] = 10.0 + 1e-9 * (double)(i & 1023);
      if (pfam_nonlinear(&A, v, w, 0u, f, g) == PFAM_OK)
        acc += g[0];
    }
    t[r] = (now_ns() - t0) / (double)n;
    sink = acc;
  }
  return median(t, reps);
}

static double bench_accelerations(long n, int reps)
{
  static double t[MAXREPS];
  pfam_canopy c = pfam_canopy_make(3.0, 1.0, 0.15, 2.5, 0.611);
  pfam_terms terms;
  pfam_mat6 Aa, AR;
  const pfam_mat3 J = {{{12.0, 0.0, 0.3}, {0.0, 11.0, 0.0}, {0.3, 0.0, 3.0}}};
  const double o[3] = {0.0, 0.0, 0.0}, rcg[3] = {0.05, 0.0, 0.4};
  const double wind[3] = {1.0, -2.0, 0.0}, f[3] = {1.0, 2.0, 110.0}, g[3] = {0.5, -1.0, 0.2};
  double v[3] = {10.0, 0.5, 3.0}, w[3] = {0.1, -0.2, 0.3}, dv[3], dw[3];
  int r;
  if (pfam_arched_terms(&c, &terms) != PFAM_OK || pfam_matrix(&terms, 1.225, o, &Aa) != PFAM_OK ||
      pfam_rigid_matrix(12.0, rcg, &J, &AR) != PFAM_OK)
    return -1.0;
  for (r = 0; r < reps; ++r) {
    double t0 = now_ns(), acc = 0.0;
    long i;
    for (i = 0; i < n; ++i) {
      v[0] = 10.0 + 1e-9 * (double)(i & 1023);
      if (pfam_accelerations(&AR, &Aa, v, w, wind, f, g, 0u, dv, dw) == PFAM_OK)
        acc += dw[0];
    }
    t[r] = (now_ns() - t0) / (double)n;
    sink = acc;
  }
  return median(t, reps);
}

int main(int argc, char **argv)
{
  long n = argc > 1 ? atol(argv[1]) : 200000;
  int reps = argc > 2 ? atoi(argv[2]) : 31;
  if (n < 1 || reps < 1 || reps > MAXREPS) {
    fprintf(stderr, "usage: pfam-bench [calls-per-batch [batches (1..%d)]]\n", MAXREPS);
    return 2;
  }
  printf("parafoil_am %s: median ns per call, %d batches of %ld calls\n", pfam_version(), reps, n);
  printf("  %-20s %8.1f ns\n", "pfam_arched_terms", bench_arched(n, reps));
  printf("  %-20s %8.1f ns\n", "pfam_matrix", bench_matrix(n, reps));
  printf("  %-20s %8.1f ns\n", "pfam_translate", bench_translate(n, reps));
  printf("  %-20s %8.1f ns\n", "pfam_nonlinear", bench_nonlinear(n, reps));
  printf("  %-20s %8.1f ns\n", "pfam_accelerations", bench_accelerations(n, reps));
  return 0;
}
