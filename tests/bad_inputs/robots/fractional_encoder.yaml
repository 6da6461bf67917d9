name: fractional_encoder
links:
  - {a: 0, alpha: 0, d: 0, mass: 1, com: [0, 0, 0], inertia: [0.1, 0.1, 0.1], G: 50, encoder_counts: 4000.5}
  - {a: 0, alpha: 0, d: 0, mass: 1, com: [0, 0, 0], inertia: [0.1, 0.1, 0.1]}
  - {a: 0, alpha: 0, d: 0, mass: 1, com: [0, 0, 0], inertia: [0.1, 0.1, 0.1]}
  - {a: 0, alpha: 0, d: 0, mass: 1, com: [0, 0, 0], inertia: [0.1, 0.1, 0.1]}
  - {a: 0, alpha: 0, d: 0, mass: 1, com: [0, 0, 0], inertia: [0.1, 0.1, 0.1]}
  - {a: 0, alpha: 0, d: 0, mass: 1, com: [0, 0, 0], inertia: [0.1, 0.1, 0.1]}
