% PFAM_MOMENTUM  Linear and angular momentum about O, Eq. 26: [p; h] = A_o
%                [v; w].
%
%   [p, h] = pfam_momentum(A_o, v, w)
%
%   Inputs:
%     A_o  any 6x6 matrix, finite; a real double 6x6 matrix, A(i, j) the C
%          pfam_mat6's m[i-1][j-1].
%     v    velocity of O [length/time]; a real double array of 3 elements,
%          row or column.
%     w    angular velocity [rad/time]; a real double array of 3 elements,
%          row or column.
%
%   Outputs:
%     p    linear momentum [mass length/time]; a 3x1 column.
%     h    angular momentum about O [mass length^2/time]; a 3x1 column.
%
%   Body axes: x forward, y right, z down, origin at the confluence point;
%   the state is [v; w], so rows and columns 1-3 of a 6x6 are translation
%   and 4-6 rotation (roll, pitch, yaw).
%
%   Errors (the identifier is pfam: and the library's status; the message is
%   pfam_diag_format's line, 'FN: PFAM_EDOM: FIELD: WHY (STRERROR)'):
%     pfam:ENONFINITE  an input is NaN or infinite.
%     pfam:EDOM        the result would overflow.
%     pfam:usage       a wrong argument count, class, size or struct
%                      field, before the library is called.
%
%   See also PFAM_NONLINEAR, PFAM_ACCELERATIONS.
%   C: pfam_momentum (parafoil_am/dynamics.h).
