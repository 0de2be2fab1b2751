/*
 * pfam-fig6: Fig. 6 of Barrows (2002), the roll inertia about the roll
 * centre against the radius-to-span ratio R/b at AR = 3, from Eq. 53.
 *
 * The span is held at b = 3 (c = 1, t = 0.15) and the arc closes on it:
 * Theta = asin(b / 2R), from the semicircle (R/b = 1/2) upward. The flat
 * wing's I_f11 (Eq. 37), the limit as R/b grows, is drawn for reference.
 * Writes CSV and SVG.
 *
 * usage: pfam-fig6 [--csv PATH] [--svg PATH] [--max-ratio X] [--points N]
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <parafoil_am/parafoil_am.h>

#include "cli.h"
#include "svgplot.h"

#define PROG "pfam-fig6"
#define MAXPTS 2001

static int usage(FILE *f, int rc)
{
  fprintf(f, "usage: " PROG " [--csv PATH] [--svg PATH] [--max-ratio X] [--points N]\n"
             "Fig. 6 of Barrows (2002): roll inertia about the roll centre vs R/b, AR = 3.\n"
             "Defaults: fig6.csv, fig6.svg, R/b from 0.5 to 5, 400 points.\n");
  return rc;
}

int main(int argc, char **argv)
{
  static double ratio[MAXPTS], I11[MAXPTS], If11[MAXPTS], Jc11[MAXPTS];
  const char *csv = "fig6.csv", *svg = "fig6.svg";
  double max_ratio = 5.0, points = 400.0;
  pfam_cli it;
  pfam_terms flat;
  pfam_canopy c = pfam_canopy_make(3.0, 1.0, 0.15, 0.0, 0.0);
  FILE *f;
  int r, i, n;

  pfam_cli_init(&it, argc, argv);
  while ((r = pfam_cli_next(&it)) != 0) {
    const char *val;
    if (r < 0)
      return usage(stderr, 2);
    if (strcmp(it.name, "--help") == 0)
      return usage(stdout, 0);
    val = pfam_cli_value(&it);
    if (val == NULL)
      return usage(stderr, 2);
    if (strcmp(it.name, "--csv") == 0)
      csv = val;
    else if (strcmp(it.name, "--svg") == 0)
      svg = val;
    else if (strcmp(it.name, "--max-ratio") == 0) {
      if (!pfam_cli_double(val, &max_ratio) || !(max_ratio > 0.5 && max_ratio <= 1e3))
        return usage(stderr, 2);
    } else if (strcmp(it.name, "--points") == 0) {
      if (!pfam_cli_double(val, &points) || !(points >= 2.0 && points <= MAXPTS))
        return usage(stderr, 2);
    } else
      return usage(stderr, 2);
  }
  n = (int)points;

  if (pfam_flat_terms(&c, &flat) != PFAM_OK)
    return 1;
  for (i = 0; i < n; ++i) {
    pfam_terms t;
    pfam_status s;
    ratio[i] = 0.5 + (max_ratio - 0.5) * (double)i / (double)(n - 1);
    c.arc_radius = ratio[i] * c.span;
    c.arc_half_angle = asin(fmin(1.0, c.span / (2.0 * c.arc_radius)));
    s = pfam_arched_terms(&c, &t);
    if (s != PFAM_OK) {
      fprintf(stderr, PROG ": R/b = %g: %s\n", ratio[i], pfam_strerror(s));
      return 1;
    }
    I11[i] = t.I[0];
    If11[i] = flat.I[0];
    Jc11[i] = c.arc_radius * c.arc_radius * flat.m[1]; /* Eq. 45 */
  }

  if ((f = fopen(csv, "w")) == NULL) {
    fprintf(stderr, PROG ": cannot write %s\n", csv);
    return 1;
  }
  fprintf(f, "R_over_b,arc_half_angle_rad,I11_roll_centre,I_f11_flat,J_c11_confluence\n");
  for (i = 0; i < n; ++i)
    fprintf(f, "%.6g,%.9g,%.9g,%.9g,%.9g\n", ratio[i], asin(fmin(1.0, 0.5 / ratio[i])), I11[i],
            If11[i], Jc11[i]);
  if (fclose(f) != 0) {
    fprintf(stderr, PROG ": cannot write %s\n", csv);
    return 1;
  }
  {
    const svg_series s[3] = {
        {"I11 about the roll centre (Eq. 53)", "#d62728", ratio, I11, n, 0},
        {"flat wing I_f11 (Eq. 37)", "#1f77b4", ratio, If11, n, 1},
        {"J_c11 = R^2 m_f22 (Eq. 45)", "#7f7f7f", ratio, Jc11, n, 1},
    };
    const svg_panel p = {"roll inertia / rho [chord^5]", s, 3};
    if (svg_write(svg, "Fig. 6 of Barrows (2002): roll inertia vs R/b, AR = 3 (b = 3, c = 1, "
                       "t = 0.15)",
                  "R / b", &p, 1) != 0) {
      fprintf(stderr, PROG ": cannot write %s\n", svg);
      return 1;
    }
  }
  printf("pfam-fig6: %d points, R/b from 0.5 to %g; I11 = %.4g at R/b = 0.5, %.4g at %g "
         "(flat limit %.4g); wrote %s and %s\n",
         n, max_ratio, I11[0], I11[n - 1], max_ratio, flat.I[0], csv, svg);
  return 0;
}
