% PFAM_ELLIPSOID_MATRIX  Apparent-mass matrix of an ellipsoid about its
%                        centre.
%
%   A = pfam_ellipsoid_matrix(semi_axes, rho)
%
%   Lamb, Hydrodynamics, sec. 373. With semi-axes a, b, c along x, y, z,
%   the volume V = (4/3) pi a b c and alpha0 = (2/3) a b c R_D(b^2, c^2,
%   a^2) (and cyclically beta0, gamma0; Carlson's symmetric integral, by
%   the duplication algorithm):
%   - m11 = alpha0 / (2 - alpha0) V, and cyclically;
%   - I_x = (V/5) (b^2-c^2)^2 (gamma0-beta0) / [2(b^2-c^2) +
%     (b^2+c^2)(beta0-gamma0)], and cyclically.
%   The matrix is diagonal in the body axes. The forms are rearranged with
%   alpha0 + beta0 + gamma0 = 2 so that no difference of nearly equal
%   numbers remains, the semi-axes are scaled by a power of two before
%   R_D, and the terms are formed with an extended exponent: thin disks
%   keep full precision (16 eps against their closed forms) down to axis
%   ratios of 1e-300. A needle whose middle semi-axis is below 2^-760 of
%   the largest is refused with PFAM_EDOM, since no density gives it a
%   nonzero m11 and a finite I22 (docs/equations.md, "Range of the
%   arithmetic").
%
%   Inputs:
%     semi_axes  a, b, c > 0 [length]; a real double array of 3 elements,
%                row or column.
%     rho        fluid density > 0 [mass/length^3]; a real double scalar.
%
%   Outputs:
%     A          rho times diag(m11, m22, m33, I_x, I_y, I_z); 6x6, A(i,
%                j) the C pfam_mat6's m[i-1][j-1].
%
%   Body axes: x forward, y right, z down, origin at the confluence point;
%   the state is [v; w], so rows and columns 1-3 of a 6x6 are translation
%   and 4-6 rotation (roll, pitch, yaw).
%
%   Errors (the identifier is pfam: and the library's status; the message is
%   pfam_diag_format's line, 'FN: PFAM_EDOM: FIELD: WHY (STRERROR)'):
%     pfam:ENONFINITE  an input is NaN or infinite.
%     pfam:EDOM        a semi-axis or rho is <= 0, or a term would
%                      overflow or a mass underflow to zero (rho is
%                      applied before the one rounding to double), or the
%                      needle above.
%     pfam:usage       a wrong argument count, class, size or struct
%                      field, before the library is called.
%
%   See also PFAM_MATRIX, PFAM_TRANSLATE, PFAM_CENTRES,
%   PFAM_ENCLOSED_AIR_MATRIX, PFAM_RIGID_MATRIX.
%   C: pfam_ellipsoid_matrix (parafoil_am/ellipsoid.h).
