% BENCH_PFAM  Per-call time of pfam_matrix and pfam_accelerations from
% Octave or MATLAB: loops of n calls (default 1e5; set n before running
% to change it), and the same loop calling a no-op for the interpreter's
% own cost. Not a test: run by hand,
%   addpath build/matlab; addpath src/bench; bench_pfam
if ~exist('n', 'var')
  n = 1e5;
end
t = pfam_arched_terms(pfam_canopy_from_span_angle(3, 1, 0.15, 0.611));
o = [0 0 -0.0991];
A_app = pfam_matrix(t, 1.225, o);
A_real = pfam_rigid_matrix(9.7, [0 0 0], diag([8.26 7.44 1.13]));
v = [7.85; 0; 4.14];
w = [0.01; 0.02; 0.12];
wind = [0; 0; 0];
f = [1; -2; 80];
g = [0.3; 0.2; -0.1];
noop = @(varargin) [];
tic;
for k = 1:n
  noop(t, 1.225, o);
end
t_loop = toc / n;
tic;
for k = 1:n
  A = pfam_matrix(t, 1.225, o);
end
t_matrix = toc / n;
tic;
for k = 1:n
  [dv, dw] = pfam_accelerations(A_real, A_app, v, w, wind, f, g, 1);
end
t_acc = toc / n;
fprintf('bench_pfam: %d calls each\n', n);
fprintf('  pfam_matrix          %6.2f us per call\n', 1e6 * t_matrix);
fprintf('  pfam_accelerations   %6.2f us per call\n', 1e6 * t_acc);
fprintf('  (a loop calling an anonymous no-op: %.2f us per call)\n', 1e6 * t_loop);
