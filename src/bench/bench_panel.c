/*
 * pfam-panel-bench: how the panel module's time, memory and error grow with
 * the number of panels, for the dense and the fast method. Prints a
 * Markdown table; --csv and --svg write the data and the plot of
 * docs/panel.md. A benchmark, never a test: run it by hand (Release).
 *
 * usage: pfam-panel-bench [--body ellipsoid|canopy] [--panels N1,N2,...]
 *                         [--dense-max N] [--symmetry] [--threads T]
 *                         [--far-tolerance E] [--csv FILE] [--svg FILE]
 *
 * ellipsoid: semi-axes (3, 2, 1), whose exact matrix is Lamb's
 * (pfam_ellipsoid_matrix, Hydrodynamics sec. 373): the error column is the
 * worst diagonal term against it, and "Richardson" extrapolates each
 * resolution with the one before (pfam_panel_richardson, error O(1/N)).
 * canopy: the arched canopy of Barrows (2002), Figs. 3-5, whose reference
 * is the dense matrix where it fits.
 * Exits 1 if a fast matrix is farther from the dense one than the far-field
 * tolerance allows (relative to the largest entry), after the library's
 * line for a mesh or a solve it refuses, or when standard output or a file
 * cannot be written (the files are checked before the runs, and placed
 * whole or not at all); 2 for a usage error, in one line.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <parafoil_am/panel.h>
#include <parafoil_am/parafoil_am.h>

#include "cli.h"
#include "failure.h"
#include "output.h"
#include "svgplot.h"

#define PROG "pfam-panel-bench"

#define MAXN 32

typedef struct row {
  size_t panels;
  int have_dense;
  pfam_panel_result fast, dense;
  double err_fast, err_dense, err_rich, fast_vs_dense;
} row;

static double rel_max(const pfam_mat6 *a, const pfam_mat6 *b)
{
  double mx = 0.0, d = 0.0;
  int i, j;
  for (i = 0; i < 6; ++i)
    for (j = 0; j < 6; ++j) {
      mx = fmax(mx, fabs(b->m[i][j]));
      d = fmax(d, fabs(a->m[i][j] - b->m[i][j]));
    }
  return d / mx;
}

static double worst_diag(const pfam_mat6 *a, const pfam_mat6 *e)
{
  double w = 0.0;
  int i;
  for (i = 0; i < 6; ++i)
    w = fmax(w, fabs(a->m[i][i] / e->m[i][i] - 1.0));
  return w;
}

static pfam_mesh make_mesh(int canopy, size_t n)
{
  pfam_mesh m;
  pfam_status s;
  pfam_diag d = {0};
  if (canopy) { /* about n panels, as pfam-panel --panels (pfam_canopy_mesh_options) */
    pfam_canopy c;
    pfam_canopy_mesh_options mo;
    if ((s = pfam_canopy_make(2.0 * 2.5 * sin(0.611) + 0.15, 1.0, 0.15, 2.5, 0.611, &c, &d)) ==
            PFAM_OK &&
        (s = pfam_canopy_mesh_options_init(&mo, sizeof mo, &d)) == PFAM_OK) {
      mo.panels = n;
      s = pfam_mesh_canopy(&c, &mo, &m, &d);
    }
  } else { /* n = n_around n_along, n_along = n_around / 2 */
    const double ax[3] = {3, 2, 1};
    const size_t a = 4 * (size_t)floor(sqrt(2.0 * (double)n) / 4.0 + 0.5);
    s = pfam_mesh_ellipsoid(ax, 0, a, a / 2, &m, &d);
  }
  if (s != PFAM_OK) {
    char where[96];
    snprintf(where, sizeof where, "pfam-panel-bench: %zu panels", n);
    exit(pfamp_fail(where, &d, NULL));
  }
  return m;
}

static pfam_panel_result solve(const pfam_mesh *m, pfam_panel_engine engine,
                               const pfam_panel_options *base)
{
  pfam_panel_options o = *base;
  pfam_panel_result r;
  pfam_diag d = {0};
  const double ref[3] = {0, 0, 0};
  o.engine = engine;
  d.index_base = 1;
  if (pfam_panel_result_init(&r, sizeof r, &d) != PFAM_OK ||
      pfam_panel_solve(m, ref, 1.0, &o, &r, &d) != PFAM_OK)
    exit(pfamp_fail("pfam-panel-bench", &d, NULL));
  return r;
}

static int parse_list(const char *s, size_t *out)
{
  int k = 0;
  if (strpbrk(s, "xX") != NULL) /* no hexadecimal */
    return -1;
  while (*s != '\0' && k < MAXN) {
    char *end;
    const double v = strtod(s, &end);
    if (end == s || !(v >= 16 && v <= 2e6) || v != floor(v))
      return -1;
    out[k++] = (size_t)v;
    s = *end == ',' ? end + 1 : end;
    if (*end != ',' && *end != '\0')
      return -1;
  }
  return k;
}

/* The two panels of the plot, time and memory against N (log-log), for
 * pfamp_output_files: the series point into *g. */
typedef struct plot_data {
  double xf[MAXN], tf[MAXN], mf[MAXN], xd[MAXN], td[MAXN], md[MAXN], xe[2], te[2], me[2];
  pfamp_svg_series ts[3], ms[3];
  pfamp_svg_panel panels[2];
  pfamp_svg_plot plot;
} plot_data;

static void make_plot(plot_data *g, const row *rw, int n, int canopy)
{
  int k, nf = 0, nd = 0;
  for (k = 0; k < n; ++k) {
    g->xf[nf] = log10((double)rw[k].panels);
    g->tf[nf] = log10(rw[k].fast.seconds);
    g->mf[nf++] = log10((double)rw[k].fast.bytes / 1e6);
    if (rw[k].have_dense) {
      g->xd[nd] = g->xf[nf - 1];
      g->td[nd] = log10(rw[k].dense.seconds);
      g->md[nd++] = log10((double)rw[k].dense.bytes / 1e6);
    }
  }
  /* dense beyond what was run: time and memory as N^2 from the largest run */
  if (nd > 0) {
    g->xe[0] = g->xd[nd - 1];
    g->xe[1] = g->xf[nf - 1];
    g->te[0] = g->td[nd - 1];
    g->te[1] = g->td[nd - 1] + 2.0 * (g->xe[1] - g->xe[0]);
    g->me[0] = g->md[nd - 1];
    g->me[1] = g->md[nd - 1] + 2.0 * (g->xe[1] - g->xe[0]);
  }
  g->ts[0] = (pfamp_svg_series){"fast", "#1f77b4", g->xf, g->tf, nf, 0};
  g->ts[1] = (pfamp_svg_series){"dense", "#d62728", g->xd, g->td, nd, 0};
  g->ts[2] = (pfamp_svg_series){"dense, as N^2 beyond", "#d62728", g->xe, g->te, nd > 0 ? 2 : 0, 1};
  g->ms[0] = (pfamp_svg_series){"fast", "#1f77b4", g->xf, g->mf, nf, 0};
  g->ms[1] = (pfamp_svg_series){"dense", "#d62728", g->xd, g->md, nd, 0};
  g->ms[2] = (pfamp_svg_series){"dense, as N^2 beyond", "#d62728", g->xe, g->me, nd > 0 ? 2 : 0, 1};
  g->panels[0] = (pfamp_svg_panel){"log10 time [s]", g->ts, 3};
  g->panels[1] = (pfamp_svg_panel){"log10 peak memory [MB]", g->ms, 3};
  g->plot = (pfamp_svg_plot){canopy ? "Panel method cost: the arched canopy"
                                    : "Panel method cost: ellipsoid (3, 2, 1)",
                             "log10 panels", g->panels, 2};
}

static void put_svg(FILE *f, const void *ctx)
{
  pfamp_svg_print(f, &((const plot_data *)ctx)->plot);
}

/* What --csv writes: the rows, and whether the body is the canopy. */
typedef struct table {
  const row *rw;
  int n, canopy;
} table;

static void put_csv(FILE *f, const void *ctx)
{
  const table *t = (const table *)ctx;
  int k;
  fprintf(f, "body,panels,method,seconds,bytes,iterations,error_exact,fast_vs_dense\n");
  for (k = 0; k < t->n; ++k) {
    const row *r = &t->rw[k];
    fprintf(f, "%s,%zu,fast,%.4g,%zu,%d,%.4g,%.4g\n", t->canopy ? "canopy" : "ellipsoid", r->panels,
            r->fast.seconds, r->fast.bytes, r->fast.iterations,
            t->canopy ? (double)NAN : r->err_fast, r->have_dense ? r->fast_vs_dense : (double)NAN);
    if (r->have_dense)
      fprintf(f, "%s,%zu,dense,%.4g,%zu,%d,%.4g,0\n", t->canopy ? "canopy" : "ellipsoid", r->panels,
              r->dense.seconds, r->dense.bytes, r->dense.iterations,
              t->canopy ? (double)NAN : r->err_dense);
  }
}

static const char help[] =
    "usage: " PROG " [--body ellipsoid|canopy] [--panels N1,N2,...] [--dense-max N]\n"
    "                        [--symmetry] [--threads T] [--far-tolerance E]\n"
    "                        [--csv FILE] [--svg FILE]\n"
    "The panel method's time, memory and error against N, dense and fast, as a\n"
    "Markdown table (docs/panel.md); a benchmark, for Release builds.\n"
    "  --body B            ellipsoid: (3, 2, 1), against Lamb's exact matrix;\n"
    "                      canopy: the arched canopy of Barrows (2002)  [ellipsoid]\n"
    "  --panels LIST       whole numbers from 16 to 2e6, at most 32\n"
    "                      [2000,4000,8000,16000,20000,50000,100000,200000]\n"
    "  --dense-max N       the dense engine up to N panels, 0 for never [20000]\n"
    "  --symmetry          use the plane y = 0\n"
    "  --threads T         the fast engine's threads, 0 for one per processor [0]\n"
    "  --far-tolerance E   the fast engine's far-field tolerance, 1e-7 to 1e-2 [1e-5]\n"
    "  --csv FILE          the data; --svg FILE the plot (both checked before the\n"
    "                      runs, each placed whole or not at all)\n"
    "  --help              this text\n"
    "Exit status: 0 success, 1 a fast matrix beyond the tolerance from the dense\n"
    "one, a value or mesh the library refuses, or an output error; 2 a usage\n"
    "error.\n";

/* A whole number in [lo, hi] from s ("1e6" is a million; no hexadecimal). */
static int whole(const char *s, double lo, double hi, double *out)
{
  double v;
  if (strpbrk(s, "xX") != NULL || !pfamp_cli_double(s, &v) || !(v >= lo && v <= hi) ||
      v != floor(v))
    return 0;
  *out = v;
  return 1;
}

/* The command line into the options; 0, or the exit status after a line on
 * stderr (2 for a usage error) or the help on stdout. */
static int parse_args(int argc, char **argv, pfam_panel_options *o, size_t *list, int *n,
                      size_t *dense_max, int *canopy, const char **csv, const char **svg)
{
  pfamp_cli it;
  int r;
  pfamp_cli_init(&it, argc, argv);
  while ((r = pfamp_cli_next(&it)) != 0) {
    const char *val;
    double x;
    if (r < 0)
      return pfamp_cli_bad_argument(PROG, &it);
    if (strcmp(it.name, "--help") == 0) {
      fputs(help, stdout);
      return pfamp_output_stdout(PROG) != 0 ? 1 : -1;
    }
    if (strcmp(it.name, "--symmetry") == 0) {
      if (it.eq != NULL)
        return pfamp_cli_usage_line(PROG, "option '%s' takes no value", it.name);
      o->symmetry = 1;
      continue;
    }
    if (strcmp(it.name, "--body") != 0 && strcmp(it.name, "--panels") != 0 &&
        strcmp(it.name, "--dense-max") != 0 && strcmp(it.name, "--threads") != 0 &&
        strcmp(it.name, "--far-tolerance") != 0 && strcmp(it.name, "--csv") != 0 &&
        strcmp(it.name, "--svg") != 0)
      return pfamp_cli_usage_line(PROG, "unknown option '%s'", it.name);
    val = pfamp_cli_value(&it);
    if (val == NULL)
      return pfamp_cli_usage_line(PROG, "%s needs a value", it.name);
    if (strcmp(it.name, "--body") == 0) {
      if (strcmp(val, "canopy") != 0 && strcmp(val, "ellipsoid") != 0)
        return pfamp_cli_usage_line(PROG, "--body wants ellipsoid or canopy, got '%s'", val);
      *canopy = strcmp(val, "canopy") == 0;
    } else if (strcmp(it.name, "--panels") == 0) {
      if ((*n = parse_list(val, list)) <= 0)
        return pfamp_cli_usage_line(
            PROG, "--panels wants whole numbers from 16 to 2e6 separated by commas, got '%s'", val);
    } else if (strcmp(it.name, "--dense-max") == 0) {
      if (!whole(val, 0.0, 1e9, &x))
        return pfamp_cli_usage_line(
            PROG, "--dense-max wants a whole number from 0 to 1e9, got '%s'", val);
      *dense_max = (size_t)x;
    } else if (strcmp(it.name, "--threads") == 0) {
      if (!whole(val, 0.0, 1024.0, &x))
        return pfamp_cli_usage_line(PROG, "--threads wants a whole number from 0 to 1024, got '%s'",
                                    val);
      o->threads = (int)x;
    } else if (strcmp(it.name, "--far-tolerance") == 0) {
      if (!pfamp_cli_double(val, &o->far_tolerance)) /* the library checks its range */
        return pfamp_cli_bad_value(PROG, it.name, val);
    } else if (strcmp(it.name, "--csv") == 0) {
      *csv = val;
    } else {
      *svg = val;
    }
  }
  return 0;
}

int main(int argc, char **argv)
{
  size_t list[MAXN] = {2000, 4000, 8000, 16000, 20000, 50000, 100000, 200000}, dense_max = 20000;
  int n = 8, canopy = 0, k, rc;
  const char *csv = NULL, *svg = NULL;
  pfam_panel_options o;
  pfam_mat6 E;
  const double ax[3] = {3, 2, 1};
  static row rw[MAXN];
  static plot_data g;
  table tab;
  pfamp_output_file files[2];
  size_t nfiles = 0;
  pfam_diag d = {0};

  pfamp_output_init();
  if (pfam_panel_options_init(&o, sizeof o, &d) != PFAM_OK)
    return pfamp_fail(PROG, &d, NULL);
  rc = parse_args(argc, argv, &o, list, &n, &dense_max, &canopy, &csv, &svg);
  if (rc != 0)
    return rc < 0 ? 0 : rc;
  tab = (table){rw, n, canopy};
  if (csv != NULL && *csv != '\0')
    files[nfiles++] = (pfamp_output_file){csv, put_csv, &tab};
  if (svg != NULL && *svg != '\0')
    files[nfiles++] = (pfamp_output_file){svg, put_svg, &g};
  /* the targets before minutes of runs, not after */
  if (pfamp_output_check(PROG, files, nfiles) != 0)
    return 1;
  if (pfam_ellipsoid_matrix(ax, 1.0, &E, &d) != PFAM_OK)
    return pfamp_fail(PROG, &d, NULL);
  printf("## Panel method cost, %s (parafoil_am %s)\n\n",
         canopy ? "arched canopy" : "ellipsoid (3, 2, 1)", pfam_version());
  printf("| panels | dense [s] | dense [MB] | fast [s] | fast [MB] | iterations | fast vs dense "
         "| %s |\n|---|---|---|---|---|---|---|---|\n",
         canopy ? "order, angle" : "error (dense, fast, Richardson)");
  for (k = 0; k < n; ++k) {
    pfam_mesh m = make_mesh(canopy, list[k]);
    row *r = &rw[k];
    memset(r, 0, sizeof *r);
    r->fast = solve(&m, PFAM_ENGINE_FAST, &o);
    r->panels = r->fast.panels;
    r->have_dense = r->panels <= dense_max;
    if (r->have_dense) {
      r->dense = solve(&m, PFAM_ENGINE_DENSE_GMRES, &o);
      r->fast_vs_dense = rel_max(&r->fast.A, &r->dense.A);
      r->err_dense = worst_diag(&r->dense.A, &E);
    }
    r->err_fast = worst_diag(&r->fast.A, &E);
    r->err_rich = (double)NAN;
    if (k > 0) {
      pfam_mat6 R;
      if (pfam_panel_richardson(&rw[k - 1].fast.A, (double)rw[k - 1].panels, &r->fast.A,
                                (double)r->panels, 1.0, &R, NULL) == PFAM_OK)
        r->err_rich = worst_diag(&R, &E);
    }
    if (r->have_dense)
      printf("| %zu | %.2f | %.0f | %.2f | %.0f | %d | %.1e |", r->panels, r->dense.seconds,
             (double)r->dense.bytes / 1e6, r->fast.seconds, (double)r->fast.bytes / 1e6,
             r->fast.iterations, r->fast_vs_dense);
    else
      printf("| %zu | - | (%.0f) | %.2f | %.0f | %d | - |", r->panels,
             8e-6 * (double)r->panels * (double)r->panels / (o.symmetry ? 2.0 : 1.0),
             r->fast.seconds, (double)r->fast.bytes / 1e6, r->fast.iterations);
    if (canopy)
      printf(" %d, %.2f |\n", r->fast.far_order, r->fast.opening_angle);
    else if (r->have_dense)
      printf(" %.3f%%, %.3f%%, %.4f%% |\n", 100 * r->err_dense, 100 * r->err_fast,
             100 * r->err_rich);
    else
      printf(" -, %.3f%%, %.4f%% |\n", 100 * r->err_fast, 100 * r->err_rich);
    fflush(stdout);
    pfam_mesh_free(&m);
  }
  make_plot(&g, rw, n, canopy);
  if (pfamp_output_files(PROG, files, nfiles) != 0)
    return 1;
  for (k = 0; k < n; ++k)
    if (rw[k].have_dense && !(rw[k].fast_vs_dense <= o.far_tolerance)) {
      printf("\nFAILED: at %zu panels the fast matrix is %.2e from the dense one, beyond the "
             "far-field tolerance %.0e\n",
             rw[k].panels, rw[k].fast_vs_dense, o.far_tolerance);
      return pfamp_output_exit(PROG, 1);
    }
  return pfamp_output_exit(PROG, 0);
}
