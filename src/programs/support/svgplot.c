/*
 * svgplot.c: minimal SVG line plots (see svgplot.h).
 */
#include "svgplot.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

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

int svg_digits(double v, double step)
{
  char buf[64];
  int p;
  for (p = 6; p < 17; ++p) {
    snprintf(buf, sizeof buf, "%.*g", p, v);
    if (fabs(strtod(buf, NULL) - v) <= 1e-3 * step)
      break;
  }
  return p;
}

/* a "nice" tick step for the range */
static double tick_step(double span)
{
  const double raw = span / 5.0, p = pow(10.0, floor(log10(raw))), f = raw / p;
  const double step = (f < 1.5 ? 1.0 : f < 3.5 ? 2.0 : f < 7.5 ? 5.0 : 10.0) * p;
  return isfinite(step) && step > 0.0 ? step : span; /* a guard: range() keeps spans >= 1e-290 */
}

/* a panel's x window: the points it draws and scales to */
typedef struct window {
  double lo, hi;
} window;

static int inside(const window *w, double x)
{
  return x >= w->lo && x <= w->hi;
}

/* The range of x (use_x) or y over the plottable points whose x is in w. */
static void range(const pfamp_svg_series *s, int ns, int use_x, const window *w, double *lo,
                  double *hi)
{
  int i, k;
  *lo = (double)INFINITY;
  *hi = -(double)INFINITY;
  for (k = 0; k < ns; ++k)
    for (i = 0; i < s[k].n; ++i) {
      const double v = use_x ? s[k].x[i] : s[k].y[i];
      if (plottable(v) && plottable(s[k].x[i]) && inside(w, s[k].x[i])) {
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

/* point i of s is drawn in w, and so are its neighbours, for the line
 * that leaves the frame (clipped) */
static int point_in(const pfamp_svg_series *s, int i, const window *w)
{
  return i >= 0 && i < s->n && plottable(s->x[i]) && plottable(s->y[i]) && inside(w, s->x[i]);
}

void pfamp_svg_print(FILE *f, const pfamp_svg_plot *plot)
{
  pfamp_svg_print_ex(f, plot, NULL);
}

void pfamp_svg_print_ex(FILE *f, const pfamp_svg_plot *plot, const pfamp_svg_extras *ex)
{
  static const window all = {-(double)INFINITY, (double)INFINITY};
  const pfamp_svg_panel *panels = plot->panels;
  const int npanels = plot->npanels;
  const double ph = ex != NULL && ex->panel_height > 0.0 ? ex->panel_height : PH;
  double sx0, sx1, cap = 0.0;
  int p, k, i;
  double H;
  if (ex != NULL && ex->views != NULL)
    for (p = 0; p < npanels; ++p)
      if (ex->views[p].caption != NULL)
        cap = 22.0; /* room above every panel for a caption */
  H = MT + npanels * (ph + GAP + cap) + 30.0;
  /* the shared x range */
  sx0 = (double)INFINITY;
  sx1 = -(double)INFINITY;
  for (p = 0; p < npanels; ++p) {
    double lo, hi;
    range(panels[p].series, panels[p].nseries, 1, &all, &lo, &hi);
    sx0 = lo < sx0 ? lo : sx0;
    sx1 = hi > sx1 ? hi : sx1;
  }
  fprintf(f,
          "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%.0f\" height=\"%.0f\" "
          "viewBox=\"0 0 %.0f %.0f\" font-family=\"sans-serif\" font-size=\"13\">\n"
          "<rect width=\"100%%\" height=\"100%%\" fill=\"#fff\"/>\n"
          "<text x=\"%.0f\" y=\"28\" font-size=\"16\" font-weight=\"bold\">%s</text>\n",
          W, H, W, H, ML, plot->title);
  for (p = 0; p < npanels; ++p) {
    const pfamp_svg_panel *pp = &panels[p];
    const pfamp_svg_view *view = ex != NULL && ex->views != NULL ? &ex->views[p] : NULL;
    const double vlo = view != NULL ? view->x_lo : (double)NAN;
    const double vhi = view != NULL ? view->x_hi : (double)NAN;
    const int zoom = plottable(vlo) && plottable(vhi) && vlo < vhi; /* NaN: no view */
    const window win = {zoom ? vlo : -(double)INFINITY, zoom ? vhi : (double)INFINITY};
    const double x0 = zoom ? vlo : sx0, x1 = zoom ? vhi : sx1;
    const double dx = tick_step(x1 - x0);
    const double top = MT + cap + p * (ph + GAP + cap), left = ML, right = W - MR,
                 bottom = top + ph;
    double y0, y1, dy, nt, i0;
    range(pp->series, pp->nseries, 0, &win, &y0, &y1);
    dy = tick_step(y1 - y0);
    y0 = floor(y0 / dy) * dy;
    y1 = ceil(y1 / dy) * dy;
#define PX(v) (left + ((v)-x0) / (x1 - x0) * (right - left))
#define PY(v) (bottom - ((v)-y0) / (y1 - y0) * (bottom - top))
    if (view != NULL && view->caption != NULL)
      fprintf(f, "<text x=\"%.1f\" y=\"%.1f\" font-size=\"14\" font-weight=\"bold\">%s</text>\n",
              left, top - 8.0, view->caption);
    if (zoom)
      fprintf(f,
              "<clipPath id=\"frame%d\"><rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" "
              "height=\"%.1f\"/></clipPath>\n",
              p, left, top, right - left, ph);
    fprintf(f,
            "<rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"%.1f\" fill=\"none\" "
            "stroke=\"#444\"/>\n",
            left, top, right - left, ph);
    nt = floor((y1 - y0) / dy + 0.5);
    for (k = 0; k <= MAXTICKS && k <= nt; ++k) {
      const double yt = y0 + k * dy;
      const double yy = PY(yt), v = fabs(yt) < 1e-9 * dy ? 0.0 : yt;
      fprintf(f, "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"#e4e4e4\"/>\n",
              left, yy, right, yy);
      fprintf(f, "<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"end\">%.*g</text>\n", left - 6.0,
              yy + 4.0, svg_digits(v, dy), v);
    }
    i0 = ceil(x0 / dx);
    for (k = 0; k <= MAXTICKS && (i0 + k) * dx <= x1 + 1e-9 * dx; ++k) {
      const double xt = (i0 + k) * dx;
      const double xx = PX(xt), v = fabs(xt) < 1e-9 * dx ? 0.0 : xt;
      fprintf(f, "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"#e4e4e4\"/>\n", xx,
              top, xx, bottom);
      fprintf(f, "<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"middle\">%.*g</text>\n", xx,
              bottom + 16.0, svg_digits(v, dx), v);
    }
    fprintf(f,
            "<text transform=\"translate(%.1f,%.1f) rotate(-90)\" text-anchor=\"middle\">%s"
            "</text>\n",
            left - 58.0, top + ph / 2.0, pp->ylabel);
    if (ex != NULL && ex->mark_label != NULL && plottable(ex->mark_x) && ex->mark_x >= x0 &&
        ex->mark_x <= x1) {
      const double xm = PX(ex->mark_x);
      fprintf(f,
              "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"#888\" "
              "stroke-dasharray=\"2 3\"/>\n",
              xm, top, xm, bottom);
      fprintf(f, "<text x=\"%.1f\" y=\"%.1f\" font-size=\"11\" fill=\"#555\">%s</text>\n", xm + 4.0,
              top + 13.0, ex->mark_label);
    }
    for (k = 0; k < pp->nseries; ++k) {
      const pfamp_svg_series *s = &pp->series[k];
      int pen = 0;
      fprintf(f, "<path fill=\"none\" stroke=\"%s\" stroke-width=\"1.8\"%s", s->color,
              s->dashed ? " stroke-dasharray=\"6 4\"" : "");
      if (zoom)
        fprintf(f, " clip-path=\"url(#frame%d)\"", p);
      fprintf(f, " d=\"");
      for (i = 0; i < s->n; ++i) {
        if (!plottable(s->x[i]) || !plottable(s->y[i]) ||
            !(point_in(s, i, &win) || point_in(s, i - 1, &win) || point_in(s, i + 1, &win))) {
          pen = 0;
          continue;
        }
        fprintf(f, "%c%.2f,%.2f ", pen ? 'L' : 'M', PX(s->x[i]), PY(s->y[i]));
        pen = 1;
      }
      fprintf(f, "\"/>\n");
      fprintf(f,
              "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"%s\" "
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

int pfamp_svg_write(const char *path, const char *title, const char *xlabel,
                    const pfamp_svg_panel *panels, int npanels)
{
  const pfamp_svg_plot plot = {title, xlabel, panels, npanels};
  FILE *f = fopen(path, "w");
  int bad;
  if (f == NULL)
    return -1;
  pfamp_svg_print(f, &plot);
  bad = fflush(f) != 0 || ferror(f);
  return fclose(f) == 0 && !bad ? 0 : -1;
}
