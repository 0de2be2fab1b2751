% PFAM_CORRECTED_TERMS  The corrected model: Barrows' arched-wing terms
%                       times correction factors fitted to the panel method
%                       over the design space.
%
%   out = pfam_corrected_terms(c)
%
%   With AR = b/c, t* = t/c, x = (AR - 4)/2, y = (t* - 0.165)/0.085 and z
%   = (Theta / 60 deg)^2 (each in [-1, 1] or [0, 1] over the box), q_d the
%   monomials of x, y, z of total degree at most d, and
%   - B = the terms of pfam_arched_terms() for the canopy with the paper's
%     constants k_A = 0.85, k_B = 1 and h* = Theta/4, Eqs. 43-55;
%   - w = 1 - B.a_rc / B.a_pc = I_f11 / (R^2 m_f22 + I_f11) (Eq. 50), the
%     share of the flat wing's roll inertia in the arched side mass (Eq.
%     52);
%   - k = s(Theta) / (AR^2 t*^2), s(Theta) = (1 - sin(2 Theta)/(2
%     Theta))/2, the yaw inertia of the inclined sections turning
%     chordwise (which goes as c^4 b s) against the t^2 b^3 of Eq. 55;
%   - P = q_d0 . C0 + w q_d1 . C1 + k q_d2 . C2, with degrees d0 <= 3 and
%     d1, d2 <= 3 (or the block absent) chosen per term;
%
%   each term is
%   - m_ii = B.m_ii P_i and I_ii = B.I_ii P_{3+i};
%   - a_pc = B.a_pc + R (z q_d0 . C0 + w q_d1 . C1 + k q_d2 . C2);
%   - a_rc = a_pc (1 - w P_7);
%
%   with 199 coefficients in all, fitted by least squares to the panel
%   method's terms (Richardson-extrapolated, elliptic sections) on the 175
%   canopies of the map; docs/accuracy.md gives the fit, its errors on
%   canopies left out of it, and how to redo it.
%
%   Properties: continuous in the canopy; dimensionally consistent (the
%   factors depend on ratios only, so the terms scale as c^3 and c^5 and
%   the centres as c); as Theta -> 0, z, w and k vanish and the terms tend
%   to those at Theta = 0: the flat-wing terms of Eqs. 34-39 times the
%   factors q_d0(x, y, 0) . C0, with both centres at height R. k_A, k_B
%   and hstar of c are validated but not used: the fit replaces them.
%   Costs about three times pfam_arched_terms().
%
%   Validity: the box above, for canopies with elliptic sections; within
%   it every term is within 1% of the panel method and both centres within
%   0.2% of R, on canopies left out of the fit (docs/accuracy.md). Airfoil
%   sections move the terms by the amounts docs/accuracy.md lists.
%
%   Inputs:
%     c    the canopy (see pfam_canopy), inside the box; a canopy struct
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
%     pfam:EDOM        the canopy is outside its domain or outside the
%                      fitted box,
%                      b/c in [2, 6], t/c in [0.08, 0.25] and Theta in [0, 60 deg]
%                      (the diag names the member and the box, as
%                      pfam_corrected_check()), or the result would
%                      overflow.
%     pfam:usage       a wrong argument count, class, size or struct
%                      field, before the library is called.
%
%   Example:
%     t = pfam_corrected_terms(pfam_canopy_from_span_angle(3, 1, 0.15, 0.611))
%
%   See also PFAM_FLAT_TERMS, PFAM_ARCHED_TERMS,
%   PFAM_LISSAMAN_BROWN_TERMS.
%   C: pfam_corrected_terms (parafoil_am/terms.h).
