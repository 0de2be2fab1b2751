% PFAM_FLAT_TERMS  Flat-wing terms, Eqs. 34-39.
%
%   out = pfam_flat_terms(c)
%
%   m11 = k_A pi t^2 b/4 (34), m22 = k_B pi t^2 c/4 (35), m33 = AR/(1+AR)
%   pi c^2 b/4 (36), I11 = 0.055 AR/(1+AR) b S^2 (37), I22 = 0.0308
%   AR/(1+AR) c^3 S (38), I33 = 0.055 b^3 t^2 (39), with AR = b/c and S =
%   b c.
%
%   A flat wing has one centre, its centroid, at height R above the
%   confluence point: a_pc = a_rc = arc_radius. R = 0 makes the frame
%   origin the centroid. arc_half_angle is validated but otherwise
%   ignored.
%
%   Validity: the constants 0.055 and 0.0308 are calibrated near AR = 3
%   (Lissaman and Brown, via the text after Eq. 39).
%
%   Inputs:
%     c    the canopy (see pfam_canopy for the domain); a canopy struct
%          with the C member names (pfam_canopy_make); hstar
%          'quarter-theta' or 'arc' (or 0, 1).
%
%   Outputs:
%     out  the eight parameters, per unit density [length^3, length^5,
%          length]; a struct with m (1x3), I (1x3), a_pc and a_rc.
%
%   Errors (the identifier is pfam: and the library's status; the message is
%   pfam_diag_format's line, 'FN: PFAM_EDOM: FIELD: WHY (STRERROR)'):
%     pfam:EINVAL      c.hstar is unknown.
%     pfam:ENONFINITE  a member of c is NaN or infinite.
%     pfam:EDOM        a member of c is outside the domain of pfam_canopy,
%                      or the result would overflow (e.g. b^3 t^2 beyond
%                      DBL_MAX). An intermediate value never causes a
%                      refusal: inputs outside [2^-64, 2^64) are evaluated
%                      with an extended exponent (docs/equations.md,
%                      "Range of the arithmetic").
%     pfam:usage       a wrong argument count, class, size or struct
%                      field, before the library is called.
%
%   See also PFAM_ARCHED_TERMS, PFAM_LISSAMAN_BROWN_TERMS,
%   PFAM_CORRECTED_TERMS.
%   C: pfam_flat_terms (parafoil_am/terms.h).
