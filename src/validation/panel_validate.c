/*
 * pfam-panel-validate: the accuracy and cost of the panel module at about
 * 2000 and 8000 panels, which is too slow for CI. Prints the Markdown tables
 * of docs/validation.md and exits 1 if any target is missed.
 *
 * usage: pfam-panel-validate [--quick] [--fig6 CSV SVG]
 *   --quick  skip the 8000-panel runs (for a first look; the 8000-panel and
 *            Richardson targets are then not checked)
 *   --fig6   also Fig. 6 from the panel code, as CSV and SVG (both or
 *            neither, checked before the runs)
 * Exit status: 0 every target met, 1 a target missed, a failed solve or an
 * output error (standard output is checked), 2 a usage error.
 *
 * References: the exact ellipsoid (pfam_ellipsoid_matrix, Lamb sec. 373);
 * the VSAERO columns of Tables 1 and 2 of Barrows (2002); Eq. 45 and
 * Eq. 53 of the same paper.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <parafoil_am/panel.h>
#include <parafoil_am/parafoil_am.h>

#include "eight_terms.h"
#include "failure.h"
#include "output.h"
#include "svgplot.h"

#define PROG "pfam-panel-validate"

static int failures;

static void target(int ok, const char *what)
{
  if (!ok) {
    printf("\n**TARGET MISSED: %s**\n", what);
    ++failures;
  }
}

/* A computation that cannot go on, what failed and the library's line
 * (d): exit status 1, not 2 (a usage error). */
static void die(const char *what, const pfam_diag *d)
{
  char where[128];
  (void)snprintf(where, sizeof where, PROG ": %s", what);
  exit(pfamp_fail(where, d, NULL));
}

static pfam_panel_result solve_with(const pfam_mesh *m, const double ref[3], int symmetry,
                                    pfam_panel_engine engine)
{
  pfam_panel_options o;
  pfam_panel_result r;
  pfam_diag d = {0};
  d.index_base = 1;
  if (pfam_panel_options_init(&o, sizeof o, &d) != PFAM_OK ||
      pfam_panel_result_init(&r, sizeof r, &d) != PFAM_OK)
    die("pfam_panel_solve", &d);
  o.symmetry = symmetry;
  o.engine = engine;
  if (pfam_panel_solve(m, ref, 1.0, &o, &r, &d) != PFAM_OK)
    die("pfam_panel_solve", &d);
  return r;
}

/* the default engine: chosen by size */
static pfam_panel_result solve(const pfam_mesh *m, const double ref[3], int symmetry)
{
  return solve_with(m, ref, symmetry, PFAM_ENGINE_AUTO);
}

static pfam_mesh ell_mesh(const double ax[3], size_t na, size_t nl)
{
  pfam_mesh m;
  pfam_diag d = {0};
  int polar = 0, k;
  for (k = 1; k < 3; ++k) /* the polar axis along the longest semi-axis */
    if (ax[k] > ax[polar])
      polar = k;
  if (pfam_mesh_ellipsoid(ax, polar, na, nl, &m, &d) != PFAM_OK)
    die("pfam_mesh_ellipsoid", &d);
  return m;
}

/* the paper's ellipse, na faces around, ns along and nt rings on each cap */
static pfam_mesh canopy_mesh(const pfam_canopy *c, size_t na, size_t ns, size_t nt)
{
  pfam_canopy_mesh_options mo;
  pfam_mesh m;
  pfam_diag d = {0};
  if (pfam_canopy_mesh_options_init(&mo, sizeof mo, &d) != PFAM_OK)
    die("pfam_canopy_mesh_options_init", &d);
  mo.panels = 0;
  mo.n_around = na;
  mo.n_span = ns;
  mo.n_tip = nt;
  if (pfam_mesh_canopy(c, &mo, &m, &d) != PFAM_OK)
    die("pfam_mesh_canopy", &d);
  return m;
}

/* a canopy of the paper's constants, or exit 1 */
static pfam_canopy canopy(double b, double c, double t, double R, double theta)
{
  pfam_canopy k;
  pfam_diag d = {0};
  if (pfam_canopy_make(b, c, t, R, theta, &k, &d) != PFAM_OK)
    die("pfam_canopy_make", &d);
  return k;
}

static double pct(double got, double want)
{
  return 100.0 * (got / want - 1.0);
}

static void sphere_table(void)
{
  static const size_t res[][2] = {{16, 12}, {32, 24}, {48, 36}, {64, 48}, {80, 64}};
  const double ax[3] = {1, 1, 1}, zero[3] = {0, 0, 0};
  const double exact = 2.0 / 3.0 * 3.14159265358979323846;
  double last = 0.0;
  size_t k;
  printf("\n### Sphere, radius 1 (exact m = 2 pi / 3)\n\n");
  printf("| panels | m11 (polar axis) | m22 | m33 | worst | time [s] | memory [MB] |\n");
  printf("|---|---|---|---|---|---|---|\n");
  for (k = 0; k < sizeof res / sizeof res[0]; ++k) {
    pfam_mesh m = ell_mesh(ax, res[k][0], res[k][1]);
    pfam_panel_result r = solve(&m, zero, 0);
    double worst = 0.0;
    int i;
    for (i = 0; i < 3; ++i)
      worst = fmax(worst, fabs(pct(r.A.m[i][i], exact)));
    printf("| %zu | %+.3f%% | %+.3f%% | %+.3f%% | %.3f%% | %.2f | %.0f |\n", r.panels,
           pct(r.A.m[0][0], exact), pct(r.A.m[1][1], exact), pct(r.A.m[2][2], exact), worst,
           r.seconds, (double)r.bytes / 1e6);
    last = worst;
    pfam_mesh_free(&m);
  }
  target(last < 0.2, "sphere within 0.2% at about 5000 panels");
}

static void ellipsoid_table(const double ax[3], int quick)
{
  const double zero[3] = {0, 0, 0};
  static const char *const names[6] = {"m11", "m22", "m33", "I11", "I22", "I33"};
  pfam_mat6 E, R;
  pfam_mesh m1 = ell_mesh(ax, 48, 40), m2;
  pfam_panel_result r1 = solve(&m1, zero, 0), r2;
  pfam_diag d = {0};
  double w1 = 0.0, w2 = 0.0, wr = 0.0, off = 0.0;
  int i, j;
  if (pfam_ellipsoid_matrix(ax, 1.0, &E, &d) != PFAM_OK)
    die("pfam_ellipsoid_matrix", &d);
  if (!quick) {
    m2 = ell_mesh(ax, 96, 80);
    r2 = solve(&m2, zero, 0);
    if (pfam_panel_richardson(&r1.A, (double)r1.panels, &r2.A, (double)r2.panels, 1.0, &R, &d) !=
        PFAM_OK)
      die("pfam_panel_richardson", &d);
  }
  printf("\n### Ellipsoid (%g, %g, %g)\n\n", ax[0], ax[1], ax[2]);
  printf("| term | exact | %zu panels | %s | %s |\n", r1.panels, quick ? "-" : "7680 panels",
         quick ? "-" : "Richardson");
  printf("|---|---|---|---|---|\n");
  for (i = 0; i < 6; ++i) {
    const double e1 = pct(r1.A.m[i][i], E.m[i][i]);
    w1 = fmax(w1, fabs(e1));
    if (!quick) {
      const double e2 = pct(r2.A.m[i][i], E.m[i][i]), er = pct(R.m[i][i], E.m[i][i]);
      w2 = fmax(w2, fabs(e2));
      wr = fmax(wr, fabs(er));
      printf("| %s | %.6g | %+.3f%% | %+.3f%% | %+.4f%% |\n", names[i], E.m[i][i], e1, e2, er);
    } else {
      printf("| %s | %.6g | %+.3f%% | - | - |\n", names[i], E.m[i][i], e1);
    }
    for (j = 0; j < 6; ++j)
      if (i != j)
        off = fmax(off, fabs(r1.A.m[i][j]) / E.m[i < 3 ? 2 : 5][i < 3 ? 2 : 5]);
  }
  printf("\nlargest off-diagonal term relative to the diagonal: %.1e; asymmetry %.1e; "
         "%.2f s and %.0f MB at %zu panels",
         off, r1.asymmetry, r1.seconds, (double)r1.bytes / 1e6, r1.panels);
  if (!quick)
    printf(", %.2f s and %.0f MB at %zu", r2.seconds, (double)r2.bytes / 1e6, r2.panels);
  printf("\n");
  target(w1 < 1.0, "ellipsoid within 1% at about 2000 panels");
  target(off < 1e-9, "ellipsoid off-diagonal terms near 0");
  if (!quick) {
    target(w2 < 0.3, "ellipsoid within 0.3% at about 8000 panels");
    target(wr < 0.05, "ellipsoid within 0.05% after Richardson");
    pfam_mesh_free(&m2);
  }
  pfam_mesh_free(&m1);
}

/* the VSAERO columns of Tables 1 and 2 */
static const double vs_flat[6] = {0.0466, 0.0176, 1.94, 1.041, 0.0646, 0.0257};
static const double vs_arch[8] = {0.0503, 0.206, 1.90, 0.104, 0.0624, 0.0379, 2.38, 0.172};

/* the eight parameters of a matrix about c (eight_terms.h), or exit 1 */
static void eight(const pfam_mat6 *A, double t[8])
{
  pfam_diag d = {0};
  if (eight_terms(A, t, &d) != 0)
    die("the eight terms of a matrix", &d);
}

/* The paper's arched wing as its panel code saw it: R = 2.5 and Theta =
 * 0.611, so that it spans b = 2 R sin(Theta) + t = 3.018 across its caps
 * ("almost exactly 3"); the parametric model takes the printed b = 3, which
 * is within the 5% the span check allows. */
static pfam_canopy vsaero_arched(void)
{
  return canopy(2.0 * 2.5 * sin(0.611) + 0.15, 1.0, 0.15, 2.5, 0.611);
}

static void wings(double *R2mf22)
{
  static const char *const names[8] = {"m11", "m22", "m33", "I11", "I22", "I33", "a_pc", "a_rc"};
  const double zero[3] = {0, 0, 0};
  pfam_canopy flat = canopy(3.0, 1.0, 0.15, 0.0, 0.0);
  pfam_canopy arch = canopy(3.0, 1.0, 0.15, 2.5, 0.611), meshed = vsaero_arched();
  pfam_mesh mf = canopy_mesh(&flat, 40, 40, 4), mfc = canopy_mesh(&flat, 20, 20, 2);
  pfam_mesh ma = canopy_mesh(&meshed, 40, 40, 4), mac = canopy_mesh(&meshed, 20, 20, 2);
  pfam_panel_result rf = solve(&mf, zero, 1), rfc = solve(&mfc, zero, 1);
  pfam_panel_result ra = solve(&ma, zero, 1), rac = solve(&mac, zero, 1);
  pfam_mat6 Rf, Ra;
  pfam_terms pf, pa;
  pfam_diag d = {0};
  double ta[8], tr[8], worst = 0.0;
  int i;
  if (pfam_panel_richardson(&rfc.A, (double)rfc.panels, &rf.A, (double)rf.panels, 1.0, &Rf, &d) ||
      pfam_panel_richardson(&rac.A, (double)rac.panels, &ra.A, (double)ra.panels, 1.0, &Ra, &d) ||
      pfam_flat_terms(&flat, &pf, &d) || pfam_arched_terms(&arch, &pa, &d))
    die("the wings' Richardson or parametric terms", &d);

  printf("\n### The flat wing (Table 1), about its centroid: %zu panels, symmetry plane\n\n",
         rf.panels);
  printf("| term | VSAERO | panel, %zu | Richardson (%zu, %zu) | panel vs VSAERO | "
         "approximation (Eqs. 34-39) |\n",
         rf.panels, rfc.panels, rf.panels);
  printf("|---|---|---|---|---|---|\n");
  for (i = 0; i < 6; ++i) {
    const double got = rf.A.m[i][i];
    const double app = i < 3 ? pf.m[i] : pf.I[i - 3];
    worst = fmax(worst, fabs(pct(got, vs_flat[i])));
    printf("| %s | %.4g | %.5g | %.5g | %+.1f%% | %.4g |\n", names[i], vs_flat[i], got, Rf.m[i][i],
           pct(got, vs_flat[i]), app);
  }
  target(worst < 3.0, "flat wing within a few percent of VSAERO");

  eight(&ra.A, ta);
  eight(&Ra, tr);
  worst = 0.0;
  printf("\n### The arched wing (Table 2), about the confluence point: %zu panels, "
         "symmetry plane\n\n",
         ra.panels);
  printf("| term | VSAERO | panel, %zu | Richardson (%zu, %zu) | panel vs VSAERO | "
         "approximation (Eqs. 43-55) |\n",
         ra.panels, rac.panels, ra.panels);
  printf("|---|---|---|---|---|---|\n");
  for (i = 0; i < 8; ++i) {
    const double app = i < 3 ? pa.m[i] : i < 6 ? pa.I[i - 3] : i == 6 ? pa.a_pc : pa.a_rc;
    worst = fmax(worst, fabs(pct(ta[i], vs_arch[i])));
    printf("| %s | %.4g | %.5g | %.5g | %+.1f%% | %.4g |\n", names[i], vs_arch[i], ta[i], tr[i],
           pct(ta[i], vs_arch[i]), app);
  }
  target(worst < 3.0, "arched wing within a few percent of VSAERO");

  /* Eq. 45: the arched wing rolling about c against the flat wing sliding */
  *R2mf22 = 2.5 * 2.5 * rf.A.m[1][1];
  printf("\nEq. 45: J_c11 of the arched wing = %.5f; R^2 m_f22 of the flat wing = %.5f "
         "(difference %.5f; Richardson: %.5f and %.5f)\n",
         ra.A.m[3][3], *R2mf22, ra.A.m[3][3] - *R2mf22, Ra.m[3][3], 2.5 * 2.5 * Rf.m[1][1]);
  target(fabs(ra.A.m[3][3] - *R2mf22) < 5e-4, "Eq. 45 to three decimal places");
  pfam_mesh_free(&mf);
  pfam_mesh_free(&mfc);
  pfam_mesh_free(&ma);
  pfam_mesh_free(&mac);
}

/* The paper's two wings by the fast method at 1920 and 7680 panels (the
 * symmetry plane): against the dense method and VSAERO, and Richardson
 * from the two fast results. */
static void fast_wings(void)
{
  static const char *const names[8] = {"m11", "m22", "m33", "I11", "I22", "I33", "a_pc", "a_rc"};
  const double zero[3] = {0, 0, 0};
  const pfam_canopy wings[2] = {canopy(3.0, 1.0, 0.15, 0.0, 0.0), vsaero_arched()};
  int w, i;
  for (w = 0; w < 2; ++w) {
    pfam_mesh m1 = canopy_mesh(&wings[w], 40, 40, 4), m2 = canopy_mesh(&wings[w], 80, 80, 8);
    pfam_panel_result f1 = solve_with(&m1, zero, 1, PFAM_ENGINE_FAST);
    pfam_panel_result d1 = solve_with(&m1, zero, 1, PFAM_ENGINE_DENSE_GMRES);
    pfam_panel_result f2 = solve_with(&m2, zero, 1, PFAM_ENGINE_FAST);
    pfam_mat6 R;
    pfam_diag d = {0};
    double tf[8], td[8], tr[8], worst = 0.0, diff = 0.0;
    const int n = w == 0 ? 6 : 8;
    if (pfam_panel_richardson(&f1.A, (double)f1.panels, &f2.A, (double)f2.panels, 1.0, &R, &d))
      die("pfam_panel_richardson", &d);
    if (w == 0) {
      for (i = 0; i < 6; ++i) {
        tf[i] = f1.A.m[i][i];
        td[i] = d1.A.m[i][i];
        tr[i] = R.m[i][i];
      }
    } else {
      eight(&f1.A, tf);
      eight(&d1.A, td);
      eight(&R, tr);
    }
    printf("\n### The %s wing (Table %d) by the fast method, symmetry plane\n\n",
           w == 0 ? "flat" : "arched", w + 1);
    printf("| term | VSAERO | fast, %zu | fast vs dense | fast, %zu | Richardson (fast) | "
           "Richardson vs VSAERO |\n|---|---|---|---|---|---|---|\n",
           f1.panels, f2.panels);
    for (i = 0; i < n; ++i) {
      const double vs = w == 0 ? vs_flat[i] : vs_arch[i];
      double t2[8];
      if (w == 0)
        t2[i] = f2.A.m[i][i];
      else
        eight(&f2.A, t2);
      diff = fmax(diff, fabs(tf[i] / td[i] - 1.0));
      worst = fmax(worst, fabs(pct(tr[i], vs)));
      printf("| %s | %.4g | %.5g | %.1e | %.5g | %.5g | %+.1f%% |\n", names[i], vs, tf[i],
             tf[i] / td[i] - 1.0, t2[i], tr[i], pct(tr[i], vs));
    }
    printf("\n%s: %.2f s and %.0f MB at %zu panels (dense: %.2f s, %.0f MB); %.2f s and "
           "%.0f MB at %zu\n",
           w == 0 ? "flat" : "arched", f1.seconds, (double)f1.bytes / 1e6, f1.panels, d1.seconds,
           (double)d1.bytes / 1e6, f2.seconds, (double)f2.bytes / 1e6, f2.panels);
    target(diff < 1e-4, "the fast method within 1e-4 of dense on the paper's wing");
    target(worst < 3.0, "Richardson of the fast method within a few percent of VSAERO");
    pfam_mesh_free(&m1);
    pfam_mesh_free(&m2);
  }
}

static void cost_table(int quick)
{
  static const size_t na[] = {20, 40, 60, 80};
  const double zero[3] = {0, 0, 0};
  pfam_canopy arch = vsaero_arched();
  size_t k;
  printf("\n### Cost against N (the arched canopy, GMRES, the default method)\n\n");
  printf("| panels | symmetry plane | method | assembly [s] | solve [s] | total [s] | "
         "GMRES iterations | memory [MB] | m22 | I11 about c |\n");
  printf("|---|---|---|---|---|---|---|---|---|---|\n");
  for (k = 0; k < sizeof na / sizeof na[0]; ++k) {
    int sym;
    if (quick && na[k] > 40)
      break;
    for (sym = 0; sym < 2; ++sym) {
      pfam_mesh m = canopy_mesh(&arch, na[k], na[k], na[k] / 10);
      pfam_panel_result r = solve(&m, zero, sym);
      printf("| %zu | %s | %s | %.2f | %.2f | %.2f | %d | %.0f | %.5f | %.5f |\n", r.panels,
             sym ? "yes" : "no", r.engine == PFAM_ENGINE_FAST ? "fast" : "dense",
             r.seconds_assembly, r.seconds_solve, r.seconds, r.iterations, (double)r.bytes / 1e6,
             r.A.m[1][1], r.A.m[3][3]);
      if (na[k] == 40 && !sym)
        target(r.seconds < 1.5, "about 2000 panels in under 1.5 s");
      if (na[k] == 80 && !sym)
        target(r.seconds < 60.0, "about 8000 panels in under 60 s");
      pfam_mesh_free(&m);
    }
  }
}

enum { NPT = 11 };

/* the curves of Fig. 6, for the writers */
typedef struct fig6_curves {
  double x[NPT], eq53[NPT], panel[NPT], flat[NPT];
  pfamp_svg_series s[3];
  pfamp_svg_panel p;
  pfamp_svg_plot plot;
} fig6_curves;

static void put_fig6_csv(FILE *f, const void *ctx)
{
  const fig6_curves *g = (const fig6_curves *)ctx;
  int i;
  fprintf(f, "R_over_b,I11_panel,I11_eq53,I_f11_flat_panel\n");
  for (i = 0; i < NPT; ++i)
    fprintf(f, "%.6g,%.9g,%.9g,%.9g\n", g->x[i], g->panel[i], g->eq53[i], g->flat[i]);
}

static void put_fig6_svg(FILE *f, const void *ctx)
{
  pfamp_svg_print(f, &((const fig6_curves *)ctx)->plot);
}

/* Fig. 6 from the panel code, beside Eq. 53: b = 3, c = 1, t = 0.15, and
 * the arc that spans b with its caps, sin(Theta) = (b - t)/(2R), for both.
 * Writes files[0] (the CSV) and files[1] (the SVG), both or neither;
 * returns 0, or 1 after the message of an output error. */
static int fig6(pfamp_output_file files[2])
{
  static const double ratios[NPT] = {0.5, 0.6, 0.7, 0.8333, 1.0, 1.25, 1.5, 2.0, 2.5, 3.0, 4.0};
  static fig6_curves g;
  double *x = g.x, *eq53 = g.eq53, *panel = g.panel, *flat = g.flat;
  const double zero[3] = {0, 0, 0};
  pfam_terms ft;
  pfam_canopy fc = canopy(3.0, 1.0, 0.15, 0.0, 0.0);
  pfam_diag d = {0};
  int i;
  if (pfam_flat_terms(&fc, &ft, &d) != PFAM_OK)
    die("pfam_flat_terms", &d);
  {
    pfam_mesh m = canopy_mesh(&fc, 40, 40, 4);
    pfam_panel_result r = solve(&m, zero, 1);
    for (i = 0; i < NPT; ++i)
      flat[i] = r.A.m[3][3];
    pfam_mesh_free(&m);
  }
  printf("\n### Fig. 6 extended: I11 about the roll centre, panel code (1920 panels) and "
         "Eq. 53\n\n| R/b | Theta [rad] | panel | Eq. 53 | Eq. 53 vs panel "
         "|\n|---|---|---|---|---|\n");
  for (i = 0; i < NPT; ++i) {
    pfam_canopy c;
    pfam_terms t;
    pfam_mesh m;
    pfam_panel_result r;
    double e[8];
    if (pfam_canopy_from_span_radius(3.0, 1.0, 0.15, 3.0 * ratios[i], &c, &d) != PFAM_OK ||
        pfam_arched_terms(&c, &t, &d) != PFAM_OK)
      die("a Fig. 6 canopy", &d);
    m = canopy_mesh(&c, 40, 40, 4);
    r = solve(&m, zero, 1);
    eight(&r.A, e);
    x[i] = ratios[i];
    eq53[i] = t.I[0];
    panel[i] = e[3];
    printf("| %.4g | %.4f | %.5f | %.5f | %+.0f%% |\n", ratios[i], c.arc_half_angle, e[3], t.I[0],
           pct(t.I[0], e[3]));
    pfam_mesh_free(&m);
  }
  g.s[0] = (pfamp_svg_series){"panel code, 1920 panels", "#1f77b4", x, panel, NPT, 0};
  g.s[1] = (pfamp_svg_series){"Eq. 53", "#d62728", x, eq53, NPT, 0};
  g.s[2] = (pfamp_svg_series){"flat wing, panel code", "#7f7f7f", x, flat, NPT, 1};
  g.p = (pfamp_svg_panel){"I11 about the roll centre / rho", g.s, 3};
  g.plot = (pfamp_svg_plot){"Fig. 6 extended: roll inertia about the roll centre, AR = 3", "R / b",
                            &g.p, 1};
  files[0].write = put_fig6_csv;
  files[0].ctx = &g;
  files[1].write = put_fig6_svg;
  files[1].ctx = &g;
  return pfamp_output_files(PROG, files, 2);
}

static void usage(FILE *f)
{
  fprintf(f, "usage: " PROG " [--quick] [--fig6 CSV SVG]\n"
             "The panel module at about 2000 and 8000 panels against the exact ellipsoid\n"
             "and the VSAERO columns of Barrows (2002): the tables of docs/validation.md.\n"
             "  --quick          skip the 8000-panel runs and their targets\n"
             "  --fig6 CSV SVG   also Fig. 6 from the panel code (both files or neither)\n"
             "Exit status: 0 every target met, 1 a target missed, a failed solve or an\n"
             "output error, 2 a usage error.\n");
}

static int usage_error(const char *fmt, const char *arg)
{
  fprintf(stderr, PROG ": ");
  fprintf(stderr, fmt, arg);
  fprintf(stderr, "; see --help\n");
  return 2;
}

int main(int argc, char **argv)
{
  const double e1[3] = {3, 2, 1}, e2[3] = {1.5, 0.5, 0.075};
  pfamp_output_file files[2] = {{NULL, NULL, NULL}, {NULL, NULL, NULL}};
  double R2mf22;
  int quick = 0, i;
  pfamp_output_init();
  for (i = 1; i < argc; ++i) {
    if (strcmp(argv[i], "--help") == 0) {
      usage(stdout);
      return pfamp_output_stdout(PROG);
    } else if (strcmp(argv[i], "--quick") == 0) {
      if (quick)
        return usage_error("%s given twice", argv[i]);
      quick = 1;
    } else if (strcmp(argv[i], "--fig6") == 0) {
      if (files[0].path != NULL)
        return usage_error("%s given twice", argv[i]);
      if (i + 2 >= argc)
        return usage_error("%s wants two paths, CSV and SVG", argv[i]);
      files[0].path = argv[++i];
      files[1].path = argv[++i];
    } else {
      return usage_error(strncmp(argv[i], "--", 2) == 0 ? "unknown option '%s'"
                                                        : "unexpected argument '%s'",
                         argv[i]);
    }
  }
  /* what the run cannot write, before the minutes it takes */
  if (files[0].path != NULL) {
    for (i = 0; i < 2; ++i) {
      files[i].write = put_fig6_csv; /* not called by the check */
      files[i].ctx = NULL;
    }
    if (pfamp_output_check(PROG, files, 2) != 0)
      return 1;
  }
  printf("## Panel method validation (parafoil_am %s)\n", pfam_version());
  if (pfamp_output_stdout(PROG) != 0) /* a standard output that takes nothing, found now */
    return 1;
  sphere_table();
  ellipsoid_table(e1, quick);
  ellipsoid_table(e2, quick);
  wings(&R2mf22);
  if (!quick)
    fast_wings();
  cost_table(quick);
  if (files[0].path != NULL && fig6(files) != 0)
    return pfamp_output_exit(PROG, 1);
  printf("\n%s: %d target%s missed\n", failures ? "FAILED" : "passed", failures,
         failures == 1 ? "" : "s");
  return pfamp_output_exit(PROG, failures ? 1 : 0);
}
