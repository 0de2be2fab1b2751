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

#endif /* PFAM_MESH_SUPPORT_H */
