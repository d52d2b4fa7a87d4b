name: roll_decay
description: >
  Roll decay (references.md sections 1 and 4; Ren et al. 2015 run a damped roll of the
  same box): the free 0.3 m x 0.2 m box of 500 kg/m3 at its equilibrium draft (0.10 m) in
  0.4 m of water, released at rest at 15 degrees, all three motions free. Analytic (small
  angles): metacentric height GM = KB + BM - KG = 0.05 + B^2/(12 d) - 0.10 = 0.025 m,
  restoring moment rho g A GM = 7.36 N m/m per radian, inertia m (B^2 + H^2)/12 =
  0.325 kg m^2/m, so the roll period without added inertia is 1.32 s; the added inertia of
  the surface-piercing box and its coupling with sway lengthen it (measured 1.65 s below;
  no independent reference for that here). 15 degrees is
  beyond the linear range: the waterline reaches 0.04 m up and down the sides.
  The box must return towards upright (angle 0) and drift neither up nor down.
  The fluid settings are those of a moving body that keeps its contact (docs/validation.md,
  "Moving bodies", Session 9): wall particles dx/2 behind the surface (fluid.wall_layout,
  which also raises the default wall_row_quality to 0.4), density relaxation, which that
  layout makes neutral beside the flat tank, and the wave flumes' numerical viscosity. With
  the defaults the run stops at t = 1.73 s; with these it decays 15 -> -11.1 -> 7.4 -> -5.3
  degrees in its 3 s, at a period of 1.65 s.
time: {end: 3.0, output_interval: 0.02}
fluid:
  dx: 0.01
  wall_layout: behind
  density_relaxation: 0.01
  viscosity: 3.0e-4
  blocks:
    - box: {min: [0.0, 0.0], max: [1.5, 0.4]}
walls:
  - polyline: [[0.0, 0.7], [0.0, 0.0], [1.5, 0.0], [1.5, 0.7]]
bodies:
  - name: box
    shape: {box: {width: 0.3, height: 0.2}}
    density: 500
    position: [0.75, 0.4]
    angle: 0.2617993877991494
    model: rigid
coupling: {scheme: implicit, relaxation: added_mass}
