# mstraj through two via points whose second segment is shorter than a blend.
name: trajectory_overlapping_blends
blocks:
  - {name: traj, type: mstraj, params: {q0: 0, via: [[1], [1.5]], durations: [2, 0.3], t_acc: 0.5}}
  - {name: out, type: terminator}
connections:
  - traj.q -> out
