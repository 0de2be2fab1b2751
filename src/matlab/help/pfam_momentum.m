% PFAM_MOMENTUM  Linear and angular momentum about O, Eq. 26.
%
%   [p, h] = pfam_momentum(A_o, v, w)
%
%   [p; h] = A_o [v; w].
%
%   Inputs:
%     A_o  any 6x6 real double matrix, finite
%     v    velocity of O [m/s], body axes, 3 elements
%     w    angular velocity [rad/s], body axes, 3 elements
%
%   Outputs: p (linear momentum) and h (angular momentum about O), 3x1.
%
%   Body axes: x forward, y right, z down; the state is [v; w] (velocity
%   of the reference point, then angular velocity), so rows and columns
%   1-3 are translation and 4-6 rotation (roll, pitch, yaw). A 6x6 matrix
%   here is the C pfam_mat6 with A(i, j) = A.m[i-1][j-1].
%
%   Errors: pfam:ENONFINITE (a NaN or infinite input), pfam:EDOM
%   (overflow), pfam:usage (wrong arguments).
%
%   Example:
%     A = pfam_rigid_matrix(2, [0 0 0], eye(3));
%     [p, h] = pfam_momentum(A, [1 0 0], [0 0 0.5])   % p = [2;0;0], h = [0;0;0.5]
%
%   See also PFAM_NONLINEAR. C: pfam_momentum (parafoil_am/dynamics.h).
