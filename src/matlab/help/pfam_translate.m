% PFAM_TRANSLATE  Move a 6x6 generalized inertia from point O to Q = O + d.
%
%   A_q = pfam_translate(A_o, d)
%
%   With v_o = v_q - w x d, A_q = T' A_o T, T = [I, d^x; 0, I], so that the
%   kinetic energy of a given motion is unchanged. Any 6x6 matrix (apparent,
%   rigid, from a panel code). pfam_translate(pfam_matrix(t, rho, o), d)
%   equals pfam_matrix(t, rho, o + d) to rounding.
%
%   Inputs:
%     A_o  6x6 real double, every entry finite
%     d    Q - O in body axes [length], 3 elements
%
%   Output: A_q, 6x6 double.
%
%   Body axes: x forward, y right, z down; the state is [v; w] (velocity
%   of the reference point, then angular velocity), so rows and columns
%   1-3 are translation and 4-6 rotation (roll, pitch, yaw). A 6x6 matrix
%   here is the C pfam_mat6 with A(i, j) = A.m[i-1][j-1].
%
%   Errors: pfam:ENONFINITE (a NaN or infinite entry), pfam:EDOM
%   (overflow), pfam:usage (wrong arguments).
%
%   Example:
%     t = pfam_arched_terms(pfam_canopy_make(3, 1, 0.15, 2.5, 0.611));
%     A_c = pfam_matrix(t, 1.225, [0 0 0]);
%     A_q = pfam_translate(A_c, [0 0 -2]);  % about 2 m above c
%
%   See also PFAM_MATRIX. C: pfam_translate (parafoil_am/matrix.h).
