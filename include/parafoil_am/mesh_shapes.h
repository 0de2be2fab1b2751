/**
 * @file mesh_shapes.h
 * @brief Generated meshes: the canopy of Barrows (2002) with the paper's
 *        or other sections, and ellipsoids (libparafoil_am_panel).
 *
 * Index: ::pfam_section, pfam_section_ellipse(), pfam_section_parse(),
 * pfam_section_eval(), ::pfam_canopy_mesh_options,
 * pfam_canopy_mesh_options_init(), pfam_mesh_canopy(), pfam_mesh_ellipsoid().
 */
#ifndef PARAFOIL_AM_MESH_SHAPES_H
#define PARAFOIL_AM_MESH_SHAPES_H

#include <stddef.h>

#include "defs.h"
#include "status.h"
#include "diag.h"
#include "canopy.h"
#include "mesh.h"

PFAM_BEGIN_DECLS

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
 *        Figs. 3-5), the default of ::pfam_canopy_mesh_options.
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
 * own thickness (pfam_mesh_canopy()), so that "naca4:2412" on a
 * canopy with t/c = 0.15 is the 24xx mean line with the NACA 4-digit
 * thickness form at 15%. A program may check the digits against t/c, or
 * take them for t/c when none is given (pfam-panel does).
 *
 * @param[in]  spec             the name, NUL-terminated, in lower case.
 * @param[out] out              the section.
 * @param[out] thickness_ratio  optional (NULL): the name's thickness over
 *                              the chord, 0 for "ellipse".
 * @param[out] diag             optional: on failure, the field "section" and
 *                              why ("naca4:24x2 is not naca4: and four
 *                              digits").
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
                                                       double *thickness_ratio, pfam_diag *diag);

/**
 * @brief The mean line and half-thickness of a section at a station, over
 *        the chord: the curves pfam_mesh_canopy() meshes.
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
 * @param[out] diag             optional: on failure, the field at fault and why.
 * @retval PFAM_OK
 * @retval PFAM_EINVAL      a pointer is NULL, or s->kind is unknown.
 * @retval PFAM_ENONFINITE  s->camber, s->camber_position (when read),
 *                          thickness_ratio or x is NaN or infinite.
 * @retval PFAM_EDOM        camber outside [0, ::PFAM_SECTION_MAX_CAMBER],
 *                          camber_position (when read) outside (0.05, 0.95),
 *                          thickness_ratio or x outside its range.
 * On failure the outputs are untouched.
 */
PFAM_API PFAM_NODISCARD pfam_status pfam_section_eval(const pfam_section *s, double thickness_ratio,
                                                      double x, double *mean,
                                                      double *half_thickness, pfam_diag *diag);

/**
 * @brief How pfam_mesh_canopy() meshes a canopy. Versioned: fill it with
 *        pfam_canopy_mesh_options_init(), then set what differs.
 */
typedef struct pfam_canopy_mesh_options {
  size_t size;          /**< sizeof the struct as the caller compiled it (set by init) */
  pfam_section section; /**< the section; default pfam_section_ellipse(), the paper's */
  size_t panels;        /**< > 0: about this many panels, the counts chosen as
                             n_around = n_span = 2 round(sqrt(panels / 1.2) / 2), at
                             least 8, and n_tip = n_around / 10, at least 1, so that
                             panels = 1.2 n_around^2 (the paper's 1920 gives 40, 40,
                             4); 0: the three counts below. Default 1920, at most
                             ::PFAM_MESH_MAX_ITEMS */
  size_t n_around;      /**< with panels = 0: faces around a section, even, 8..4096 */
  size_t n_span;        /**< with panels = 0: faces along the constant part, even, 2..4096 */
  size_t n_tip;         /**< with panels = 0: rings on each cap, 1..256 */
} pfam_canopy_mesh_options;

/**
 * @brief Fill canopy mesh options with the defaults: the paper's ellipse,
 *        about 1920 panels (40 around, 40 along, 4 rings on each cap).
 *
 * @param[out] o     the options.
 * @param[in]  size  sizeof *o, as the caller compiled it.
 * @param[out] diag  optional: on failure, why.
 * @retval PFAM_OK
 * @retval PFAM_EINVAL  @p o is NULL, or @p size is smaller than this
 *                      version's struct.
 */
PFAM_API PFAM_NODISCARD pfam_status pfam_canopy_mesh_options_init(pfam_canopy_mesh_options *o,
                                                                  size_t size, pfam_diag *diag);

/**
 * @brief Mesh of the canopy of Barrows (2002), Figs. 3-5, with the paper's
 *        elliptic section or another (::pfam_section).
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
 *
 * Coordinates are body axes relative to the confluence point (canopy at
 * negative z). Panels: n_around n_span quadrilaterals on the constant part
 * and n_around n_tip on each cap (triangles at the cap apex).
 *
 *
 * Sections other than the paper's ellipse:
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
 *
 * With pfam_section_ellipse() the section is the paper's ellipse exactly.
 *
 * @param[in]  c     the canopy (see ::pfam_canopy; k_A, k_B, hstar unused);
 *                   its thickness is the section's maximum thickness.
 * @param[in]  opt   the section and the resolution, or NULL for the
 *                   defaults (pfam_canopy_mesh_options_init()).
 * @param[out] out   the mesh; release with pfam_mesh_free(). Untouched on
 *                   failure.
 * @param[out] diag  optional: on failure, the member or option at fault
 *                   ("span", "options.n_around", "section.camber") and why.
 * @retval PFAM_OK
 * @retval PFAM_EINVAL      a pointer is NULL, the options' size is wrong, or
 *                          the section's kind is unknown.
 * @retval PFAM_ENONFINITE  a canopy member, the camber or the camber
 *                          position (when read) is NaN or infinite.
 * @retval PFAM_EDOM        the canopy is outside pfam_canopy_check()'s
 *                          domain, a count is out of range, b <= t (no room
 *                          between the caps), the arc's radius (b - t)/(2
 *                          sin Theta) is not above t/2 (the sections would
 *                          meet or cross on the x axis through the
 *                          confluence point, and the surface would bound no
 *                          body), the camber is outside [0,
 *                          ::PFAM_SECTION_MAX_CAMBER] or its position
 *                          (when read) outside (0.05, 0.95).
 * @retval PFAM_ENOMEM
 * When several inputs are bad the first of PFAM_EINVAL, PFAM_ENONFINITE,
 * PFAM_EDOM decides.
 */
PFAM_API PFAM_NODISCARD pfam_status pfam_mesh_canopy(const pfam_canopy *c,
                                                     const pfam_canopy_mesh_options *opt,
                                                     pfam_mesh *out, pfam_diag *diag);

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
 *
 * @param[in]  semi_axes   a, b, c > 0.
 * @param[in]  polar_axis  0, 1 or 2.
 * @param[in]  n_around    even, 8..4096.
 * @param[in]  n_along     2..4096.
 * @param[out] out         the mesh; release with pfam_mesh_free().
 * @param[out] diag        optional: on failure, the argument at fault and why.
 * @retval PFAM_OK, PFAM_EINVAL (NULL, polar_axis), PFAM_ENONFINITE,
 *         PFAM_EDOM, PFAM_ENOMEM.
 */
PFAM_API PFAM_NODISCARD pfam_status pfam_mesh_ellipsoid(const double semi_axes[3], int polar_axis,
                                                        size_t n_around, size_t n_along,
                                                        pfam_mesh *out, pfam_diag *diag);

PFAM_END_DECLS

#endif /* PARAFOIL_AM_MESH_SHAPES_H */
