% PFAM_ACCELERATIONS  Body-frame accelerations of a rigid body with real and
%                     apparent mass, in a steady uniform wind, Eq. 69
%                     (corrected and generalized).
%
%   [dv, dw] = pfam_accelerations(A_real, A_app, v, w, wind, f_ext, g_ext)
%   [dv, dw] = pfam_accelerations(A_real, A_app, v, w, wind, f_ext, g_ext, flags)
%
%   Solves (A_real + A_app) [dv; dw] = [f_ext; g_ext] + nl(A_real; v, w) +
%   nl(A_app; v - wind, w) - A_app [w x wind; 0] by a 6x6 Cholesky
%   factorization (square-root-free, L D L^T), where nl is
%   pfam_nonlinear() (with flags applied to the apparent-mass term only).
%   The apparent momenta use the air-relative velocity v - wind; the last
%   term is the rate of the earth-fixed wind seen from the body,
%   d(wind)/dt = -w x wind. For a rigid A_real (Eq. 59) this is exactly
%   the still-air equation in air-relative variables (Galilean
%   invariance). Derivation: docs/dynamics.md.
%
%   Inputs:
%     A_real  real-mass inertia about O (e.g. pfam_rigid_matrix()); a real
%             double 6x6 matrix, A(i, j) the C pfam_mat6's m[i-1][j-1].
%     A_app   apparent-mass inertia about O, times density (e.g.
%             pfam_matrix()); a real double 6x6 matrix, A(i, j) the C
%             pfam_mat6's m[i-1][j-1].
%     v       inertial velocity of O, body axes [length/time]; a real
%             double array of 3 elements, row or column.
%     w       angular velocity, body axes [rad/time]; a real double array
%             of 3 elements, row or column.
%     wind    velocity of the air mass, body axes at this instant (zeros
%             for still air) [length/time]; a real double array of 3
%             elements, row or column.
%     f_ext   every other force: aerodynamic (from coefficients), gravity,
%             ... body axes [force]; a real double array of 3 elements,
%             row or column.
%     g_ext   every other moment about O [force length]; a real double
%             array of 3 elements, row or column.
%     flags   0 or PFAM_OMIT_MUNK (apparent-mass terms only); 1 is
%             PFAM_OMIT_MUNK; may be left out (0).
%
%   Outputs:
%     dv      dv/dt as seen in the body frame [length/time^2]; a 3x1
%             column.
%     dw      dw/dt as seen in the body frame [rad/time^2]; a 3x1 column.
%
%   Body axes: x forward, y right, z down, origin at the confluence point;
%   the state is [v; w], so rows and columns 1-3 of a 6x6 are translation
%   and 4-6 rotation (roll, pitch, yaw).
%
%   Errors (the identifier is pfam: and the library's status; the message is
%   pfam_diag_format's line, 'FN: PFAM_EDOM: FIELD: WHY (STRERROR)'):
%     pfam:EINVAL      flags has an unknown bit.
%     pfam:ENONFINITE  an input is NaN or infinite.
%     pfam:EDOM        the right-hand side, the diagonal of A_real + A_app
%                      or the result would overflow (also when the
%                      matrices are not symmetric or their sum not
%                      positive definite as well: EDOM comes first,
%                      status.h).
%     pfam:ENOTSPD     A_real or A_app is not symmetric (to
%                      PFAM_SYMMETRY_RTOL), or their sum is not positive
%                      definite: a pivot of its L D L^T factorization at
%                      or below 16 eps times its diagonal entry counts as
%                      singular.
%     pfam:usage       a wrong argument count, class, size or struct
%                      field, before the library is called.
%
%   Example:
%     A_real = pfam_rigid_matrix(9.24, [0 0 0], diag([8.29 7.49 1.12]));
%     t = pfam_arched_terms(pfam_canopy_from_span_angle(3, 1, 0.15, 0.611));
%     A_app = pfam_matrix(t, 1.225, [0 0 -0.0988]);
%     [dv, dw] = pfam_accelerations(A_real, A_app, [9 0 4], [0 0 0], ...
%                                   [0 0 0], [0 0 -80], [0 0 0], 1)
%
%   See also PFAM_MOMENTUM, PFAM_NONLINEAR.
%   C: pfam_accelerations (parafoil_am/dynamics.h).
