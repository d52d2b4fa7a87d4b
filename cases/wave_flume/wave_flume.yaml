name: wave_flume
description: >
  Piston wave flume (references.md section 6, issue #4): depth d = 0.4 m, regular waves
  H = 0.1 m, T = 1.2 s (L = 1.94 m, kd = 1.30, H/L = 0.052), Biesel stroke with Madsen's
  second-order correction, ramped over two periods; gauges two, two and a half and three
  wavelengths from the paddle, each with a partner a quarter wavelength on for the
  reflection analysis; a relaxation absorber of two wavelengths from x = 9.2 m, far enough
  that its reflection is back at the 3 L gauge only after 4 settled waves have passed it.
  Target at the gauges: H within 10 %, T within 1 %, reflection below 10 % (22 s needed).
  Numerical viscosity 3e-4 m2/s: with water's 1e-6 the flow at the paddle turns noisy
  from t = 7 s and the run stops at 10 s; with 1e-4 it runs to the end, but the noise
  modulates the wave heights by up to +100 %. The viscous decay 2 nu k^2 it adds is
  0.63 %/s of the amplitude, 2.2 % between the 1 L and the 3 L gauge.
  Analyse with analyse_gauges.py RUN_DIR; status in docs/validation.md (wave flume).
time: {end: 22.0, cfl: 0.2, dt_max: 2.0e-3, output_interval: 0.05}
fluid:
  dx: 0.02
  viscosity: 3.0e-4
  shifting_wall_offset: 0.25   # fluid held on the paddle (method.md eq. 6b)
  still_water_level: 0.4
  solver: {method: bicgstab, preconditioner: jacobi, tolerance: 1.0e-6, max_iterations: 1000}
  blocks:
    - box: {min: [-0.2, 0.0], max: [13.1, 0.4]}   # clipped behind the paddle at x = 0
walls:
  - polyline: [[-0.2, 0.8], [-0.2, 0.0], [13.1, 0.0], [13.1, 0.8]]
waves:
  maker: {type: piston, x: 0.0, height: 0.1, period: 1.2, depth: 0.4, theory: second_order, ramp: 2.4}
  absorber: {type: relaxation, from: 9.2, to: 13.1}
gauges:
  - {name: g2L, x: 3.87}
  - {name: g25L, x: 4.84}
  - {name: g3L, x: 5.81}
  - {name: g2Lq, x: 4.355}
  - {name: g1L, x: 1.94}
  - {name: g1Lq, x: 2.425}
reference:
  - {name: period_2L, quantity: period.g2L, value: 1.2, tolerance: 0.01, t_min: 6.6}
  - {name: period_3L, quantity: period.g3L, value: 1.2, tolerance: 0.01, t_min: 8.4}
output:
  fields: [velocity, pressure]
# Measured (dx = 0.02, 1 thread, 791 s; docs/validation.md "Wave flume"): runs to 22 s; at
# 2, 2.25, 2.5, 3 L: H -5.3, -4.2, -4.9, -5.0 %; T by the least-squares fit of analyse_gauges.py
# +0.31, +0.22, +0.08, -0.14 % (zero-up-crossing means -0.26, +0.64, +0.59, +1.96 %, the last
# over three waves); reflection K_R = 4.6 %.
