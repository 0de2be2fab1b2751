% parafoil_am: apparent mass of parafoil canopies (Barrows 2002), MEX functions.
%
% Canopies
%   pfam_canopy_make             - a canopy struct with the paper's constants
%   pfam_canopy_from_span_angle  - an arched canopy from b and Theta
%   pfam_canopy_from_span_radius - an arched canopy from b and R
% The eight terms (per unit density)
%   pfam_flat_terms              - flat wing, Eqs. 34-39
%   pfam_arched_terms            - arched wing, Eqs. 43-55
%   pfam_lissaman_brown_terms    - Lissaman and Brown (1993)
%   pfam_corrected_terms         - arched wing x factors fitted to the panel method
% 6x6 matrices (x forward, y right, z down; state [v; w])
%   pfam_matrix                  - apparent mass about any point, Eqs. 25, 27
%   pfam_translate               - move a 6x6 inertia to another point
%   pfam_centres                 - pitch and roll centres, Eqs. 56, 57
%   pfam_ellipsoid_matrix        - exact apparent mass of an ellipsoid
%   pfam_enclosed_air_matrix     - the air inside the canopy (real mass)
%   pfam_rigid_matrix            - real mass, Eq. 59
% Dynamics
%   pfam_momentum                - [p; h] = A [v; w], Eq. 26
%   pfam_nonlinear               - velocity-product force and moment
%   pfam_accelerations           - dv/dt, dw/dt with real and apparent mass, Eq. 69
%
% Errors have the identifiers pfam:EINVAL, pfam:ENONFINITE, pfam:EDOM and
% pfam:ENOTSPD (the library's status), and pfam:usage (a wrong argument
% count, class, size or struct field). Example: examples/octave/pfam_sim_turn.m.
