/**
 * @file panel.h
 * @brief The optional panel module, libparafoil_am_panel: the potential-flow
 *        apparent-mass matrix of any closed surface, as the paper's VSAERO
 *        column, with meshes of canopies and ellipsoids, a Wavefront OBJ
 *        reader and writer, and an STL reader.
 *
 * Link with parafoil_am::panel (CMake) or -lparafoil_am_panel -lparafoil_am.
 * Unlike the core library this module allocates: its memory is O(N^2) for N
 * panels (8 N^2 bytes for the influence matrix; a quarter of that per half
 * problem with the symmetry plane). Every allocation failure is reported as
 * ::PFAM_ENOMEM, with nothing leaked and the outputs untouched. It keeps no
 * global state and is reentrant; separate calls may run in separate threads
 * (the OBJ and STL functions switch only the calling thread to the C
 * locale).
 *
 * Statuses: when several inputs are bad, the first of ::PFAM_EINVAL,
 * ::PFAM_ENONFINITE, ::PFAM_EDOM, then ::PFAM_EMESH decides (status.h); the
 * other codes arise while the work is done. Every function with a `why`
 * argument fills it, when not NULL, on every failure with a reason that
 * names the face, edge, vertex, component or line at fault (faces,
 * vertices and components numbered from 1, as in an OBJ file).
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
#include <stdio.h>

#include "defs.h"
#include "status.h"
#include "types.h"
#include "canopy.h"

PFAM_BEGIN_DECLS

/**
 * @brief A surface mesh of triangles and quadrilaterals.
 *
 * Vertex indices are 0-based. A face is a triangle when f[i][3] < 0. Faces
 * are wound counter-clockwise seen from outside, so that the right-hand
 * normal points out of the body, into the fluid. Meshes made by this module
 * are released with pfam_mesh_free(); a caller may also fill the struct with
 * arrays of its own and pass it to the functions that only read it.
 */
typedef struct pfam_mesh {
  size_t nv;       /**< number of vertices */
  size_t nf;       /**< number of faces */
  double (*v)[3];  /**< vertices [length] */
  long (*f)[4];    /**< faces: 3 or 4 vertex indices, f[i][3] < 0 for a triangle */
} pfam_mesh;

/** @brief Room for a human-readable reason, e.g. "edge 12-13 is used by 3 faces". */
#define PFAM_WHY_LEN 256

/**
 * @brief Allocate a mesh with room for nv vertices and nf faces (contents
 *        zero).
 * @param[in]  nv  number of vertices, 1 to 2^28.
 * @param[in]  nf  number of faces, 1 to 2^28.
 * @param[out] m   the mesh; release with pfam_mesh_free().
 * @retval PFAM_OK          success.
 * @retval PFAM_EINVAL      @p m is NULL.
 * @retval PFAM_EDOM        nv or nf is 0 or too large.
 * @retval PFAM_ENOMEM      allocation failed (nothing is leaked).
 */
PFAM_API PFAM_NODISCARD pfam_status pfam_mesh_alloc(size_t nv, size_t nf, pfam_mesh *m);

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
 * - at least 4 vertices and 4 faces, at most 2^28 of each;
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
 * @param[in]  m    the mesh.
 * @param[out] why  optional: on failure, the reason (PFAM_WHY_LEN bytes),
 *                  e.g. "component 2 (192 faces from face 193) is wound
 *                  inward". Untouched on success.
 * @retval PFAM_OK
 * @retval PFAM_EINVAL      @p m or its arrays are NULL.
 * @retval PFAM_ENONFINITE  a vertex coordinate is NaN or infinite.
 * @retval PFAM_EMESH       anything else listed above.
 * @retval PFAM_ENOMEM      the working memory (O(N)) could not be had.
 */
PFAM_API PFAM_NODISCARD pfam_status pfam_mesh_check(const pfam_mesh *m, char *why);

/** @brief The shape of a canopy's section (docs/panel.md, "Sections"). */
typedef enum pfam_section_kind {
  PFAM_SECTION_ELLIPSE = 0, /**< the paper's ellipse, with an optional NACA mean line */
  PFAM_SECTION_NACA4 = 1,   /**< the NACA 4-digit thickness form, with an optional NACA mean line */
  PFAM_SECTION_CLARKY = 2   /**< the Clark Y's thickness form, with its own mean line scaled */
} pfam_section_kind;

/** @brief The largest camber a section takes, over the chord. */
#define PFAM_SECTION_MAX_CAMBER 0.2

/** @brief The Clark Y's published thickness over its chord. */
#define PFAM_SECTION_CLARKY_THICKNESS 0.117

/**
 * @brief A canopy's section: a thickness form and a mean line.
 *
 * The section is drawn on its chord c, x from the leading edge: its
 * surfaces are y_c(x) +- (t/2) T(x), with the mean line y_c and the
 * thickness form T scaled so that its maximum is exactly 1: the canopy's
 * thickness t is the section's maximum thickness, laid off normal to the
 * chord about the mean line (the common simplification; NACA lays it off
 * normal to the mean line).
 *
 * - ::PFAM_SECTION_ELLIPSE: T = 2 sqrt(x/c (1 - x/c)), the ellipse of
 *   Barrows (2002); with camber > 0, about the NACA mean line below.
 * - ::PFAM_SECTION_NACA4: the NACA 4-digit thickness form (Jacobs, Ward
 *   and Pinkerton, NACA Report 460, 1933; Abbott and von Doenhoff, Theory
 *   of Wing Sections, 1959, sec. 6.4, Eq. 6.2) with the x^4 coefficient
 *   -0.1036 for -0.1015, so that it closes at one trailing-edge point, and
 *   normalised numerically to its maximum (at x = 0.2995 c); with
 *   camber > 0, about the NACA mean line below.
 * - ::PFAM_SECTION_CLARKY: the Clark Y from its published ordinates
 *   (11.7% thick, flat lower surface from 30% of the chord aft), its
 *   0.12% thick trailing edge closed, as a thickness form and a mean line
 *   (natural cubic splines in sqrt(x/c)). Its mean line, from the chord
 *   through its leading and trailing edges, is scaled so that its maximum
 *   is camber: pfam_section_parse("clarky") sets the published one's own
 *   (0.0360 at 0.417 c); camber 0 gives the symmetric Clark Y thickness
 *   form; camber_position is not read.
 *
 * The NACA mean line (Abbott and von Doenhoff, Eq. 6.4) is two parabolas
 * of maximum m = camber at x = p c, p = camber_position:
 * y_c = m/p^2 (2 p x/c - (x/c)^2) c ahead of it, m/(1 - p)^2 ((1 - 2 p) +
 * 2 p x/c - (x/c)^2) c behind it.
 */
typedef struct pfam_section {
  pfam_section_kind kind; /**< the thickness form (and for Clark Y, the mean line) */
  double camber;          /**< the mean line's maximum over the chord, 0 to
                               ::PFAM_SECTION_MAX_CAMBER (0: none, a symmetric section) */
  double camber_position; /**< NACA mean line: where the maximum is, from the leading
                               edge over the chord, in (0.05, 0.95); read only when
                               camber > 0 and kind is not ::PFAM_SECTION_CLARKY */
} pfam_section;

/**
 * @brief The paper's section: an ellipse without camber (Barrows 2002,
 *        Figs. 3-5), which makes pfam_mesh_canopy_section() the same as
 *        pfam_mesh_canopy().
 * @return kind ::PFAM_SECTION_ELLIPSE, camber 0, camber_position 0.5 (the
 *         mid-chord, for a camber set later).
 */
PFAM_API pfam_section pfam_section_ellipse(void);

/**
 * @brief A section from its name, as the programs take it.
 *
 * - "ellipse": pfam_section_ellipse(); thickness ratio 0 (none of its own).
 * - "naca4:MPXX", four digits: camber M/100 at P/10 of the chord, thickness
 *   ratio XX/100 ("naca4:2412": 0.02 at 0.4, 0.12; "naca4:0012": no
 *   camber, camber_position 0.5).
 * - "clarky": the Clark Y with its published mean line (camber 0.0360,
 *   camber_position 0.417, where its maximum is: informative only) and
 *   thickness ratio ::PFAM_SECTION_CLARKY_THICKNESS (0.117).
 *
 * The thickness ratio is reported, not applied: a mesh takes the canopy's
 * own thickness (pfam_mesh_canopy_section()), so that "naca4:2412" on a
 * canopy with t/c = 0.15 is the 24xx mean line with the NACA 4-digit
 * thickness form at 15%. A program may check the digits against t/c, or
 * take them for t/c when none is given (pfam-panel does).
 *
 * @param[in]  spec             the name, NUL-terminated, in lower case.
 * @param[out] out              the section.
 * @param[out] thickness_ratio  optional (NULL): the name's thickness over
 *                              the chord, 0 for "ellipse".
 * @retval PFAM_OK
 * @retval PFAM_EINVAL  a pointer is NULL, or spec is none of the forms
 *                      above (a name unknown, "naca4:" not followed by
 *                      exactly four digits).
 * @retval PFAM_EDOM    four digits of no section: M0XX with M > 0 (camber
 *                      at the leading edge), 0PXX with P > 0, MP00 (no
 *                      thickness).
 * On failure the outputs are untouched.
 */
PFAM_API PFAM_NODISCARD pfam_status pfam_section_parse(const char *spec, pfam_section *out,
                                                       double *thickness_ratio);

/**
 * @brief The mean line and half-thickness of a section at a station, over
 *        the chord: the curves pfam_mesh_canopy_section() meshes.
 *
 * The upper surface is at mean + half_thickness, the lower at mean -
 * half_thickness, heights normal to the chord toward the upper surface;
 * 2 half_thickness has its maximum, thickness_ratio, exactly (to rounding).
 *
 * @param[in]  s                the section.
 * @param[in]  thickness_ratio  t/c, in (0, 1].
 * @param[in]  x                the station from the leading edge over the
 *                              chord, in [0, 1].
 * @param[out] mean             the mean line's height over the chord.
 * @param[out] half_thickness   half the thickness over the chord.
 * @retval PFAM_OK
 * @retval PFAM_EINVAL      a pointer is NULL, or s->kind is unknown.
 * @retval PFAM_ENONFINITE  s->camber, s->camber_position (when read),
 *                          thickness_ratio or x is NaN or infinite.
 * @retval PFAM_EDOM        camber outside [0, ::PFAM_SECTION_MAX_CAMBER],
 *                          camber_position (when read) outside (0.05, 0.95),
 *                          thickness_ratio or x outside its range.
 * On failure the outputs are untouched.
 */
PFAM_API PFAM_NODISCARD pfam_status pfam_section_eval(const pfam_section *s,
                                                      double thickness_ratio, double x,
                                                      double *mean, double *half_thickness);

/**
 * @brief Mesh of the canopy of Barrows (2002), Figs. 3-5.
 *
 * - Elliptic sections of chord c and thickness t, at uniform angle around
 *   the ellipse (clustered at the leading and trailing edges).
 * - Ellipsoidal tip caps, semicircular in x = const planes: half-ellipsoids
 *   of semi-axes (c/2, t/2, t/2) continuing the section at each tip.
 * - Flat (Theta = 0): the constant section spans b - t, so that with the caps
 *   the span is b. Arched (Theta > 0): the constant section lies on an arc
 *   of half-angle Theta about the confluence point, and the caps continue
 *   it along the arc's tangent; the arc's radius is the one that makes the
 *   mesh b wide across its caps, (b - t)/(2 sin Theta), which is R for a
 *   canopy whose span fits its arc exactly (pfam_canopy_check() allows 5%).
 *   The paper's wing as VSAERO meshed it has R = 2.5 and Theta = 0.611, so
 *   b = 2 R sin(Theta) + t = 3.018, its "almost exactly 3".
 * - Spanwise stations in cosine spacing (clustered at the tips).
 *
 * Coordinates are body axes relative to the confluence point (canopy at
 * negative z). Panels: n_around n_span quadrilaterals on the constant part
 * and n_around n_tip on each cap (triangles at the cap apex). Other
 * sections: pfam_mesh_canopy_section().
 *
 * @param[in]  c         the canopy (see ::pfam_canopy; k_A, k_B, hstar unused).
 * @param[in]  n_around  faces around a section, even, 8..4096.
 * @param[in]  n_span    faces along the constant part, even, 2..4096.
 * @param[in]  n_tip     rings on each cap, 1..256.
 * @param[out] out       the mesh; release with pfam_mesh_free().
 * @retval PFAM_OK, PFAM_EINVAL, PFAM_ENONFINITE, PFAM_ENOMEM.
 * @retval PFAM_EDOM  the canopy is outside pfam_canopy_check()'s domain, a
 *                    count is out of range, b <= t (no room between the
 *                    caps), or the arc's radius (b - t)/(2 sin Theta) is not
 *                    above t/2: the sections would meet or cross on the x
 *                    axis through the confluence point, and the surface
 *                    would bound no body.
 */
PFAM_API PFAM_NODISCARD pfam_status pfam_mesh_canopy(const pfam_canopy *c, int n_around,
                                                     int n_span, int n_tip, pfam_mesh *out);

/**
 * @brief Mesh of the canopy of Barrows (2002) with sections of any shape
 *        (::pfam_section): pfam_mesh_canopy() with its ellipses replaced.
 *
 * - Sections: the point at angle phi around the section is at
 *   x = (c/2) cos(phi) (the leading edge forward, at +c/2; the trailing edge
 *   at -c/2; so the points cluster at both edges as the ellipse's do), at
 *   the height y_c + sign(sin phi) (t/2) T at its station (pfam_section_eval(),
 *   times c) along the section's "up" direction, radially out of the arc
 *   (-z at the centre section, away from the confluence point): the
 *   upper surface, and the camber, are on the side away from the
 *   confluence point. The chord lies where pfam_mesh_canopy()'s does.
 * - Tips: the ring at angle psi of each cap is the tip section scaled by
 *   cos(psi) toward its mid-chord point on the mean line (x = 0, height
 *   y_c(c/2)) and moved out (t/2) sin(psi) along the span, 0 <= psi <=
 *   pi/2: for an uncambered ellipse, the half-ellipsoid of
 *   pfam_mesh_canopy(). Each ring lies in a plane of its own, parallel to the
 *   tip section's, and each face between two rings is a flat trapezoid, so
 *   a cap cannot cross itself.
 * - The camber raises the sections, so that an arched canopy with camber
 *   spans a little more than b across its caps (up to 2 camber c
 *   sin(Theta)); the arc's radius is pfam_mesh_canopy()'s.
 *
 * With pfam_section_ellipse() the mesh is pfam_mesh_canopy()'s, bit for bit.
 *
 * @param[in]  c         the canopy (see ::pfam_canopy; k_A, k_B, hstar unused);
 *                       its thickness is the section's maximum thickness.
 * @param[in]  s         the section.
 * @param[in]  n_around  faces around a section, even, 8..4096.
 * @param[in]  n_span    faces along the constant part, even, 2..4096.
 * @param[in]  n_tip     rings on each cap, 1..256.
 * @param[out] out       the mesh; release with pfam_mesh_free().
 * @retval PFAM_OK, PFAM_ENOMEM.
 * @retval PFAM_EINVAL      a pointer is NULL, or s->kind is unknown.
 * @retval PFAM_ENONFINITE  a canopy member, s->camber or s->camber_position
 *                          (when read) is NaN or infinite.
 * @retval PFAM_EDOM        as pfam_mesh_canopy(), or camber outside
 *                          [0, ::PFAM_SECTION_MAX_CAMBER], or camber_position
 *                          (when read) outside (0.05, 0.95).
 * When several inputs are bad the first of PFAM_EINVAL, PFAM_ENONFINITE,
 * PFAM_EDOM decides; on failure @p out is untouched.
 */
PFAM_API PFAM_NODISCARD pfam_status pfam_mesh_canopy_section(const pfam_canopy *c,
                                                             const pfam_section *s,
                                                             int n_around, int n_span,
                                                             int n_tip, pfam_mesh *out);

/**
 * @brief Mesh of an ellipsoid with semi-axes along x, y, z, centred at 0.
 *
 * Parametrised about a polar axis p (0 = x, 1 = y, 2 = z): the coordinate
 * along p is s_p sin(psi), and the next two axes in cyclic order are
 * s cos(psi) cos(phi) and s cos(psi) sin(phi), with uniform psi (n_along
 * bands, triangles at the poles) and uniform phi (n_around). This clusters
 * panels at the poles and, for a thin ellipsoid, at its edges. With
 * n_along even there is a ring in the plane through the centre normal to p;
 * with n_around divisible by 4 there are rings in the other two planes of
 * symmetry, so that no face crosses the plane y = 0 (for the symmetry option
 * of pfam_panel_solve()).
 *
 * @param[in]  semi_axes   a, b, c > 0.
 * @param[in]  polar_axis  0, 1 or 2.
 * @param[in]  n_around    even, 8..4096.
 * @param[in]  n_along     2..4096.
 * @param[out] out         the mesh; release with pfam_mesh_free().
 * @retval PFAM_OK, PFAM_EINVAL (NULL, polar_axis), PFAM_ENONFINITE,
 *         PFAM_EDOM, PFAM_ENOMEM.
 */
PFAM_API PFAM_NODISCARD pfam_status pfam_mesh_ellipsoid(const double semi_axes[3], int polar_axis,
                                                        int n_around, int n_along,
                                                        pfam_mesh *out);

/**
 * @brief Read a Wavefront OBJ file: "v x y z" and "f a b c [d ...]" lines.
 *
 * - Face entries are "v", "v/t", "v//n" or "v/t/n"; negative indices count
 *   back from the last vertex read. A face of any number of vertices above
 *   four is split into a fan of triangles.
 * - Numbers are decimal ([+-]digits[.digits][e[+-]digits], of any length;
 *   "inf" and "nan" are read and refused as ::PFAM_ENONFINITE), read in the
 *   C locale whatever the caller's locale is. Every byte of a number is
 *   checked: "0,5", "0x1p3" and a NUL byte are malformed.
 * - Every other statement (vn, vt, g, o, s, l, usemtl, mtllib, comments)
 *   and any extra number on a "v" line is ignored.
 * - The limits are 2^28 vertices and 2^28 faces (after the fans).
 * The mesh is not checked: call pfam_mesh_check().
 *
 * @param[in]  path  the file; any readable file, including a FIFO.
 * @param[out] out   the mesh; release with pfam_mesh_free().
 * @param[out] why   optional: on failure, the reason with its line number.
 * @retval PFAM_OK
 * @retval PFAM_EINVAL      a pointer is NULL.
 * @retval PFAM_EIO         the file cannot be opened or read (a directory,
 *                          say).
 * @retval PFAM_ENONFINITE  a coordinate is NaN or infinite (or overflows).
 * @retval PFAM_EMESH       a malformed line, an index out of range, no
 *                          vertices or no faces, a limit passed.
 * @retval PFAM_ENOMEM
 */
PFAM_API PFAM_NODISCARD pfam_status pfam_mesh_read_obj(const char *path, pfam_mesh *out,
                                                       char *why);

/**
 * @brief As pfam_mesh_read_obj(), from an open stream, read to its end.
 *
 * Works on any stream: a file, a pipe, a FIFO or stdin.
 *
 * @param[in]  f     the stream.
 * @param[in]  name  what to call it in messages, or NULL.
 * @param[out] out   the mesh; release with pfam_mesh_free().
 * @param[out] why   optional: on failure, the reason.
 * @return the statuses of pfam_mesh_read_obj().
 */
PFAM_API PFAM_NODISCARD pfam_status pfam_mesh_read_obj_stream(FILE *f, const char *name,
                                                              pfam_mesh *out, char *why);

/**
 * @brief As pfam_mesh_read_obj(), from a buffer in memory.
 * @param[in]  text  the OBJ text (no terminating NUL needed); not NULL,
 *                   even when @p len is 0.
 * @param[in]  len   its length in bytes.
 * @param[out] out   the mesh; release with pfam_mesh_free().
 * @param[out] why   optional: on failure, the reason with its line number.
 * @return the statuses of pfam_mesh_read_obj() except PFAM_EIO.
 */
PFAM_API PFAM_NODISCARD pfam_status pfam_mesh_parse_obj(const char *text, size_t len,
                                                        pfam_mesh *out, char *why);

/**
 * @brief Read an STL file, binary or ASCII, as CAD programs export it.
 *
 * - Binary: an 80-byte header (any bytes: it may begin with "solid"), a
 *   little-endian uint32 count of triangles, and 50 bytes for each (twelve
 *   little-endian IEEE float32, the normal then three vertices, and a
 *   2-byte attribute, ignored); the size must be exactly 84 + 50 count
 *   bytes, so that a truncated file is refused, naming both sizes.
 * - ASCII: "solid [name]", then "facet normal ni nj nk", "outer loop",
 *   three "vertex x y z", "endloop", "endfacet" for each triangle, then
 *   "endsolid [name]". Keywords in any case, any white space and line ends
 *   (LF, CR LF, CR) between them, a UTF-8 byte-order mark, several solids
 *   one after another, names missing or different at "endsolid", and a
 *   last "endsolid" missing are all read. Numbers as for
 *   pfam_mesh_read_obj(): decimal, in the C locale, every byte checked.
 * - Which: a file whose size is 84 + 50 times the count in its bytes 80 to
 *   83 is binary, even if it begins with "solid"; one that begins with
 *   "solid" and has no NUL byte among its first 84 is ASCII; anything else
 *   is taken as binary (and refused if its size does not fit).
 * - Facet normals are not used: as for OBJ, the winding decides the
 *   outside (counter-clockwise seen from outside). A file wound the other
 *   way (its normals then disagree with its winding) reads, and
 *   pfam_mesh_check() reports it as wound inward.
 * - Welding: the file repeats every shared vertex, and the copies are
 *   merged. Vertices less than tol = 2^-23 L apart in each coordinate (L
 *   the largest side of the bounding box of the file's vertices; 2^-23 is
 *   float32's spacing relative to a number, FLT_EPSILON) always merge, and
 *   so exactly equal ones always do; vertices 2 tol or more apart in a
 *   coordinate never merge, but through a chain of others between them.
 *   The merged vertex is the first of its copies in the order of x, then
 *   y, then z, so that the mesh's geometry does not depend on the order of
 *   the triangles; vertices are numbered in the order the triangles first
 *   use them. O(N log N).
 * - A triangle with two corners merged is dropped: it encloses nothing,
 *   and without it a closed surface stays closed. On success @p why, when
 *   not NULL, is "" or a note counting them ("STL: 2 of its 14 triangles
 *   dropped, enclosing nothing: 2 of zero area in the file, 0 collapsed by
 *   welding vertices within 1.2e-07").
 * - Binary: float32 holds a coordinate x only to its spacing there,
 *   2^-23 |x| or less. A body far from the origin, whose farthest
 *   coordinate's spacing s is more than 2^-14 L, is refused (::PFAM_EMESH,
 *   naming s, s/L and how many triangles the rounding collapsed): the
 *   rounding has moved its vertices by up to s/2, and its matrix by up to
 *   about 2 s/L (docs/panel.md).
 * - The welded surface must be watertight (every edge used by at least two
 *   triangles); else ::PFAM_EMESH with a reason such as "the STL surface is
 *   not watertight after welding vertices within 1.2e-07: edge 12-57 (at
 *   0.5, 0.25, 1) is used by one face only (34 open edges in all)".
 * - At most 2^28 triangles. Beyond watertightness the mesh is not checked:
 *   call pfam_mesh_check().
 *
 * @param[in]  path  the file; any readable file, including a FIFO.
 * @param[out] out   the mesh, all triangles; release with pfam_mesh_free().
 *                   Untouched on failure.
 * @param[out] why   optional: on failure, the reason (PFAM_WHY_LEN bytes),
 *                   with the line (ASCII) or triangle (binary) at fault;
 *                   on success "" or the note of the triangles dropped.
 * @retval PFAM_OK
 * @retval PFAM_EINVAL      a pointer is NULL.
 * @retval PFAM_EIO         the file cannot be opened or read (a directory,
 *                          say).
 * @retval PFAM_ENONFINITE  a vertex coordinate is NaN or infinite (a
 *                          normal's may be: it is not used).
 * @retval PFAM_EMESH       an empty or malformed file, a binary one whose
 *                          size does not fit its count, no triangles, more
 *                          than 2^28, every triangle collapsed by the
 *                          welding, a surface not watertight, or a binary
 *                          file whose float32 spacing is more than 2^-14
 *                          of the body's size.
 * @retval PFAM_ENOMEM
 */
PFAM_API PFAM_NODISCARD pfam_status pfam_mesh_read_stl(const char *path, pfam_mesh *out,
                                                       char *why);

/**
 * @brief As pfam_mesh_read_stl(), from an open stream, read to its end.
 *
 * Works on any stream: a file, a pipe, a FIFO or stdin (opened in binary
 * mode where that differs).
 *
 * @param[in]  f     the stream.
 * @param[in]  name  what to call it in messages, or NULL.
 * @param[out] out   the mesh; release with pfam_mesh_free().
 * @param[out] why   optional: on failure, the reason.
 * @return the statuses of pfam_mesh_read_stl().
 */
PFAM_API PFAM_NODISCARD pfam_status pfam_mesh_read_stl_stream(FILE *f, const char *name,
                                                              pfam_mesh *out, char *why);

/**
 * @brief As pfam_mesh_read_stl(), from a buffer in memory.
 * @param[in]  data  the file's bytes (no terminating NUL needed); not NULL,
 *                   even when @p len is 0.
 * @param[in]  len   their number.
 * @param[out] out   the mesh; release with pfam_mesh_free().
 * @param[out] why   optional: on failure, the reason.
 * @return the statuses of pfam_mesh_read_stl() except PFAM_EIO.
 */
PFAM_API PFAM_NODISCARD pfam_status pfam_mesh_parse_stl(const char *data, size_t len,
                                                        pfam_mesh *out, char *why);

/**
 * @brief Read a mesh file of any format the module reads, told by its
 *        content, not its name.
 *
 * A binary STL (its size is 84 + 50 times the count in its bytes 80 to
 * 83, or it has a NUL byte among its first 84, which no text file has),
 * an ASCII STL (it begins with the word "solid"), else Wavefront OBJ; then
 * as pfam_mesh_read_stl() or pfam_mesh_read_obj(). An empty file is read
 * as OBJ (no vertices).
 *
 * @param[in]  path  the file; any readable file, including a FIFO.
 * @param[out] out   the mesh; release with pfam_mesh_free(). Untouched on
 *                   failure.
 * @param[out] why   optional: on failure, the reason.
 * @return the statuses of pfam_mesh_read_stl() and pfam_mesh_read_obj().
 */
PFAM_API PFAM_NODISCARD pfam_status pfam_mesh_read(const char *path, pfam_mesh *out, char *why);

/**
 * @brief As pfam_mesh_read(), from an open stream, read to its end.
 * @param[in]  f     the stream: a file, a pipe, a FIFO or stdin.
 * @param[in]  name  what to call it in messages, or NULL.
 * @param[out] out   the mesh; release with pfam_mesh_free().
 * @param[out] why   optional: on failure, the reason.
 * @return the statuses of pfam_mesh_read().
 */
PFAM_API PFAM_NODISCARD pfam_status pfam_mesh_read_stream(FILE *f, const char *name,
                                                          pfam_mesh *out, char *why);

/**
 * @brief As pfam_mesh_read(), from a buffer in memory.
 * @param[in]  data  the file's bytes; not NULL, even when @p len is 0.
 * @param[in]  len   their number.
 * @param[out] out   the mesh; release with pfam_mesh_free().
 * @param[out] why   optional: on failure, the reason.
 * @return the statuses of pfam_mesh_read() except PFAM_EIO.
 */
PFAM_API PFAM_NODISCARD pfam_status pfam_mesh_parse(const char *data, size_t len, pfam_mesh *out,
                                                    char *why);

/**
 * @brief Write a mesh as Wavefront OBJ.
 *
 * Numbers have 17 significant digits in the C locale, so that reading the
 * file back gives the same doubles bit for bit. The file is written to a
 * temporary beside @p path ("PATH.tmp-PID-K", created exclusively), then
 * renamed over it: a failure (a full disk, say) leaves no partial file, and
 * an older file at @p path as it was. A path that exists and is not a
 * regular file (a FIFO, a device, a symbolic link such as /dev/stdout) is
 * written directly.
 *
 * @param[in] m     the mesh.
 * @param[in] path  the file to write.
 * @retval PFAM_OK      success.
 * @retval PFAM_EINVAL  a pointer is NULL.
 * @retval PFAM_ENOMEM  no memory for the temporary file's name or the C
 *                      locale.
 * @retval PFAM_EIO     the file cannot be written (nothing is left behind);
 *                      errno is then that of the C call that failed.
 */
PFAM_API PFAM_NODISCARD pfam_status pfam_mesh_write_obj(const pfam_mesh *m, const char *path);

/**
 * @brief Write a mesh as Wavefront OBJ to an open stream, and flush it.
 * @param[in] m  the mesh.
 * @param[in] f  the stream.
 * @retval PFAM_OK      success.
 * @retval PFAM_EINVAL  a pointer is NULL.
 * @retval PFAM_ENOMEM  no memory for the C locale.
 * @retval PFAM_EIO     a write failed.
 */
PFAM_API PFAM_NODISCARD pfam_status pfam_mesh_write_obj_stream(const pfam_mesh *m, FILE *f);

/** @brief Linear solver for the dense panel system. */
typedef enum pfam_panel_solver {
  PFAM_PANEL_GMRES = 0, /**< restarted GMRES, O(iterations N^2); the default */
  PFAM_PANEL_LU = 1     /**< blocked LU with partial pivoting, O(N^3) */
} pfam_panel_solver;

/**
 * @brief How pfam_panel_solve() forms the panel system (docs/panel.md).
 *
 * Both methods use the same integrals: exact out to exact_diameters panel
 * diameters, a point source and dipole beyond. Dense forms the N x N matrix
 * (8 N^2 bytes, N^2 integrals). Fast clusters the panels in a tree, keeps
 * only the near field's integrals (O(N) of them), and sums the far field by
 * multipole expansions chosen for far_tolerance, with GMRES over the
 * operator (no matrix), on several threads: O(N) memory, and about
 * O(N log N) time.
 */
typedef enum pfam_panel_method {
  PFAM_PANEL_AUTO = 0,  /**< fast from ::PFAM_PANEL_FAST_FROM panels on (GMRES, finite
                             exact_diameters), else dense: the default */
  PFAM_PANEL_DENSE = 1, /**< the dense matrix */
  PFAM_PANEL_FAST = 2   /**< the tree (GMRES only; exact_diameters finite) */
} pfam_panel_method;

/** @brief The panel count from which ::PFAM_PANEL_AUTO picks the fast method
 *         (the unknowns: half the panels with the symmetry plane). */
#define PFAM_PANEL_FAST_FROM 2000

/** @brief Progress callback: stage name and fraction done in [0, 1]. */
typedef void (*pfam_panel_progress)(void *ctx, const char *stage, double fraction);

/** @brief Options of pfam_panel_solve(); pfam_panel_defaults() fills them. */
typedef struct pfam_panel_options {
  pfam_panel_solver solver;    /**< default PFAM_PANEL_GMRES */
  int symmetry;                /**< nonzero: use the plane y = 0 (mesh must be mirror-symmetric) */
  double exact_diameters;      /**< exact integrals out to this many panel diameters, >= 7 (default 10; inf: all) */
  double tolerance;            /**< GMRES relative residual, in (0, 1e-3] (default 1e-10) */
  int max_iterations;          /**< GMRES iterations before ::PFAM_ECONVERGE, 1 to 10^6 (default 600) */
  pfam_panel_progress progress; /**< optional, may be NULL */
  void *progress_ctx;          /**< passed to progress */
  pfam_panel_method method;    /**< default ::PFAM_PANEL_AUTO */
  double far_tolerance;        /**< fast method: the far field's error in the matrix, relative to
                                    its largest entry, in [1e-7, 1e-2] (default 1e-5) */
  int threads;                 /**< fast method: threads, 0 (the default) for one per processor
                                    online, else 1 to 1024 */
} pfam_panel_options;

/**
 * @brief The default options.
 * @return GMRES, no symmetry plane, exact integrals to 10 diameters,
 *         tolerance 1e-10, at most 600 iterations, no progress callback; the
 *         method chosen by size (::PFAM_PANEL_AUTO), far-field tolerance
 *         1e-5, a thread per processor.
 */
PFAM_API pfam_panel_options pfam_panel_defaults(void);

/** @brief Result and diagnostics of pfam_panel_solve(). */
typedef struct pfam_panel_result {
  pfam_mat6 A;              /**< the apparent-mass matrix about the reference point, symmetrised */
  double asymmetry;         /**< max |A_ij - A_ji| / max |A_ij| before symmetrising: an error indicator */
  size_t panels;            /**< panels in the mesh */
  size_t unknowns;          /**< size of the largest linear system solved */
  int iterations;           /**< GMRES iterations, summed over right-hand sides (0 for LU) */
  size_t bytes;             /**< peak memory allocated */
  double seconds_assembly;  /**< wall time to build the system */
  double seconds_solve;     /**< wall time of the linear solves */
  double seconds;           /**< total wall time */
  double size_ratio;        /**< largest panel diameter over the median one: the error
                                 estimates (about 8/N) assume a mesh refined everywhere,
                                 and a ratio above about 8 says it is not */
  pfam_panel_method method; /**< the method that ran: ::PFAM_PANEL_DENSE or ::PFAM_PANEL_FAST */
  int far_order;            /**< fast: the order of the expansions (0 for dense) */
  double opening_angle;     /**< fast: the opening angle of the tree (0 for dense) */
} pfam_panel_result;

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
 * @param[in]  opt   options, or NULL for pfam_panel_defaults().
 * @param[out] out   the matrix and diagnostics; untouched on failure.
 * @param[out] why   optional: on failure, the reason.
 * @retval PFAM_OK
 * @retval PFAM_EINVAL      a pointer or the mesh's arrays are NULL, or the
 *                          solver is unknown.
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
                                                     pfam_panel_result *out, char *why);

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
 * @retval PFAM_OK
 * @retval PFAM_EINVAL      a pointer is NULL.
 * @retval PFAM_ENONFINITE  an input is NaN or infinite.
 * @retval PFAM_EDOM        n1, p out of range, the results too far apart,
 *                          or an extrapolation that overflows.
 * @retval PFAM_ENOTSPD     the extrapolated matrix is not positive
 *                          semi-definite.
 */
PFAM_API PFAM_NODISCARD pfam_status pfam_panel_richardson(const pfam_mat6 *A1, double n1,
                                                          const pfam_mat6 *A2, double n2,
                                                          double p, pfam_mat6 *out);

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
 * @param[out] why  optional: on failure, the reason (PFAM_WHY_LEN bytes);
 *                  for a mesh that pfam_mesh_check() refuses, its reason.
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
                                                         char *why);

PFAM_END_DECLS

#endif /* PARAFOIL_AM_PANEL_H */
