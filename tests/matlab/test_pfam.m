function nfail = test_pfam(reference, pfam_print)
% TEST_PFAM  Tests of the MEX functions (src/matlab/), run by ctest in Octave.
%
%   nfail = test_pfam(reference, pfam_print)
%
%   reference   the path of pfam_mex_reference (matlab/tests), which prints
%               the C library's outputs for the inputs used below
%   pfam_print  the path of pfam-print, or '' to leave out the comparison
%               with it (the build has no examples)
%
%   Sections: the paper's Tables 1 and 2; every function bit for bit
%   against the C library (the reference program and pfam-print's json);
%   the layout of matrices and vectors (A(i,j) is C's m[i-1][j-1]);
%   properties and round trips; every error identifier, with the member at
%   fault; each kind of refusal in the words of C's pfam_diag (the line
%   pfam_diag_format makes, as the reference program prints it); the
%   argument checks. Prints each failure and a closing line
%   'N passed, N failed'; returns the number of failures (the exit status
%   of the ctest command).

  global PFAMT_PASS PFAMT_FAIL
  PFAMT_PASS = 0;
  PFAMT_FAIL = 0;
  if nargin < 2
    pfam_print = '';
  end

  paper_tables();
  against_reference(reference);
  if isempty(pfam_print)
    printf('pfam-print not built: the comparison with its json is left out\n');
  else
    against_pfam_print(pfam_print);
  end
  layout();
  properties_and_round_trips();
  error_identifiers();
  same_words_as_c(reference);
  argument_checks();

  printf('octave MEX tests: %d passed, %d failed\n', PFAMT_PASS, PFAMT_FAIL);
  nfail = PFAMT_FAIL;
end

% ---- the checks -----------------------------------------------------------

function ok(cond, what)
  global PFAMT_PASS PFAMT_FAIL
  if isequal(cond, true) || (islogical(cond) && ~isempty(cond) && all(cond(:)))
    PFAMT_PASS = PFAMT_PASS + 1;
  else
    PFAMT_FAIL = PFAMT_FAIL + 1;
    printf('FAIL: %s\n', what);
  end
end

% |got - want| <= tol
function near(got, want, tol, what)
  d = max(abs(got(:) - want(:)));
  ok(~isempty(d) && d <= tol, sprintf('%s: off by %g, tolerance %g', what, d, tol));
end

% the same doubles, bit for bit (the sign of zero too, unless the source
% prints none: pfam-print writes -0 as 0, so its_zeros = 'unsigned zeros')
function same(got, want, what, its_zeros)
  got = double(got(:));
  want = double(want(:));
  if nargin > 3 && strcmp(its_zeros, 'unsigned zeros')
    got(got == 0) = 0;
    ok(~any(signbit(want(want == 0))), [what ': the source prints no -0']);
  end
  if numel(got) ~= numel(want)
    ok(false, sprintf('%s: %d numbers, want %d', what, numel(got), numel(want)));
    return;
  end
  differ = typecast(got, 'uint64') ~= typecast(want, 'uint64');
  if any(differ)
    k = find(differ, 1);
    ok(false, sprintf('%s: element %d is %.17g, C has %.17g (%d differ)', what, k, got(k), ...
                      want(k), nnz(differ)));
  else
    ok(true, what);
  end
end

% f() must raise the identifier id, with every string of parts in its message
function raises(f, id, parts, what)
  if nargin < 3
    parts = {};
  end
  try
    f();
    ok(false, sprintf('%s: no error, want %s', what, id));
  catch err
    good = strcmp(err.identifier, id);
    for k = 1:numel(parts)
      good = good && ~isempty(strfind(err.message, parts{k}));
    end
    ok(good, sprintf('%s: got %s "%s", want %s with "%s"', what, err.identifier, ...
                     err.message, id, strjoin(parts, '", "')));
  end
end

function v = terms_vector(t)
  v = [t.m(:); t.I(:); t.a_pc; t.a_rc];
end

% ---- the paper's Tables 1 and 2 --------------------------------------------

% Source: Barrows (2002), Table 1 (flat wing) and Table 2 (arched wing),
% "Approximation" columns, as printed, for b = 3, c = 1, t = 0.15, R = 2.5,
% Theta = 0.611 (tests/support/ref_barrows2002.h). Tolerance: half a unit in the
% last printed digit, except the entries where the paper's own rounding or
% inputs differ, with the tolerances and reasons of tests/core/test_flat.c and
% tests/core/test_arched.c.
function paper_tables()
  % order m11 m22 m33 I11 I22 I33
  t1 = [0.0449 0.0177 1.77 1.11 0.0693 0.0334];
  h1 = [0.00005 0.00005 0.005 0.005 0.00005 0.00005];
  h1(1) = 2e-4; % Eq. 34 gives 0.045062, 1.6 units off the print (test_flat.c)
  f = pfam_flat_terms(pfam_canopy_make(3, 1, 0.15, 0, 0));
  v = terms_vector(f);
  names = {'m11', 'm22', 'm33', 'I11', 'I22', 'I33'};
  for k = 1:6
    near(v(k), t1(k), h1(k), ['Table 1 ' names{k}]);
  end
  near(f.m(1), 0.85 * pi * 0.15^2 * 3 / 4, 4 * eps, 'Eq. 34 by hand');

  % order m11 m22 m33 I11 I22 I33 a_pc a_rc
  t2 = [0.0478 0.221 1.77 0.100 0.0693 0.0395 2.35 0.215];
  h2 = [1e-4 2e-3 0.005 0.0005 0.00005 2e-4 0.005 4e-3]; % test_arched.c
  a = pfam_arched_terms(pfam_canopy_make(3, 1, 0.15, 2.5, 0.611));
  v = terms_vector(a);
  names = [names, {'a_pc', 'a_rc'}];
  for k = 1:8
    near(v(k), t2(k), h2(k), ['Table 2 ' names{k}]);
  end
  % Eq. 44 and Eq. 51 by hand
  near(a.a_pc, 2.5 * sin(0.611) / 0.611, 4 * eps * 2.5, 'Eq. 44 by hand');
  hs = 0.611 / 4;
  near(a.m(1), 0.85 * (1 + 8 / 3 * hs^2) * pi * 0.15^2 * 3 / 4, 8 * eps, 'Eq. 51 by hand');
end

% ---- bit for bit against the C library ----------------------------------------

function r = read_reference(reference)
  [status, out] = system(['"' reference '"']);
  ok(status == 0, sprintf('%s ran (exit status %d)', reference, status));
  r = struct();
  lines = strsplit(strtrim(out), "\n");
  for k = 1:numel(lines)
    w = strsplit(strtrim(lines{k}), ' ');
    if strncmp(w{1}, 'msg_', 4) % a line of words: pfam_diag_format's
      r.(w{1}) = strjoin(w(2:end), ' ');
    else
      r.(w{1}) = str2double(w(2:end));
    end
  end
end

% the C program prints matrices row by row
function A = rows6(x)
  A = reshape(x, 6, 6).';
end

% the inputs of pfam_mex_reference.c, in its order
function c = nth_canopy(k)
  c = pfam_canopy_make(3, 1, 0.15, 2.5, 0.611);
  if k == 1
    c.hstar = 'arc';
  elseif k == 2
    c.arc_half_angle = 0;
  elseif k == 3
    c = pfam_canopy_make(8, 2.5, 0.4, 6.74, 0.6);
    c.k_A = 0.9;
    c.k_B = 0.339;
  end
end

function against_reference(reference)
  r = read_reference(reference);
  o = [0.1, -0.2, 0.3];
  for k = 0:3
    c = nth_canopy(k);
    same(terms_vector(pfam_flat_terms(c)), r.(sprintf('flat%d', k)), sprintf('flat terms %d', k));
    same(terms_vector(pfam_lissaman_brown_terms(c)), r.(sprintf('lb%d', k)), ...
         sprintf('Lissaman-Brown terms %d', k));
    same(terms_vector(pfam_corrected_terms(c)), r.(sprintf('corrected%d', k)), ...
         sprintf('corrected terms %d', k));
    same(pfam_enclosed_air_matrix(c, 1.225, o), rows6(r.(sprintf('air%d', k))), ...
         sprintf('enclosed air %d', k));
    t = pfam_arched_terms(c);
    same(terms_vector(t), r.(sprintf('arched%d', k)), sprintf('arched terms %d', k));
    same(pfam_matrix(t, 1.225, o), rows6(r.(sprintf('matrix%d', k))), sprintf('matrix %d', k));
  end
  canopy_numbers = @(c) [c.span c.chord c.thickness c.arc_radius c.arc_half_angle c.k_A c.k_B];
  c = pfam_canopy_from_span_angle(3, 1, 0.15, 0.611);
  same(canopy_numbers(c), r.from_span_angle(1:7), 'pfam_canopy_from_span_angle');
  ok(strcmp(c.hstar, 'quarter-theta') && r.from_span_angle(8) == 0, 'from_span_angle hstar');
  c = pfam_canopy_from_span_radius(4, 1.3, 0.2, 3);
  same(canopy_numbers(c), r.from_span_radius(1:7), 'pfam_canopy_from_span_radius');
  c = pfam_canopy_make(3, 1, 0.15, 2.5, 0.611);
  same(canopy_numbers(c), r.make(1:7), 'pfam_canopy_make');

  d = [0.5, 0.25, -1.5];
  rr = [0.05, 0, 0.4];
  v = [9, 1.2, 2.5];
  w = [0.3, -0.2, 0.5];
  wind = [1, -2, 0.5];
  f = [5, -3, 110];
  g = [1.5, -8, 0.7];
  J = [12 0 0.3; 0 11 0; 0.3 0 3];
  A = pfam_matrix(pfam_arched_terms(nth_canopy(0)), 1.225, o);
  Q = pfam_translate(A, d);
  same(Q, rows6(r.translate), 'pfam_translate');
  [pc, rc] = pfam_centres(Q);
  same([pc rc], r.centres, 'pfam_centres');
  R = pfam_rigid_matrix(12, rr, J);
  same(R, rows6(r.rigid), 'pfam_rigid_matrix');
  [p, h] = pfam_momentum(A, v, w);
  same(p, r.momentum_p, 'pfam_momentum p');
  same(h, r.momentum_h, 'pfam_momentum h');
  [ff, gg] = pfam_nonlinear(A, v, w, 0);
  same(ff, r.nonlinear_f, 'pfam_nonlinear f');
  same(gg, r.nonlinear_g, 'pfam_nonlinear g');
  [ff3, gg3] = pfam_nonlinear(A, v, w); % flags default to 0
  same([ff3; gg3], [ff; gg], 'pfam_nonlinear without flags');
  [ff, gg] = pfam_nonlinear(A, v', w', 1);
  same(ff, r.nonlinear_omit_f, 'pfam_nonlinear f, PFAM_OMIT_MUNK');
  same(gg, r.nonlinear_omit_g, 'pfam_nonlinear g, PFAM_OMIT_MUNK');
  [dv, dw] = pfam_accelerations(R, A, v, w, wind, f, g, 0);
  same(dv, r.accelerations_dv, 'pfam_accelerations dv');
  same(dw, r.accelerations_dw, 'pfam_accelerations dw');
  [dv7, dw7] = pfam_accelerations(R, A, v, w, wind, f, g);
  same([dv7; dw7], [dv; dw], 'pfam_accelerations without flags');
  [dv, dw] = pfam_accelerations(R, A, v', w', wind', f', g', 1);
  same(dv, r.accelerations_omit_dv, 'pfam_accelerations dv, PFAM_OMIT_MUNK');
  same(dw, r.accelerations_omit_dw, 'pfam_accelerations dw, PFAM_OMIT_MUNK');
  same(pfam_ellipsoid_matrix([3 2 1], 1.225), rows6(r.ellipsoid), 'pfam_ellipsoid_matrix');
end

% The value after "key": in a json text, from the k-th occurrence on: a
% number or a (nested) array of numbers, parsed with str2double (strtod,
% correctly rounded), flattened in the order written (rows of a matrix).
function x = json_numbers(txt, key, k)
  if nargin < 3
    k = 1;
  end
  at = strfind(txt, ['"' key '":']);
  s = txt(at(k) + numel(key) + 3:end);
  if s(1) == '['
    depth = 0;
    for e = 1:numel(s)
      depth = depth + (s(e) == '[') - (s(e) == ']');
      if depth == 0
        break;
      end
    end
    s = s(1:e);
  else
    s = s(1:find(s == ',' | s == '}', 1) - 1);
  end
  x = str2double(strsplit(regexprep(s, '[\[\]]', ''), ','));
end

function c = json_canopy(txt)
  c = pfam_canopy_make(json_numbers(txt, 'span'), json_numbers(txt, 'chord'), ...
                       json_numbers(txt, 'thickness'), json_numbers(txt, 'arc_radius'), ...
                       json_numbers(txt, 'arc_half_angle'));
  c.k_A = json_numbers(txt, 'k_A');
  c.k_B = json_numbers(txt, 'k_B');
  tok = regexp(txt, '"hstar":"([a-z-]+)"', 'tokens', 'once');
  c.hstar = tok{1};
end

% pfam-print's json against the MEX functions, for the canopy it prints:
% the terms, the 6x6 about --ref and the enclosed air's 6x6, bit for bit.
function against_pfam_print(pfam_print)
  cases = {
    {'', 'barrows', [0 0 0], 1}
    {'--ref 0.1,0.2,-3 --density 1.225', 'barrows', [0.1 0.2 -3], 1.225}
    {'--span 3 --radius 2.5 --half-angle 0.611 --ref 0.3,-0.1,0.7', 'barrows', [0.3 -0.1 0.7], 1}
    {'--hstar arc --kA 0.9 --kB 0.4 --density 0.9', 'barrows', [0 0 0], 0.9}
    {'--model lissaman-brown --ref 0,0,-2.3 --density 1.1', 'lissaman-brown', [0 0 -2.3], 1.1}
    {'--model corrected --ref 0.1,0.2,-3 --density 1.225', 'corrected', [0.1 0.2 -3], 1.225}
    {'--model corrected --span 5 --chord 1.2 --thickness 0.25 --half-angle-deg 55', ...
     'corrected', [0 0 0], 1}
    {'--model flat --ref 1,2,3', 'flat', [1 2 3], 1}
    {'--span 8 --chord 2.5 --thickness 0.4 --half-angle-deg 40 --ref 0.2,0,-5', 'barrows', ...
     [0.2 0 -5], 1}
  };
  for k = 1:numel(cases)
    [args, model, ref, rho] = cases{k}{:};
    [status, txt] = system(sprintf('"%s" --format json %s', pfam_print, args));
    what = sprintf('pfam-print %s', args);
    ok(status == 0, [what ': exit status 0']);
    if status ~= 0
      continue;
    end
    c = json_canopy(txt);
    switch model
      case 'barrows'
        t = pfam_arched_terms(c);
      case 'flat'
        t = pfam_flat_terms(c);
      case 'corrected'
        t = pfam_corrected_terms(c);
      otherwise
        t = pfam_lissaman_brown_terms(c);
    end
    names = {'m11', 'm22', 'm33', 'I11', 'I22', 'I33', 'a_pc', 'a_rc'};
    want = zeros(8, 1);
    for j = 1:8
      want(j) = json_numbers(txt, names{j});
    end
    same(terms_vector(t), want, [what ': terms'], 'unsigned zeros');
    same(json_numbers(txt, 'reference_point'), ref, [what ': the reference point']);
    same(json_numbers(txt, 'density'), rho, [what ': the density']);
    same(pfam_matrix(t, rho, ref), rows6(json_numbers(txt, 'A', 1)), [what ': A'], ...
         'unsigned zeros');
    if ~isempty(strfind(txt, '"enclosed_air"'))
      same(pfam_enclosed_air_matrix(c, rho, ref), rows6(json_numbers(txt, 'A', 2)), ...
           [what ': enclosed air A'], 'unsigned zeros');
    else
      ok(false, [what ': no enclosed air']);
    end
  end
  % the default canopy is the constructor's: R = (b - t)/(2 sin Theta)
  [status, txt] = system(sprintf('"%s" --format json', pfam_print));
  c = pfam_canopy_from_span_angle(3, 1, 0.15, 0.611);
  same(json_numbers(txt, 'arc_radius'), c.arc_radius, ...
       'pfam-print''s default R is pfam_canopy_from_span_angle''s');
end

% ---- layout: column-major MATLAB against row-major C ---------------------------

function layout()
  % A(1,5) = -rho m11 a_pc and A(2,4) = rho m22 a_rc about the confluence
  % point (Eqs. 56, 57 read backwards); A(5,1) equals it (symmetric)
  t = pfam_arched_terms(pfam_canopy_make(3, 1, 0.15, 2.5, 0.611));
  A = pfam_matrix(t, 2, [0 0 0]);
  near(A(1, 5), -2 * t.m(1) * t.a_pc, 4 * eps * abs(A(1, 5)), 'A(1,5) = -rho m11 a_pc');
  near(A(2, 4), 2 * t.m(2) * t.a_rc, 4 * eps * abs(A(2, 4)), 'A(2,4) = rho m22 a_rc');
  same(A, A.', 'pfam_matrix is exactly symmetric');
  % a matrix that is not symmetric tells a transposition: momentum is A [v; w]
  B = reshape(1:36, 6, 6) + 0.5 * magic(6);
  v = [0.3 -1.1 2];
  w = [0.7 0.2 -0.4];
  [p, h] = pfam_momentum(B, v, w);
  near([p; h], B * [v.'; w.'], 64 * eps * 200, 'pfam_momentum is A [v; w] (row i of A)');
  ok(isequal(size(p), [3 1]) && isequal(size(h), [3 1]), 'returned vectors are 3x1');
  % and pfam_translate is T' A T with T = [I, d^x; 0, I]
  d = [0.4 -0.3 1.2];
  dx = [0 -d(3) d(2); d(3) 0 -d(1); -d(2) d(1) 0];
  T = [eye(3) dx; zeros(3) eye(3)];
  near(pfam_translate(B, d), T.' * B * T, 1e-12, 'pfam_translate is T'' A T on any matrix');
  % the terms struct: m and I are 1x3
  ok(isequal(size(t.m), [1 3]) && isequal(size(t.I), [1 3]), 'terms m and I are 1x3');
  % J_cg(1,3) goes where C's J.m[0][2] does
  J = [2 0 0.3; 0 3 0; 0.3 0 4];
  R = pfam_rigid_matrix(1, [0 0 0], J);
  same(R(4:6, 4:6), J, 'pfam_rigid_matrix keeps J_cg in place');
end

% ---- properties and round trips ---------------------------------------------

function properties_and_round_trips()
  c = pfam_canopy_from_span_angle(3, 1, 0.15, 0.611);
  t = pfam_arched_terms(c);
  rho = 1.225;
  % the centres back from the matrix about the confluence point (Eqs. 56, 57)
  [pc, rc] = pfam_centres(pfam_matrix(t, rho, [0 0 0]));
  near([pc rc], [t.a_pc t.a_rc], 8 * eps * 3, 'pfam_centres recovers a_pc, a_rc');
  % moving the point: matrix at o + d = translate(matrix at o, d)
  o = [0.1 -0.2 0.3];
  d = [0.5 0.25 -1.5];
  A = pfam_matrix(t, rho, o);
  near(pfam_translate(A, d), pfam_matrix(t, rho, o + d), 1e-14 * 10, ...
       'pfam_translate(pfam_matrix(o), d) = pfam_matrix(o + d)');
  near(pfam_translate(pfam_translate(A, d), -d), A, 1e-14 * 10, 'translate by d and back');
  % the constructors invert each other
  c2 = pfam_canopy_from_span_radius(c.span, c.chord, c.thickness, c.arc_radius);
  near(c2.arc_half_angle, 0.611, 4 * eps, 'from_span_radius(from_span_angle) gives Theta back');
  near(2 * c.arc_radius * sin(0.611) + 0.15, 3, 4 * eps * 3, 'b = 2 R sin(Theta) + t');
  % hstar as a name or a number
  ca = c;
  ca.hstar = 'arc';
  cn = c;
  cn.hstar = 1;
  same(terms_vector(pfam_arched_terms(cn)), terms_vector(pfam_arched_terms(ca)), ...
       'hstar 1 is ''arc''');
  cn.hstar = 0;
  same(terms_vector(pfam_arched_terms(cn)), terms_vector(t), 'hstar 0 is ''quarter-theta''');
  ok(~isequal(terms_vector(pfam_arched_terms(ca)), terms_vector(t)), 'hstar changes m11');
  % a struct built by hand is a canopy as good as the constructor's
  s = struct('span', 3, 'chord', 1, 'thickness', 0.15, 'arc_radius', c.arc_radius, ...
             'arc_half_angle', 0.611, 'k_A', 0.85, 'k_B', 1, 'hstar', 'quarter-theta');
  same(terms_vector(pfam_arched_terms(s)), terms_vector(t), 'a canopy struct by hand');
  % a terms struct round trip, and row or column vectors alike
  tt = struct('m', t.m.', 'I', t.I.', 'a_pc', t.a_pc, 'a_rc', t.a_rc);
  same(pfam_matrix(tt, rho, o.'), A, 'terms with column m, I and a column o');
  % a sphere: m = rho (2/3) pi r^3, no rotational inertia (Lamb)
  E = pfam_ellipsoid_matrix([2 2 2], 1);
  near(diag(E(1:3, 1:3)), (2 / 3) * pi * 8 * [1; 1; 1], 1e-13 * 16, 'sphere: half its volume');
  near(E(4:6, 4:6), zeros(3), 1e-13, 'sphere: no apparent rotational inertia');
  % the enclosed air: mass rho V, V by Pappus for the flat wing's cylinder
  cf = pfam_canopy_make(3, 1, 0.15, 2.5, 0);
  Af = pfam_enclosed_air_matrix(cf, 1.225, [0 0 0]);
  V = pi * 0.5 * 0.075 * (3 - 0.15) + 4 / 3 * pi * 0.5 * 0.075^2;
  near(Af(1, 1), 1.225 * V, 1e-14, 'flat wing''s air: rho times the volume');
  near(Af(1, 5) / Af(1, 1), -2.5, 1e-14, 'flat wing''s air: centroid at height R');
  % accelerations: (A_real + A_app) [dv; dw] equals the right-hand side,
  % here in still air without rotation: [f; g] alone
  R = pfam_rigid_matrix(9.24, [0 0 0], diag([8.29 7.49 1.12]));
  f = [1 -2 80];
  g = [0.3 0.2 -0.1];
  [dv, dw] = pfam_accelerations(R, A, [0 0 0], [0 0 0], [0 0 0], f, g, 0);
  near((R + A) * [dv; dw], [f g].', 1e-12, '(A_real + A_app) [dv; dw] = [f; g]');
  % the Munk flag changes nothing for a body without apparent mass
  [dv0, dw0] = pfam_accelerations(R, zeros(6), [9 1 4], [0.1 0 0.2], [1 2 0], f, g, 0);
  [dv1, dw1] = pfam_accelerations(R, zeros(6), [9 1 4], [0.1 0 0.2], [1 2 0], f, g, 1);
  same([dv1; dw1], [dv0; dw0], 'no apparent mass: PFAM_OMIT_MUNK changes nothing');
end

% ---- every error identifier, with the member at fault ---------------------------

function error_identifiers()
  c = pfam_canopy_make(3, 1, 0.15, 2.5, 0.611);
  t = pfam_arched_terms(c);
  A = pfam_matrix(t, 1, [0 0 0]);
  R = pfam_rigid_matrix(9, [0 0 0], eye(3));
  z = [0 0 0];
  einval = 'NULL pointer or unknown enum value';
  enonfinite = 'NaN or infinite input';
  edom = 'finite input outside the model''s domain';
  enotspd = 'matrix is not symmetric positive definite';

  % EINVAL: an unknown hstar (name or number), an unknown flag bit
  raises(@() pfam_arched_terms(setfield(c, 'hstar', 'exact')), 'pfam:EINVAL', ...
         {'pfam_arched_terms', 'PFAM_EINVAL: hstar: hstar = 2 is not PFAM_HSTAR_QUARTER_THETA (0) or PFAM_HSTAR_ARC (1)', einval}, ...
         'hstar ''exact''');
  raises(@() pfam_flat_terms(setfield(c, 'hstar', 2)), 'pfam:EINVAL', {'hstar: hstar = 2 is not'}, ...
         'hstar 2');
  raises(@() pfam_enclosed_air_matrix(setfield(c, 'hstar', -1), 1, z), 'pfam:EINVAL', ...
         {'hstar: hstar = -1 is not'}, 'enclosed air, hstar -1');
  raises(@() pfam_nonlinear(A, z, z, 2), 'pfam:EINVAL', {einval}, 'nonlinear flags 2');
  raises(@() pfam_accelerations(R, A, z, z, z, z, z, 4), 'pfam:EINVAL', {einval}, ...
         'accelerations flags 4');

  % ENONFINITE, each with its member or function
  raises(@() pfam_arched_terms(setfield(c, 'chord', NaN)), 'pfam:ENONFINITE', ...
         {'chord: chord = nan', enonfinite}, 'NaN chord');
  raises(@() pfam_lissaman_brown_terms(setfield(c, 'k_B', Inf)), 'pfam:ENONFINITE', ...
         {'k_B: k_B = inf'}, 'infinite k_B');
  raises(@() pfam_corrected_terms(setfield(c, 'arc_radius', NaN)), 'pfam:ENONFINITE', ...
         {'pfam_corrected_terms', 'arc_radius: arc_radius = nan', enonfinite}, 'corrected, NaN R');
  % a NaN comes before the box: Theta = 1.3 is outside it, the NaN k_A is named
  raises(@() pfam_corrected_terms(setfield(setfield(c, 'arc_half_angle', 1.3), 'k_A', NaN)), ...
         'pfam:ENONFINITE', {'k_A: k_A = nan'}, 'corrected, NaN k_A and Theta outside the box');
  raises(@() pfam_matrix(t, NaN, z), 'pfam:ENONFINITE', {'pfam_matrix', enonfinite}, 'NaN rho');
  raises(@() pfam_matrix(setfield(t, 'a_pc', Inf), 1, z), 'pfam:ENONFINITE', {}, 'infinite a_pc');
  % the element in C's words, from 0 (docs/octave.md): d(2) is d[1]
  raises(@() pfam_translate(A, [0 NaN 0]), 'pfam:ENONFINITE', ...
         {'pfam_translate: PFAM_ENONFINITE: d: d[1] = nan (NaN or infinite input)'}, ...
         'translate NaN d');
  B = A;
  B(3, 4) = Inf;
  raises(@() pfam_centres(B), 'pfam:ENONFINITE', {}, 'centres Inf entry');
  raises(@() pfam_momentum(A, [NaN 0 0], z), 'pfam:ENONFINITE', {}, 'momentum NaN v');
  raises(@() pfam_nonlinear(A, z, [0 0 Inf]), 'pfam:ENONFINITE', {}, 'nonlinear Inf w');
  raises(@() pfam_accelerations(R, A, z, z, [NaN 0 0], z, z), 'pfam:ENONFINITE', {}, ...
         'accelerations NaN wind');
  raises(@() pfam_rigid_matrix(NaN, z, eye(3)), 'pfam:ENONFINITE', {}, 'rigid NaN mass');
  raises(@() pfam_ellipsoid_matrix([1 Inf 1], 1), 'pfam:ENONFINITE', {}, 'ellipsoid Inf axis');
  raises(@() pfam_enclosed_air_matrix(c, NaN, z), 'pfam:ENONFINITE', ...
         {'pfam_enclosed_air_matrix', enonfinite}, 'enclosed air NaN rho');
  raises(@() pfam_canopy_from_span_angle(3, NaN, 0.15, 0.611), 'pfam:ENONFINITE', ...
         {'chord: chord = nan'}, 'from_span_angle NaN chord');
  raises(@() pfam_canopy_from_span_radius(Inf, 1, 0.15, 2.5), 'pfam:ENONFINITE', {}, ...
         'from_span_radius Inf span');

  % EDOM, with the member pfam_canopy_check names
  raises(@() pfam_arched_terms(setfield(c, 'span', 9)), 'pfam:EDOM', ...
         {'pfam_arched_terms', 'span: b = 9 does not fit 2 R sin(Theta) + t = 3.018 within 5%', ...
          edom}, 'a span that does not fit the arc');
  raises(@() pfam_flat_terms(setfield(c, 'thickness', 2)), 'pfam:EDOM', ...
         {'thickness: thickness = 2 is more than the chord, 1'}, ...
         'thickness > chord');
  raises(@() pfam_arched_terms(setfield(c, 'arc_half_angle', 2)), 'pfam:EDOM', ...
         {'arc_half_angle: arc_half_angle = 2 is not in [0, pi/2]'}, 'Theta > pi/2');
  raises(@() pfam_arched_terms(setfield(c, 'k_A', 0)), 'pfam:EDOM', {'k_A: k_A = 0 is not > 0'}, ...
         'k_A = 0');
  % the corrected model: its canopy's own domain as above, then the fitted
  % box (terms.h), with the member pfam_corrected_check names and the box
  box = ['is outside the corrected model''s fitted box, b/c in [2, 6], t/c in [0.08, 0.25] ' ...
         'and Theta in [0, 60 deg] (' edom ')'];
  raises(@() pfam_corrected_terms(setfield(c, 'span', 9)), 'pfam:EDOM', ...
         {'pfam_corrected_terms', ['PFAM_EDOM: span: b = 9 does not fit 2 R sin(Theta) + t = ' ...
          '3.018 within 5% (' edom ')']}, 'corrected, a span off its arc');
  outside = {
    {pfam_canopy_from_span_angle(7.2, 1, 0.15, 0.611), 'span', 'b/c = 7.2'}
    {pfam_canopy_from_span_angle(3, 2, 0.2, 0.611), 'span', 'b/c = 1.5'}
    {pfam_canopy_from_span_angle(3, 1, 0.3, 0.611), 'thickness', 't/c = 0.3'}
    {pfam_canopy_from_span_angle(3, 1, 0.05, 0.611), 'thickness', 't/c = 0.05'}
    {pfam_canopy_from_span_angle(3, 1, 0.15, 70 * pi / 180), 'arc_half_angle', ...
     'Theta = 1.2217304763960306 rad (70 deg)'}
    {pfam_canopy_from_span_angle(8, 1, 0.01, 0.611), 'span', 'b/c = 8'}
  };
  for k = 1:numel(outside)
    [co, field, has] = outside{k}{:};
    raises(@() pfam_corrected_terms(co), 'pfam:EDOM', ...
           {'pfam_corrected_terms', sprintf('PFAM_EDOM: %s: %s %s', field, has, box)}, ...
           sprintf('corrected, outside the box: %s', has));
    ok(isstruct(pfam_arched_terms(co)), sprintf('arched terms take %s', has));
  end
  % a bound is met within a relative 1e-9 (terms.h)
  ok(isstruct(pfam_corrected_terms(pfam_canopy_from_span_angle(6 * (1 + 5e-10), 1, 0.15, ...
     0.6))), 'corrected, b/c just above 6 within 1e-9');
  raises(@() pfam_corrected_terms(pfam_canopy_from_span_angle(6 * (1 + 2e-9), 1, 0.15, 0.6)), ...
         'pfam:EDOM', {'span: b/c = 6.000000011999999 is outside'}, 'corrected, b/c 2e-9 above 6');
  ok(isstruct(pfam_corrected_terms(pfam_canopy_make(3, 1, 0.15, 0, 0))), ...
     'corrected, a flat wing with R = 0');
  raises(@() pfam_enclosed_air_matrix(setfield(c, 'chord', -1), 1, z), 'pfam:EDOM', ...
         {'chord: chord = -1 is not > 0'}, 'enclosed air, negative chord');
  raises(@() pfam_enclosed_air_matrix(c, -1, z), 'pfam:EDOM', {edom}, 'enclosed air, rho < 0');
  raises(@() pfam_matrix(t, 0, z), 'pfam:EDOM', {edom}, 'rho = 0');
  raises(@() pfam_matrix(setfield(t, 'm', [1 0 1]), 1, z), 'pfam:EDOM', {}, 'm22 = 0');
  raises(@() pfam_centres(zeros(6)), 'pfam:EDOM', {}, 'centres A11 = 0');
  raises(@() pfam_rigid_matrix(-1, z, eye(3)), 'pfam:EDOM', {}, 'negative mass');
  raises(@() pfam_ellipsoid_matrix([1 0 1], 1), 'pfam:EDOM', {}, 'ellipsoid zero axis');
  raises(@() pfam_translate(1e300 * ones(6), [1e300 0 0]), 'pfam:EDOM', {}, 'translate overflow');
  raises(@() pfam_canopy_from_span_angle(3, -1, 0.15, 0.611), 'pfam:EDOM', ...
         {'chord: chord = -1 is not > 0'}, ...
         'from_span_angle negative chord');
  raises(@() pfam_canopy_from_span_angle(3, 1, 0.15, 0), 'pfam:EDOM', {edom}, ...
         'from_span_angle Theta = 0');
  raises(@() pfam_canopy_from_span_radius(3, 1, 0.15, 1), 'pfam:EDOM', {edom}, ...
         'from_span_radius b - t > 2 R');

  % ENOTSPD
  raises(@() pfam_rigid_matrix(1, z, -eye(3)), 'pfam:ENOTSPD', {'pfam_rigid_matrix', enotspd}, ...
         'J_cg negative definite');
  raises(@() pfam_rigid_matrix(1, z, [1 0.5 0; 0 1 0; 0 0 1]), 'pfam:ENOTSPD', {}, ...
         'J_cg not symmetric');
  raises(@() pfam_accelerations(-R, zeros(6), z, z, z, z, z), 'pfam:ENOTSPD', {enotspd}, ...
         'A_real + A_app not positive definite');
  Ab = A;
  Ab(1, 2) = 1;
  raises(@() pfam_accelerations(R, Ab, z, z, z, z, z), 'pfam:ENOTSPD', {}, 'A_app not symmetric');
end

% ---- each kind of refusal in C's words ---------------------------------------------

% f() must raise id with exactly the line the C program printed for the same
% call (pfam_diag_format's, tests/support/refusals.h), which holds the words
% pinned in tests/core/test_canopy.c, test_corrected.c and test_matrix.c
function raises_line(f, id, line, words, what)
  try
    f();
    ok(false, sprintf('%s: no error, want %s', what, id));
  catch err
    ok(strcmp(err.identifier, id) && strcmp(err.message, line) && ...
       ~isempty(strfind(line, words)), ...
       sprintf('%s: got %s "%s", want %s "%s" with "%s"', what, err.identifier, err.message, ...
               id, line, words));
  end
end

function same_words_as_c(reference)
  r = read_reference(reference);
  c = pfam_canopy_make(3, 1, 0.15, 2.5, 0.611);
  raises_line(@() pfam_arched_terms(setfield(c, 'span', -1)), 'pfam:EDOM', r.msg_member, ...
              'PFAM_EDOM: span: span = -1 is not > 0', 'a canopy member');
  raises_line(@() pfam_arched_terms(setfield(c, 'span', 0.1)), 'pfam:EDOM', r.msg_span_rule, ...
              'span: b = 0.1 does not fit 2 R sin(Theta) + t = 3.018 within 5%', 'the span rule');
  raises_line(@() pfam_corrected_terms(setfield(setfield(c, 'span', 7.2), 'arc_half_angle', 0)), ...
              'pfam:EDOM', r.msg_box, ['span: b/c = 7.2 is outside the corrected model''s ' ...
              'fitted box, b/c in [2, 6], t/c in [0.08, 0.25] and Theta in [0, 60 deg]'], ...
              'the corrected model''s box');
  raises_line(@() pfam_matrix(pfam_arched_terms(c), 1.225, [0 NaN 0]), 'pfam:ENONFINITE', ...
              r.msg_nan, 'PFAM_ENONFINITE: o: o[1] = nan', 'a NaN argument');
  raises_line(@() pfam_canopy_from_span_radius(6.15, 1, 0.15, 2.5), 'pfam:EDOM', ...
              r.msg_constructor, 'span: b - t = 6 is more than 2 R = 5 (beyond the semicircle)', ...
              'a constructor');
  % pfam_canopy_make is checked, as in C: the same words as the check's
  raises(@() pfam_canopy_make(0.1, 1, 0.15, 2.5, 0.611), 'pfam:EDOM', ...
         {'pfam_canopy_make: PFAM_EDOM: span: b = 0.1 does not fit'}, 'pfam_canopy_make checks');
end

% ---- argument checks: pfam:usage -----------------------------------------------

function argument_checks()
  c = pfam_canopy_make(3, 1, 0.15, 2.5, 0.611);
  t = pfam_arched_terms(c);
  A = pfam_matrix(t, 1, [0 0 0]);
  z = [0 0 0];
  u = 'pfam:usage';

  % counts, for every function
  raises(@() pfam_canopy_make(3, 1, 0.15, 2.5), u, {'expected 5 inputs, got 4'}, 'make, 4 inputs');
  raises(@() pfam_canopy_from_span_angle(3, 1, 0.15), u, {'expected 4 inputs'}, 'from_span_angle');
  raises(@() pfam_canopy_from_span_radius(), u, {'expected 4 inputs, got 0'}, 'from_span_radius');
  raises(@() pfam_flat_terms(), u, {'expected 1 input, got 0'}, 'flat terms, none');
  raises(@() pfam_arched_terms(c, c), u, {'expected 1 input, got 2'}, 'arched terms, two');
  raises(@() pfam_lissaman_brown_terms(), u, {}, 'Lissaman-Brown, none');
  raises(@() pfam_corrected_terms(c, c), u, {'expected 1 input, got 2'}, 'corrected, two');
  raises(@() two_out(@() pfam_corrected_terms(c)), u, {}, 'corrected, 2 outputs');
  raises(@() pfam_corrected_terms(3), u, {'argument 1 (c)', '1x1 struct'}, ...
         'corrected, canopy a number');
  raises(@() pfam_matrix(t, 1), u, {'pfam_matrix', 'expected 3 inputs, got 2'}, 'matrix, 2');
  raises(@() pfam_translate(A), u, {}, 'translate, 1');
  raises(@() pfam_centres(), u, {}, 'centres, 0');
  raises(@() pfam_rigid_matrix(1, z), u, {}, 'rigid, 2');
  raises(@() pfam_momentum(A, z), u, {}, 'momentum, 2');
  raises(@() pfam_nonlinear(A, z), u, {'expected 3 to 4 inputs, got 2'}, 'nonlinear, 2');
  raises(@() pfam_nonlinear(A, z, z, 0, 0), u, {}, 'nonlinear, 5');
  raises(@() pfam_accelerations(A, A, z, z, z, z), u, {'expected 7 to 8 inputs, got 6'}, ...
         'accelerations, 6');
  raises(@() pfam_accelerations(A, A, z, z, z, z, z, 0, 0), u, {}, 'accelerations, 9');
  raises(@() pfam_ellipsoid_matrix([1 1 1]), u, {}, 'ellipsoid, 1');
  raises(@() pfam_enclosed_air_matrix(c, 1), u, {}, 'enclosed air, 2');
  % outputs
  raises(@() two_out(@() pfam_matrix(t, 1, z)), u, {'at most 1 output, asked for 2'}, ...
         'matrix, 2 outputs');
  raises(@() three_out(@() pfam_centres(A)), u, {'at most 2 outputs'}, 'centres, 3 outputs');
  raises(@() two_out(@() pfam_arched_terms(c)), u, {}, 'terms, 2 outputs');

  % classes and sizes
  raises(@() pfam_matrix(t, single(1), z), u, {'argument 2 (rho)', 'real double scalar', ...
         'single'}, 'single rho');
  raises(@() pfam_matrix(t, 1 + 2i, z), u, {'complex'}, 'complex rho');
  raises(@() pfam_matrix(t, [1 2], z), u, {'size 1x2'}, 'rho 1x2');
  raises(@() pfam_matrix(t, '1', z), u, {'char'}, 'rho a string');
  raises(@() pfam_matrix(t, true, z), u, {'logical'}, 'logical rho');
  raises(@() pfam_matrix(t, 1, [0 0]), u, {'argument 3 (o)', 'vector of 3 elements'}, 'o 1x2');
  raises(@() pfam_matrix(t, 1, zeros(1, 4)), u, {}, 'o 1x4');
  raises(@() pfam_matrix(t, 1, zeros(3, 3)), u, {'size 3x3'}, 'o 3x3');
  raises(@() pfam_matrix(t, 1, int32([0 0 0])), u, {'int32'}, 'o int32');
  raises(@() pfam_matrix(t, 1, {0 0 0}), u, {'cell'}, 'o a cell');
  raises(@() pfam_matrix(t, 1, zeros(1, 1, 3)), u, {}, 'o 1x1x3');
  raises(@() pfam_translate(A(1:5, :), z), u, {'argument 1 (A_o)', '6x6', 'size 5x6'}, ...
         'A 5x6');
  raises(@() pfam_translate(sparse(A), z), u, {'sparse'}, 'sparse A');
  raises(@() pfam_translate(complex(A), z), u, {'complex'}, 'complex A');
  raises(@() pfam_centres(single(A)), u, {'single'}, 'single A');
  raises(@() pfam_rigid_matrix(1, z, eye(4)), u, {'argument 3 (J_cg)', '3x3'}, 'J 4x4');
  raises(@() pfam_rigid_matrix(1, z, zeros(3, 3, 2)), u, {}, 'J 3x3x2');
  raises(@() pfam_accelerations(A, A, z, z, z, z, [0 0]), u, {'argument 7 (g_ext)'}, 'g_ext 1x2');
  raises(@() pfam_accelerations(A, A, z, z, z, z, z, -1), u, {'argument 8 (flags)'}, 'flags -1');
  raises(@() pfam_nonlinear(A, z, z, 0.5), u, {'whole number'}, 'flags 0.5');
  raises(@() pfam_nonlinear(A, z, z, NaN), u, {'whole number'}, 'flags NaN');
  raises(@() pfam_nonlinear(A, z, z, 2^32), u, {'whole number'}, 'flags 2^32');
  raises(@() pfam_nonlinear(A, z, z, uint32(1)), u, {'uint32'}, 'flags uint32');
  raises(@() pfam_canopy_make(3, 1, 0.15, 2.5, [0.6 0.7]), u, {'argument 5 (arc_half_angle)'}, ...
         'make, a vector angle');

  % structs: the class, the size, missing and unknown fields, their values
  raises(@() pfam_arched_terms(3), u, {'argument 1 (c)', '1x1 struct'}, 'canopy a number');
  raises(@() pfam_arched_terms([c c]), u, {'size 1x2'}, 'canopy struct array');
  raises(@() pfam_arched_terms(rmfield(c, 'k_B')), u, {'no field ''k_B'''}, 'no k_B');
  raises(@() pfam_arched_terms(setfield(c, 'K_A', 1)), u, {'unknown field ''K_A'''}, 'extra K_A');
  raises(@() pfam_arched_terms(setfield(c, 'span', [3 3])), u, {'field ''span''', ...
         'real double scalar'}, 'span 1x2');
  raises(@() pfam_arched_terms(setfield(c, 'span', '3')), u, {'field ''span''', 'char'}, ...
         'span a string');
  raises(@() pfam_arched_terms(setfield(c, 'span', single(3))), u, {'single'}, 'single span');
  raises(@() pfam_arched_terms(setfield(c, 'hstar', {1})), u, {'field ''hstar'''}, 'hstar a cell');
  raises(@() pfam_arched_terms(setfield(c, 'hstar', [0 1])), u, {'field ''hstar'''}, 'hstar 1x2');
  raises(@() pfam_matrix(rmfield(t, 'a_rc'), 1, z), u, {'argument 1 (t)', 'no field ''a_rc'''}, ...
         'terms without a_rc');
  raises(@() pfam_matrix(setfield(t, 'm', [1 2]), 1, z), u, {'field ''m''', '3 elements'}, ...
         'terms m 1x2');
  raises(@() pfam_matrix(setfield(t, 'x', 1), 1, z), u, {'unknown field ''x'''}, 'terms extra x');
  raises(@() pfam_matrix(c, 1, z), u, {'argument 1 (t)'}, 'a canopy for terms');
end

function two_out(f)
  [a, b] = f();
end

function three_out(f)
  [a, b, c] = f();
end
