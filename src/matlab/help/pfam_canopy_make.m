% PFAM_CANOPY_MAKE  A canopy from its five numbers, with the paper's model
%                   constants, checked.
%
%   out = pfam_canopy_make(span, chord, thickness, arc_radius, arc_half_angle)
%
%   Sets k_A = 0.85, k_B = 1.0 and h* = Theta/4, the choices behind Tables
%   1 and 2 (text after Eq. 40), and checks the canopy as
%   pfam_canopy_check() does: an arched wing's span must fit its arc, b =
%   2 R sin(Theta) + t within PFAM_SPAN_RTOL (the paper's wing, b = 3, R =
%   2.5, Theta = 0.611, spans 3.018). To give two of b, R and Theta and
%   derive the third, use pfam_canopy_from_span_angle() or
%   pfam_canopy_from_span_radius().
%
%   Inputs:
%     span            b [length]; a real double scalar.
%     chord           c [length]; a real double scalar.
%     thickness       t [length]; a real double scalar.
%     arc_radius      R (for a flat wing, the height of its centroid)
%                     [length]; a real double scalar.
%     arc_half_angle  Theta [rad]; 0 for a flat wing; a real double
%                     scalar.
%
%   Outputs:
%     out             the canopy; a canopy struct with the C member names;
%                     hstar 'quarter-theta' or 'arc'.
%
%   Errors (the identifier is pfam: and the library's status; the message is
%   pfam_diag_format's line, 'FN: PFAM_EDOM: FIELD: WHY (STRERROR)'):
%     The statuses of pfam_canopy_check() otherwise.
%     pfam:usage       a wrong argument count, class, size or struct
%                      field, before the library is called.
%
%   Example:
%     c = pfam_canopy_make(3, 1, 0.15, 2.5, 0.611);  % the paper's wing
%     t = pfam_arched_terms(c)
%
%   See also PFAM_CANOPY_FROM_SPAN_ANGLE, PFAM_CANOPY_FROM_SPAN_RADIUS.
%   C: pfam_canopy_make (parafoil_am/canopy.h).
