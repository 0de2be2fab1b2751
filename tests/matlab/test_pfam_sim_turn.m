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
%   digits, 7.282); the roll acceleration at the brake step to 1e-3
%   relative: both take it from the state at the step with the brake on
%   (pfam-sim splits its RK4 step there, ode45 restarts there), and they
%   agreed to the 4 digits the example printed (-5.267, -4.216, -5.189
%   against -5.26717, -4.21552, -5.18859: within 2.4e-4 after rounding).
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
              abs(run{m}.pdot_step / sim(1) - 1) <= 1e-3, ...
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
