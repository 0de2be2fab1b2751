% PFAM_ENCLOSED_AIR_MATRIX  6x6 rigid-body inertia of the air inside the canopy.
%
%   A_o = pfam_enclosed_air_matrix(c, rho, o)
%
%   The air filling the canopy's body (elliptic sections of semi-axes c/2
%   and t/2 along the arc, half-ellipsoid tip caps; parafoil_am/air.h and
%   docs/dynamics.md section 2) is real mass, moving with the canopy: add
%   this matrix to pfam_rigid_matrix's about the same point and pass the
%   sum to pfam_accelerations as A_real. Closed form, Eq. 59's shape.
%   The mass is A_o(1,1), the centroid O + [A_o(2,6), -A_o(1,6), A_o(1,5)]
%   / A_o(1,1).
%
%   Inputs:
%     c    a canopy struct (pfam_canopy_make); also span > thickness and,
%          for an arched wing, (b - t) >= t sin(Theta)
%     rho  density of the enclosed air > 0 [kg/m^3]
%     o    O relative to the confluence point, body axes [m], 3 elements
%
%   Output: A_o, 6x6 double, exactly symmetric (kg, kg m, kg m^2).
%
%   Body axes: x forward, y right, z down; the state is [v; w] (velocity
%   of the reference point, then angular velocity), so rows and columns
%   1-3 are translation and 4-6 rotation (roll, pitch, yaw). A 6x6 matrix
%   here is the C pfam_mat6 with A(i, j) = A.m[i-1][j-1].
%
%   Errors: pfam:EINVAL (unknown hstar), pfam:ENONFINITE (a NaN or
%   infinite member, rho or o), pfam:EDOM (a canopy outside its domain,
%   with the member named, or span <= thickness, an arc too tight for the
%   body, rho <= 0, overflow), pfam:usage (wrong arguments).
%
%   Example (the paper's wing at sea level: 0.452 kg of air):
%     c = pfam_canopy_from_span_angle(3, 1, 0.15, 0.611);
%     A = pfam_enclosed_air_matrix(c, 1.225, [0 0 0]);  A(1,1)
%
%   See also PFAM_RIGID_MATRIX, PFAM_ACCELERATIONS.
%   C: pfam_enclosed_air_matrix (parafoil_am/air.h).
