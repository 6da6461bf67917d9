# sample_time from a parameter that evaluates below zero: the message gives the value.
name: sample_time_param_negative
parameters: {Ts: 0.01}
blocks:
  - {name: c, type: constant, params: {value: 1.0}}
  - {name: h, type: zero_order_hold, sample_time: "-$Ts"}
  - {name: t, type: terminator}
connections: [c -> h, h -> t]
