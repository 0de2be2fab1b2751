/*
 * mesh_support.h: meshes for the panel module's tests, built and changed in
 * the ways users' meshes differ: subdivided cubes, ellipsoids, several
 * bodies in one mesh, moved, scaled, turned inside out. Each function
 * asserts its own success (cmocka), so a test reads as a list of cases.
 */
#ifndef PFAM_MESH_SUPPORT_H
#define PFAM_MESH_SUPPORT_H

#include <parafoil_am/panel.h>

/* A cube of side `side` centred at the origin, each face an n x n grid of
 * quadrilaterals, wound outward. */
pfam_mesh pfamt_cube(int n, double side);
/* pfam_mesh_ellipsoid() with the semi-axes a, b, c. */
pfam_mesh pfamt_ellipsoid(double a, double b, double c, int polar, int n_around, int n_along);
/* One mesh holding a's faces, then b's. */
pfam_mesh pfamt_merge(const pfam_mesh *a, const pfam_mesh *b);
/* v = scale v + shift, for every vertex. */
void pfamt_affine(pfam_mesh *m, double scale, const double shift[3]);
/* Reverses the winding of faces [f0, f1). */
void pfamt_reverse(pfam_mesh *m, size_t f0, size_t f1);
/* The status of pfam_mesh_check(), with why checked to hold every needle
 * (NULL ends the list). */
void pfamt_check_says(const pfam_mesh *m, pfam_status want, const char *needle1,
                      const char *needle2, const char *file, int line);
#define assert_check(m, want, n1, n2) pfamt_check_says((m), (want), (n1), (n2), __FILE__, __LINE__)

/* A diag that numbers faces, vertices and components from 1, as OBJ files
 * do: the numbering the tests' expected messages were written in. */
#define PFAMT_DIAG1                                                                                \
  {                                                                                                \
    1, PFAM_OK, "", ""                                                                             \
  }

/* Read options that force a format (a test of one reader). */
extern const pfam_mesh_read_options pfamt_as_obj, pfamt_as_stl;

/* pfam_panel_options_init()'s options, and a result prepared with
 * pfam_panel_result_init(), by value (each asserts its own success). */
pfam_panel_options pfamt_panel_defaults(void);
pfam_panel_result pfamt_result(void);

/* pfam_mesh_canopy() with the counts given (panels = 0) and the section s
 * (NULL: the paper's ellipse). */
pfam_status pfamt_mesh_canopy(const pfam_canopy *c, const pfam_section *s, int n_around, int n_span,
                              int n_tip, pfam_mesh *out);

#endif /* PFAM_MESH_SUPPORT_H */
