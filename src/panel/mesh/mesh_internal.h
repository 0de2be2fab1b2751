/*
 * mesh/mesh_internal.h: the mesh subsystem's internal functions (storage,
 * the closed-surface check, polygons, panels and volumes, the mirror
 * check). Not installed.
 */
#ifndef PFAM_PANEL_MESH_INTERNAL_H
#define PFAM_PANEL_MESH_INTERNAL_H

#include "../panel_internal.h"

/* ---- geometry.c ----------------------------------------------------------- */

/* A flat panel: the face projected onto its mean plane. */
typedef struct pfami_panel {
  int nv;         /* 3 or 4 */
  double v[4][3]; /* vertices, counter-clockwise about n */
  double t[4][3]; /* unit edge directions v[k] -> v[k+1] */
  double u[4][3]; /* t x n: in-plane normals pointing out of the panel */
  double n[3];    /* unit normal, out of the body */
  double c[3];    /* centroid: the collocation point */
  double area;
  double diam; /* largest vertex-to-vertex distance */
} pfami_panel;

/* Newell's normal (twice the vector area) of face f, formed from its
 * vertices relative to the first one, so that it is as accurate far from
 * the origin as near it. */
PFAMI_HIDDEN void pfami_newell(const pfam_mesh *m, const int32_t f[4], double out[3]);

/* Builds the flat panel of face i of a mesh that passed pfam_mesh_check
 * (every face has an area, every edge a length). */
PFAMI_HIDDEN void pfami_panel_make(const pfam_mesh *m, size_t i, pfami_panel *p);

/* The mirror image of p in the plane y = 0, wound so that its normal still
 * points out of the (mirrored) body. */
PFAMI_HIDDEN void pfami_panel_mirror(const pfami_panel *p, pfami_panel *out);

/* The triangles of face f, as vertex indices: one for a triangle, two for
 * a quadrilateral, split along its shorter diagonal (the same split
 * whichever vertex the face starts from; ties go to the diagonal with the
 * smaller vertex index). Returns the count. */
PFAMI_HIDDEN int pfami_face_triangles(const pfam_mesh *m, const int32_t f[4], int32_t tri[2][3]);

/* Six times the volume enclosed by the faces [0, nf) listed in idx (all
 * faces when idx is NULL), positive for outward normals: a tetrahedron
 * from the point o over each triangle of pfami_face_triangles(). */
PFAMI_HIDDEN double pfami_volume6(const pfam_mesh *m, const size_t *idx, size_t nf,
                                  const double o[3]);

/* The frame in which a mesh has unit size: the centre c of the bounding
 * box of the vertices its faces use (with c[1] = 0 if keep_y), and e with
 * the box's largest side between 2^(e-2) and 2^(e-1). Every geometric test
 * and the solver work on the copy (v - c) 2^-e (pfami_unit_copy), which is
 * exact but for the one rounding of the subtraction, so that they do not
 * depend on where the body lies or on its units. */
PFAMI_HIDDEN void pfami_unit_frame(const pfam_mesh *m, int keep_y, double c[3], int *e);
PFAMI_HIDDEN void pfami_unit_copy(const pfam_mesh *m, const double c[3], int e, double (*v)[3]);

/* ---- polygon.c ------------------------------------------------------------ */

/* The most vertices of a non-convex face that can be split (ear clipping
 * costs O(k^2) for one; a convex one costs O(k) and has no limit). */
#define PFAMI_MAX_NONCONVEX 10000

/* The faces of polygon ix[0..k), k >= 4, of vertices v: itself for a
 * convex quadrilateral, else k - 2 triangles by ear clipping in its plane;
 * out has room for k - 2 faces, *nout is set. PFAM_EMESH, with *reason,
 * for a polygon that has no area or is not simple; PFAM_ENOMEM. */
PFAMI_HIDDEN pfam_status pfami_polygon_split(const double (*v)[3], const int32_t *ix, size_t k,
                                             int32_t (*out)[4], size_t *nout, const char **reason);

/* ---- check.c, intersect.c ------------------------------------------------ */

/* The connected components of a mesh's faces (joined across edges). */
typedef struct pfami_components {
  size_t n;      /* how many */
  size_t *comp;  /* the 0-based component of each face */
  size_t *first; /* the first face of each component */
} pfami_components;

PFAMI_HIDDEN void pfami_components_free(pfami_components *cs);

/* On the unit-size copy mn of a closed, outward mesh: no two faces cross
 * or overlap (a bounding-volume hierarchy keeps it O(N log N)), and no
 * component lies inside another (a winding number). */
PFAMI_HIDDEN pfam_status pfami_check_crossings(const pfam_mesh *mn, const pfami_components *cs,
                                               pfam_diag *diag);

/* Triangles s and t (vertex coordinates, and vertex indices to tell shared
 * vertices) cross or overlap: 0 for neighbours across an edge, and for
 * triangles that meet only at a shared vertex. Distances under 1e-10 count
 * as contact (the mesh has unit size). */
PFAMI_HIDDEN int pfami_triangles_meet(const double *const s[3], const int32_t is[3],
                                      const double *const t[3], const int32_t it[3]);

/* ---- symmetry.c ----------------------------------------------------------- */

/* Checks that mesh m is its own mirror image in the plane y = 0 and copies
 * the panels P (of m, or of its unit-size copy) at y > 0 into H (room for
 * n), setting *nh. */
PFAMI_HIDDEN pfam_status pfami_half_of(const pfam_mesh *m, const pfami_panel *P, size_t n,
                                       pfami_panel *H, size_t *nh, pfam_diag *diag);

#endif /* PFAM_PANEL_MESH_INTERNAL_H */
