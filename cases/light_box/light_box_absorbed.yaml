name: light_box_absorbed
description: >
  The light box of light_box.yaml (0.3 m x 0.2 m, 150 kg/m3, body/fluid density 0.15,
  released 2 cm below its 3 cm draft) at twice the resolution (dx = 5 mm, draft 6 dx) in a
  2.5 m tank with relaxation absorbers at both ends, so that the waves the box radiates
  leave instead of sloshing back (issue #3: the light box must settle at its draft with
  implicit coupling). With the moving-body settings of docs/validation.md ("Moving bodies",
  Session 9): wall particles dx/2 behind the surface and density relaxation. The release
  lowers the water by 2.4 mm (the fill is clipped around the box at its release draft), so
  the box rests at y = 0.4676 m. Runs to 8 s with a checkpoint every second; the long test
  LightBoxWithAbsorbers.SettlesAtItsDraftWithImplicitCoupling asserts heave within 0.2 dx
  of that height over the last 1.5 s, roll below 1 deg and every step at dt_max (measured
  figures and wall time: docs/validation.md, "Light box with absorbers").
time: {end: 8.0, output_interval: 0.05}
output: {checkpoint_interval: 1.0}
fluid:
  dx: 0.005
  viscosity: 1.0e-4
  wall_layout: behind
  density_relaxation: 0.01
  wall_row_quality: 0.6
  still_water_level: 0.4
  blocks:
    - box: {min: [0.0, 0.0], max: [2.5, 0.4]}
walls:
  - polyline: [[0.0, 0.8], [0.0, 0.0], [2.5, 0.0], [2.5, 0.8]]
bodies:
  - name: box
    shape: {box: {width: 0.3, height: 0.2}}
    density: 150
    position: [1.25, 0.45]
    model: rigid
waves:
  absorber:
    - {type: relaxation, from: 0.0, to: 0.6}
    - {type: relaxation, from: 1.9, to: 2.5}
coupling: {scheme: implicit, relaxation: added_mass}
