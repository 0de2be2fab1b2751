/*
 * panel_internal.h: what all of the panel module's sources share. Not
 * installed. Each folder has a header of its own for its internal
 * functions (mesh/mesh_internal.h, io/io_internal.h,
 * shapes/shapes_internal.h, solver/solver_internal.h, fmm/fmm_internal.h),
 * which includes this one and the headers of the subsystems it uses.
 *
 * The module, by file:
 *   fail.c             failures: faces named in messages, the diag's numbering
 *   memory.c           allocation with a byte count (the result's peak memory)
 *   mesh/mesh.c        mesh storage
 *   mesh/check.c       the closed-surface checks of pfam_mesh_check
 *   mesh/intersect.c   crossing faces and nested components
 *   mesh/polygon.c     faces of more than three vertices made into panels
 *   mesh/geometry.c    flat panels made from faces; face normals and volumes
 *   mesh/symmetry.c    the mirror check of the plane y = 0
 *   mesh/mass.c        pfam_mesh_air_matrix, the enclosed air's inertia
 *   io/input.c         what the readers share; pfam_mesh_read_*, any format
 *   io/obj.c           Wavefront OBJ reading and writing; pfam_mesh_write_*
 *   io/stl.c           STL reading (binary and ASCII), vertices welded;
 *                      binary STL writing
 *   shapes/section.c   the canopy's section shapes: ellipse, NACA 4-digit, Clark Y
 *   shapes/generate.c  the canopy and ellipsoid meshes and their options
 *   solver/influence.c the exact source and doublet integrals of a flat panel
 *   solver/assembly.c  the dense systems and the apparent mass from their solution
 *   solver/linsolve.c  GMRES and LU
 *   solver/solve.c     pfam_panel_solve: options, engines, order of the steps
 *   solver/richardson.c pfam_panel_richardson
 *   fmm/expansion.c    Cartesian multipole and local expansions (the fast far field)
 *   fmm/tree.c         the k-d tree of points the fast method clusters panels by
 *   fmm/threads.c      a parallel loop over pthreads
 *   fmm/fast.c         the fast method: near field, far field, preconditioner
 */
#ifndef PFAM_PANEL_INTERNAL_H
#define PFAM_PANEL_INTERNAL_H

#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#include "../core/internal.h"
#include "parafoil_am/panel.h"

/* An upper bound on vertices and faces that keeps every size computation
 * far from overflow (PFAM_MESH_MAX_ITEMS). */
#define PFAMI_MAX_ITEMS PFAM_MESH_MAX_ITEMS

#define PFAMI_FOUR_PI (4.0 * PFAMI_PI)

/* ---- failures (fail.c; pfam_diag_fail, diag.h) ----------------------------- */

/* How the diag numbers faces, vertices and components in messages: 1 when
 * it asks for 1 (as OBJ files and MATLAB count), else 0; a NULL diag needs
 * no numbering. */
static inline long pfami_base(const pfam_diag *d)
{
  return d != NULL && d->index_base == 1 ? 1 : 0;
}

/* "face 12 (vertices 3 4 9 8)": a face named so that it can be found in
 * the user's file whatever the numbering (a reader may split polygons),
 * numbered from base (pfami_base). */
#define PFAMI_FACE_NAME 112
PFAMI_HIDDEN const char *pfami_face_name(const pfam_mesh *m, size_t i, long base,
                                         char buf[PFAMI_FACE_NAME]);

/* The versioned-struct rule (panel.h): a struct of `size` bytes whose
 * version-1.0 layout is `known` bytes is refused when smaller, and when
 * larger unless every byte beyond `known` is zero. PFAM_EINVAL names
 * `field` ("options.size"). */
PFAMI_HIDDEN pfam_status pfami_check_size(const void *s, size_t size, size_t known,
                                          const char *field, pfam_diag *d);

/* The start of every versioned struct's init function: s (named name)
 * not NULL, size at least known (this version's sizeof), then s zeroed
 * over its size bytes and its first member, size, set to it. */
PFAMI_HIDDEN pfam_status pfami_versioned_init(void *s, size_t size, size_t known, const char *name,
                                              pfam_diag *d);

/* ---- memory.c ------------------------------------------------------------- */

/* Allocation with a running total, for the peak-memory diagnostic. */
typedef struct pfami_arena {
  size_t bytes, peak;
} pfami_arena;

/* count * size zeroed bytes (count > 0), or NULL; give() takes back what
 * take() gave, with the same count and size. */
PFAMI_HIDDEN void *pfami_take(pfami_arena *a, size_t count, size_t size);
PFAMI_HIDDEN void pfami_give(pfami_arena *a, void *p, size_t count, size_t size);

/* ---- faces ---------------------------------------------------------------- */

/* Two points at the same place, by value (so 0 and -0 agree; the mesh's
 * coordinates are finite) */
static inline int pfami_same_point(const double a[3], const double b[3])
{
  return a[0] == b[0] && a[1] == b[1] && a[2] == b[2];
}

/* 3 for a triangle (f[3] < 0), else 4 */
static inline int pfami_face_size(const int32_t f[4])
{
  return f[3] < 0 ? 3 : 4;
}

/* ---- union-find (check.c's components, stl.c's welding) ----------------- */

/* The root of i, halving the path on the way. */
static inline size_t pfami_find(size_t *parent, size_t i)
{
  while (parent[i] != i) {
    parent[i] = parent[parent[i]];
    i = parent[i];
  }
  return i;
}

/* Joins the sets of a and b; the smaller root stays the root, so that the
 * result does not depend on the order of the joins. */
static inline void pfami_unite(size_t *parent, size_t a, size_t b)
{
  a = pfami_find(parent, a);
  b = pfami_find(parent, b);
  if (a < b)
    parent[b] = a;
  else if (b < a)
    parent[a] = b;
}

#endif /* PFAM_PANEL_INTERNAL_H */
