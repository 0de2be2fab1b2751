/**
 * @file matrix.h
 * @brief The 6x6 apparent-mass matrix about any point, moving a generalized
 *        inertia between reference points, and recovering the centres.
 *
 * Body axes: x forward, y right, z down; state order [v; omega].
 * See docs/conventions.md and docs/equations.md.
 */
#ifndef PARAFOIL_AM_MATRIX_H
#define PARAFOIL_AM_MATRIX_H

#include "defs.h"
#include "status.h"
#include "diag.h"
#include "types.h"
#include "terms.h"

PFAM_BEGIN_DECLS

/**
 * @brief The apparent-mass matrix A_o about a reference point O, Eqs. 25, 27.
 *
 * Eq. 27 with J_o from Eq. 25 and Q = S2 a_pr^x M a_ro^x (the Nomenclature's
 * Q; the sentence before Eq. 24 misprints a_po for a_ro). Equivalently, the
 * kinetic energy of the air is
 * T = 1/2 sum_k m_k ((v_o + omega x a_ko)_k)^2 + 1/2 sum_k I_k omega_k^2,
 * where a_ko runs from O to the pitch centre for k = 1 and to the roll centre
 * for k = 2, 3 (Eq. 4). On the line through the centres this is Eq. 29.
 *
 * @param[in]  t    the eight parameters, per unit density.
 *                  Domain: m[k] > 0, I[k] >= 0, a_pc and a_rc finite.
 * @param[in]  rho  air density, > 0 [mass/length^3].
 * @param[in]  o    O relative to the confluence point, body axes [length], any point
 *                  (also off the plane of symmetry).
 * @param[out] A_o  rho times the matrix [mass, mass length, mass length^2];
 *                  exactly symmetric.
 * @param[out] diag     optional (may be NULL): on failure, the member or argument at
 *                      fault and why (diag.h); untouched on success.
 * @retval PFAM_OK
 * @retval PFAM_EINVAL      a pointer is NULL.
 * @retval PFAM_ENONFINITE  a term, rho or a component of o is NaN or infinite.
 * @retval PFAM_EDOM        m[k] <= 0, I[k] < 0 or rho <= 0, a mass rho
 *                          m[k], or an inertia rho I[k] above 1e-6 of the
 *                          largest, that underflows below the normal range
 *                          of double precision (DBL_MIN), or a result that
 *                          would overflow.
 *
 * Aliasing: @p o may point into @p A_o.
 */
PFAM_API PFAM_NODISCARD pfam_status pfam_matrix(const pfam_terms *t, double rho, const double o[3],
                                                pfam_mat6 *A_o, pfam_diag *diag);

/**
 * @brief Move a generalized inertia from point O to point Q = O + d.
 *
 * With v_o = v_q - omega x d the state transforms as x_o = T x_q,
 * T = [I, d^x; 0, I], and A_q = T^T A_o T, so that the kinetic energy
 * 1/2 x^T A x of a given physical motion is unchanged. Valid for any 6x6
 * matrix (apparent, rigid, from a panel code); nothing of the Barrows
 * structure is assumed. pfam_translate(pfam_matrix(o), d) equals
 * pfam_matrix(o + d) to rounding.
 *
 * @param[in]  A_o  the matrix about O; every entry finite.
 * @param[in]  d    Q - O in body axes [length]; finite.
 * @param[out] A_q  the matrix about Q.
 * @param[out] diag     optional (may be NULL): on failure, the member or argument at
 *                      fault and why (diag.h); untouched on success.
 * @retval PFAM_OK
 * @retval PFAM_EINVAL      a pointer is NULL.
 * @retval PFAM_ENONFINITE  an entry of A_o or of d is NaN or infinite.
 * @retval PFAM_EDOM        the result would overflow.
 *
 * Aliasing: @p A_q may be @p A_o; @p d may point into either.
 */
PFAM_API PFAM_NODISCARD pfam_status pfam_translate(const pfam_mat6 *A_o, const double d[3],
                                                   pfam_mat6 *A_q, pfam_diag *diag);

/**
 * @brief Pitch- and roll-centre heights of a matrix about the confluence
 *        point, Eqs. 56, 57.
 *
 * a_pc = -A_c15/A_c11 (56) and a_rc = A_c24/A_c22 (57), in the paper's
 * 1-based indices (m[0][4] and m[1][3] here). Works for a matrix from any
 * source, e.g. a panel code, as the paper does for Table 2.
 *
 * @param[in]  A_c   the matrix about the confluence point; every entry finite.
 * @param[out] a_pc  height of the pitch centre above the confluence point [length].
 * @param[out] a_rc  height of the roll centre above the confluence point [length].
 * @param[out] diag     optional (may be NULL): on failure, the member or argument at
 *                      fault and why (diag.h); untouched on success.
 * @retval PFAM_OK
 * @retval PFAM_EINVAL      a pointer is NULL.
 * @retval PFAM_ENONFINITE  an entry of A_c is NaN or infinite.
 * @retval PFAM_EDOM        A_c11 <= 0 or A_c22 <= 0, or a ratio overflows.
 *
 * Aliasing: the outputs may point into @p A_c or at each other (a_rc is then
 * the value kept).
 */
PFAM_API PFAM_NODISCARD pfam_status pfam_centres(const pfam_mat6 *A_c, double *a_pc, double *a_rc,
                                                 pfam_diag *diag);

PFAM_END_DECLS

#endif /* PARAFOIL_AM_MATRIX_H */
