% PFAM_ARCHED_TERMS  Arched-wing apparent-mass terms, Barrows (2002) Eqs. 43-55.
%
%   t = pfam_arched_terms(c)
%
%   h* from Eq. 43 (as c.hstar selects), a_pc = R sin(Theta)/Theta (44),
%   a_rc (50), m11 (51), m22 (52), m33 = m_f33, I11 (53), I22 = I_f22 (54),
%   I33 (55), from the flat terms of the same canopy. Theta = 0 gives
%   exactly pfam_flat_terms.
%
%   Input: c, a canopy struct (pfam_canopy_make). Domain (checked):
%   span, chord, thickness > 0 and thickness <= chord; 0 <= arc_half_angle
%   <= pi/2; arc_radius > 0 when arc_half_angle > 0 (>= 0 when flat); an
%   arched span within 5% of 2 R sin(Theta) + t; k_A, k_B > 0; hstar
%   'quarter-theta' or 'arc' (0 or 1).
%
%   Output: t, a struct of the eight parameters per unit air density
%   (masses in length^3, inertias in length^5; multiply by rho, or give
%   rho to pfam_matrix):
%     t.m     [m11 m22 m33], apparent masses along x, y, z (1x3)
%     t.I     [I11 I22 I33], about the roll centre, the pitch centre, and
%             in yaw (1x3)
%     t.a_pc  height of the pitch centre above the confluence point
%     t.a_rc  height of the roll centre above the confluence point
%   (body axes x forward, y right, z down: the centres are the points
%   (0, 0, -a_pc) and (0, 0, -a_rc)).
%
%   Errors: pfam:EINVAL (unknown hstar), pfam:ENONFINITE (a NaN or
%   infinite member), pfam:EDOM (a member outside the domain, or a result
%   that would overflow). The message names the member at fault as
%   pfam_canopy_check finds it, e.g.
%     pfam_arched_terms: invalid span: finite input outside the model's
%     domain (PFAM_EDOM)
%   pfam:usage: a wrong argument count, or c not such a struct.
%
%   Example (Table 2 of the paper, R = 2.5, Theta = 0.611 rad):
%     t = pfam_arched_terms(pfam_canopy_make(3, 1, 0.15, 2.5, 0.611))
%     % t.m = [0.0479 0.222 1.77], t.I = [0.100 0.0693 0.0396],
%     % t.a_pc = 2.347, t.a_rc = 0.212
%
%   See also PFAM_FLAT_TERMS, PFAM_LISSAMAN_BROWN_TERMS, PFAM_CORRECTED_TERMS,
%   PFAM_MATRIX.
%   C: pfam_arched_terms (parafoil_am/terms.h).
