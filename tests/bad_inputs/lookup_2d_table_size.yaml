# Two row breakpoints and three column breakpoints, but the table is written 3 x 2 (transposed).
name: lookup_2d_size
blocks:
  - {name: a, type: constant, params: {value: 0.5}}
  - {name: b, type: constant, params: {value: 1.5}}
  - {name: map, type: lookup_2d, params: {rows: [0, 1], cols: [0, 1, 2], table: [[0, 3], [1, 4], [2, 5]]}}
  - {name: out, type: terminator}
connections:
  - a -> map.u1
  - b -> map.u2
  - map -> out
