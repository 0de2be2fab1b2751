% PFAM_MATRIX  The apparent-mass matrix A_o about a reference point O, Eqs.
%              25, 27.
%
%   A_o = pfam_matrix(t, rho, o)
%
%   Eq. 27 with J_o from Eq. 25 and Q = S2 a_pr^x M a_ro^x (the
%   Nomenclature's Q; the sentence before Eq. 24 misprints a_po for a_ro).
%   Equivalently, the kinetic energy of the air is T = 1/2 sum_k m_k ((v_o
%   + omega x a_ko)_k)^2 + 1/2 sum_k I_k omega_k^2, where a_ko runs from O
%   to the pitch centre for k = 1 and to the roll centre for k = 2, 3 (Eq.
%   4). On the line through the centres this is Eq. 29.
%
%   Inputs:
%     t    the eight parameters, per unit density. Domain: m[k] > 0, I[k]
%          >= 0, a_pc and a_rc finite; a struct with m (1x3), I (1x3),
%          a_pc and a_rc, per unit density.
%     rho  air density, > 0 [mass/length^3]; a real double scalar.
%     o    O relative to the confluence point, body axes [length], any
%          point (also off the plane of symmetry); a real double array of
%          3 elements, row or column.
%
%   Outputs:
%     A_o  rho times the matrix [mass, mass length, mass length^2];
%          exactly symmetric; 6x6, A(i, j) the C pfam_mat6's m[i-1][j-1].
%
%   Body axes: x forward, y right, z down, origin at the confluence point;
%   the state is [v; w], so rows and columns 1-3 of a 6x6 are translation
%   and 4-6 rotation (roll, pitch, yaw).
%
%   Errors (the identifier is pfam: and the library's status; the message is
%   pfam_diag_format's line, 'FN: PFAM_EDOM: FIELD: WHY (STRERROR)'):
%     pfam:ENONFINITE  a term, rho or a component of o is NaN or infinite.
%     pfam:EDOM        m[k] <= 0, I[k] < 0 or rho <= 0, a mass rho m[k],
%                      or an inertia rho I[k] above 1e-6 of the largest,
%                      that underflows below the normal range of double
%                      precision (DBL_MIN), or a result that would
%                      overflow.
%     pfam:usage       a wrong argument count, class, size or struct
%                      field, before the library is called.
%
%   Example:
%     A = pfam_matrix(pfam_arched_terms(pfam_canopy_make(3, 1, 0.15, 2.5, 0.611)), 1.225, [0 0 0])
%
%   See also PFAM_TRANSLATE, PFAM_CENTRES, PFAM_ELLIPSOID_MATRIX,
%   PFAM_ENCLOSED_AIR_MATRIX, PFAM_RIGID_MATRIX.
%   C: pfam_matrix (parafoil_am/matrix.h).
