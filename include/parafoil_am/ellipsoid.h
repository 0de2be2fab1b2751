/**
 * @file ellipsoid.h
 * @brief The exact apparent mass of an ellipsoid in an unbounded ideal fluid:
 *        the yardstick for panel methods and parametric models.
 */
#ifndef PARAFOIL_AM_ELLIPSOID_H
#define PARAFOIL_AM_ELLIPSOID_H

#include "defs.h"
#include "status.h"
#include "diag.h"
#include "types.h"

PFAM_BEGIN_DECLS

/**
 * @brief Apparent-mass matrix of an ellipsoid about its centre.
 *
 * Lamb, Hydrodynamics, sec. 373. With semi-axes a, b, c along x, y, z, the
 * volume V = (4/3) pi a b c and
 * alpha0 = (2/3) a b c R_D(b^2, c^2, a^2) (and cyclically beta0, gamma0;
 * Carlson's symmetric integral, by the duplication algorithm):
 * - m11 = alpha0 / (2 - alpha0) V, and cyclically;
 * - I_x = (V/5) (b^2-c^2)^2 (gamma0-beta0) / [2(b^2-c^2) + (b^2+c^2)(beta0-gamma0)],
 *   and cyclically.
 * The matrix is diagonal in the body axes. The forms are rearranged with
 * alpha0 + beta0 + gamma0 = 2 so that no difference of nearly equal numbers
 * remains, the semi-axes are scaled by a power of two before R_D, and the
 * terms are formed with an extended exponent: thin disks keep full precision
 * (16 eps against their closed forms) down to axis ratios of 1e-300.
 * A needle whose middle semi-axis is below 2^-760 of the largest is refused
 * with PFAM_EDOM, since no density gives it a nonzero m11 and a finite I22
 * (docs/equations.md, "Range of the arithmetic").
 *
 * @param[in]  semi_axes  a, b, c > 0 [length].
 * @param[in]  rho        fluid density > 0 [mass/length^3].
 * @param[out] A          rho times diag(m11, m22, m33, I_x, I_y, I_z).
 * @param[out] diag     optional (may be NULL): on failure, the member or argument at
 *                      fault and why (diag.h); untouched on success.
 * @retval PFAM_OK
 * @retval PFAM_EINVAL      a pointer is NULL.
 * @retval PFAM_ENONFINITE  an input is NaN or infinite.
 * @retval PFAM_EDOM        a semi-axis or rho is <= 0, or a term would
 *                          overflow or a mass underflow to zero (rho is
 *                          applied before the one rounding to double), or
 *                          the needle above.
 *
 * Aliasing: @p semi_axes may point into @p A.
 */
PFAM_API PFAM_NODISCARD pfam_status pfam_ellipsoid_matrix(const double semi_axes[3], double rho,
                                                          pfam_mat6 *A, pfam_diag *diag);

PFAM_END_DECLS

#endif /* PARAFOIL_AM_ELLIPSOID_H */
