name: negative_tau_max
links:
  - {a: 0, alpha: 0, d: 0, mass: 1, com: [0, 0, 0], inertia: [0.1, 0.1, 0.1]}
  - {a: 0, alpha: 0, d: 0, mass: 1, com: [0, 0, 0], inertia: [0.1, 0.1, 0.1], tau_max: -50}
  - {a: 0, alpha: 0, d: 0, mass: 1, com: [0, 0, 0], inertia: [0.1, 0.1, 0.1]}
  - {a: 0, alpha: 0, d: 0, mass: 1, com: [0, 0, 0], inertia: [0.1, 0.1, 0.1]}
  - {a: 0, alpha: 0, d: 0, mass: 1, com: [0, 0, 0], inertia: [0.1, 0.1, 0.1]}
  - {a: 0, alpha: 0, d: 0, mass: 1, com: [0, 0, 0], inertia: [0.1, 0.1, 0.1]}
