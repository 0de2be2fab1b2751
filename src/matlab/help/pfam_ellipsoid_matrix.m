% PFAM_ELLIPSOID_MATRIX  Exact apparent mass of an ellipsoid about its centre.
%
%   A = pfam_ellipsoid_matrix(semi_axes, rho)
%
%   Lamb, Hydrodynamics, sec. 373, with Carlson's R_D: the yardstick for
%   panel methods and parametric models. Diagonal in the body axes:
%   rho diag(m11, m22, m33, I_x, I_y, I_z).
%
%   Inputs:
%     semi_axes  [a b c] > 0 along x, y, z [m], 3 elements
%     rho        fluid density > 0 [kg/m^3]
%
%   Output: A, 6x6 double (kg, kg m^2).
%
%   Body axes: x forward, y right, z down; the state is [v; w] (velocity
%   of the reference point, then angular velocity), so rows and columns
%   1-3 are translation and 4-6 rotation (roll, pitch, yaw). A 6x6 matrix
%   here is the C pfam_mat6 with A(i, j) = A.m[i-1][j-1].
%
%   Errors: pfam:ENONFINITE (a NaN or infinite input), pfam:EDOM (a
%   semi-axis or rho <= 0, overflow, a mass that underflows, or a needle
%   whose middle semi-axis is below 2^-760 of the largest), pfam:usage.
%
%   Example (a sphere of radius 1: m = rho (2/3) pi, half its volume):
%     A = pfam_ellipsoid_matrix([1 1 1], 1);  A(1,1) / (2*pi/3)
%
%   See also PFAM_MATRIX. C: pfam_ellipsoid_matrix (parafoil_am/ellipsoid.h).
