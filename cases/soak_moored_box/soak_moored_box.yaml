name: soak_moored_box
description: >
  Soak case (issue #6): a 0.6 m x 0.3 m box of 500 kg/m3 (draft 0.15 m) at its draft, held by two
  springs, in regular waves H = 0.05 m, T = 1.2 s (kd = 1.30, L = 1.94 m) from a
  relaxation inlet, absorbed at the far end, for 100 wave periods at a coarse dx = 0.02 m
  (d/dx = 20, draft 7.5 dx). Must run to the end without a blow-up, with a fluid-area drift
  below 0.5 % and flat memory (docs/validation.md, "Soak"). Long: not part of the default
  tests (ctest --preset long). The settings below (wall particles dx/2 behind the surface,
  density relaxation, the wave flumes' numerical viscosity, wall rows below quality 0.6
  extrapolated) are those that hold a moving body's contact (docs/validation.md, "Moving
  bodies", Session 9). At dx = 0.04 (d/dx = 10, draft 3.75 dx) the same case stops at
  t = 82.3 s: a cavity opens under the box's bottom corner as it heaves near resonance.
time: {end: 120.0, cfl: 0.2, dt_max: 4.0e-3, output_interval: 0.5}
fluid:
  dx: 0.02
  viscosity: 3.0e-4
  wall_layout: behind
  density_relaxation: 0.01
  wall_row_quality: 0.6
  still_water_level: 0.4
  solver: {method: bicgstab, preconditioner: jacobi, tolerance: 1.0e-6, max_iterations: 1000}
  blocks:
    - box: {min: [0.0, 0.0], max: [7.0, 0.4]}
walls:
  - polyline: [[0.0, 0.8], [0.0, 0.0], [7.0, 0.0], [7.0, 0.8]]
bodies:
  - name: box
    shape: {box: {width: 0.6, height: 0.3}}
    density: 500
    position: [3.2, 0.4]
    model: rigid
moorings:
  - {name: upwave, type: spring, body: box, fairlead: [-0.3, -0.15], anchor: [2.1, 0.0], stiffness: 50.0, damping: 0.0, length: 1.05}
  - {name: downwave, type: spring, body: box, fairlead: [0.3, -0.15], anchor: [4.3, 0.0], stiffness: 50.0, damping: 0.0, length: 1.05}
waves:
  maker: {type: relaxation, from: 0.0, to: 2.0, height: 0.05, period: 1.2, depth: 0.4, theory: stokes2, ramp: 2.4}
  absorber: {type: relaxation, from: 5.0, to: 7.0}
gauges:
  - {name: g_box_upwave, x: 2.6}
coupling: {scheme: implicit, relaxation: added_mass}
output:
  fields: [velocity, pressure]
