% PFAM_ACCELERATIONS  Body-frame accelerations with real and apparent mass, Eq. 69.
%
%   [dv, dw] = pfam_accelerations(A_real, A_app, v, w, wind, f_ext, g_ext)
%   [dv, dw] = pfam_accelerations(A_real, A_app, v, w, wind, f_ext, g_ext, flags)
%
%   Solves, by a 6x6 L D L' factorization,
%     (A_real + A_app) [dv; dw] = [f_ext; g_ext] + nl(A_real; v, w)
%                   + nl(A_app; v - wind, w) - A_app [w x wind; 0]
%   where nl is pfam_nonlinear (flags apply to the apparent-mass term only)
%   and the last term is the rate of the earth-fixed steady wind seen from
%   the body (docs/dynamics.md). Both matrices are about the same
%   body-fixed point O.
%
%   Inputs (vectors: 3 elements, row or column, body axes):
%     A_real  real-mass inertia about O (pfam_rigid_matrix, plus
%             pfam_enclosed_air_matrix), symmetric
%     A_app   apparent-mass inertia about O times density (pfam_matrix),
%             symmetric
%     v       inertial velocity of O [m/s]
%     w       angular velocity [rad/s]
%     wind    velocity of the air mass [m/s] (zeros for still air)
%     f_ext   every other force [N]: aerodynamic, gravity, ...
%     g_ext   every other moment about O [N m]
%     flags   0 (the default) or 1 = PFAM_OMIT_MUNK (drop the steady Munk
%             moment from the apparent-mass terms)
%
%   Outputs: dv [m/s^2] and dw [rad/s^2], 3x1, the rates of v and w as
%   seen in the body frame (what an integrator of v and w integrates).
%
%   Body axes: x forward, y right, z down; the state is [v; w] (velocity
%   of the reference point, then angular velocity), so rows and columns
%   1-3 are translation and 4-6 rotation (roll, pitch, yaw). A 6x6 matrix
%   here is the C pfam_mat6 with A(i, j) = A.m[i-1][j-1].
%
%   Errors: pfam:EINVAL (flags has an unknown bit), pfam:ENONFINITE (a NaN
%   or infinite input), pfam:EDOM (overflow), pfam:ENOTSPD (a matrix not
%   symmetric to 1e-12, or A_real + A_app not positive definite),
%   pfam:usage (wrong arguments).
%
%   Example (a glide: 9 m/s forward, 4 m/s down; see
%   examples/octave/pfam_sim_turn.m for a whole simulation):
%     A_real = pfam_rigid_matrix(9.24, [0 0 0], diag([8.29 7.49 1.12]));
%     t = pfam_arched_terms(pfam_canopy_from_span_angle(3, 1, 0.15, 0.611));
%     A_app = pfam_matrix(t, 1.225, [0 0 -0.0988]);
%     [dv, dw] = pfam_accelerations(A_real, A_app, [9 0 4], [0 0 0], ...
%                                   [0 0 0], [0 0 -80], [0 0 0], 1)
%
%   See also PFAM_RIGID_MATRIX, PFAM_MATRIX, PFAM_NONLINEAR.
%   C: pfam_accelerations (parafoil_am/dynamics.h).
