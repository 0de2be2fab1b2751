/**
 * @file terms.h
 * @brief The eight fundamental parameters of apparent mass and the parametric
 *        models that estimate them.
 *
 * References: T. M. Barrows, "Apparent Mass of Parafoils with Spanwise
 * Camber", J. Aircraft 39(3), 2002. Equation numbers are the paper's.
 */
#ifndef PARAFOIL_AM_TERMS_H
#define PARAFOIL_AM_TERMS_H

#include "defs.h"
#include "status.h"
#include "diag.h"
#include "canopy.h"

PFAM_BEGIN_DECLS

/**
 * @brief The eight fundamental parameters of apparent inertia (paper's
 *        Conclusions; Table 2).
 *
 * Per unit air density: masses in length^3, inertias in length^5. The
 * centres are heights above the confluence point (positive for a canopy above
 * it), so the pitch centre is the point (0, 0, -a_pc) in body axes and the
 * roll centre (0, 0, -a_rc).
 */
typedef struct pfam_terms {
  double m[3]; /**< m11, m22, m33: apparent masses along x, y, z */
  double I[3]; /**< I11 about the roll centre, I22 about the pitch centre, I33 (yaw) */
  double a_pc; /**< height of the pitch centre above the confluence point */
  double a_rc; /**< height of the roll centre above the confluence point */
} pfam_terms;

/**
 * @brief Flat-wing terms, Eqs. 34-39.
 *
 * m11 = k_A pi t^2 b/4 (34), m22 = k_B pi t^2 c/4 (35),
 * m33 = AR/(1+AR) pi c^2 b/4 (36), I11 = 0.055 AR/(1+AR) b S^2 (37),
 * I22 = 0.0308 AR/(1+AR) c^3 S (38), I33 = 0.055 b^3 t^2 (39),
 * with AR = b/c and S = b c.
 *
 * A flat wing has one centre, its centroid, at height R above the confluence
 * point: a_pc = a_rc = arc_radius. R = 0 makes the frame origin the centroid.
 * arc_half_angle is validated but otherwise ignored.
 *
 * @param[in]  c    the canopy (see ::pfam_canopy for the domain).
 * @param[out] out  the eight parameters, per unit density [length^3, length^5,
 *                  length].
 * @param[out] diag     optional (may be NULL): on failure, the member or argument at
 *                      fault and why (diag.h); untouched on success.
 * @retval PFAM_OK          success.
 * @retval PFAM_EINVAL      @p c or @p out is NULL, or c->hstar is unknown.
 * @retval PFAM_ENONFINITE  a member of @p c is NaN or infinite.
 * @retval PFAM_EDOM        a member of @p c is outside the domain of
 *                          ::pfam_canopy, or the result would overflow
 *                          (e.g. b^3 t^2 beyond DBL_MAX). An intermediate
 *                          value never causes a refusal: inputs outside
 *                          [2^-64, 2^64) are evaluated with an extended
 *                          exponent (docs/equations.md, "Range of the
 *                          arithmetic").
 *
 *
 * Validity: the constants 0.055 and 0.0308 are calibrated near AR = 3
 * (Lissaman and Brown, via the text after Eq. 39).
 */
PFAM_API PFAM_NODISCARD pfam_status pfam_flat_terms(const pfam_canopy *c, pfam_terms *out,
                                                    pfam_diag *diag);

/**
 * @brief Arched-wing terms, Eqs. 43-55.
 *
 * - h* from Eq. 43, as selected by c->hstar;
 * - a_pc = R sin(Theta)/Theta, the arc centroid (44);
 * - a_rc = a_pc m_f22 / (m_f22 + I_f11/R^2) (50);
 * - m11 = k_A (1 + (8/3) h*^2) pi t^2 b/4 (51);
 * - m22 = (R^2 m_f22 + I_f11)/a_pc^2 (52);
 * - m33 = m_f33 (text after Eq. 52);
 * - I11 = (a_pr/a_pc)^2 R^2 m_f22 + (a_rc/a_pc)^2 I_f11, a_pr = a_pc - a_rc (53);
 * - I22 = I_f22 (54);
 * - I33 = 0.055 (1 + 8 h*^2) b^3 t^2 (55);
 *
 * where the f terms are those of pfam_flat_terms() for the same canopy.
 *
 * For Theta = 0 the result is exactly that of pfam_flat_terms(). As R grows
 * with the span fixed (Theta = asin(b/2R)) the terms converge to the flat
 * ones, with an error of order (b/R)^2.
 *
 * @param[in]  c    the canopy (see ::pfam_canopy for the domain).
 * @param[out] out  the eight parameters, per unit density [length^3, length^5,
 *                  length].
 * @param[out] diag     optional (may be NULL): on failure, the member or argument at
 *                      fault and why (diag.h); untouched on success.
 * @retval PFAM_OK          success.
 * @retval PFAM_EINVAL      @p c or @p out is NULL, or c->hstar is unknown.
 * @retval PFAM_ENONFINITE  a member of @p c is NaN or infinite.
 * @retval PFAM_EDOM        a member of @p c is outside the domain of
 *                          ::pfam_canopy, or the result would overflow
 *                          (e.g. b^3 t^2 beyond DBL_MAX). An intermediate
 *                          value never causes a refusal: inputs outside
 *                          [2^-64, 2^64) are evaluated with an extended
 *                          exponent (docs/equations.md, "Range of the
 *                          arithmetic").
 *
 *
 * Validity: calibrated by the paper at AR = 3, t/c = 0.15, R/c = 2.5,
 * Theta = 35 deg against potential-flow panel results (Table 2).
 */
PFAM_API PFAM_NODISCARD pfam_status pfam_arched_terms(const pfam_canopy *c, pfam_terms *out,
                                                      pfam_diag *diag);

/**
 * @brief The Lissaman-Brown (1993) ellipsoid-based terms, for comparison.
 *
 * Per unit density, with a* = h* (Eq. 43, following c->hstar), t* = t/c and
 * AR = b/c:
 * - m11 = 0.666 (1 + 8/3 a*^2) t^2 b
 * - m22 = 0.267 [1 + 2 (a* / t*)^2 AR^2 (1 - t*^2)] t^2 c
 * - m33 = 0.785 sqrt(1 + 2 a*^2 (1 - t*^2)) AR/(1+AR) b c^2
 * - I11 = 0.055 AR/(1+AR) b^3 c^2
 * - I22 = 0.0308 AR/(1+AR) [1 + (pi/6)(1+AR) AR a*^2 t*^2] c^4 b
 * - I33 = 0.0555 (1 + 8 a*^2) t^2 b^3
 *
 * The model has a single centre. This library puts it at the arc centroid,
 * a_pc = a_rc = R sin(Theta)/Theta (Eq. 44), or at height R when Theta = 0.
 * k_A and k_B are validated but not used: the model's constants 0.666 and
 * 0.267 correspond to k_A = 0.848 and k_B = 0.339.
 *
 * @param[in]  c    the canopy (see ::pfam_canopy for the domain).
 * @param[out] out  the eight parameters, per unit density [length^3, length^5,
 *                  length].
 * @param[out] diag     optional (may be NULL): on failure, the member or argument at
 *                      fault and why (diag.h); untouched on success.
 * @retval PFAM_OK          success.
 * @retval PFAM_EINVAL      @p c or @p out is NULL, or c->hstar is unknown.
 * @retval PFAM_ENONFINITE  a member of @p c is NaN or infinite.
 * @retval PFAM_EDOM        a member of @p c is outside the domain, or the
 *                          result would overflow (an intermediate value never
 *                          causes a refusal: the model is evaluated with an
 *                          extended exponent).
 *
 * Reference: P. B. S. Lissaman and G. J. Brown, "Apparent Mass Effects on
 * Parafoil Dynamics", AIAA 93-1236, 1993.
 */
PFAM_API PFAM_NODISCARD pfam_status pfam_lissaman_brown_terms(const pfam_canopy *c, pfam_terms *out,
                                                              pfam_diag *diag);

/**
 * @name The box the corrected model was fitted over
 * Aspect ratio b/c, thickness ratio t/c and arc half-angle Theta of the
 * canopies of the design-space map (docs/accuracy.md). pfam_corrected_terms()
 * refuses a canopy outside it rather than extrapolate.
 * @{
 */
#define PFAM_CORRECTED_AR_MIN 2.0                   /**< smallest b/c */
#define PFAM_CORRECTED_AR_MAX 6.0                   /**< largest b/c */
#define PFAM_CORRECTED_TC_MIN 0.08                  /**< smallest t/c */
#define PFAM_CORRECTED_TC_MAX 0.25                  /**< largest t/c */
#define PFAM_CORRECTED_THETA_MAX 1.0471975511965976 /**< largest Theta [rad]: 60 deg */
/** @} */

/**
 * @brief Check a canopy against the domain of pfam_corrected_terms(): the
 *        canopy's own (pfam_canopy_check()) and the fitted box.
 *
 * A bound is met within a relative 1e-9, so that a ratio computed from
 * rounded lengths (b/c = 6.0000000001) is inside.
 *
 * @param[in]  c      the canopy.
 * @param[out] diag   optional (may be NULL). On failure, its field is the
 *                    member at fault as pfam_canopy_check() names it; for
 *                    the box, "span" when b/c is outside
 *                    [::PFAM_CORRECTED_AR_MIN, ::PFAM_CORRECTED_AR_MAX],
 *                    "thickness" when t/c is outside
 *                    [::PFAM_CORRECTED_TC_MIN, ::PFAM_CORRECTED_TC_MAX],
 *                    "arc_half_angle" when Theta is above
 *                    ::PFAM_CORRECTED_THETA_MAX, and its message the
 *                    quantity and the box ("b/c = 7.2 is outside the
 *                    corrected model's fitted box, b/c in [2, 6], t/c in
 *                    [0.08, 0.25] and Theta in [0, 60 deg]"). Untouched on
 *                    success.
 * @retval PFAM_OK          inside the box.
 * @retval PFAM_EINVAL      @p c is NULL or c->hstar is unknown.
 * @retval PFAM_ENONFINITE  a member is NaN or infinite.
 * @retval PFAM_EDOM        outside the canopy's domain or outside the box.
 */
PFAM_API PFAM_NODISCARD pfam_status pfam_corrected_check(const pfam_canopy *c, pfam_diag *diag);

/**
 * @brief The corrected model: Barrows' arched-wing terms times correction
 *        factors fitted to the panel method over the design space.
 *
 * With AR = b/c, t* = t/c, x = (AR - 4)/2, y = (t* - 0.165)/0.085 and
 * z = (Theta / 60 deg)^2 (each in [-1, 1] or [0, 1] over the box), q_d the
 * monomials of x, y, z of total degree at most d, and
 * - B = the terms of pfam_arched_terms() for the canopy with the paper's
 *   constants k_A = 0.85, k_B = 1 and h* = Theta/4, Eqs. 43-55;
 * - w = 1 - B.a_rc / B.a_pc = I_f11 / (R^2 m_f22 + I_f11) (Eq. 50), the
 *   share of the flat wing's roll inertia in the arched side mass (Eq. 52);
 * - k = s(Theta) / (AR^2 t*^2), s(Theta) = (1 - sin(2 Theta)/(2 Theta))/2,
 *   the yaw inertia of the inclined sections turning chordwise (which
 *   goes as c^4 b s) against the t^2 b^3 of Eq. 55;
 * - P = q_d0 . C0 + w q_d1 . C1 + k q_d2 . C2, with degrees d0 <= 3 and
 *   d1, d2 <= 3 (or the block absent) chosen per term;
 *
 * each term is
 * - m_ii = B.m_ii P_i and I_ii = B.I_ii P_{3+i};
 * - a_pc = B.a_pc + R (z q_d0 . C0 + w q_d1 . C1 + k q_d2 . C2);
 * - a_rc = a_pc (1 - w P_7);
 *
 * with 199 coefficients in all, fitted by least squares to the panel
 * method's terms (Richardson-extrapolated, elliptic sections) on the 175
 * canopies of the map; docs/accuracy.md gives the fit, its errors on
 * canopies left out of it, and how to redo it.
 *
 * Properties: continuous in the canopy; dimensionally consistent (the
 * factors depend on ratios only, so the terms scale as c^3 and c^5 and the
 * centres as c); as Theta -> 0, z, w and k vanish and the terms tend to
 * those at Theta = 0: the flat-wing terms of Eqs. 34-39 times the factors
 * q_d0(x, y, 0) . C0, with both centres at height R. k_A, k_B and hstar
 * of @p c are validated but not used: the fit replaces them. Costs about
 * three times pfam_arched_terms().
 *
 * @param[in]  c    the canopy (see ::pfam_canopy), inside the box.
 * @param[out] out  the eight parameters, per unit density [length^3, length^5,
 *                  length]; untouched on error.
 * @param[out] diag     optional (may be NULL): on failure, the member or argument at
 *                      fault and why (diag.h); untouched on success.
 * @retval PFAM_OK          success.
 * @retval PFAM_EINVAL      @p c or @p out is NULL, or c->hstar is unknown.
 * @retval PFAM_ENONFINITE  a member of @p c is NaN or infinite.
 * @retval PFAM_EDOM        the canopy is outside its domain or outside the
 *                          fitted box, b/c in [2, 6], t/c in [0.08, 0.25]
 *                          and Theta in [0, 60 deg] (the diag names the
 *                          member and the box, as pfam_corrected_check()),
 *                          or the result would overflow.
 *
 * Validity: the box above, for canopies with elliptic sections; within it
 * every term is within 1% of the panel method and both centres within 0.2%
 * of R, on canopies left out of the fit (docs/accuracy.md). Airfoil sections
 * move the terms by the amounts docs/accuracy.md lists.
 */
PFAM_API PFAM_NODISCARD pfam_status pfam_corrected_terms(const pfam_canopy *c, pfam_terms *out,
                                                         pfam_diag *diag);

PFAM_END_DECLS

#endif /* PARAFOIL_AM_TERMS_H */
