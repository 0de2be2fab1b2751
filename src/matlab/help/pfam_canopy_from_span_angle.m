% PFAM_CANOPY_FROM_SPAN_ANGLE  An arched canopy from its span and
%                              half-angle: R = (b - t) / (2 sin Theta), with
%                              the paper's model constants (as
%                              pfam_canopy_make()).
%
%   out = pfam_canopy_from_span_angle(span, chord, thickness, arc_half_angle)
%
%   Inputs:
%     span            b, > thickness [length]; a real double scalar.
%     chord           c [length]; a real double scalar.
%     thickness       t [length]; a real double scalar.
%     arc_half_angle  Theta [rad], in (0, pi/2]; a real double scalar.
%
%   Outputs:
%     out             the canopy; a canopy struct with the C member names;
%                     hstar 'quarter-theta' or 'arc'.
%
%   Errors (the identifier is pfam: and the library's status; the message is
%   pfam_diag_format's line, 'FN: PFAM_EDOM: FIELD: WHY (STRERROR)'):
%     pfam:ENONFINITE  an input is NaN or infinite.
%     pfam:EDOM        Theta out of (0, pi/2], b <= t, a radius that
%                      overflows, or a canopy pfam_canopy_check() refuses.
%     pfam:usage       a wrong argument count, class, size or struct
%                      field, before the library is called.
%
%   Example:
%     c = pfam_canopy_from_span_angle(3, 1, 0.15, 0.611)  % R = 2.484
%
%   See also PFAM_CANOPY_MAKE, PFAM_CANOPY_FROM_SPAN_RADIUS.
%   C: pfam_canopy_from_span_angle (parafoil_am/canopy.h).
