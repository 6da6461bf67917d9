# A DC motor's speed loop with a PI controller and a supply limit of +-12 V (the motor of the Michigan
# "Control Tutorials for MATLAB and Simulink" speed example):
#   L di/dt = V - R i - Ke w        (armature circuit)
#   J dw/dt = Kt i - b w            (rotor, viscous friction b)
# as one state_space block, state [w, i], input V, output w. The controller is a pid_controller in parallel
# form, V = P (w_ref - w) + I int (w_ref - w), clamped to [-V_max, V_max] with clamping anti-windup. The
# setpoint steps from rest to w_ref = 0.1 rad/s at t = 0: V(0+) = P w_ref = 10 V, a peak of about 10.1 V in
# the first 20 ms while the integral builds up faster than the error falls, then down to its steady value
# w_ref (R b + Kt Ke) / Kt = 1.001 V, so the limit is never reached and the loop is linear (tests/examples/dc_motor_pi_test.cpp compares it with scipy.signal.lsim of the closed loop). A
# setpoint of 1 rad/s would ask for 100 V and ride the limit.
name: dc_motor_pi
solver: {method: dopri5, t_end: 3.0, log_dt: 0.01, rtol: 1.0e-10, atol: 1.0e-12}
parameters: {R: 1.0, L: 0.5, Kt: 0.01, Ke: 0.01, J: 0.01, b: 0.1, P: 100.0, I: 200.0, w_ref: 0.1, V_max: 12.0}
blocks:
  - {name: setpoint, type: constant, params: {value: $w_ref}}
  - name: pi
    type: pid_controller
    params: {p: $P, i: $I, u_min: "-$V_max", u_max: $V_max, anti_windup: clamping}
  - name: motor
    type: state_space
    params:
      A: [["-$b/$J", "$Kt/$J"], ["-$Ke/$L", "-$R/$L"]]
      B: [[0], ["1/$L"]]
      C: [[1, 0]]
  - {name: scope, type: scope, params: {file: dc_motor_pi.csv, labels: [w_ref, w, V]}}
connections:
  - setpoint -> pi.setpoint
  - motor -> pi.measurement
  - pi -> motor
  - setpoint -> scope.u1
  - motor -> scope.u2
  - pi -> scope.u3
