% PFAM_TRANSLATE  Move a generalized inertia from point O to point Q = O +
%                 d.
%
%   A_q = pfam_translate(A_o, d)
%
%   With v_o = v_q - omega x d the state transforms as x_o = T x_q, T =
%   [I, d^x; 0, I], and A_q = T^T A_o T, so that the kinetic energy 1/2
%   x^T A x of a given physical motion is unchanged. Valid for any 6x6
%   matrix (apparent, rigid, from a panel code); nothing of the Barrows
%   structure is assumed. pfam_translate(pfam_matrix(o), d) equals
%   pfam_matrix(o + d) to rounding.
%
%   Inputs:
%     A_o  the matrix about O; every entry finite; a real double 6x6
%          matrix, A(i, j) the C pfam_mat6's m[i-1][j-1].
%     d    Q - O in body axes [length]; finite; a real double array of 3
%          elements, row or column.
%
%   Outputs:
%     A_q  the matrix about Q; 6x6, A(i, j) the C pfam_mat6's m[i-1][j-1].
%
%   Body axes: x forward, y right, z down, origin at the confluence point;
%   the state is [v; w], so rows and columns 1-3 of a 6x6 are translation
%   and 4-6 rotation (roll, pitch, yaw).
%
%   Errors (the identifier is pfam: and the library's status; the message is
%   pfam_diag_format's line, 'FN: PFAM_EDOM: FIELD: WHY (STRERROR)'):
%     pfam:ENONFINITE  an entry of A_o or of d is NaN or infinite.
%     pfam:EDOM        the result would overflow.
%     pfam:usage       a wrong argument count, class, size or struct
%                      field, before the library is called.
%
%   See also PFAM_MATRIX, PFAM_CENTRES, PFAM_ELLIPSOID_MATRIX,
%   PFAM_ENCLOSED_AIR_MATRIX, PFAM_RIGID_MATRIX.
%   C: pfam_translate (parafoil_am/matrix.h).
