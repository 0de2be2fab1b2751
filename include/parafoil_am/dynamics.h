/**
 * @file dynamics.h
 * @brief Equations of motion with real and apparent mass (Barrows 2002,
 *        Eqs. 58-69), in the general Kirchhoff form, with a steady wind.
 *
 * Nothing here assumes the Barrows structure: every matrix may be any
 * symmetric 6x6 generalized inertia about the same body-fixed point O (from
 * pfam_matrix(), a panel code or a measurement). Derivation: docs/dynamics.md.
 * State order [v; omega], body axes (x forward, y right, z down).
 */
#ifndef PARAFOIL_AM_DYNAMICS_H
#define PARAFOIL_AM_DYNAMICS_H

#include "defs.h"
#include "status.h"
#include "diag.h"
#include "types.h"

PFAM_BEGIN_DECLS

/**
 * Matrices that must be symmetric are accepted when
 * |A_ij - A_ji| <= PFAM_SYMMETRY_RTOL * max_k |A_kk|; the symmetric part
 * (A + A^T)/2 is then what is used as the inertia (J_cg in
 * pfam_rigid_matrix(), the left side of pfam_accelerations()), while momenta
 * [p; h] = A [v; w] use A as given. (For a positive semi-definite matrix the
 * largest diagonal entry bounds every entry.) Matrices moved by
 * pfam_translate() are symmetric to a few ulps and pass.
 */
#define PFAM_SYMMETRY_RTOL 1e-12

/** Flag: drop the steady-state "Munk" moment -v x (A11 v) from the
 *  apparent-mass terms (text after Eq. 66), because aerodynamic moment
 *  coefficients usually contain it already. */
#define PFAM_OMIT_MUNK 0x1u

/**
 * @brief Generalized inertia of the real mass about O, Eq. 59.
 *
 * A_o = [m I, -m r^x; m r^x, J_cg - m r^x r^x], where r^x r^x is the cross
 * product matrix of r_cg squared (J_oR of Eq. 59 by the parallel-axis theorem).
 * "Real mass" is the solid mass plus the enclosed air (Nomenclature).
 *
 * @param[in]  mass  m > 0 [mass].
 * @param[in]  r_cg  centre of real mass relative to O, body axes [length].
 * @param[in]  J_cg  inertia about the centre of mass [mass length^2];
 *                   symmetric (to ::PFAM_SYMMETRY_RTOL) and positive definite.
 * @param[out] A_o   the 6x6 matrix; exactly symmetric.
 * @param[out] diag     optional (may be NULL): on failure, the member or argument at
 *                      fault and why (diag.h); untouched on success.
 * @retval PFAM_OK
 * @retval PFAM_EINVAL      a pointer is NULL.
 * @retval PFAM_ENONFINITE  an input is NaN or infinite.
 * @retval PFAM_EDOM        mass <= 0, or the result would overflow (also
 *                          when J_cg is not symmetric or not positive
 *                          definite as well: EDOM comes first, status.h).
 * @retval PFAM_ENOTSPD     J_cg is not symmetric, or not positive definite:
 *                          a Cholesky pivot at or below 16 eps times its
 *                          diagonal entry counts as singular.
 *
 * Aliasing: r_cg may point into J_cg; outputs never overlap inputs of
 * another type in valid C, and the result is written last.
 */
PFAM_API PFAM_NODISCARD pfam_status pfam_rigid_matrix(double mass, const double r_cg[3],
                                                      const pfam_mat3 *J_cg, pfam_mat6 *A_o,
                                                      pfam_diag *diag);

/**
 * @brief Linear and angular momentum about O, Eq. 26: [p; h] = A_o [v; w].
 *
 * @param[in]  A_o  any 6x6 matrix, finite.
 * @param[in]  v    velocity of O [length/time].
 * @param[in]  w    angular velocity [rad/time].
 * @param[out] p    linear momentum [mass length/time].
 * @param[out] h    angular momentum about O [mass length^2/time].
 * @param[out] diag     optional (may be NULL): on failure, the member or argument at
 *                      fault and why (diag.h); untouched on success.
 * @retval PFAM_OK
 * @retval PFAM_EINVAL      a pointer is NULL.
 * @retval PFAM_ENONFINITE  an input is NaN or infinite.
 * @retval PFAM_EDOM        the result would overflow.
 *
 * Aliasing: p and h may alias v, w or each other's inputs (p = v is fine);
 * p and h must not overlap each other.
 */
PFAM_API PFAM_NODISCARD pfam_status pfam_momentum(const pfam_mat6 *A_o, const double v[3],
                                                  const double w[3], double p[3], double h[3],
                                                  pfam_diag *diag);

/**
 * @brief Nonlinear (velocity-product) force and moment, Kirchhoff's form of
 *        Eqs. 60-61 and 63-68, corrected.
 *
 * With [p; h] = A_o [v; w]: f = -w x p and g = -v x p - w x h. These are the
 * terms that join the external force and moment on the right of Eq. 69.
 * The printed Eqs. 60 and 61 have f = +w x p, and Eq. 68 orders M_a D^T as
 * D^T M_a; both are corrected here (docs/equations.md).
 *
 * With ::PFAM_OMIT_MUNK, v x (A11 v) is added to g, which removes the
 * steady-state Munk moment -v x (A11 v) (text after Eq. 66). For real mass
 * (A11 = m I) that term is zero anyway.
 *
 * @param[in]  A_o    any 6x6 matrix, finite (symmetric for the result to be
 *                    Kirchhoff's).
 * @param[in]  v      velocity of O relative to the fluid the momenta belong
 *                    to (the air for apparent mass, inertial for real mass)
 *                    [length/time].
 * @param[in]  w      angular velocity [rad/time].
 * @param[in]  flags  0 or ::PFAM_OMIT_MUNK.
 * @param[out] f      nonlinear force [mass length/time^2].
 * @param[out] g      nonlinear moment about O [mass length^2/time^2].
 * @param[out] diag     optional (may be NULL): on failure, the member or argument at
 *                      fault and why (diag.h); untouched on success.
 * @retval PFAM_OK
 * @retval PFAM_EINVAL      a pointer is NULL, or flags has an unknown bit.
 * @retval PFAM_ENONFINITE  an input is NaN or infinite.
 * @retval PFAM_EDOM        the result would overflow.
 *
 * Aliasing: f and g may alias v or w; f and g must not overlap each other.
 */
PFAM_API PFAM_NODISCARD pfam_status pfam_nonlinear(const pfam_mat6 *A_o, const double v[3],
                                                   const double w[3], unsigned flags, double f[3],
                                                   double g[3], pfam_diag *diag);

/**
 * @brief Body-frame accelerations of a rigid body with real and apparent
 *        mass, in a steady uniform wind, Eq. 69 (corrected and generalized).
 *
 * Solves
 *   (A_real + A_app) [dv; dw] = [f_ext; g_ext] + nl(A_real; v, w)
 *                               + nl(A_app; v - wind, w) - A_app [w x wind; 0]
 * by a 6x6 Cholesky factorization (square-root-free, L D L^T), where nl is
 * pfam_nonlinear() (with
 * @p flags applied to the apparent-mass term only). The apparent momenta use
 * the air-relative velocity v - wind; the last term is the rate of the
 * earth-fixed wind seen from the body, d(wind)/dt = -w x wind. For a rigid
 * A_real (Eq. 59) this is exactly the still-air equation in air-relative
 * variables (Galilean invariance). Derivation: docs/dynamics.md.
 *
 * @param[in]  A_real  real-mass inertia about O (e.g. pfam_rigid_matrix()).
 * @param[in]  A_app   apparent-mass inertia about O, times density (e.g.
 *                     pfam_matrix()).
 * @param[in]  v       inertial velocity of O, body axes [length/time].
 * @param[in]  w       angular velocity, body axes [rad/time].
 * @param[in]  wind    velocity of the air mass, body axes at this instant
 *                     (zeros for still air) [length/time].
 * @param[in]  f_ext   every other force: aerodynamic (from coefficients),
 *                     gravity, ... body axes [force].
 * @param[in]  g_ext   every other moment about O [force length].
 * @param[in]  flags   0 or ::PFAM_OMIT_MUNK (apparent-mass terms only).
 * @param[out] dv      dv/dt as seen in the body frame [length/time^2].
 * @param[out] dw      dw/dt as seen in the body frame [rad/time^2].
 * @param[out] diag     optional (may be NULL): on failure, the member or argument at
 *                      fault and why (diag.h); untouched on success.
 * @retval PFAM_OK
 * @retval PFAM_EINVAL      a pointer is NULL, or flags has an unknown bit.
 * @retval PFAM_ENONFINITE  an input is NaN or infinite.
 * @retval PFAM_EDOM        the right-hand side, the diagonal of
 *                          A_real + A_app or the result would overflow (also
 *                          when the matrices are not symmetric or their sum
 *                          not positive definite as well: EDOM comes first,
 *                          status.h).
 * @retval PFAM_ENOTSPD     A_real or A_app is not symmetric (to
 *                          ::PFAM_SYMMETRY_RTOL), or their sum is not
 *                          positive definite: a pivot of its L D L^T
 *                          factorization at or below 16 eps times its
 *                          diagonal entry counts as singular.
 *
 * Aliasing: dv and dw may alias any vector input; they must not overlap
 * each other.
 */
PFAM_API PFAM_NODISCARD pfam_status pfam_accelerations(const pfam_mat6 *A_real,
                                                       const pfam_mat6 *A_app, const double v[3],
                                                       const double w[3], const double wind[3],
                                                       const double f_ext[3], const double g_ext[3],
                                                       unsigned flags, double dv[3], double dw[3],
                                                       pfam_diag *diag);

PFAM_END_DECLS

#endif /* PARAFOIL_AM_DYNAMICS_H */
