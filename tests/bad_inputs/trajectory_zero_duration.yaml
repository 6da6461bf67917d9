# A jtraj whose motion takes no time: its acceleration would be infinite.
name: trajectory_zero_duration
blocks:
  - {name: traj, type: jtraj, params: {q0: [0, 0], qf: [1, 1], duration: 0}}
  - {name: out, type: terminator}
connections:
  - traj.q -> out
