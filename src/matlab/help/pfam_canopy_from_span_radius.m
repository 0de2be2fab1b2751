% PFAM_CANOPY_FROM_SPAN_RADIUS  An arched canopy from its span and arc radius.
%
%   c = pfam_canopy_from_span_radius(span, chord, thickness, arc_radius)
%
%   Theta = asin((b - t) / (2 R)), with the model constants of
%   pfam_canopy_make (k_A = 0.85, k_B = 1, hstar = 'quarter-theta').
%
%   Inputs (real double scalars; lengths in any consistent unit):
%     span        b > thickness, with b - t <= 2 R (at most the semicircle)
%     chord       c
%     thickness   t (a length)
%     arc_radius  R > 0
%
%   Output: a canopy struct (see pfam_canopy_make).
%
%   Errors: pfam:ENONFINITE (a NaN or infinite input), pfam:EDOM (R <= 0,
%   b <= t, b - t > 2 R, or a canopy outside the models' domain; the member
%   at fault is named when it can be), pfam:usage (wrong arguments).
%
%   Example:
%     c = pfam_canopy_from_span_radius(4, 1.3, 0.2, 3);  % Theta = 0.6859 rad
%
%   See also PFAM_CANOPY_FROM_SPAN_ANGLE, PFAM_CANOPY_MAKE.
%   C: pfam_canopy_from_span_radius (parafoil_am/canopy.h).
