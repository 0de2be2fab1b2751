function [dx, pdot] = pfam_sim_turn_deriv(veh, A_app, da, x)
% PFAM_SIM_TURN_DERIV  The derivative of pfam_sim_turn's state (pfam_sim.c,
% loads() and deriv()).
%
%   [dx, pdot] = pfam_sim_turn_deriv(veh, A_app, da, x)
%
%   x = [position NED; quaternion body to NED (w x y z); v body; w body],
%   13x1 (SI units, rad); veh the vehicle struct of pfam_sim_turn; A_app
%   the apparent mass about O (6x6); da the asymmetric brake. pdot is the
%   roll acceleration dw(1) [rad/s^2].

  [CL0, CLa, CD0, CDa2, CYb, Clb, Clp, Clr, Clda, Cm0, Cma, Cmq, Cnb, Cnp, Cnr, Cnda] = veh.k{:};
  q = x(4:7) / norm(x(4:7));
  v = x(8:10);
  w = x(11:13);
  qw = q(1); qx = q(2); qy = q(3); qz = q(4);
  Rbn = [1 - 2 * (qy^2 + qz^2), 2 * (qx * qy - qw * qz), 2 * (qx * qz + qw * qy);
         2 * (qx * qy + qw * qz), 1 - 2 * (qx^2 + qz^2), 2 * (qy * qz - qw * qx);
         2 * (qx * qz - qw * qy), 2 * (qy * qz + qw * qx), 1 - 2 * (qx^2 + qy^2)];
  wind_b = Rbn.' * veh.wind_n;
  gb = Rbn(3, :).' * veh.g0;
  va = v + cross(w, veh.r_aero) - wind_b;
  V = norm(va);
  a = atan2(va(3), va(1));
  bta = asin(va(2) / V);
  qS = 0.5 * veh.rho * V^2 * veh.S;
  CL = CL0 + CLa * a;
  CD = CD0 + CDa2 * a^2;
  f = -qS * CD * va / V + qS * [CL * sin(a); CYb * bta; -CL * cos(a)];
  ph = w(1) * veh.b / (2 * V);
  qh = w(2) * veh.c / (2 * V);
  rh = w(3) * veh.b / (2 * V);
  g = qS * [veh.b * (Clb * bta + Clp * ph + Clr * rh + Clda * da);
            veh.c * (Cm0 + Cma * a + Cmq * qh);
            veh.b * (Cnb * bta + Cnp * ph + Cnr * rh + Cnda * da)];
  fg = veh.m_solid * gb;
  g = g + cross(veh.r_aero, f) + cross(veh.r_solid, fg);
  f = f + fg;
  [dv, dw] = pfam_accelerations(veh.A_real, A_app, v, w, wind_b, f, g, 1); % PFAM_OMIT_MUNK
  dq = 0.5 * [-q(2) * w(1) - q(3) * w(2) - q(4) * w(3);
              q(1) * w(1) + q(3) * w(3) - q(4) * w(2);
              q(1) * w(2) + q(4) * w(1) - q(2) * w(3);
              q(1) * w(3) + q(2) * w(2) - q(3) * w(1)];
  dx = [Rbn * v; dq; dv; dw];
  pdot = dw(1);
end
