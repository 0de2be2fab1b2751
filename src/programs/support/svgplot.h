/*
 * svgplot.h: minimal SVG line plots for the example programs (no
 * dependency). Panels are stacked vertically and share the x axis.
 */
#ifndef PFAMP_SVGPLOT_H
#define PFAMP_SVGPLOT_H

#include <stdio.h>

typedef struct pfamp_svg_series {
  const char *label;
  const char *color; /* any SVG colour, e.g. "#1f77b4" */
  const double *x, *y;
  int n;
  int dashed;
} pfamp_svg_series;

typedef struct pfamp_svg_panel {
  const char *ylabel;
  const pfamp_svg_series *series;
  int nseries;
} pfamp_svg_panel;

typedef struct pfamp_svg_plot {
  const char *title, *xlabel;
  const pfamp_svg_panel *panels;
  int npanels;
} pfamp_svg_plot;

/* What a panel shows beyond its series: a caption above it, and its own x
 * range (a zoom). */
typedef struct pfamp_svg_view {
  const char *caption; /* NULL: none */
  double x_lo, x_hi;   /* the x range when x_lo < x_hi (both finite); else the shared range */
} pfamp_svg_view;

/* Layout beyond pfamp_svg_plot's; zeros give pfamp_svg_print()'s plot. */
typedef struct pfamp_svg_extras {
  const pfamp_svg_view *views; /* one per panel, or NULL */
  double panel_height;         /* in pixels; 0 for the default, 230 */
  const char *mark_label;      /* a dotted vertical line at x = mark_x, labelled, in every */
  double mark_x;               /* panel whose range holds it; NULL for none */
} pfamp_svg_extras;

/* The significant digits, at least 6 (those of printf's %g) and at most
 * 17, with which "%.*g" prints v to within a thousandth of step (> 0): so
 * that labels step apart read apart, e.g. ticks 2.5e-8 apart about 0.5. */
int svg_digits(double v, double step);

/* Prints the plot to f; the caller checks the stream (pfamp_output_files).
 * Points that are not finite or beyond 1e300 in magnitude are skipped. */
void pfamp_svg_print(FILE *f, const pfamp_svg_plot *plot);

/* As pfamp_svg_print(), with the extras (NULL for none). A panel with its own x
 * range draws the points inside it and their neighbours, clipped to the
 * frame; its y range is that of the points inside. */
void pfamp_svg_print_ex(FILE *f, const pfamp_svg_plot *plot, const pfamp_svg_extras *ex);

/* Writes the plot to path directly (no temporary); returns 0 on success, -1
 * if the file cannot be written whole. */
int pfamp_svg_write(const char *path, const char *title, const char *xlabel,
                    const pfamp_svg_panel *panels, int npanels);

#endif /* PFAMP_SVGPLOT_H */
