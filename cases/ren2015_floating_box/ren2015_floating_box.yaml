name: ren2015_floating_box
description: >
  Floating box in regular waves (references.md section 4; Ren, He, Dong & Wen 2015,
  Applied Ocean Research 50:1-12, experiment): flume depth 0.4 m, piston at x = 0.2 m,
  H = 0.10 m, T = 1.2 s, Biesel stroke with Madsen's second-order correction; a free
  0.3 m x 0.2 m box of 500 kg/m3 (draft 0.10 m) initially at x = 1.85-2.15 m. The
  experiment's beach (from x = 5 m) is replaced by a relaxation absorber of two
  wavelengths from x = 4.7 m. Reference (cases/ren2015_floating_box/reference/, from
  ../shared/reference/ren2015_floating_box_motion.csv): heave half-range 0.045-0.051 m,
  roll half-range 10.3-12.0 degrees, surge drift in the wave direction. Targets (issue #4):
  heave within 15 %, roll within 25 % of the experiment. Analyse with analyse_motion.py.
time: {end: 9.0, cfl: 0.2, dt_max: 1.0e-3, output_interval: 0.05}
fluid:
  dx: 0.01
  viscosity: 3.0e-4
  wall_layout: behind
  density_relaxation: 0.01
  still_water_level: 0.4
  blocks:
    - box: {min: [0.0, 0.0], max: [8.6, 0.4]}   # clipped behind the paddle at x = 0.2
walls:
  - polyline: [[0.0, 0.9], [0.0, 0.0], [8.6, 0.0], [8.6, 0.9]]
bodies:
  - name: box
    shape: {box: {width: 0.3, height: 0.2}}
    density: 500
    position: [2.0, 0.4]
    model: rigid
waves:
  maker: {type: piston, x: 0.2, height: 0.1, period: 1.2, depth: 0.4, theory: second_order, ramp: 1.2}
  absorber: {type: relaxation, from: 4.7, to: 8.6}
gauges:
  - {name: g_up, x: 1.2}
  - {name: g_down, x: 3.5}
coupling: {scheme: implicit, relaxation: added_mass}
output:
  fields: [velocity, pressure]
# Measured (docs/validation.md, "Bodies in waves"): dx = 0.01, 1 thread, 3 675 s: heave
# half-range -2.6 %, roll -14.3 %, drift +0.144 m per period (experiment +0.118). At dx = 0.02
# the result depends on the step sequence (-15.1 % / +27.2 % with this output interval,
# -6.8 % / -17.6 % with 0.1 s); at 0.04 the run blows up at 8.65 s.
# Session 17 (docs/validation.md, "what damps the roll"): at dx = 0.01 the hull's friction
# from the numerical viscosity holds the roll down; --set fluid.body_viscosity=1e-6 gives
# +14.4 % over the two periods from 4.01 s (-3.7 % as shipped). At dx = 0.005 it does not
# restore the roll, which stays about 35 % low.
# Session 21: --set time.dt_max=0.98e-3 (every step 3.8 % shorter) gives roll +14.7 % over the
# four periods from 4.01 s (up to +20.6 % in one), heave +0.5 %: the roll at dx = 0.01 is not
# reproducible to better than about 15 % under such a change (docs/validation.md).
