% PFAM_LISSAMAN_BROWN_TERMS  The Lissaman-Brown (1993) ellipsoid-based
%                            terms, for comparison.
%
%   out = pfam_lissaman_brown_terms(c)
%
%   Per unit density, with a* = h* (Eq. 43, following c.hstar), t* = t/c
%   and AR = b/c:
%   - m11 = 0.666 (1 + 8/3 a*^2) t^2 b
%   - m22 = 0.267 [1 + 2 (a* / t*)^2 AR^2 (1 - t*^2)] t^2 c
%   - m33 = 0.785 sqrt(1 + 2 a*^2 (1 - t*^2)) AR/(1+AR) b c^2
%   - I11 = 0.055 AR/(1+AR) b^3 c^2
%   - I22 = 0.0308 AR/(1+AR) [1 + (pi/6)(1+AR) AR a*^2 t*^2] c^4 b
%   - I33 = 0.0555 (1 + 8 a*^2) t^2 b^3
%
%   The model has a single centre. This library puts it at the arc
%   centroid, a_pc = a_rc = R sin(Theta)/Theta (Eq. 44), or at height R
%   when Theta = 0. k_A and k_B are validated but not used: the model's
%   constants 0.666 and 0.267 correspond to k_A = 0.848 and k_B = 0.339.
%
%   Reference: P. B. S. Lissaman and G. J. Brown, "Apparent Mass Effects
%   on Parafoil Dynamics", AIAA 93-1236, 1993.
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
%     pfam:EDOM        a member of c is outside the domain, or the result
%                      would overflow (an intermediate value never causes
%                      a refusal: the model is evaluated with an extended
%                      exponent).
%     pfam:usage       a wrong argument count, class, size or struct
%                      field, before the library is called.
%
%   See also PFAM_FLAT_TERMS, PFAM_ARCHED_TERMS, PFAM_CORRECTED_TERMS.
%   C: pfam_lissaman_brown_terms (parafoil_am/terms.h).
