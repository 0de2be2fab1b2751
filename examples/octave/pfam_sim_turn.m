% PFAM_SIM_TURN  pfam-sim's turn, flown in Octave or MATLAB with ode45.
%
%   The vehicle, the aerodynamics and the scenario of src/programs/pfam_sim.c
%   (docs/dynamics.md, sections 4 and 5), with the MEX functions of
%   build/matlab:
%   - the paper's wing at 1 m chord, b = 3 m, t = 0.15 m, Theta = 0.611 rad
%     and R = (b - t)/(2 sin Theta) = 2.484 m (pfam_canopy_from_span_angle);
%     0.8 kg of fabric spread over the arc and an 8 kg payload, a 0.3 m
%     cube a quarter chord below the confluence point c (pfam_rigid_matrix),
%     plus the enclosed air (pfam_enclosed_air_matrix, 0.45 kg);
%   - the equations about O, the centre of the real mass (pfam_translate),
%     with the apparent mass about O (pfam_matrix) of three models: none,
%     Lissaman-Brown, Barrows arched;
%   - the Snowflake coefficients at the canopy, gravity on the solid mass,
%     PFAM_OMIT_MUNK (the moment coefficients hold the Munk moment);
%   - a glide from approximate trim (9 m/s at alpha = 0.45 rad), then an
%     asymmetric brake of 0.5 at t = 15 s, for 40 s.
%   pfam-sim integrates with fixed-step RK4 (5 ms); here ode45 (adaptive
%   Dormand-Prince, RelTol 1e-9), restarted at the brake step.
%
%   Usage, from the repository root after building with
%   -DPFAM_BUILD_MEX=ON:
%     addpath build/matlab; addpath examples/octave; pfam_sim_turn
%   It prints, per model, the roll acceleration at the brake step and the
%   turn rate at the end (pfam-sim prints -5.26717, -4.21552, -5.18859
%   deg/s^2 and 7.282, 7.275, 7.283 deg/s), and plots the roll acceleration about the
%   step, the roll rate, the bank and the turn rate: on the screen, or to
%   the file named by a variable out set before the script runs (its
%   extension picks the format, e.g. out = 'turn.svg'), or to
%   pfam_sim_turn.svg when there is no display. The derivative is
%   pfam_sim_turn_deriv.m, the attitude pfam_sim_turn_attitude.m.

names = {'no apparent mass', 'Lissaman-Brown (1993)', 'Barrows (2002) arched'};
rho = 1.225;
g0 = 9.80665;
brake = 0.5;
brake_time = 15;
duration = 40;

% ---- the vehicle (pfam_sim.c, build()) ------------------------------------
% The real mass is two bodies, each a 6x6 about the confluence point c,
% summed and moved to their centre of mass O: the solid (the fabric spread
% evenly over the arc, and the payload) and the enclosed air.
c = pfam_canopy_from_span_angle(3, 1, 0.15, 0.611);
th = c.arc_half_angle;
R = c.arc_radius;
m_f = 0.8;                           % the fabric [kg]
m_p = 8;                             % the payload [kg]
m_s = m_f + m_p;
z_can = -R * sin(th) / th;           % the arc's centroid, z down from c [m]
z_pay = 0.25 * c.chord;              % the payload, a quarter chord below c
z_s = (m_f * z_can + m_p * z_pay) / m_s;
df = z_can - z_s;
dp = z_pay - z_s;
y2 = R^2 * (0.5 - sin(2 * th) / (4 * th)); % the arc's second moments
z2 = R^2 * (0.5 + sin(2 * th) / (4 * th)) - (R * sin(th) / th)^2;
J = diag([m_f * (y2 + z2 + df^2) + m_p * (0.09 / 6 + dp^2), ...
          m_f * (c.chord^2 / 12 + z2 + df^2) + m_p * (0.09 / 6 + dp^2), ...
          m_f * (c.chord^2 / 12 + y2) + m_p * 0.09 / 6]); % the payload a 0.3 m cube
A_c = pfam_rigid_matrix(m_s, [0 0 z_s], J) + pfam_enclosed_air_matrix(c, rho, [0 0 0]);
z_cg = A_c(1, 5) / A_c(1, 1);        % O, the centre of the real mass, from c
A_real = pfam_translate(A_c, [0 0 z_cg]);
fprintf('pfam_sim_turn: %.4g kg of enclosed air; O is %.4g m above c\n', ...
        A_c(1, 1) - m_s, -z_cg);

veh.A_real = A_real;
veh.S = c.span * c.chord;
veh.b = c.span;
veh.c = c.chord;
veh.rho = rho;
veh.g0 = g0;
veh.m_solid = m_s;                   % gravity on the solid; the air's weight and buoyancy cancel
veh.r_solid = [0; 0; z_s - z_cg];
veh.r_aero = [0; 0; z_can - z_cg];
veh.wind_n = [0; 0; 0];
% Snowflake: CL0 CLa CD0 CDa2 CYb Clb Clp Clr Clda Cm0 Cma Cmq Cnb Cnp Cnr Cnda
veh.k = num2cell([0.091 0.90 0.25 0.12 -0.23 -0.036 -0.84 -0.082 -0.0035 0.35 -0.72 ...
                  -1.49 -0.0015 -0.082 -0.27 0.0115]);

% ---- three runs -----------------------------------------------------------
x0 = zeros(13, 1);
x0(3) = -1000;
x0(4) = 1;
x0(8) = 9 * cos(0.45);
x0(10) = 9 * sin(0.45);
opts = odeset('RelTol', 1e-9, 'AbsTol', 1e-9);
deg = 180 / pi;
run = cell(1, 3);
fprintf('pfam_sim_turn: brake %g at t = %g s, %g s, ode45 (RelTol 1e-9)\n', brake, ...
       brake_time, duration);
fprintf('  %-24s %14s %16s\n', 'model', 'p'' at step', 'turn rate @end');
fprintf('  %-24s %14s %16s\n', '', '[deg/s^2]', '[deg/s]');
tic;
for m = 1:3
  if m == 1
    A_app = zeros(6);
  else
    if m == 2
      t = pfam_lissaman_brown_terms(c);
    else
      t = pfam_arched_terms(c);
    end
    A_app = pfam_matrix(t, rho, [0 0 z_cg]);
  end
  f0 = @(tt, x) pfam_sim_turn_deriv(veh, A_app, 0, x);
  f1 = @(tt, x) pfam_sim_turn_deriv(veh, A_app, brake, x);
  [t0, X0] = ode45(f0, [0 brake_time], x0, opts);
  [t1, X1] = ode45(f1, [brake_time duration], X0(end, :).', opts);
  % the roll acceleration at the step: the trim state with the brake on
  [~, pdot_step] = pfam_sim_turn_deriv(veh, A_app, brake, X1(1, :).');
  [~, ~, turn_end] = pfam_sim_turn_attitude(X1(end, :).');
  r.t = [t0; t1];
  r.X = [X0; X1];
  r.da = [zeros(size(t0)); brake * ones(size(t1))];
  r.pdot_step = pdot_step * deg;
  r.turn_end = turn_end * deg;
  run{m} = r;
  fprintf('  %-24s %14.4g %16.4g\n', names{m}, r.pdot_step, r.turn_end);
end
fprintf('  (%.1f s of CPU for the three runs)\n', toc);

% ---- the plot -------------------------------------------------------------
% the roll acceleration, bank and turn rate along each run
for m = 1:3
  n = numel(run{m}.t);
  run{m}.pdot = zeros(n, 1);
  run{m}.phi = zeros(n, 1);
  run{m}.turn = zeros(n, 1);
  A_app = zeros(6);
  if m > 1
    if m == 2
      t = pfam_lissaman_brown_terms(c);
    else
      t = pfam_arched_terms(c);
    end
    A_app = pfam_matrix(t, rho, [0 0 z_cg]);
  end
  for i = 1:n
    x = run{m}.X(i, :).';
    [~, run{m}.pdot(i)] = pfam_sim_turn_deriv(veh, A_app, run{m}.da(i), x);
    [run{m}.phi(i), ~, run{m}.turn(i)] = pfam_sim_turn_attitude(x);
  end
end

if ~exist('out', 'var')
  out = '';
end
headless = isempty(getenv('DISPLAY')) || ~isempty(out);
if headless && isempty(out)
  out = 'pfam_sim_turn.svg';
end
plotted = false;
if exist('OCTAVE_VERSION', 'builtin') && isempty(available_graphics_toolkits())
  fprintf('  no graphics toolkit: no plot (Debian: apt-get install gnuplot-nox)\n');
else
  try
    if headless
      fig = figure('visible', 'off');
    else
      fig = figure();
    end
    colours = {[0.5 0.5 0.5], [0.12 0.47 0.71], [0.84 0.15 0.16]};
    set(fig, 'position', [100 100 800 900]);
    panels = {'pdot', 'dp/dt [deg/s^2]', [brake_time - 0.5, brake_time + 3];
              'p', 'p [deg/s]', [brake_time - 1, brake_time + 7];
              'phi', 'bank [deg]', [0 duration];
              'turn', 'turn rate [deg/s]', [0 duration]};
    for k = 1:4
      subplot(4, 1, k);
      hold on;
      for m = 1:3
        switch panels{k, 1}
          case 'p'
            y = run{m}.X(:, 11);
          otherwise
            y = run{m}.(panels{k, 1});
        end
        label = sprintf('%s: dp/dt %.3g at the step', names{m}, run{m}.pdot_step);
        plot(run{m}.t, y * deg, 'color', colours{m}, 'displayname', label);
      end
      xlim(panels{k, 3});
      ylabel(panels{k, 2});
      grid on;
      if k == 1
        title(sprintf('pfam-sim''s turn in Octave (ode45): brake %g at t = %g s', brake, ...
                      brake_time));
      elseif k == 2
        legend('location', 'northeast');
      end
    end
    xlabel('time [s]');
    if headless
      [~, ~, ext] = fileparts(out);
      print(fig, ['-d' ext(2:end)], out);
      fprintf('  wrote %s\n', out);
    end
    plotted = true;
  catch err
    fprintf('  no plot: %s\n', err.message);
  end
end
