name: memory_width
blocks:
  - {name: src, type: constant, params: {value: [1, 2, 3]}}
  - {name: m, type: memory, params: {x0: [0, 0]}}
  - {name: out, type: terminator}
connections:
  - src -> m
  - m -> out
