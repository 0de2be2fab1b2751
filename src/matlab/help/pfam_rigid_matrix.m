% PFAM_RIGID_MATRIX  6x6 generalized inertia of the real mass about O, Eq. 59.
%
%   A_o = pfam_rigid_matrix(mass, r_cg, J_cg)
%
%   A_o = [m I, -m r^x; m r^x, J_cg - m r^x r^x] (the parallel-axis
%   theorem), r^x the cross-product matrix of r_cg. "Real mass" is the
%   solid mass plus the enclosed air (pfam_enclosed_air_matrix, which can be
%   added to this one about the same point).
%
%   Inputs:
%     mass  m > 0 [kg]
%     r_cg  the centre of mass relative to O, body axes [m], 3 elements
%     J_cg  3x3 inertia about the centre of mass [kg m^2], symmetric (to
%           1e-12 relative) and positive definite
%
%   Output: A_o, 6x6 double, exactly symmetric.
%
%   Body axes: x forward, y right, z down; the state is [v; w] (velocity
%   of the reference point, then angular velocity), so rows and columns
%   1-3 are translation and 4-6 rotation (roll, pitch, yaw). A 6x6 matrix
%   here is the C pfam_mat6 with A(i, j) = A.m[i-1][j-1].
%
%   Errors: pfam:ENONFINITE (a NaN or infinite input), pfam:EDOM
%   (mass <= 0, or overflow), pfam:ENOTSPD (J_cg not symmetric or not
%   positive definite), pfam:usage (wrong arguments).
%
%   Example (pfam-sim's vehicle: 9.24 kg, about its centre of mass):
%     A_real = pfam_rigid_matrix(9.24, [0 0 0], diag([8.29 7.49 1.12]));
%
%   See also PFAM_ACCELERATIONS, PFAM_ENCLOSED_AIR_MATRIX.
%   C: pfam_rigid_matrix (parafoil_am/dynamics.h).
