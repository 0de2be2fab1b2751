% PFAM_CANOPY_FROM_SPAN_RADIUS  An arched canopy from its span and arc
%                               radius: Theta = asin((b - t) / (2 R)), with
%                               the paper's model constants (as
%                               pfam_canopy_make()).
%
%   out = pfam_canopy_from_span_radius(span, chord, thickness, arc_radius)
%
%   Inputs:
%     span        b, > thickness and b - t <= 2 R (at most the semicircle)
%                 [length]; a real double scalar.
%     chord       c [length]; a real double scalar.
%     thickness   t [length]; a real double scalar.
%     arc_radius  R > 0 [length]; a real double scalar.
%
%   Outputs:
%     out         the canopy; a canopy struct with the C member names;
%                 hstar 'quarter-theta' or 'arc'.
%
%   Errors (the identifier is pfam: and the library's status; the message is
%   pfam_diag_format's line, 'FN: PFAM_EDOM: FIELD: WHY (STRERROR)'):
%     pfam:ENONFINITE  an input is NaN or infinite.
%     pfam:EDOM        R <= 0, b <= t, b - t > 2 R, or a canopy
%                      pfam_canopy_check() refuses.
%     pfam:usage       a wrong argument count, class, size or struct
%                      field, before the library is called.
%
%   See also PFAM_CANOPY_MAKE, PFAM_CANOPY_FROM_SPAN_ANGLE.
%   C: pfam_canopy_from_span_radius (parafoil_am/canopy.h).
