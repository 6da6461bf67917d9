# A discrete PI controller on a first-order plant with dead time (issue 23), the first-order-plus-dead-time
# loop of process control:
#   G(s) = K e^(-theta s) / (T s + 1),  K = 1, T = 1 s, theta = 0.35 s,
# the plant a transfer_fcn and the dead time a transport_delay on its output (the measurement). The
# controller is pid_controller made discrete by its sample_time Ts = 0.1 s (forward-Euler integral:
# u[k] = Kc e[k] + s[k], s[k+1] = s[k] + Ts Ki e[k], u held over each period). It is tuned by Skogestad's
# SIMC rules with tau_c = theta_eff, where theta_eff = theta + Ts/2 = 0.4 s counts half a sample period for
# the hold:
#   Kc = T / (K (tau_c + theta_eff)) = 1.25,  tau_I = min(T, 4 (tau_c + theta_eff)) = 1 s,
#   Ki = Kc / tau_I = 1.25 /s.
# The setpoint steps from 0 to 1 at t = 1 s: the plant moves from t = 1, the measurement y from t = 1.35
# (exactly 0 before). The dead time is 3.5 sample periods, so each hit reads the plant half-way between two
# earlier hits; rk4's dt = 0.01 divides both theta and Ts, so the delay reads recorded points exactly and the
# loop is the sampled one of the modified z-transform, which tests/examples/dead_time_pi_test.cpp computes
# by hand. y overshoots by 4.7 % (1.0468 at t = 2.95) and stays within 2 % of 1 from t = 3.73 on.
name: dead_time_pi
solver: {method: rk4, t_end: 6.0, dt: 0.01}
parameters: {K: 1.0, T: 1.0, theta: 0.35, Kc: 1.25, Ki: 1.25, r: 1.0}
blocks:
  - {name: setpoint, type: step, params: {time: 1.0, final: $r}}
  - {name: pi, type: pid_controller, sample_time: 0.1, params: {p: $Kc, i: $Ki}}
  - {name: plant, type: transfer_fcn, params: {num: [$K], den: [$T, 1.0]}}
  - {name: dead_time, type: transport_delay, params: {delay: $theta}}
  - {name: scope, type: scope, params: {file: dead_time_pi.csv, labels: [r, u, y_plant, y]}}
connections:
  - setpoint -> pi.setpoint
  - dead_time -> pi.measurement
  - pi -> plant
  - plant -> dead_time
  - setpoint -> scope.u1
  - pi -> scope.u2
  - plant -> scope.u3
  - dead_time -> scope.u4
