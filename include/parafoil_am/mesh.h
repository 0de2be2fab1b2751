/**
 * @file mesh.h
 * @brief The panel module's surface meshes: storage and the closed-surface
 *        check (libparafoil_am_panel).
 *
 * Index: ::pfam_mesh, pfam_mesh_alloc(), pfam_mesh_free(), pfam_mesh_check().
 * Files: mesh_io.h; generated shapes: mesh_shapes.h; the solver: panel.h.
 */
#ifndef PARAFOIL_AM_MESH_H
#define PARAFOIL_AM_MESH_H

#include <stddef.h>
#include <stdint.h>

#include "defs.h"
#include "status.h"
#include "diag.h"

PFAM_BEGIN_DECLS

/** @brief The most vertices, and the most faces, of a mesh: 2^28. */
#define PFAM_MESH_MAX_ITEMS ((size_t)1 << 28)

/**
 * @brief A surface mesh of triangles and quadrilaterals.
 *
 * Vertex indices are 0-based, 32 bits on every platform. A face is a
 * triangle when f[i][3] is -1 (any negative value). Faces are wound
 * counter-clockwise seen from outside, so that the right-hand normal points
 * out of the body, into the fluid. Meshes made by this module are released
 * with pfam_mesh_free(); a caller may also fill the struct with arrays of its
 * own and pass it to the functions that only read it.
 */
typedef struct pfam_mesh {
  size_t nv;       /**< number of vertices */
  size_t nf;       /**< number of faces */
  double (*v)[3];  /**< vertices [length] */
  int32_t (*f)[4]; /**< faces: 3 or 4 vertex indices, f[i][3] = -1 for a triangle */
} pfam_mesh;

/**
 * @brief Allocate a mesh with room for nv vertices and nf faces (contents
 *        zero).
 * @param[in]  nv    number of vertices, 1 to ::PFAM_MESH_MAX_ITEMS.
 * @param[in]  nf    number of faces, 1 to ::PFAM_MESH_MAX_ITEMS.
 * @param[out] m     the mesh; release with pfam_mesh_free(). Untouched on
 *                   failure.
 * @param[out] diag  optional (may be NULL): on failure, why (diag.h).
 * @retval PFAM_OK          success.
 * @retval PFAM_EINVAL      @p m is NULL.
 * @retval PFAM_EDOM        nv or nf is 0 or too large.
 * @retval PFAM_ENOMEM      allocation failed (nothing is leaked).
 */
PFAM_API PFAM_NODISCARD pfam_status pfam_mesh_alloc(size_t nv, size_t nf, pfam_mesh *m,
                                                    pfam_diag *diag);

/**
 * @brief Release a mesh made by this module and zero the struct.
 * @param[in,out] m  the mesh; NULL is a no-op.
 */
PFAM_API void pfam_mesh_free(pfam_mesh *m);

/**
 * @brief Check that a mesh bounds bodies that pfam_panel_solve() can
 *        solve.
 *
 * In this order:
 * - at least 4 vertices and 4 faces, at most ::PFAM_MESH_MAX_ITEMS of each;
 * - finite coordinates (every vertex, used or not);
 * - vertex indices in range, no vertex twice in a face;
 * - no face of zero area and no edge of zero length (below 1e-12 of the
 *   mesh's size, squared for the area);
 * - every edge shared by exactly two faces that run along it in opposite
 *   directions (closed, manifold, consistently wound);
 * - each connected component (faces joined across edges) encloses a
 *   positive volume about its own centroid: wound outward, and not a sheet
 *   (volume above 1e-9 of its area^3/2);
 * - no two faces cross, overlap or touch (within 1e-10 of the mesh's size)
 *   other than along their shared edges and vertices: no self-intersection
 *   and no two bodies in contact. A bounding-volume hierarchy keeps this
 *   O(N log N);
 * - no component lies inside another (the winding number of a point of
 *   each about the others).
 * Every test works on a copy of the mesh moved to its own centre and
 * scaled to unit size by a power of two, so the verdict does not depend on
 * where the mesh lies or on its units; a mesh whose coordinates cannot
 * resolve its own faces (a unit cube at 7e15, where doubles are 1 apart)
 * is refused as degenerate. Vertices that no face uses are allowed.
 *
 * @param[in]  m     the mesh.
 * @param[out] diag  optional (may be NULL): on failure, the field "mesh"
 *                   and the reason naming the face, edge, vertex or
 *                   component at fault, numbered from diag->index_base
 *                   ("component 2 (192 faces from face 193) is wound
 *                   inward" with index_base 1). Untouched on success.
 * @retval PFAM_OK
 * @retval PFAM_EINVAL      @p m or its arrays are NULL.
 * @retval PFAM_ENONFINITE  a vertex coordinate is NaN or infinite.
 * @retval PFAM_EMESH       anything else listed above.
 * @retval PFAM_ENOMEM      the working memory (O(N)) could not be had.
 */
PFAM_API PFAM_NODISCARD pfam_status pfam_mesh_check(const pfam_mesh *m, pfam_diag *diag);

PFAM_END_DECLS

#endif /* PARAFOIL_AM_MESH_H */
