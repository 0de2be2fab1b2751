/*
 * panel_internal.h: shared by the panel module's sources. Not installed.
 */
#ifndef PFAM_PANEL_INTERNAL_H
#define PFAM_PANEL_INTERNAL_H

#include <stdarg.h>
#include <stdio.h>

#include "internal.h"
#include "parafoil_am/panel.h"

/* A flat panel: the face projected onto its mean plane. */
typedef struct pfami_panel {
  int nv;          /* 3 or 4 */
  double v[4][3];  /* vertices, counter-clockwise about n */
  double t[4][3];  /* unit edge directions v[k] -> v[k+1] */
  double u[4][3];  /* t x n: in-plane normals pointing out of the panel */
  double n[3];     /* unit normal, out of the body */
  double c[3];     /* centroid: the collocation point */
  double area;
  double diam;     /* largest vertex-to-vertex distance */
} pfami_panel;

/* Builds the flat panel of face i; returns 0 for a degenerate face. */
PFAMI_HIDDEN int pfami_panel_make(const pfam_mesh *m, size_t i, pfami_panel *p);

/* The mirror image of p in the plane y = 0, wound so that its normal still
 * points out of the (mirrored) body. */
PFAMI_HIDDEN void pfami_panel_mirror(const pfami_panel *p, pfami_panel *out);

/* Exact source and doublet integrals of panel p at x (docs/panel.md):
 * *S = int dS/|x - x'|, *D = int n.(x - x')/|x - x'|^3 dS (the solid angle). */
PFAMI_HIDDEN void pfami_panel_influence(const pfami_panel *p, const double x[3], double *S,
                                        double *D);

/* why, if not NULL: a formatted reason, PFAM_WHY_LEN bytes */
PFAMI_HIDDEN void pfami_why(char *why, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

#endif /* PFAM_PANEL_INTERNAL_H */
