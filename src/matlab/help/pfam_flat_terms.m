% PFAM_FLAT_TERMS  Flat-wing apparent-mass terms, Barrows (2002) Eqs. 34-39.
%
%   t = pfam_flat_terms(c)
%
%   m11 = k_A pi t^2 b/4 (34), m22 = k_B pi t^2 c/4 (35),
%   m33 = AR/(1+AR) pi c^2 b/4 (36), I11 = 0.055 AR/(1+AR) b S^2 (37),
%   I22 = 0.0308 AR/(1+AR) c^3 S (38), I33 = 0.055 b^3 t^2 (39), with
%   AR = b/c and S = b c. One centre, the centroid, at height R:
%   a_pc = a_rc = arc_radius. arc_half_angle is checked but not used.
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
%   Example (Table 1 of the paper: 0.0449, 0.0177, 1.77, 1.11, 0.0693,
%   0.0334):
%     t = pfam_flat_terms(pfam_canopy_make(3, 1, 0.15, 0, 0))
%
%   See also PFAM_ARCHED_TERMS, PFAM_MATRIX. C: pfam_flat_terms
%   (parafoil_am/terms.h).
