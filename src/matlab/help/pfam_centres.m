% PFAM_CENTRES  Pitch- and roll-centre heights of a matrix about the
%               confluence point, Eqs. 56, 57.
%
%   [a_pc, a_rc] = pfam_centres(A_c)
%
%   a_pc = -A_c15/A_c11 (56) and a_rc = A_c24/A_c22 (57), in the paper's
%   1-based indices (m[0][4] and m[1][3] here). Works for a matrix from
%   any source, e.g. a panel code, as the paper does for Table 2.
%
%   Inputs:
%     A_c   the matrix about the confluence point; every entry finite; a
%           real double 6x6 matrix, A(i, j) the C pfam_mat6's m[i-1][j-1].
%
%   Outputs:
%     a_pc  height of the pitch centre above the confluence point
%           [length]; a double.
%     a_rc  height of the roll centre above the confluence point [length];
%           a double.
%
%   Body axes: x forward, y right, z down, origin at the confluence point;
%   the state is [v; w], so rows and columns 1-3 of a 6x6 are translation
%   and 4-6 rotation (roll, pitch, yaw).
%
%   Errors (the identifier is pfam: and the library's status; the message is
%   pfam_diag_format's line, 'FN: PFAM_EDOM: FIELD: WHY (STRERROR)'):
%     pfam:ENONFINITE  an entry of A_c is NaN or infinite.
%     pfam:EDOM        A_c11 <= 0 or A_c22 <= 0, or a ratio overflows.
%     pfam:usage       a wrong argument count, class, size or struct
%                      field, before the library is called.
%
%   See also PFAM_MATRIX, PFAM_TRANSLATE, PFAM_ELLIPSOID_MATRIX,
%   PFAM_ENCLOSED_AIR_MATRIX, PFAM_RIGID_MATRIX.
%   C: pfam_centres (parafoil_am/matrix.h).
