/*
 * pfam-fig6: Fig. 6 of Barrows (2002), the roll inertia about the roll
 * centre against the radius-to-span ratio R/b at AR = 3, from Eq. 53.
 *
 * The span is held at b = 3 (c = 1, t = 0.15) and the arc closes on it:
 * Theta = asin((b - t) / 2R), the span rule of canopy.h, from R/b = 1/2
 * upward. The flat wing's I_f11 (Eq. 37), the limit as R/b grows, is
 * drawn for reference.
 * Writes CSV and SVG, both or neither.
 *
 * usage: pfam-fig6 [--csv PATH] [--svg PATH] [--max-ratio X] [--points N]
 * Exit status: 0 success, 1 an output error, 2 a usage error.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <parafoil_am/parafoil_am.h>

#include "cli.h"
#include "failure.h"
#include "output.h"
#include "svgplot.h"

#define PROG "pfam-fig6"
#define MAXPTS 2001

static void usage(FILE *f)
{
  fprintf(f,
          "usage: " PROG " [--csv PATH] [--svg PATH] [--max-ratio X] [--points N]\n"
          "Fig. 6 of Barrows (2002): roll inertia about the roll centre vs R/b, AR = 3.\n"
          "Defaults: fig6.csv, fig6.svg, R/b from 0.5 to 5 (at most 1000), 400 points\n"
          "(2 to %d). Both files are written or neither; an empty PATH skips one.\n"
          "R/b is written, and the ticks labelled, with the digits that tell them\n"
          "apart (6 at least).\n"
          "Exit status: 0 success, 1 an output error, 2 a usage error.\n",
          MAXPTS);
}

static int usage_error(const char *fmt, const char *arg)
{
  return pfamp_cli_usage_line(PROG, fmt, arg);
}

/* the curves, for the CSV writer */
typedef struct fig {
  const double *ratio, *theta, *I11, *If11, *Jc11;
  int n;
  int digits; /* of R/b: enough to tell the rows apart (svg_digits) */
} fig;

static void put_csv(FILE *f, const void *ctx)
{
  const fig *g = (const fig *)ctx;
  int i;
  fprintf(f, "R_over_b,arc_half_angle_rad,I11_roll_centre,I_f11_flat,J_c11_confluence\n");
  for (i = 0; i < g->n; ++i)
    fprintf(f, "%.*g,%.9g,%.9g,%.9g,%.9g\n", g->digits, g->ratio[i], g->theta[i], g->I11[i],
            g->If11[i], g->Jc11[i]);
}

static void put_svg(FILE *f, const void *ctx)
{
  pfamp_svg_print(f, (const pfamp_svg_plot *)ctx);
}

int main(int argc, char **argv)
{
  static double ratio[MAXPTS], theta[MAXPTS], I11[MAXPTS], If11[MAXPTS], Jc11[MAXPTS];
  const char *csv = "fig6.csv", *svg = "fig6.svg";
  double max_ratio = 5.0, points = 400.0;
  pfamp_cli it;
  pfam_terms flat;
  pfam_canopy c;
  pfam_diag d = {0};
  int r, i, n, digits = 6;

  pfamp_output_init();
  pfamp_cli_init(&it, argc, argv);
  while ((r = pfamp_cli_next(&it)) != 0) {
    const char *val;
    if (r < 0)
      return pfamp_cli_bad_argument(PROG, &it);
    if (strcmp(it.name, "--help") == 0) {
      usage(stdout);
      return pfamp_output_stdout(PROG);
    }
    if (strcmp(it.name, "--csv") != 0 && strcmp(it.name, "--svg") != 0 &&
        strcmp(it.name, "--max-ratio") != 0 && strcmp(it.name, "--points") != 0)
      return usage_error("unknown option '%s'", it.name);
    val = pfamp_cli_value(&it);
    if (val == NULL)
      return usage_error("%s needs a value", it.name);
    if (strcmp(it.name, "--csv") == 0)
      csv = val;
    else if (strcmp(it.name, "--svg") == 0)
      svg = val;
    else if (strcmp(it.name, "--max-ratio") == 0) {
      if (!pfamp_cli_double(val, &max_ratio) || !(max_ratio > 0.5 && max_ratio <= 1e3))
        return usage_error("--max-ratio wants a number in (0.5, 1000], got '%s'", val);
    } else if (!pfamp_cli_double(val, &points) || !(points >= 2.0 && points <= MAXPTS) ||
               points != floor(points)) {
      return usage_error("--points wants a whole number from 2 to 2001, got '%s'", val);
    }
  }
  n = (int)points;

  /* the flat wing of Eq. 37, AR = 3 */
  if (pfam_canopy_make(3.0, 1.0, 0.15, 0.0, 0.0, &c, &d) != PFAM_OK ||
      pfam_flat_terms(&c, &flat, &d) != PFAM_OK)
    return pfamp_fail(PROG, &d, NULL);
  for (i = 0; i < n; ++i) {
    pfam_terms t;
    pfam_status s;
    pfam_canopy a;
    ratio[i] = 0.5 + (max_ratio - 0.5) * (double)i / (double)(n - 1);
    /* the arc that spans b with its tip caps: sin(Theta) = (b - t)/(2 R) */
    s = pfam_canopy_from_span_radius(c.span, c.chord, c.thickness, ratio[i] * c.span, &a, &d);
    if (s == PFAM_OK)
      s = pfam_arched_terms(&a, &t, &d);
    if (s != PFAM_OK) {
      char where[64];
      snprintf(where, sizeof where, PROG ": R/b = %g", ratio[i]);
      return pfamp_fail(where, &d, NULL);
    }
    theta[i] = a.arc_half_angle;
    I11[i] = t.I[0];
    If11[i] = flat.I[0];
    Jc11[i] = a.arc_radius * a.arc_radius * flat.m[1]; /* Eq. 45 */
  }
  /* R/b to the digits that tell the rows apart: 6 (%g's) unless they are
   * closer than that, as from 0.5 to 0.5000001 */
  for (i = 0; i < n; ++i) {
    const int dg = svg_digits(ratio[i], (max_ratio - 0.5) / (double)(n - 1));
    digits = dg > digits ? dg : digits;
  }

  {
    const pfamp_svg_series s[3] = {
        {"I11 about the roll centre (Eq. 53)", "#d62728", ratio, I11, n, 0},
        {"flat wing I_f11 (Eq. 37)", "#1f77b4", ratio, If11, n, 1},
        {"J_c11 = R^2 m_f22 (Eq. 45)", "#7f7f7f", ratio, Jc11, n, 1},
    };
    const pfamp_svg_panel p = {"roll inertia / rho [chord^5]", s, 3};
    const pfamp_svg_plot plot = {
        "Fig. 6 of Barrows (2002): roll inertia vs R/b, AR = 3 (b = 3, c = 1, "
        "t = 0.15)",
        "R / b", &p, 1};
    const fig g = {ratio, theta, I11, If11, Jc11, n, digits};
    pfamp_output_file files[2];
    size_t nf = 0;
    if (csv[0] != '\0') /* an empty path: that file is not wanted */
      files[nf++] = (pfamp_output_file){csv, put_csv, &g};
    if (svg[0] != '\0')
      files[nf++] = (pfamp_output_file){svg, put_svg, &plot};
    if (pfamp_output_files(PROG, files, nf) != 0)
      return 1;
    printf("pfam-fig6: %d points, R/b from 0.5 to %.*g; I11 = %.4g at R/b = 0.5, %.4g at %.*g "
           "(flat limit %.4g)",
           n, digits, max_ratio, I11[0], I11[n - 1], digits, max_ratio, flat.I[0]);
    pfamp_output_print_names("; wrote ", files, nf);
    printf("\n");
  }
  return pfamp_output_exit(PROG, 0);
}
