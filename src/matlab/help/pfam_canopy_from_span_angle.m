% PFAM_CANOPY_FROM_SPAN_ANGLE  An arched canopy from its span and half-angle.
%
%   c = pfam_canopy_from_span_angle(span, chord, thickness, arc_half_angle)
%
%   R = (b - t) / (2 sin Theta), so that b = 2 R sin(Theta) + t exactly,
%   with the model constants of pfam_canopy_make (k_A = 0.85, k_B = 1,
%   hstar = 'quarter-theta').
%
%   Inputs (real double scalars; lengths in any consistent unit):
%     span            b > thickness
%     chord           c
%     thickness       t (a length)
%     arc_half_angle  Theta [rad], in (0, pi/2]
%
%   Output: a canopy struct (see pfam_canopy_make).
%
%   Errors: pfam:ENONFINITE (a NaN or infinite input), pfam:EDOM (Theta
%   outside (0, pi/2], b <= t, a radius that overflows, or a canopy outside
%   the models' domain; the member at fault is named when it can be, e.g.
%   "invalid chord"), pfam:usage (wrong arguments).
%
%   Example (pfam-sim's and pfam-print's default wing, R = 2.484):
%     c = pfam_canopy_from_span_angle(3, 1, 0.15, 0.611);
%
%   See also PFAM_CANOPY_FROM_SPAN_RADIUS, PFAM_CANOPY_MAKE.
%   C: pfam_canopy_from_span_angle (parafoil_am/canopy.h).
