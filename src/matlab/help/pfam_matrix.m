% PFAM_MATRIX  The 6x6 apparent-mass matrix about a point O, Eqs. 25, 27.
%
%   A_o = pfam_matrix(t, rho, o)
%
%   The kinetic energy of the air is 1/2 [v; w]' A_o [v; w], with
%   T = 1/2 sum_k m_k ((v_o + w x a_ko)_k)^2 + 1/2 sum_k I_k w_k^2, where
%   a_ko runs from O to the pitch centre for k = 1 and to the roll centre
%   for k = 2, 3 (Eq. 4).
%
%   Inputs:
%     t    the eight terms (pfam_arched_terms, pfam_flat_terms,
%          pfam_lissaman_brown_terms, or a struct of your own with the
%          fields m, I (3 elements each), a_pc, a_rc), per unit density:
%          m > 0, I >= 0, a_pc and a_rc finite
%     rho  air density > 0 (e.g. 1.225 kg/m^3 with lengths in m)
%     o    O relative to the confluence point, body axes [length]
%          (3 elements, row or column), any point
%
%   Output: A_o, 6x6 double, rho times the matrix, exactly symmetric
%   (kg, kg m, kg m^2 in SI).
%
%   Body axes: x forward, y right, z down; the state is [v; w] (velocity
%   of the reference point, then angular velocity), so rows and columns
%   1-3 are translation and 4-6 rotation (roll, pitch, yaw). A 6x6 matrix
%   here is the C pfam_mat6 with A(i, j) = A.m[i-1][j-1].
%
%   Errors: pfam:ENONFINITE (a NaN or infinite term, rho or o),
%   pfam:EDOM (m <= 0, I < 0, rho <= 0, or overflow), pfam:usage (wrong
%   arguments).
%
%   Example (about the confluence point; A(1,5) = -rho m11 a_pc):
%     t = pfam_arched_terms(pfam_canopy_make(3, 1, 0.15, 2.5, 0.611));
%     A = pfam_matrix(t, 1.225, [0 0 0]);
%     [a_pc, a_rc] = pfam_centres(A)   % 2.347, 0.212 back
%
%   See also PFAM_TRANSLATE, PFAM_CENTRES, PFAM_ACCELERATIONS.
%   C: pfam_matrix (parafoil_am/matrix.h).
