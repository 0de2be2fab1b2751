function [phi, theta, turn] = pfam_sim_turn_attitude(x)
% PFAM_SIM_TURN_ATTITUDE  Bank phi, pitch theta [rad] and turn rate
% d(psi)/dt = (q sin phi + r cos phi)/cos theta [rad/s] of a state of
% pfam_sim_turn (see pfam_sim_turn_deriv).

  q = x(4:7) / norm(x(4:7));
  qw = q(1); qx = q(2); qy = q(3); qz = q(4);
  phi = atan2(2 * (qy * qz + qw * qx), 1 - 2 * (qx^2 + qy^2));
  theta = -asin(max(-1, min(1, 2 * (qx * qz - qw * qy))));
  turn = (x(12) * sin(phi) + x(13) * cos(phi)) / cos(theta);
end
