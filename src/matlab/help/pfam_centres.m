% PFAM_CENTRES  Pitch- and roll-centre heights of a 6x6 matrix, Eqs. 56, 57.
%
%   [a_pc, a_rc] = pfam_centres(A_c)
%
%   a_pc = -A_c(1,5)/A_c(1,1) (56) and a_rc = A_c(2,4)/A_c(2,2) (57), for a
%   matrix about the confluence point from any source (e.g. a panel code,
%   as the paper does for Table 2).
%
%   Input: A_c, 6x6 real double about the confluence point, finite.
%   Outputs: the heights of the pitch and roll centres above the confluence
%   point [length] (body axes x forward, y right, z down: the centres are
%   at z = -a_pc and z = -a_rc).
%
%   Body axes: x forward, y right, z down; the state is [v; w] (velocity
%   of the reference point, then angular velocity), so rows and columns
%   1-3 are translation and 4-6 rotation (roll, pitch, yaw). A 6x6 matrix
%   here is the C pfam_mat6 with A(i, j) = A.m[i-1][j-1].
%
%   Errors: pfam:ENONFINITE (a NaN or infinite entry), pfam:EDOM
%   (A_c(1,1) <= 0 or A_c(2,2) <= 0, or a ratio that overflows),
%   pfam:usage (wrong arguments).
%
%   Example:
%     t = pfam_arched_terms(pfam_canopy_make(3, 1, 0.15, 2.5, 0.611));
%     [a_pc, a_rc] = pfam_centres(pfam_matrix(t, 1, [0 0 0]))
%
%   See also PFAM_MATRIX. C: pfam_centres (parafoil_am/matrix.h).
