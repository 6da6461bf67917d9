# Seed of params_fuzzer: vector block parameters, one element, an expression and a diagram parameter.
ctrl.kp: [100, 200, 50]
ctrl.ki[1]: 30
ctrl.kd[2]: 9
ctrl.derivative: measured
kp: "2*$m"
m: 1.5
ref.final: [1, 0.5, 0.25]
