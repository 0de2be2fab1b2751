% PFAM_NONLINEAR  Velocity-product force and moment (Kirchhoff's form).
%
%   [f, g] = pfam_nonlinear(A_o, v, w)
%   [f, g] = pfam_nonlinear(A_o, v, w, flags)
%
%   With [p; h] = A_o [v; w]: f = -w x p and g = -v x p - w x h, the terms
%   that join the external force and moment on the right of Eq. 69 (the
%   paper's Eqs. 60-61 and 68, corrected; docs/equations.md).
%
%   Inputs:
%     A_o    any 6x6 real double matrix, finite (symmetric for the result
%            to be Kirchhoff's)
%     v      velocity of O relative to the fluid the momenta belong to
%            [m/s], body axes, 3 elements
%     w      angular velocity [rad/s], 3 elements
%     flags  0 (the default) or 1 = PFAM_OMIT_MUNK: add v x (A_o(1:3,1:3) v)
%            to g, which removes the steady Munk moment (for aerodynamic
%            moment coefficients that already hold it)
%
%   Outputs: f [N] and g [N m] about O, 3x1.
%
%   Body axes: x forward, y right, z down; the state is [v; w] (velocity
%   of the reference point, then angular velocity), so rows and columns
%   1-3 are translation and 4-6 rotation (roll, pitch, yaw). A 6x6 matrix
%   here is the C pfam_mat6 with A(i, j) = A.m[i-1][j-1].
%
%   Errors: pfam:EINVAL (flags has an unknown bit), pfam:ENONFINITE (a NaN
%   or infinite input), pfam:EDOM (overflow), pfam:usage (wrong arguments,
%   or flags not a whole number from 0 to 2^32 - 1).
%
%   Example:
%     t = pfam_arched_terms(pfam_canopy_make(3, 1, 0.15, 2.5, 0.611));
%     A = pfam_matrix(t, 1.225, [0 0 0]);
%     [f, g] = pfam_nonlinear(A, [9 0 4], [0 0 0.1], 1)
%
%   See also PFAM_ACCELERATIONS, PFAM_MOMENTUM.
%   C: pfam_nonlinear (parafoil_am/dynamics.h).
