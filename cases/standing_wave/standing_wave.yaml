name: standing_wave
description: >
  Linear standing wave in a 2 m x 1 m tank, eta0 = A cos(pi x), A = 0.02 m
  (references.md section 2). Linear theory: omega^2 = g k tanh(k d), T = 1.1339 s.
time: {end: 2.4, cfl: 0.2, dt_max: 2.0e-3, output_interval: 0.01}
fluid:
  dx: 0.025
  viscosity: 1.0e-6
  solver: {method: bicgstab, preconditioner: jacobi, tolerance: 1.0e-6, max_iterations: 1000}
  still_water_level: 1.0
  blocks:
    - box: {min: [0.0, 0.0], max: [2.0, 1.0]}
      surface: {amplitude: 0.02, wavenumber: 3.14159265358979, phase: 0.0}
walls:
  - polyline: [[0.0, 1.4], [0.0, 0.0], [2.0, 0.0], [2.0, 1.4]]
gauges:
  - {name: left, x: 0.05}
reference:
  - {name: period_vs_linear_theory, quantity: period.left, value: 1.1339, tolerance: 0.015}
