# A discrete pid at 0.05 s with its default derivative filter N = 100: T N = 5 >= 2, an unstable forward-Euler
# filter (it diverged silently to 1e110 before this was checked).
name: pid_discrete_unstable_filter
solver: {method: rk4, t_end: 5.0, dt: 0.01}
blocks:
  - {name: ref, type: constant, params: {value: 1.0}}
  - {name: plant, type: transfer_fcn, params: {num: [1.0], den: [1.0, 1.0]}}
  - {name: ctrl, type: pid, sample_time: 0.05, params: {kp: 2.0, ki: 1.0, kd: 0.1}}
connections:
  - ref -> ctrl.ref
  - plant -> ctrl.q
  - ctrl -> plant
