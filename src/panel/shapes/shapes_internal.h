/*
 * shapes/shapes_internal.h: the generated meshes' internal functions (the
 * sections made ready to evaluate). Not installed.
 */
#ifndef PFAM_PANEL_SHAPES_INTERNAL_H
#define PFAM_PANEL_SHAPES_INTERNAL_H

#include "../panel_internal.h"

/* ---- section.c ------------------------------------------------------------ */

/* A section ready to evaluate (section.c): its mean line and its thickness
 * form, of maximum 1, at x from the leading edge over the chord. */
#define PFAMI_CLARKY_N 17 /* the Clark Y's stations */
typedef struct pfami_section {
  pfam_section_kind kind;
  int plain;         /* the paper's ellipse without camber: pfam_mesh_canopy's own expressions */
  double m, p;       /* the NACA mean line (ELLIPSE, NACA4): its maximum and where; m = 0: none */
  double form_scale; /* 1 / the thickness form's own maximum */
  double mean_scale; /* Clark Y: the camber over its published mean line's maximum */
  double u[PFAMI_CLARKY_N];                       /* Clark Y: sqrt of the stations */
  double th[PFAMI_CLARKY_N], th2[PFAMI_CLARKY_N]; /* its thickness: values, spline's y'' */
  double mn[PFAMI_CLARKY_N], mn2[PFAMI_CLARKY_N]; /* its mean line: values, spline's y'' */
} pfami_section;
/* The statuses of pfam_mesh_canopy() for s alone; failures name its
 * members after prefix ("section": "section.camber", ...). */
PFAMI_HIDDEN pfam_status pfami_section_check(const pfam_section *s, const char *prefix,
                                             pfam_diag *diag);
/* S from s, which pfami_section_check() accepts. */
PFAMI_HIDDEN void pfami_section_init(const pfam_section *s, pfami_section *S);
/* The mean line's height over the chord and the thickness form (maximum 1)
 * at x in [0, 1] from the leading edge. */
PFAMI_HIDDEN void pfami_section_at(const pfami_section *S, double x, double *mean, double *form);

#endif /* PFAM_PANEL_SHAPES_INTERNAL_H */
