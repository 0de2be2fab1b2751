% PFAM_RIGID_MATRIX  Generalized inertia of the real mass about O, Eq. 59.
%
%   A_o = pfam_rigid_matrix(mass, r_cg, J_cg)
%
%   A_o = [m I, -m r^x; m r^x, J_cg - m r^x r^x], where r^x r^x is the
%   cross product matrix of r_cg squared (J_oR of Eq. 59 by the
%   parallel-axis theorem). "Real mass" is the solid mass plus the
%   enclosed air (Nomenclature).
%
%   Inputs:
%     mass  m > 0 [mass]; a real double scalar.
%     r_cg  centre of real mass relative to O, body axes [length]; a real
%           double array of 3 elements, row or column.
%     J_cg  inertia about the centre of mass [mass length^2]; symmetric
%           (to PFAM_SYMMETRY_RTOL) and positive definite; a real double
%           3x3 matrix.
%
%   Outputs:
%     A_o   the 6x6 matrix; exactly symmetric; 6x6, A(i, j) the C
%           pfam_mat6's m[i-1][j-1].
%
%   Body axes: x forward, y right, z down, origin at the confluence point;
%   the state is [v; w], so rows and columns 1-3 of a 6x6 are translation
%   and 4-6 rotation (roll, pitch, yaw).
%
%   Errors (the identifier is pfam: and the library's status; the message is
%   pfam_diag_format's line, 'FN: PFAM_EDOM: FIELD: WHY (STRERROR)'):
%     pfam:ENONFINITE  an input is NaN or infinite.
%     pfam:EDOM        mass <= 0, or the result would overflow (also when
%                      J_cg is not symmetric or not positive definite as
%                      well: EDOM comes first, status.h).
%     pfam:ENOTSPD     J_cg is not symmetric, or not positive definite: a
%                      Cholesky pivot at or below 16 eps times its
%                      diagonal entry counts as singular.
%     pfam:usage       a wrong argument count, class, size or struct
%                      field, before the library is called.
%
%   See also PFAM_MATRIX, PFAM_TRANSLATE, PFAM_CENTRES,
%   PFAM_ELLIPSOID_MATRIX, PFAM_ENCLOSED_AIR_MATRIX.
%   C: pfam_rigid_matrix (parafoil_am/dynamics.h).
