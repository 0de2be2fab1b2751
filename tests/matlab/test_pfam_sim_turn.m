function nfail = test_pfam_sim_turn(pfam_sim, out)
% TEST_PFAM_SIM_TURN  examples/octave/pfam_sim_turn.m (ode45) against
% pfam-sim (RK4, 5 ms), run by ctest: the same vehicle flown by two
% integrators.
%
%   nfail = test_pfam_sim_turn(pfam_sim, out)
%
%   pfam_sim  the path of pfam-sim; out  the plot file the example writes
%   (checked when Octave has a graphics toolkit).
%
%   Tolerances: the turn rate at 40 s to 2e-3 deg/s (pfam-sim prints 4
%   digits, 7.282); the roll acceleration at the brake step to 1%: pfam-sim
%   applies the brake in the last stage of the RK4 step that ends at the
%   step (its brake is on for t >= 15 s, and that stage is at t = 15 s),
%   so its state there already rolls (r = 0.106 deg/s) and its figure is
%   0.2-0.5% stronger than the ode45 run's, which restarts at the step.
  warning('off', 'Octave:gnuplot-graphics'); % headless Octave plots with gnuplot: no notice
  evalin('base', sprintf('out = ''%s'';', out));
  evalin('base', 'pfam_sim_turn');
  run = evalin('base', 'run');
  plotted = evalin('base', 'plotted');
  [status, txt] = system(sprintf('"%s" --csv "" --svg ""', pfam_sim));
  nfail = 0;
  if status ~= 0
    printf('FAIL: %s exited with %d\n', pfam_sim, status);
    nfail = 1;
    return;
  end
  labels = {'no apparent mass', 'Lissaman-Brown \(1993\)', 'Barrows \(2002\) arched'};
  npass = 0;
  for m = 1:3
    tok = regexp(txt, [labels{m} '\s+(\S+)\s+(\S+)\s+(\S+)\s+(\S+)\s+(\S+)'], 'tokens', 'once');
    sim = str2double(tok);
    checks = {abs(run{m}.turn_end - sim(5)) <= 2e-3, ...
              sprintf('turn rate at the end: ode45 %.6g, pfam-sim %.6g deg/s', ...
                      run{m}.turn_end, sim(5));
              abs(run{m}.pdot_step / sim(1) - 1) <= 0.01, ...
              sprintf('roll acceleration at the step: ode45 %.6g, pfam-sim %.6g deg/s^2', ...
                      run{m}.pdot_step, sim(1))};
    for k = 1:2
      if checks{k, 1}
        npass = npass + 1;
      else
        nfail = nfail + 1;
        printf('FAIL: %s: %s\n', labels{m}, checks{k, 2});
      end
    end
  end
  if ~plotted
    printf('no graphics toolkit: the plot is not checked\n');
  elseif isempty(dir(out))
    printf('FAIL: no plot in %s\n', out);
    nfail = nfail + 1;
  else
    npass = npass + 1;
  end
  printf('pfam_sim_turn against pfam-sim: %d passed, %d failed\n', npass, nfail);
end
