% PFAM_ARCHED_TERMS  Arched-wing terms, Eqs. 43-55.
%
%   out = pfam_arched_terms(c)
%
%   - h* from Eq. 43, as selected by c.hstar;
%   - a_pc = R sin(Theta)/Theta, the arc centroid (44);
%   - a_rc = a_pc m_f22 / (m_f22 + I_f11/R^2) (50);
%   - m11 = k_A (1 + (8/3) h*^2) pi t^2 b/4 (51);
%   - m22 = (R^2 m_f22 + I_f11)/a_pc^2 (52);
%   - m33 = m_f33 (text after Eq. 52);
%   - I11 = (a_pr/a_pc)^2 R^2 m_f22 + (a_rc/a_pc)^2 I_f11, a_pr = a_pc -
%     a_rc (53);
%   - I22 = I_f22 (54);
%   - I33 = 0.055 (1 + 8 h*^2) b^3 t^2 (55);
%
%   where the f terms are those of pfam_flat_terms() for the same canopy.
%
%   For Theta = 0 the result is exactly that of pfam_flat_terms(). As R
%   grows with the span fixed (Theta = asin(b/2R)) the terms converge to
%   the flat ones, with an error of order (b/R)^2.
%
%   Validity: calibrated by the paper at AR = 3, t/c = 0.15, R/c = 2.5,
%   Theta = 35 deg against potential-flow panel results (Table 2).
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
%   Example:
%     t = pfam_arched_terms(pfam_canopy_make(3, 1, 0.15, 2.5, 0.611))
%     % t.m = [0.0479 0.222 1.77], t.I = [0.100 0.0693 0.0396],
%     % t.a_pc = 2.347, t.a_rc = 0.212 (Table 2)
%
%   See also PFAM_FLAT_TERMS, PFAM_LISSAMAN_BROWN_TERMS,
%   PFAM_CORRECTED_TERMS.
%   C: pfam_arched_terms (parafoil_am/terms.h).
