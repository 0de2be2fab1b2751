% PFAM_CANOPY_MAKE  A canopy struct with the paper's model constants.
%
%   c = pfam_canopy_make(span, chord, thickness, arc_radius, arc_half_angle)
%
%   Geometry of Barrows (2002), Figs. 3-5: a wing of span b, chord c and
%   section thickness t, bent on a circular arc of radius R and half-angle
%   Theta whose centre is the confluence point of the suspension lines.
%
%   Inputs (real double scalars; lengths in any consistent unit, e.g. m):
%     span            b, the projected span, tip caps included
%     chord           c
%     thickness       t, a length
%     arc_radius      R, from the confluence point to the canopy arc
%     arc_half_angle  Theta [rad]; 0 is a flat wing
%
%   Output: a 1x1 struct with the C member names
%     span, chord, thickness, arc_radius, arc_half_angle,
%     k_A = 0.85, k_B = 1.0 (the 3-D corrections of Eqs. 34, 35),
%     hstar = 'quarter-theta' (h* = Theta/4, Eq. 43; 'arc' is the exact
%     arc, (1 - cos Theta)/(2 sin Theta); the numbers 0 and 1 are accepted
%     for them too).
%   The fields may be changed before the struct is passed on; a struct
%   with a missing or unknown field is refused (pfam:usage).
%
%   Nothing is checked here (as in C): the functions that take the canopy
%   check it. An arched wing must have b = 2 R sin(Theta) + t within 5% of
%   b: pfam_canopy_from_span_angle and pfam_canopy_from_span_radius derive
%   the third of b, R, Theta from the other two.
%
%   Example (the paper's wing, Table 2):
%     c = pfam_canopy_make(3, 1, 0.15, 2.5, 0.611);
%     t = pfam_arched_terms(c)
%
%   See also PFAM_CANOPY_FROM_SPAN_ANGLE, PFAM_CANOPY_FROM_SPAN_RADIUS,
%   PFAM_ARCHED_TERMS. C: pfam_canopy_make (parafoil_am/canopy.h).
