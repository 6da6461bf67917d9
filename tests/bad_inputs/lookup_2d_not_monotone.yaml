name: lookup_2d_order
blocks:
  - {name: a, type: constant, params: {value: 0.5}}
  - {name: b, type: constant, params: {value: 1.5}}
  - {name: map, type: lookup_2d, params: {rows: [0, 1], cols: [0, 2, 1], table: [[0, 1, 2], [3, 4, 5]]}}
  - {name: out, type: terminator}
connections:
  - a -> map.u1
  - b -> map.u2
  - map -> out
