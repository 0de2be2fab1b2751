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
 * tolerance allows (relative to the largest entry), or after the library's
 * line for a mesh or a solve it refuses; 2 for a usage error.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <parafoil_am/panel.h>
#include <parafoil_am/parafoil_am.h>

#include "failure.h"
#include "svgplot.h"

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
  while (*s != '\0' && k < MAXN) {
    char *end;
    const double v = strtod(s, &end);
    if (end == s || !(v >= 16 && v <= 2e6))
      return -1;
    out[k++] = (size_t)v;
    s = *end == ',' ? end + 1 : end;
    if (*end != ',' && *end != '\0')
      return -1;
  }
  return k;
}

static void plot(const char *path, const row *rw, int n, int canopy)
{
  double xf[MAXN], tf[MAXN], mf[MAXN], xd[MAXN], td[MAXN], md[MAXN], xe[2], te[2], me[2];
  int k, nf = 0, nd = 0;
  pfamp_svg_series ts[3], ms[3];
  pfamp_svg_panel panels[2];
  for (k = 0; k < n; ++k) {
    xf[nf] = log10((double)rw[k].panels);
    tf[nf] = log10(rw[k].fast.seconds);
    mf[nf++] = log10((double)rw[k].fast.bytes / 1e6);
    if (rw[k].have_dense) {
      xd[nd] = xf[nf - 1];
      td[nd] = log10(rw[k].dense.seconds);
      md[nd++] = log10((double)rw[k].dense.bytes / 1e6);
    }
  }
  /* dense beyond what was run: time and memory as N^2 from the largest run */
  if (nd > 0) {
    xe[0] = xd[nd - 1];
    xe[1] = xf[nf - 1];
    te[0] = td[nd - 1];
    te[1] = td[nd - 1] + 2.0 * (xe[1] - xe[0]);
    me[0] = md[nd - 1];
    me[1] = md[nd - 1] + 2.0 * (xe[1] - xe[0]);
  }
  ts[0] = (pfamp_svg_series){"fast", "#1f77b4", xf, tf, nf, 0};
  ts[1] = (pfamp_svg_series){"dense", "#d62728", xd, td, nd, 0};
  ts[2] = (pfamp_svg_series){"dense, as N^2 beyond", "#d62728", xe, te, nd > 0 ? 2 : 0, 1};
  ms[0] = (pfamp_svg_series){"fast", "#1f77b4", xf, mf, nf, 0};
  ms[1] = (pfamp_svg_series){"dense", "#d62728", xd, md, nd, 0};
  ms[2] = (pfamp_svg_series){"dense, as N^2 beyond", "#d62728", xe, me, nd > 0 ? 2 : 0, 1};
  panels[0] = (pfamp_svg_panel){"log10 time [s]", ts, 3};
  panels[1] = (pfamp_svg_panel){"log10 peak memory [MB]", ms, 3};
  if (pfamp_svg_write(path,
                      canopy ? "Panel method cost: the arched canopy"
                             : "Panel method cost: ellipsoid (3, 2, 1)",
                      "log10 panels", panels, 2) != 0) {
    fprintf(stderr, "pfam-panel-bench: cannot write %s\n", path);
    exit(1);
  }
}

int main(int argc, char **argv)
{
  size_t list[MAXN] = {2000, 4000, 8000, 16000, 20000, 50000, 100000, 200000}, dense_max = 20000;
  int n = 8, canopy = 0, i, k;
  const char *csv = NULL, *svg = NULL;
  pfam_panel_options o;
  pfam_mat6 E;
  const double ax[3] = {3, 2, 1};
  row rw[MAXN];
  if (pfam_panel_options_init(&o, sizeof o, NULL) != PFAM_OK)
    return 1;
  for (i = 1; i < argc; ++i) {
    const char *a = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
    if (strcmp(a, "--symmetry") == 0) {
      o.symmetry = 1;
      continue;
    }
    if (v == NULL)
      goto usage;
    ++i;
    if (strcmp(a, "--body") == 0 && (strcmp(v, "canopy") == 0 || strcmp(v, "ellipsoid") == 0))
      canopy = strcmp(v, "canopy") == 0;
    else if (strcmp(a, "--panels") == 0 && (n = parse_list(v, list)) > 0)
      ;
    else if (strcmp(a, "--dense-max") == 0)
      dense_max = (size_t)atol(v);
    else if (strcmp(a, "--threads") == 0)
      o.threads = atoi(v);
    else if (strcmp(a, "--far-tolerance") == 0)
      o.far_tolerance = atof(v);
    else if (strcmp(a, "--csv") == 0)
      csv = v;
    else if (strcmp(a, "--svg") == 0)
      svg = v;
    else
      goto usage;
  }
  if (pfam_ellipsoid_matrix(ax, 1.0, &E, NULL) != PFAM_OK)
    return 1;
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
  if (csv != NULL) {
    FILE *f = fopen(csv, "w");
    if (f == NULL)
      return 1;
    fprintf(f, "body,panels,method,seconds,bytes,iterations,error_exact,fast_vs_dense\n");
    for (k = 0; k < n; ++k) {
      fprintf(f, "%s,%zu,fast,%.4g,%zu,%d,%.4g,%.4g\n", canopy ? "canopy" : "ellipsoid",
              rw[k].panels, rw[k].fast.seconds, rw[k].fast.bytes, rw[k].fast.iterations,
              canopy ? (double)NAN : rw[k].err_fast,
              rw[k].have_dense ? rw[k].fast_vs_dense : (double)NAN);
      if (rw[k].have_dense)
        fprintf(f, "%s,%zu,dense,%.4g,%zu,%d,%.4g,0\n", canopy ? "canopy" : "ellipsoid",
                rw[k].panels, rw[k].dense.seconds, rw[k].dense.bytes, rw[k].dense.iterations,
                canopy ? (double)NAN : rw[k].err_dense);
    }
    if (fclose(f) != 0)
      return 1;
  }
  if (svg != NULL)
    plot(svg, rw, n, canopy);
  for (k = 0; k < n; ++k)
    if (rw[k].have_dense && !(rw[k].fast_vs_dense <= o.far_tolerance)) {
      printf("\nFAILED: at %zu panels the fast matrix is %.2e from the dense one, beyond the "
             "far-field tolerance %.0e\n",
             rw[k].panels, rw[k].fast_vs_dense, o.far_tolerance);
      return 1;
    }
  return 0;
usage:
  fprintf(stderr, "usage: pfam-panel-bench [--body ellipsoid|canopy] [--panels N1,N2,...] "
                  "[--dense-max N] [--symmetry] [--threads T] [--far-tolerance E] [--csv FILE] "
                  "[--svg FILE]\n");
  return 2;
}
