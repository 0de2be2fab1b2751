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

/* Prints the plot to f; the caller checks the stream (pfam_output_files).
 * Points that are not finite or beyond 1e300 in magnitude are skipped. */
void svg_print(FILE *f, const svg_plot *plot);

/* Writes the plot to path directly (no temporary); returns 0 on success, -1
 * if the file cannot be written whole. */
int svg_write(const char *path, const char *title, const char *xlabel, const svg_panel *panels,
              int npanels);

#endif /* PFAM_SVGPLOT_H */
