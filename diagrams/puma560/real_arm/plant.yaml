# The real PUMA 560 (first three joints, wrist locked at zero): the drives saturate at the robot file's torque
# limits and the controller reads the motor encoders, not the true angles. Outputs: the true angles (for the
# scopes), the encoder angles (for the controller) and the torque the drives applied.
# payload and friction_scale are what the controller does not know: the tuning scenarios set them.
name: puma560_real_plant
parameters: {joints: 3, payload: 0.0, friction_scale: 1.0}
blocks:
  - {name: tau,         type: inport,  params: {index: 1}}
  - {name: tau_dist,    type: inport,  params: {index: 2}}
  - {name: arm,         type: robot_dynamics, params: {model: puma560, joints: $joints, payload: $payload, friction_scale: $friction_scale}}
  - {name: q,           type: outport, params: {index: 1}}
  - {name: q_enc,       type: outport, params: {index: 2}}
  - {name: tau_applied, type: outport, params: {index: 3}}
  - {name: qd,          type: terminator}
connections:
  - tau -> arm.tau
  - tau_dist -> arm.tau_dist
  - arm.q -> q
  - arm.q_enc -> q_enc
  - arm.tau_applied -> tau_applied
  - arm.qd -> qd
