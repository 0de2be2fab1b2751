/*
 * svgplot.h: minimal SVG line plots for the example programs (no
 * dependency). Panels are stacked vertically and share the x axis.
 */
#ifndef PFAM_SVGPLOT_H
#define PFAM_SVGPLOT_H

#include <stdio.h>

typedef struct svg_series {
  const char *label;
  const char *color; /* any SVG colour, e.g. "#1f77b4" */
  const double *x, *y;
  int n;
  int dashed;
} svg_series;

typedef struct svg_panel {
  const char *ylabel;
  const svg_series *series;
  int nseries;
} svg_panel;

typedef struct svg_plot {
  const char *title, *xlabel;
  const svg_panel *panels;
  int npanels;
} svg_plot;

/* What a panel shows beyond its series: a caption above it, and its own x
 * range (a zoom). */
typedef struct svg_view {
  const char *caption; /* NULL: none */
  double x_lo, x_hi;   /* the x range when x_lo < x_hi (both finite); else the shared range */
} svg_view;

/* Layout beyond svg_plot's; zeros give svg_print()'s plot. */
typedef struct svg_extras {
  const svg_view *views;  /* one per panel, or NULL */
  double panel_height;    /* in pixels; 0 for the default, 230 */
  const char *mark_label; /* a dotted vertical line at x = mark_x, labelled, in every */
  double mark_x;          /* panel whose range holds it; NULL for none */
} svg_extras;

/* The significant digits, at least 6 (those of printf's %g) and at most
 * 17, with which "%.*g" prints v to within a thousandth of step (> 0): so
 * that labels step apart read apart, e.g. ticks 2.5e-8 apart about 0.5. */
int svg_digits(double v, double step);

/* Prints the plot to f; the caller checks the stream (pfam_output_files).
 * Points that are not finite or beyond 1e300 in magnitude are skipped. */
void svg_print(FILE *f, const svg_plot *plot);

/* As svg_print(), with the extras (NULL for none). A panel with its own x
 * range draws the points inside it and their neighbours, clipped to the
 * frame; its y range is that of the points inside. */
void svg_print_ex(FILE *f, const svg_plot *plot, const svg_extras *ex);

/* Writes the plot to path directly (no temporary); returns 0 on success, -1
 * if the file cannot be written whole. */
int svg_write(const char *path, const char *title, const char *xlabel, const svg_panel *panels,
              int npanels);

#endif /* PFAM_SVGPLOT_H */
