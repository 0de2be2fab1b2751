/*
 * pfam-bench: median nanoseconds per call of the core functions.
 *
 * Each function is timed over REPS batches of N calls; the figure reported
 * is the median batch, divided by N. Inputs change on every call so that the
 * compiler cannot hoist the work, and results feed a volatile sink. Each
 * benchmark is a batch function that makes its N calls directly, so the
 * shared timing code adds nothing per call.
 *
 * usage: pfam-bench [calls-per-batch [batches]] | pfam-bench --help
 *   whole numbers, 1e6 as well as 1000000: calls 1 to 1e9, batches 1 to
 *   1001. Exit status: 0, 1 an error writing standard output, 2 a usage
 *   error (one line, ending "; see --help").
 */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <parafoil_am/parafoil_am.h>

static volatile double sink;

static const char help[] =
    "usage: pfam-bench [calls-per-batch [batches]]\n"
    "Median nanoseconds per call of the core functions, over batches of\n"
    "calls (Release builds; docs/c.md has the figures).\n"
    "  calls-per-batch   a whole number from 1 to 1e9 (1e6 is a million)  [200000]\n"
    "  batches           a whole number from 1 to 1001                    [31]\n"
    "Exit status: 0 success, 1 an error writing standard output, 2 a usage\n"
    "error.\n";

/* Flushes standard output: 0, or 1 after the reason on stderr (figures
 * that did not reach it are no figures). */
static int stdout_status(void)
{
  errno = 0;
  if (fflush(stdout) != 0 || ferror(stdout)) {
    fprintf(stderr, "pfam-bench: error writing standard output%s%s\n", errno != 0 ? ": " : "",
            errno != 0 ? strerror(errno) : "");
    return 1;
  }
  return 0;
}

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

#define MAXREPS 1001
#define MAXCALLS 1e9

/* A whole number in [1, max] from s, decimal ("1e6" is a million; atol
 * read it as 1). Returns 1 on success. */
static int whole(const char *s, double max, double *out)
{
  char *end;
  double v;
  if (*s == '\0' || strpbrk(s, "xX") != NULL) /* no hexadecimal */
    return 0;
  v = strtod(s, &end);
  if (*end != '\0' || !(v >= 1.0 && v <= max) || v != floor(v))
    return 0;
  *out = v;
  return 1;
}

/* the state a benchmark sets up once */
typedef struct bench {
  pfam_canopy c;
  pfam_terms terms;
  pfam_mat6 A, A_real;
} bench;

/* N calls of one function; returns a sum of outputs for the sink */
typedef double (*batch_fn)(bench *b, long n);

/* the median over reps batches of n calls, in ns per call */
static double time_batches(batch_fn batch, bench *b, long n, int reps)
{
  static double t[MAXREPS];
  int r;
  for (r = 0; r < reps; ++r) {
    const double t0 = now_ns();
    sink = batch(b, n);
    t[r] = (now_ns() - t0) / (double)n;
  }
  qsort(t, (size_t)reps, sizeof *t, cmp);
  return reps % 2 ? t[reps / 2] : 0.5 * (t[reps / 2 - 1] + t[reps / 2]);
}

static double batch_arched(bench *b, long n)
{
  pfam_terms out;
  double acc = 0.0;
  long i;
  for (i = 0; i < n; ++i) {
    b->c.arc_radius = 2.5 + 1e-9 * (double)(i & 1023); /* a consistent span throughout */
    if (pfam_arched_terms(&b->c, &out, NULL) == PFAM_OK)
      acc += out.I[0];
  }
  return acc;
}

static double batch_corrected(bench *b, long n)
{
  pfam_terms out;
  double acc = 0.0;
  long i;
  for (i = 0; i < n; ++i) {
    b->c.arc_radius = 2.5 + 1e-9 * (double)(i & 1023);
    if (pfam_corrected_terms(&b->c, &out, NULL) == PFAM_OK)
      acc += out.I[0];
  }
  return acc;
}

static double batch_matrix(bench *b, long n)
{
  pfam_mat6 A;
  double o[3] = {0.1, 0.0, -0.5}, acc = 0.0;
  long i;
  for (i = 0; i < n; ++i) {
    o[2] = -0.5 + 1e-9 * (double)(i & 1023);
    if (pfam_matrix(&b->terms, 1.225, o, &A, NULL) == PFAM_OK)
      acc += A.m[4][4];
  }
  return acc;
}

static double batch_translate(bench *b, long n)
{
  pfam_mat6 B;
  double d[3] = {0.3, -0.2, 1.5}, acc = 0.0;
  long i;
  for (i = 0; i < n; ++i) {
    d[2] = 1.5 + 1e-9 * (double)(i & 1023);
    if (pfam_translate(&b->A, d, &B, NULL) == PFAM_OK)
      acc += B.m[3][3];
  }
  return acc;
}

static double batch_nonlinear(bench *b, long n)
{
  double v[3] = {10.0, 0.5, 3.0}, w[3] = {0.1, -0.2, 0.3}, f[3], g[3], acc = 0.0;
  long i;
  for (i = 0; i < n; ++i) {
    v[0] = 10.0 + 1e-9 * (double)(i & 1023);
    if (pfam_nonlinear(&b->A, v, w, 0u, f, g, NULL) == PFAM_OK)
      acc += g[0];
  }
  return acc;
}

static double batch_accelerations(bench *b, long n)
{
  const double wind[3] = {1.0, -2.0, 0.0}, f[3] = {1.0, 2.0, 110.0}, g[3] = {0.5, -1.0, 0.2};
  double v[3] = {10.0, 0.5, 3.0}, w[3] = {0.1, -0.2, 0.3}, dv[3], dw[3], acc = 0.0;
  long i;
  for (i = 0; i < n; ++i) {
    v[0] = 10.0 + 1e-9 * (double)(i & 1023);
    if (pfam_accelerations(&b->A_real, &b->A, v, w, wind, f, g, 0u, dv, dw, NULL) == PFAM_OK)
      acc += dw[0];
  }
  return acc;
}

int main(int argc, char **argv)
{
  static const struct {
    const char *name;
    batch_fn batch;
  } benches[] = {
      {"pfam_arched_terms", batch_arched}, {"pfam_corrected_terms", batch_corrected},
      {"pfam_matrix", batch_matrix},       {"pfam_translate", batch_translate},
      {"pfam_nonlinear", batch_nonlinear}, {"pfam_accelerations", batch_accelerations},
  };
  const pfam_mat3 J = {{{12.0, 0.0, 0.3}, {0.0, 11.0, 0.0}, {0.3, 0.0, 3.0}}};
  const double o[3] = {0.0, 0.0, 0.0}, rcg[3] = {0.05, 0.0, 0.4};
  double calls = 200000.0, batches = 31.0;
  long n;
  int reps;
  bench b;
  size_t k;
  if (argc == 2 && strcmp(argv[1], "--help") == 0) {
    fputs(help, stdout);
    return stdout_status();
  }
  for (k = 1; k < (size_t)argc; ++k)
    if (strncmp(argv[k], "--", 2) == 0) {
      fprintf(stderr, "pfam-bench: unknown option '%s'; see --help\n", argv[k]);
      return 2;
    }
  if (argc > 3) {
    fprintf(stderr, "pfam-bench: unexpected argument '%s'; see --help\n", argv[3]);
    return 2;
  }
  if (argc > 1 && !whole(argv[1], MAXCALLS, &calls)) {
    fprintf(stderr,
            "pfam-bench: calls-per-batch wants a whole number from 1 to 1e9, got '%s'; see "
            "--help\n",
            argv[1]);
    return 2;
  }
  if (argc > 2 && !whole(argv[2], MAXREPS, &batches)) {
    fprintf(stderr, "pfam-bench: batches wants a whole number from 1 to %d, got '%s'; see --help\n",
            MAXREPS, argv[2]);
    return 2;
  }
  n = (long)calls;
  reps = (int)batches;
  /* the paper's arched wing about the confluence point, a 12 kg real mass */
  if (pfam_canopy_make(3.0, 1.0, 0.15, 2.5, 0.611, &b.c, NULL) != PFAM_OK ||
      pfam_arched_terms(&b.c, &b.terms, NULL) != PFAM_OK ||
      pfam_matrix(&b.terms, 1.225, o, &b.A, NULL) != PFAM_OK ||
      pfam_rigid_matrix(12.0, rcg, &J, &b.A_real, NULL) != PFAM_OK) {
    fprintf(stderr, "pfam-bench: set-up failed\n");
    return 1;
  }
  printf("parafoil_am %s: median ns per call, %d batches of %ld calls\n", pfam_version(), reps, n);
  for (k = 0; k < sizeof benches / sizeof benches[0]; ++k)
    printf("  %-20s %8.1f ns\n", benches[k].name, time_batches(benches[k].batch, &b, n, reps));
  return stdout_status();
}
