name: bad
blocks:
  - {name: g, type: gian, params: {k: 2}}
