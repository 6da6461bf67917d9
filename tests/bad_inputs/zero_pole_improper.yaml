# Two zeros, one pole.
name: zp_improper
blocks:
  - {name: src, type: step}
  - {name: g, type: zero_pole, params: {zeros: [-1, -2], poles: [-3]}}
  - {name: out, type: terminator}
connections:
  - src -> g
  - g -> out
