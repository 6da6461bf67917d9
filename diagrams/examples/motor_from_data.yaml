# A measured supply voltage (data/motor_voltage.csv: steps written as two rows at one time) played back into
# a motor's first-order speed response w/V = 2/(0.2 s + 1). Every row of the file is a solver breakpoint,
# so the steps are exact: between them w follows w = 2 V + (w0 - 2 V) e^(-(t - t0)/0.2).
name: motor_from_data
solver: {method: dopri5, t_end: 5.0, log_dt: 0.01, rtol: 1e-9, atol: 1e-12}
blocks:
  - {name: supply, type: from_file, params: {file: data/motor_voltage.csv, columns: [V]}}
  - {name: motor, type: transfer_fcn, params: {num: [2], den: [0.2, 1]}}
  - {name: scope, type: scope, params: {file: motor_from_data.csv, labels: [V, w], inputs: 2}}
connections: [supply -> motor, supply -> scope.u1, motor -> scope.u2]
