/**
 * @file air.h
 * @brief The air enclosed by the canopy: its rigid-body inertia, part of the
 *        real mass.
 *
 * A ram-air canopy's cells hold air that moves with it. A simulator counts
 * that air as mass of the body (Lissaman and Brown call it included mass;
 * the paper's Nomenclature counts it in the real mass of Eq. 59), not as
 * apparent mass: add this matrix to pfam_rigid_matrix()'s, about the same
 * point, and give the sum to pfam_accelerations() as A_real
 * (docs/dynamics.md, section 2).
 */
#ifndef PARAFOIL_AM_AIR_H
#define PARAFOIL_AM_AIR_H

#include "defs.h"
#include "status.h"
#include "diag.h"
#include "types.h"
#include "canopy.h"

PFAM_BEGIN_DECLS

/**
 * @brief The 6x6 rigid-body inertia, about a point O, of the air that fills
 *        the canopy's geometry.
 *
 * The geometry is the one pfam_mesh_canopy() meshes (docs/panel.md), with a
 * = c/2 and h = t/2:
 * - an arched wing (Theta > 0): elliptic sections of semi-axes a (along x)
 *   and h (radially, in the y-z plane) whose centres run along the arc of
 *   half-angle Theta about the confluence point, on the radius that makes
 *   the body b wide across its tips, R_m = (b - t)/(2 sin Theta) (R itself
 *   when the span fits the arc exactly; pfam_canopy_check() allows 5%), so
 *   that the body is the torus segment traced by the section;
 * - a flat wing (Theta = 0): a straight elliptic cylinder of length b - t
 *   along y, its axis at height R above the confluence point;
 * - at each tip a cap, the half-ellipsoid of semi-axes a, h, h that
 *   continues the tip section along the arc's tangent (along y for the flat
 *   wing).
 * The air is a rigid body of uniform density rho, so the result is
 * A_o = [m I, -m r^x; m r^x, J_G - m r^x r^x], r = G - O, with the mass m,
 * the centroid G and the inertia J_G about G of that body (Eq. 59's form,
 * as pfam_rigid_matrix() builds it). Every moment is exact, in closed form:
 * - the volume is Pappus's, V = (pi a h) 2 R_m Theta + (4/3) pi a h^2
 *   (b - t in place of 2 R_m Theta for the flat wing);
 * - the torus segment's moments integrate the section over the arc angle
 *   phi with dV = (R_m + s) dphi dA, where s is the distance from the arc
 *   across the section (outward) and dA = dx ds;
 * - the caps' are those of the half-ellipsoid, placed and turned.
 * docs/dynamics.md (section 2) gives the formulas and works the paper's
 * wing by hand. By the canopy's symmetry G lies on the z axis and J_G is
 * diagonal. The mass is A_o.m[0][0], the volume the mass over rho, and
 * G = O + (A_o.m[1][5], -A_o.m[0][5], A_o.m[0][4]) / mass.
 *
 * The moments are taken about the arc's midpoint (0, 0, -R_m), as the
 * section's area times polynomials in c, t and b - t and ratios of Theta
 * evaluated by series where the closed forms cancel (small Theta), and
 * moved to O by the parallel-axis rule last: a nearly flat arc (R_m huge)
 * loses no precision, Theta -> 0 tends continuously to the flat wing's
 * numbers (about the centroid), no ratio of the lengths loses precision,
 * and scaling every length by a power of two scales the result exactly
 * (while it stays in the normal range; entries below it are rounded to
 * subnormals or zero, not refused). The result is exactly symmetric and
 * positive semi-definite (its Schur complement is J_G, diagonal and
 * positive).
 *
 * @param[in]  c     the canopy (k_A, k_B and hstar are checked, not used).
 *                   Domain: pfam_canopy_check(), span > thickness, and for
 *                   an arched wing R_m >= t/2, that is
 *                   b - t >= t sin(Theta), so that no section crosses the
 *                   x axis through the confluence point (the body would
 *                   overlap itself; the paper's wing has R_m = 2.48, about
 *                   33 t/2).
 * @param[in]  rho   the density of the enclosed air, > 0 [mass/length^3]:
 *                   with SI lengths and kg/m^3 the result is in kg, kg m and
 *                   kg m^2.
 * @param[in]  o     O relative to the confluence point, body axes
 *                   (x forward, y right, z down) [length]; any point.
 * @param[out] A_o   the matrix about O; untouched on error.
 * @param[out] diag     optional (may be NULL): on failure, the member or argument at
 *                      fault and why (diag.h); untouched on success.
 * @retval PFAM_OK
 * @retval PFAM_EINVAL      a pointer is NULL, or hstar is unknown.
 * @retval PFAM_ENONFINITE  a canopy member, rho or a component of o is NaN
 *                          or infinite.
 * @retval PFAM_EDOM        the canopy is outside its domain
 *                          (pfam_canopy_check()), span <= thickness (no
 *                          room between the caps), R_m < t/2, rho <= 0,
 *                          R_m overflows
 *                          (a half-angle too small for the span), or the
 *                          result overflows.
 *
 * When several inputs are bad, the first of PFAM_EINVAL, PFAM_ENONFINITE,
 * PFAM_EDOM decides (status.h): a NaN density beats a canopy outside its
 * domain.
 *
 * Aliasing: @p o may point into @p A_o. No allocation, no global state.
 */
PFAM_API PFAM_NODISCARD pfam_status pfam_enclosed_air_matrix(const pfam_canopy *c, double rho,
                                                             const double o[3], pfam_mat6 *A_o,
                                                             pfam_diag *diag);

PFAM_END_DECLS

#endif /* PARAFOIL_AM_AIR_H */
