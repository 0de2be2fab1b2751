% PFAM_CORRECTED_TERMS  Barrows' terms times factors fitted to the panel method.
%
%   t = pfam_corrected_terms(c)
%
%   The corrected model: the arched-wing terms of Eqs. 43-55 (with k_A =
%   0.85, k_B = 1 and h* = Theta/4) times correction factors fitted
%   to the panel method over the box b/c in [2, 6], t/c in [0.08, 0.25]
%   and Theta in [0, 60 deg] (parafoil_am/terms.h gives the form of the
%   factors). Within the box every term is within 3% of the panel method
%   and both centres within 1% of R, on canopies left out of the fit
%   (docs/accuracy.md). A canopy outside the box is refused, never
%   extrapolated. k_A, k_B and hstar are checked but not used.
%
%   Input: c, a canopy struct (pfam_canopy_make). Domain (checked): that of
%   pfam_arched_terms (span, chord, thickness > 0 and thickness <= chord;
%   0 <= arc_half_angle <= pi/2; arc_radius > 0 when arc_half_angle > 0
%   (>= 0 when flat); an arched span within 5% of 2 R sin(Theta) + t;
%   k_A, k_B > 0; hstar 'quarter-theta' or 'arc' (0 or 1)), and the box,
%   each bound met within a relative 1e-9.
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
%   infinite member), pfam:EDOM (a member outside the domain, a canopy
%   outside the fitted box, or a result that would overflow). The message
%   names the member at fault as pfam_canopy_check finds it or, outside
%   the box, as pfam_corrected_check does: span for b/c, thickness for
%   t/c, arc_half_angle for Theta, e.g.
%     pfam_corrected_terms: invalid span: b/c = 7.2 is outside the
%     corrected model's fitted box, b/c in [2, 6], t/c in [0.08, 0.25]
%     and Theta in [0, 60 deg]: finite input outside the model's domain
%     (PFAM_EDOM)
%   pfam:usage: a wrong argument count, or c not such a struct.
%
%   Example:
%     t = pfam_corrected_terms(pfam_canopy_from_span_angle(3, 1, 0.15, 0.611))
%
%   See also PFAM_ARCHED_TERMS, PFAM_LISSAMAN_BROWN_TERMS. C:
%   pfam_corrected_terms (parafoil_am/terms.h).
