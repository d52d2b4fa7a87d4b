name: still_water_step
description: >
  Still water over a two-step floor (d/dx = 40). Analytic reference: P = rho g (d - y),
  u = 0 (docs/validation.md, references.md section 1).
time: {end: 3.0, cfl: 0.2, dt_max: 2.0e-3, output_interval: 0.1}
fluid:
  dx: 0.01
  viscosity: 1.0e-6
  solver: {method: bicgstab, preconditioner: jacobi, tolerance: 1.0e-6, max_iterations: 1000}
  blocks:
    - box: {min: [0.0, 0.0], max: [1.0, 0.4]}
walls:
  - polyline: [[0.0, 0.6], [0.0, 0.0], [0.4, 0.0], [0.4, 0.1], [0.7, 0.1], [0.7, 0.2], [1.0, 0.2], [1.0, 0.6]]
gauges:
  - {name: centre, x: 0.5}
probes:
  - {name: step_top, point: [0.55, 0.1]}
  - {name: right_wall, point: [1.0, 0.1]}
reference:
  - {name: hydrostatic_pressure, quantity: hydrostatic, tolerance: 0.01}
