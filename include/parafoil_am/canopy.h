/**
 * @file canopy.h
 * @brief The canopy description shared by every parametric model.
 *
 * Geometry follows Barrows (2002), Figs. 3-5: a wing of span b, chord c and
 * section thickness t, bent on a circular arc of radius R and half-angle
 * Theta whose centre is the confluence point of the suspension lines.
 * See docs/conventions.md for the frame.
 */
#ifndef PARAFOIL_AM_CANOPY_H
#define PARAFOIL_AM_CANOPY_H

#include "defs.h"
#include "status.h"
#include "diag.h"

PFAM_BEGIN_DECLS

/**
 * @brief How far the span of an arched canopy may be from that of its arc
 *        and tip caps, 2 R sin(Theta) + t, relative to the span: 5%.
 */
#define PFAM_SPAN_RTOL 0.05

/**
 * @brief How the arch height ratio h* = h/b of Eq. 43 is evaluated.
 */
typedef enum pfam_hstar {
  /** h* = Theta/4, the right-hand side of Eq. 43; reproduces Table 2. */
  PFAM_HSTAR_QUARTER_THETA = 0,
  /** h* = (1 - cos Theta)/(2 sin Theta), the exact arc (left of Eq. 43). */
  PFAM_HSTAR_ARC = 1
} pfam_hstar;

/**
 * @brief Geometry and model constants of one canopy.
 *
 * Lengths are in any consistent unit.
 *
 * Geometry: the span b is the projected span, tip caps included. The arc of
 * radius R and half-angle Theta is the canopy's centreline; the two tip
 * caps add t/2 each beyond it, so an arched wing has b = 2 R sin(Theta) + t
 * (the paper's wing: 2 x 2.5 sin(0.611) + 0.15 = 3.018, its "almost exactly
 * 3"). b, R and Theta are therefore not independent: give two and derive the
 * third (pfam_canopy_from_span_angle(), pfam_canopy_from_span_radius()). A
 * flat wing (Theta = 0) has no arc; R then only places its centres.
 *
 * Domain (checked by every function that takes a canopy):
 * - span, chord, thickness > 0 and thickness <= chord;
 * - 0 <= arc_half_angle <= pi/2 (pi/2 is the semicircle, R/b = 1/2 in Fig. 6);
 * - arc_radius > 0 when arc_half_angle > 0, arc_radius >= 0 for a flat wing;
 * - for an arched wing, |b - (2 R sin(Theta) + t)| <= ::PFAM_SPAN_RTOL b
 *   (the field named is "span");
 * - k_A > 0 and k_B > 0;
 * - hstar is one of the ::pfam_hstar values.
 */
typedef struct pfam_canopy {
  double span;           /**< b, the projected span */
  double chord;          /**< c */
  double thickness;      /**< t, a length (the paper calls it a ratio but uses it as a length) */
  double arc_radius;     /**< R, from the confluence point to the canopy arc */
  double arc_half_angle; /**< Theta [rad]; 0 is a flat wing */
  double k_A;            /**< 3-D correction of Eq. 34 (axial mass) */
  double k_B;            /**< 3-D correction of Eq. 35 (side mass), defined by Eq. 40 */
  pfam_hstar hstar;      /**< choice of h* in Eq. 43 */
} pfam_canopy;

/**
 * @brief A canopy from its five numbers, with the paper's model constants,
 *        checked.
 *
 * Sets k_A = 0.85, k_B = 1.0 and h* = Theta/4, the choices behind Tables 1
 * and 2 (text after Eq. 40), and checks the canopy as pfam_canopy_check()
 * does: an arched wing's span must fit its arc, b = 2 R sin(Theta) + t
 * within ::PFAM_SPAN_RTOL (the paper's wing, b = 3, R = 2.5, Theta = 0.611,
 * spans 3.018). To give two of b, R and Theta and derive the third, use
 * pfam_canopy_from_span_angle() or pfam_canopy_from_span_radius().
 *
 * @param[in]  span            b [length]
 * @param[in]  chord           c [length]
 * @param[in]  thickness       t [length]
 * @param[in]  arc_radius      R (for a flat wing, the height of its centroid) [length]
 * @param[in]  arc_half_angle  Theta [rad]; 0 for a flat wing
 * @param[out] out             the canopy; untouched on error.
 * @param[out] diag            optional (may be NULL): on failure, the member at
 *                             fault and why (diag.h); untouched on success.
 * @retval PFAM_OK
 * @retval PFAM_EINVAL      @p out is NULL.
 * @return the statuses of pfam_canopy_check() otherwise.
 */
PFAM_API PFAM_NODISCARD pfam_status pfam_canopy_make(double span, double chord, double thickness,
                                                     double arc_radius, double arc_half_angle,
                                                     pfam_canopy *out, pfam_diag *diag);

/**
 * @brief An arched canopy from its span and half-angle: R = (b - t) / (2 sin
 *        Theta), with the paper's model constants (as pfam_canopy_make()).
 *
 * @param[in]  span            b, > thickness [length]
 * @param[in]  chord           c [length]
 * @param[in]  thickness       t [length]
 * @param[in]  arc_half_angle  Theta [rad], in (0, pi/2]
 * @param[out] out             the canopy; untouched on error.
 * @param[out] diag     optional (may be NULL): on failure, the member or argument at
 *                      fault and why (diag.h); untouched on success.
 * @retval PFAM_OK
 * @retval PFAM_EINVAL      @p out is NULL.
 * @retval PFAM_ENONFINITE  an input is NaN or infinite.
 * @retval PFAM_EDOM        Theta out of (0, pi/2], b <= t, a radius that
 *                          overflows, or a canopy pfam_canopy_check() refuses.
 */
PFAM_API PFAM_NODISCARD pfam_status pfam_canopy_from_span_angle(double span, double chord,
                                                                double thickness,
                                                                double arc_half_angle,
                                                                pfam_canopy *out, pfam_diag *diag);

/**
 * @brief An arched canopy from its span and arc radius: Theta = asin((b - t)
 *        / (2 R)), with the paper's model constants (as pfam_canopy_make()).
 *
 * @param[in]  span        b, > thickness and b - t <= 2 R (at most the
 *                         semicircle) [length]
 * @param[in]  chord       c [length]
 * @param[in]  thickness   t [length]
 * @param[in]  arc_radius  R > 0 [length]
 * @param[out] out         the canopy; untouched on error.
 * @param[out] diag     optional (may be NULL): on failure, the member or argument at
 *                      fault and why (diag.h); untouched on success.
 * @retval PFAM_OK
 * @retval PFAM_EINVAL      @p out is NULL.
 * @retval PFAM_ENONFINITE  an input is NaN or infinite.
 * @retval PFAM_EDOM        R <= 0, b <= t, b - t > 2 R, or a canopy
 *                          pfam_canopy_check() refuses.
 */
PFAM_API PFAM_NODISCARD pfam_status pfam_canopy_from_span_radius(double span, double chord,
                                                                 double thickness,
                                                                 double arc_radius,
                                                                 pfam_canopy *out, pfam_diag *diag);

/**
 * @brief Check a canopy against the domain of the models.
 *
 * @param[in]  c      the canopy.
 * @param[out] diag   optional (may be NULL). On failure, its field is the
 *                    first offending member ("span", "chord", "thickness",
 *                    "arc_radius", "arc_half_angle", "k_A", "k_B", "hstar"),
 *                    or "canopy" when @p c is NULL; "span" also when an
 *                    arched wing's span does not fit its arc ("b = 9 does
 *                    not fit 2 R sin(Theta) + t = 3.018 within 5%").
 *                    Untouched on success.
 * @retval PFAM_OK          the canopy is valid.
 * @retval PFAM_EINVAL      @p c is NULL or hstar is unknown.
 * @retval PFAM_ENONFINITE  a member is NaN or infinite.
 * @retval PFAM_EDOM        a member is outside the domain listed at ::pfam_canopy.
 */
PFAM_API PFAM_NODISCARD pfam_status pfam_canopy_check(const pfam_canopy *c, pfam_diag *diag);

PFAM_END_DECLS

#endif /* PARAFOIL_AM_CANOPY_H */
