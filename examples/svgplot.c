/*
 * svgplot.c: minimal SVG line plots (see svgplot.h).
 */
#include "svgplot.h"

#include <math.h>
#include <stdio.h>

#define W 1000.0
#define PH 230.0 /* panel height */
#define ML 90.0  /* margins */
#define MR 300.0
#define MT 50.0
#define GAP 40.0

#define MAXTICKS 100 /* a bound on the tick loops, whatever the data */

/* drawn: finite and small enough that differences of two cannot overflow */
static int plottable(double v)
{
  return isfinite(v) && fabs(v) <= 1e300;
}

/* a "nice" tick step for the range */
static double tick_step(double span)
{
  const double raw = span / 5.0, p = pow(10.0, floor(log10(raw))), f = raw / p;
  const double step = (f < 1.5 ? 1.0 : f < 3.5 ? 2.0 : f < 7.5 ? 5.0 : 10.0) * p;
  return isfinite(step) && step > 0.0 ? step : span; /* a guard: range() keeps spans >= 1e-290 */
}

static void range(const svg_series *s, int ns, int use_x, double *lo, double *hi)
{
  int i, k;
  *lo = (double)INFINITY;
  *hi = -(double)INFINITY;
  for (k = 0; k < ns; ++k)
    for (i = 0; i < s[k].n; ++i) {
      const double v = use_x ? s[k].x[i] : s[k].y[i];
      if (plottable(v)) {
        *lo = v < *lo ? v : *lo;
        *hi = v > *hi ? v : *hi;
      }
    }
  if (!(*hi - *lo >= 1e-290)) { /* empty or flat: a band around it */
    const double mid = isfinite(*lo) ? *lo : 0.0, half = fmax(1.0, 1e-6 * fabs(mid));
    *lo = mid - half;
    *hi = mid + half;
  }
}

void svg_print(FILE *f, const svg_plot *plot)
{
  const svg_panel *panels = plot->panels;
  const int npanels = plot->npanels;
  double x0, x1, dx;
  int p, k, i;
  const double H = MT + npanels * (PH + GAP) + 30.0;
  /* the shared x range */
  x0 = (double)INFINITY;
  x1 = -(double)INFINITY;
  for (p = 0; p < npanels; ++p) {
    double lo, hi;
    range(panels[p].series, panels[p].nseries, 1, &lo, &hi);
    x0 = lo < x0 ? lo : x0;
    x1 = hi > x1 ? hi : x1;
  }
  dx = tick_step(x1 - x0);
  fprintf(f,
          "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%.0f\" height=\"%.0f\" "
          "viewBox=\"0 0 %.0f %.0f\" font-family=\"sans-serif\" font-size=\"13\">\n"
          "<rect width=\"100%%\" height=\"100%%\" fill=\"#fff\"/>\n"
          "<text x=\"%.0f\" y=\"28\" font-size=\"16\" font-weight=\"bold\">%s</text>\n",
          W, H, W, H, ML, plot->title);
  for (p = 0; p < npanels; ++p) {
    const svg_panel *pp = &panels[p];
    const double top = MT + p * (PH + GAP), left = ML, right = W - MR, bottom = top + PH;
    double y0, y1, dy, nt, i0;
    range(pp->series, pp->nseries, 0, &y0, &y1);
    dy = tick_step(y1 - y0);
    y0 = floor(y0 / dy) * dy;
    y1 = ceil(y1 / dy) * dy;
#define PX(v) (left + ((v) - x0) / (x1 - x0) * (right - left))
#define PY(v) (bottom - ((v) - y0) / (y1 - y0) * (bottom - top))
    fprintf(f, "<rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"%.1f\" fill=\"none\" "
               "stroke=\"#444\"/>\n",
            left, top, right - left, PH);
    nt = floor((y1 - y0) / dy + 0.5);
    for (k = 0; k <= MAXTICKS && k <= nt; ++k) {
      const double yt = y0 + k * dy;
      const double yy = PY(yt), v = fabs(yt) < 1e-9 * dy ? 0.0 : yt;
      fprintf(f, "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"#e4e4e4\"/>\n",
              left, yy, right, yy);
      fprintf(f, "<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"end\">%g</text>\n", left - 6.0,
              yy + 4.0, v);
    }
    i0 = ceil(x0 / dx);
    for (k = 0; k <= MAXTICKS && (i0 + k) * dx <= x1 + 1e-9 * dx; ++k) {
      const double xt = (i0 + k) * dx;
      const double xx = PX(xt), v = fabs(xt) < 1e-9 * dx ? 0.0 : xt;
      fprintf(f, "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"#e4e4e4\"/>\n",
              xx, top, xx, bottom);
      fprintf(f, "<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"middle\">%g</text>\n", xx,
              bottom + 16.0, v);
    }
    fprintf(f, "<text transform=\"translate(%.1f,%.1f) rotate(-90)\" text-anchor=\"middle\">%s"
               "</text>\n",
            left - 58.0, top + PH / 2.0, pp->ylabel);
    for (k = 0; k < pp->nseries; ++k) {
      const svg_series *s = &pp->series[k];
      int pen = 0;
      fprintf(f, "<path fill=\"none\" stroke=\"%s\" stroke-width=\"1.8\"%s d=\"", s->color,
              s->dashed ? " stroke-dasharray=\"6 4\"" : "");
      for (i = 0; i < s->n; ++i) {
        if (!plottable(s->x[i]) || !plottable(s->y[i])) {
          pen = 0;
          continue;
        }
        fprintf(f, "%c%.2f,%.2f ", pen ? 'L' : 'M', PX(s->x[i]), PY(s->y[i]));
        pen = 1;
      }
      fprintf(f, "\"/>\n");
      fprintf(f, "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"%s\" "
                 "stroke-width=\"2.5\"%s/>\n",
              right + 14.0, top + 16.0 + 20.0 * k, right + 40.0, top + 16.0 + 20.0 * k, s->color,
              s->dashed ? " stroke-dasharray=\"6 4\"" : "");
      fprintf(f, "<text x=\"%.1f\" y=\"%.1f\">%s</text>\n", right + 46.0, top + 20.0 + 20.0 * k,
              s->label);
    }
#undef PX
#undef PY
  }
  fprintf(f, "<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"middle\">%s</text>\n",
          ML + (W - MR - ML) / 2.0, H - 8.0, plot->xlabel);
  fprintf(f, "</svg>\n");
}

int svg_write(const char *path, const char *title, const char *xlabel, const svg_panel *panels,
              int npanels)
{
  const svg_plot plot = {title, xlabel, panels, npanels};
  FILE *f = fopen(path, "w");
  int bad;
  if (f == NULL)
    return -1;
  svg_print(f, &plot);
  bad = fflush(f) != 0 || ferror(f);
  return fclose(f) == 0 && !bad ? 0 : -1;
}
