% PFAM_LISSAMAN_BROWN_TERMS  The Lissaman-Brown (1993) ellipsoid-based terms.
%
%   t = pfam_lissaman_brown_terms(c)
%
%   For comparison with Barrows' model: with a* = h* (Eq. 43, following
%   c.hstar), t* = t/c and AR = b/c, m11 = 0.666 (1 + 8/3 a*^2) t^2 b, ...
%   (parafoil_am/terms.h lists all six). One centre, at the arc centroid
%   a_pc = a_rc = R sin(Theta)/Theta (R when Theta = 0). k_A and k_B are
%   checked but not used.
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
%   Example:
%     t = pfam_lissaman_brown_terms(pfam_canopy_from_span_angle(3, 1, 0.15, 0.611))
%
%   See also PFAM_ARCHED_TERMS. C: pfam_lissaman_brown_terms
%   (parafoil_am/terms.h).
