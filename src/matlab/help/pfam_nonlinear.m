% PFAM_NONLINEAR  Nonlinear (velocity-product) force and moment, Kirchhoff's
%                 form of Eqs. 60-61 and 63-68, corrected.
%
%   [f, g] = pfam_nonlinear(A_o, v, w)
%   [f, g] = pfam_nonlinear(A_o, v, w, flags)
%
%   With [p; h] = A_o [v; w]: f = -w x p and g = -v x p - w x h. These are
%   the terms that join the external force and moment on the right of Eq.
%   69. The printed Eqs. 60 and 61 have f = +w x p, and Eq. 68 orders M_a
%   D^T as D^T M_a; both are corrected here (docs/equations.md).
%
%   With PFAM_OMIT_MUNK, v x (A11 v) is added to g, which removes the
%   steady-state Munk moment -v x (A11 v) (text after Eq. 66). For real
%   mass (A11 = m I) that term is zero anyway.
%
%   Inputs:
%     A_o    any 6x6 matrix, finite (symmetric for the result to be
%            Kirchhoff's); a real double 6x6 matrix, A(i, j) the C
%            pfam_mat6's m[i-1][j-1].
%     v      velocity of O relative to the fluid the momenta belong to
%            (the air for apparent mass, inertial for real mass)
%            [length/time]; a real double array of 3 elements, row or
%            column.
%     w      angular velocity [rad/time]; a real double array of 3
%            elements, row or column.
%     flags  0 or PFAM_OMIT_MUNK; 1 is PFAM_OMIT_MUNK; may be left out
%            (0).
%
%   Outputs:
%     f      nonlinear force [mass length/time^2]; a 3x1 column.
%     g      nonlinear moment about O [mass length^2/time^2]; a 3x1
%            column.
%
%   Body axes: x forward, y right, z down, origin at the confluence point;
%   the state is [v; w], so rows and columns 1-3 of a 6x6 are translation
%   and 4-6 rotation (roll, pitch, yaw).
%
%   Errors (the identifier is pfam: and the library's status; the message is
%   pfam_diag_format's line, 'FN: PFAM_EDOM: FIELD: WHY (STRERROR)'):
%     pfam:EINVAL      flags has an unknown bit.
%     pfam:ENONFINITE  an input is NaN or infinite.
%     pfam:EDOM        the result would overflow.
%     pfam:usage       a wrong argument count, class, size or struct
%                      field, before the library is called.
%
%   See also PFAM_MOMENTUM, PFAM_ACCELERATIONS.
%   C: pfam_nonlinear (parafoil_am/dynamics.h).
