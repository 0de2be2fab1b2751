/**
 * @file panel.h
 * @brief The optional panel module, libparafoil_am_panel: the potential-flow
 *        apparent-mass matrix of any closed surface, as the paper's VSAERO
 *        column, with meshes of canopies and ellipsoids, a Wavefront OBJ
 *        reader and writer, and an STL reader and writer.
 *
 * Index: ::pfam_panel_engine, ::pfam_panel_options, pfam_panel_options_init(),
 * ::pfam_panel_result, pfam_panel_result_init(), pfam_panel_solve(),
 * pfam_panel_richardson(), pfam_mesh_air_matrix(); this header includes
 * mesh.h (::pfam_mesh, the check), mesh_io.h (files) and mesh_shapes.h
 * (canopies, sections, ellipsoids), so that it is the one include of the
 * module.
 *
 * Link with parafoil_am::panel (CMake) or -lparafoil_am_panel -lparafoil_am.
 * Unlike the core library this module allocates: its dense engines' memory
 * is O(N^2) for N panels (8 N^2 bytes for the influence matrix; a quarter of
 * that per half problem with the symmetry plane), the fast engine's O(N). Every allocation failure
 * is reported as
 * ::PFAM_ENOMEM, with nothing leaked and the outputs untouched. It keeps no
 * global state and is reentrant; separate calls may run in separate threads
 * (the OBJ and STL functions switch only the calling thread to the C
 * locale).
 *
 * Statuses: when several inputs are bad, the first of ::PFAM_EINVAL,
 * ::PFAM_ENONFINITE, ::PFAM_EDOM, then ::PFAM_EMESH decides (status.h); the
 * other codes arise while the work is done. Every fallible function takes a
 * ::pfam_diag last (diag.h) and fills it, when not NULL, on every failure
 * with a reason that names the face, edge, vertex, component or line at
 * fault (faces, vertices and components numbered from diag->index_base:
 * 0 as C arrays have them, 1 as an OBJ file does).
 *
 * Versioned structs (::pfam_panel_options, ::pfam_panel_result,
 * ::pfam_mesh_read_options, ::pfam_mesh_read_info,
 * ::pfam_canopy_mesh_options): the first member, size, is sizeof the struct
 * as the caller compiled it, set by its init function; later versions add
 * members at the end only. The library reads and writes only the members
 * that fit in that size and that it knows: a size smaller than the 1.0
 * struct's is refused (::PFAM_EINVAL, field "options.size"), and a larger
 * one is taken when the bytes beyond the members this version knows are
 * all zero (a newer caller asking for nothing this version lacks), else
 * refused. The outputs (::pfam_panel_result, ::pfam_mesh_read_info) are
 * refused only when smaller (field "out.size", "info.size"): the library
 * writes their 1.0 members and leaves the bytes beyond as they were.
 *
 * Method (docs/panel.md): constant-strength flat panels, the direct (Green's
 * identity, Morino-type) formulation of the six unit-motion Neumann problems,
 * collocation at panel centroids, exact flat-panel source and doublet
 * integrals out to a chosen number of panel diameters, and
 * A_kl = -rho sum_i phi_k,i b_l,i area_i.
 */
#ifndef PARAFOIL_AM_PANEL_H
#define PARAFOIL_AM_PANEL_H

#include <stddef.h>

#include "defs.h"
#include "status.h"
#include "diag.h"
#include "types.h"
#include "canopy.h"
#include "mesh.h"
#include "mesh_io.h"
#include "mesh_shapes.h"

PFAM_BEGIN_DECLS

/**
 * @brief How pfam_panel_solve() forms and solves the panel system
 *        (docs/panel.md): one choice of engine.
 *
 * Both methods use the same integrals: exact out to exact_diameters panel
 * diameters, a point source and dipole beyond. Dense forms the N x N matrix
 * (8 N^2 bytes, N^2 integrals). Fast clusters the panels in a tree, keeps
 * only the near field's integrals (O(N) of them), and sums the far field by
 * multipole expansions chosen for far_tolerance, with GMRES over the
 * operator (no matrix), on several threads: O(N) memory, and about
 * O(N log N) time.
 */
typedef enum pfam_panel_engine {
  PFAM_ENGINE_AUTO = 0,        /**< ::PFAM_ENGINE_FAST from ::PFAM_PANEL_FAST_FROM unknowns
                                    on with a finite exact_diameters, else
                                    ::PFAM_ENGINE_DENSE_GMRES: the default */
  PFAM_ENGINE_DENSE_GMRES = 1, /**< the dense matrix, restarted GMRES, O(iterations N^2) */
  PFAM_ENGINE_DENSE_LU = 2,    /**< the dense matrix, blocked LU with partial pivoting, O(N^3) */
  PFAM_ENGINE_FAST = 3         /**< the tree, GMRES over the operator (exact_diameters finite) */
} pfam_panel_engine;

/** @brief The panel count from which ::PFAM_ENGINE_AUTO picks the fast method
 *         (the unknowns: half the panels with the symmetry plane). */
#define PFAM_PANEL_FAST_FROM 2000

/** @brief Progress callback: stage name and fraction done in [0, 1]. */
typedef void (*pfam_panel_progress)(void *ctx, const char *stage, double fraction);

/**
 * @brief Options of pfam_panel_solve(). Versioned: fill them with
 *        pfam_panel_options_init(), then set what differs.
 *
 * An option that the chosen engine does not use (the GMRES tolerance with
 * LU, the far field's with a dense engine) is ignored, as it is: callers
 * that take options from a user should say so (pfam-panel refuses them).
 */
typedef struct pfam_panel_options {
  size_t size;                  /**< sizeof the struct as the caller compiled it (set by init) */
  pfam_panel_engine engine;     /**< default ::PFAM_ENGINE_AUTO */
  int symmetry;                 /**< nonzero: use the plane y = 0 (mesh must be mirror-symmetric) */
  double exact_diameters;       /**< exact integrals out to this many panel diameters, >= 7
                                     (default 10; inf: all, dense engines only) */
  double tolerance;             /**< GMRES relative residual, in (0, 1e-3] (default 1e-10) */
  int max_iterations;           /**< GMRES iterations before ::PFAM_ECONVERGE, 1 to 10^6
                                     (default 600) */
  pfam_panel_progress progress; /**< optional, may be NULL */
  void *progress_ctx;           /**< passed to progress */
  double far_tolerance;         /**< fast: the far field's error in the matrix, relative to
                                     its largest entry, in [1e-7, 1e-2] (default 1e-5) */
  int threads;                  /**< fast: threads, 0 (the default) for one per processor
                                     online, else 1 to 1024 */
} pfam_panel_options;

/**
 * @brief Fill solver options with the defaults: ::PFAM_ENGINE_AUTO, no
 *        symmetry plane, exact integrals to 10 diameters, GMRES to 1e-10 in
 *        at most 600 iterations, no progress callback, a far-field
 *        tolerance of 1e-5, a thread per processor.
 *
 * @param[out] o     the options.
 * @param[in]  size  sizeof *o, as the caller compiled it: a later version's
 *                   larger struct has its further members zeroed.
 * @param[out] diag  optional: on failure, why.
 * @retval PFAM_OK
 * @retval PFAM_EINVAL  @p o is NULL, or @p size is smaller than this
 *                      version's struct.
 */
PFAM_API PFAM_NODISCARD pfam_status pfam_panel_options_init(pfam_panel_options *o, size_t size,
                                                            pfam_diag *diag);

/** @brief Result and diagnostics of pfam_panel_solve(). Versioned: prepare it
 *         with pfam_panel_result_init(). */
typedef struct pfam_panel_result {
  size_t size;      /**< sizeof the struct as the caller compiled it: set by
                         pfam_panel_result_init() before the call */
  pfam_mat6 A;      /**< the apparent-mass matrix about the reference point, symmetrised */
  double asymmetry; /**< max |A_ij - A_ji| / max |A_ij| before symmetrising: an error indicator */
  size_t panels;    /**< panels in the mesh */
  size_t unknowns;  /**< size of the largest linear system solved */
  int iterations;   /**< GMRES iterations, summed over right-hand sides (0 for LU) */
  size_t bytes;     /**< peak memory allocated */
  double seconds_assembly;  /**< wall time to build the system */
  double seconds_solve;     /**< wall time of the linear solves */
  double seconds;           /**< total wall time */
  double size_ratio;        /**< largest panel diameter over the median one: the error
                                 estimates (about 8/N) assume a mesh refined everywhere,
                                 and a ratio above about 8 says it is not */
  pfam_panel_engine engine; /**< the engine that ran: ::PFAM_ENGINE_DENSE_GMRES,
                                 ::PFAM_ENGINE_DENSE_LU or ::PFAM_ENGINE_FAST */
  int far_order;            /**< fast: the order of the expansions (0 for dense) */
  double opening_angle;     /**< fast: the opening angle of the tree (0 for dense) */
} pfam_panel_result;

/**
 * @brief Prepare a result for pfam_panel_solve(): zeroed, its size set.
 *
 * @param[out] r     the result.
 * @param[in]  size  sizeof *r, as the caller compiled it: the solve writes
 *                   the members that fit in it.
 * @param[out] diag  optional: on failure, why.
 * @retval PFAM_OK
 * @retval PFAM_EINVAL  @p r is NULL, or @p size is smaller than this
 *                      version's struct.
 */
PFAM_API PFAM_NODISCARD pfam_status pfam_panel_result_init(pfam_panel_result *r, size_t size,
                                                           pfam_diag *diag);

/**
 * @brief The 6x6 apparent-mass matrix of one or more closed bodies about a
 *        point.
 *
 * The mesh is checked with pfam_mesh_check(), then solved on a copy moved
 * to its own centre and scaled to unit size by a power of two (so that the
 * result does not depend on where the body lies or on its units, and the
 * scaling back is exact); the matrix is solved about the centre and moved
 * to @p ref with pfam_translate(), which the discrete problem obeys
 * exactly. A matrix that is not positive semi-definite within the method's
 * own error (an eigenvalue below -max(8/N, 30 tolerance) times the largest,
 * for N panels) is refused, never returned.
 *
 * @param[in]  m     the mesh.
 * @param[in]  ref   the reference point [length], in the mesh's frame.
 * @param[in]  rho   fluid density > 0.
 * @param[in]  opt   options, or NULL for the defaults
 *                   (pfam_panel_options_init()).
 * @param[out] out   the matrix and diagnostics; its size set by the caller
 *                   (pfam_panel_result_init()); untouched on failure.
 * @param[out] diag  optional: on failure, the field ("mesh", "rho",
 *                   "options.tolerance", ...) and the reason, the mesh's
 *                   faces and vertices numbered from diag->index_base.
 * @retval PFAM_OK
 * @retval PFAM_EINVAL      a pointer or the mesh's arrays are NULL, the
 *                          engine is unknown, or the options' or the
 *                          result's size is wrong.
 * @retval PFAM_ENONFINITE  ref, rho, an option or a vertex is NaN or
 *                          infinite (exact_diameters may be +infinity).
 * @retval PFAM_EDOM        rho <= 0, an option out of range, or a matrix
 *                          that overflows or underflows double precision
 *                          (lengths of 1e100 give inertias of 1e500).
 * @retval PFAM_EMESH       see pfam_mesh_check(); with the symmetry plane,
 *                          also a mesh that is not its own mirror image in
 *                          y = 0 vertex by vertex and face by face (within
 *                          1e-6 of its size), or has a face across or in
 *                          the plane; a singular system (LU); a computed
 *                          matrix more than 10% asymmetric (panels too few
 *                          or too ill-shaped to resolve the body: a
 *                          resolved one is within 1e-3).
 * @retval PFAM_ENOTSPD     the computed matrix is not positive
 *                          semi-definite within the method's error, or a
 *                          translational mass is not positive.
 * @retval PFAM_ENOMEM
 * @retval PFAM_ECONVERGE   GMRES did not reach the tolerance within
 *                          max_iterations (try LU, or more iterations).
 */
PFAM_API PFAM_NODISCARD pfam_status pfam_panel_solve(const pfam_mesh *m, const double ref[3],
                                                     double rho, const pfam_panel_options *opt,
                                                     pfam_panel_result *out, pfam_diag *diag);

/**
 * @brief Richardson extrapolation of two panel results to N -> infinity.
 *
 * With an error that falls as N^-p (p = 1 for this method: the error goes
 * as the panel area), A_inf = (N2^p A2 - N1^p A1) / (N2^p - N1^p). The two
 * results must be of one body about one point, the first from a mesh of at
 * most 2/3 of the second's panels (the difference is then amplified at
 * most twofold for p = 1), and no translational mass may differ between
 * them by more than 25% of the largest (a larger difference means two
 * bodies, or a mesh far too coarse). The result must be positive
 * semi-definite within the finer solve's error (an eigenvalue no lower
 * than -8/N2 of the largest). Pure; no allocation.
 *
 * @param[in]  A1, n1  the coarse result and its panel count.
 * @param[in]  A2, n2  the fine result and its panel count, n1 <= 2 n2 / 3.
 * @param[in]  p       the order, > 0 (1 for this method).
 * @param[out] out     the extrapolated matrix. May alias A1 or A2.
 * @param[out] diag    optional: on failure, the argument at fault and why.
 * @retval PFAM_OK
 * @retval PFAM_EINVAL      a pointer is NULL.
 * @retval PFAM_ENONFINITE  an input is NaN or infinite.
 * @retval PFAM_EDOM        n1, p out of range, the results too far apart,
 *                          or an extrapolation that overflows.
 * @retval PFAM_ENOTSPD     the extrapolated matrix is not positive
 *                          semi-definite.
 */
PFAM_API PFAM_NODISCARD pfam_status pfam_panel_richardson(const pfam_mat6 *A1, double n1,
                                                          const pfam_mat6 *A2, double n2, double p,
                                                          pfam_mat6 *out, pfam_diag *diag);

/**
 * @brief The volume and the 6x6 rigid-body inertia, about a point O, of a
 *        uniform material (the air a canopy encloses) filling a closed mesh.
 *
 * The enclosed air is real mass (Barrows 2002, Nomenclature; docs/dynamics.md,
 * section 2): add this matrix to the solid mass's, about the same point, and
 * never to the apparent mass of pfam_panel_solve(). The result has Eq. 59's
 * form, as pfam_rigid_matrix() builds it,
 * A_o = [m I, -m r^x; m r^x, J_G - m r^x r^x], r = G - O, with the mass
 * m = rho V, the centroid G and the inertia J_G about G of the polyhedron
 * whose faces are the mesh's (a quadrilateral as the two triangles of its
 * shorter diagonal, the split pfam_mesh_check() uses). So the volume is
 * A_o.m[0][0] with rho = 1, and G = O + (A_o.m[1][5], -A_o.m[0][5],
 * A_o.m[0][4]) / m. For a mesh of several bodies it is their sum.
 *
 * Method: the divergence theorem over the triangles, in closed form (each
 * the tetrahedron from a point over it), on the copy of the mesh moved to
 * its own centre and scaled to unit size by a power of two (as the solver
 * does); the second moments are taken about the centroid itself and the
 * parallel-axis rule applied last. So the result does not depend on where
 * the mesh lies but for the one rounding of each vertex's move (a body
 * 10^6 away agrees with one at the origin to about 1e-10 of its size),
 * scaling a mesh by a power of two scales the result exactly, and the
 * matrix is exactly symmetric. An inscribed mesh of a smooth body
 * underestimates its moments by O(h^2) for panels of size h
 * (pfam_mesh_canopy()'s mesh tends to pfam_enclosed_air_matrix() so).
 *
 * @param[in]  m    the mesh, closed and wound outward: pfam_mesh_check()
 *                  must accept it (as pfam_panel_solve() does).
 * @param[in]  rho  the density, > 0 [mass/length^3].
 * @param[in]  o    the point O [length], in the mesh's frame; any point.
 * @param[out] A_o  the matrix about O; untouched on failure.
 * @param[out] diag optional: on failure, the field and the reason; for a
 *                  mesh that pfam_mesh_check() refuses, its reason.
 * @retval PFAM_OK
 * @retval PFAM_EINVAL      a pointer or the mesh's arrays are NULL.
 * @retval PFAM_ENONFINITE  o, rho or a vertex is NaN or infinite.
 * @retval PFAM_EDOM        rho <= 0, or a result that overflows, or whose
 *                          mass, or a central moment above 1e-6 of the
 *                          largest, underflows out of the normal range
 *                          (as pfam_panel_solve()).
 * @retval PFAM_EMESH       see pfam_mesh_check().
 * @retval PFAM_ENOMEM      the check's working memory (O(N)).
 *
 * When several inputs are bad the first of PFAM_EINVAL, PFAM_ENONFINITE,
 * PFAM_EDOM, PFAM_EMESH decides. Aliasing: @p o may point into @p A_o.
 * Allocates only in pfam_mesh_check().
 */
PFAM_API PFAM_NODISCARD pfam_status pfam_mesh_air_matrix(const pfam_mesh *m, double rho,
                                                         const double o[3], pfam_mat6 *A_o,
                                                         pfam_diag *diag);

PFAM_END_DECLS

#endif /* PARAFOIL_AM_PANEL_H */
