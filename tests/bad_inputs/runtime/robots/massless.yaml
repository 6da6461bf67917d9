# A robot file that loads (zero mass and inertia are allowed per link) but whose mass matrix is singular.
name: massless
convention: standard
links:
  - {a: 0, alpha: 0, d: 0, mass: 0, com: [0, 0, 0], inertia: [0, 0, 0]}
  - {a: 0.5, alpha: 0, d: 0, mass: 0, com: [0, 0, 0], inertia: [0, 0, 0]}
