name: light_box
description: >
  A light 0.3 m x 0.2 m box of 150 kg/m3 (body/fluid density 0.15, references.md section 8)
  released 2 cm below its equilibrium (draft 0.05 m instead of 0.03 m): it is thrown
  up, oscillates and must settle at its draft. Explicit staggered coupling is unstable here
  (added-mass instability); the implicit scheme must survive at the same time step.
  Numerics for a shallow-drafted light body (docs/validation.md, light box): a numerical
  viscosity of 1e-4 m2/s (cell Reynolds number |u| dx / nu of about 10 at the hull's
  corners) and wall rows of quality below 0.6 extrapolated (method.md 16b-16c); with water's
  viscosity and the default 0.2 the flow beside the hull's bottom corners, 3 dx under the
  water line, breaks up at t = 1.5 s. The closed tank has no absorber: the box keeps
  exchanging energy with the tank's sloshing and does not settle (known gap).
time: {end: 3.0, output_interval: 0.05}
fluid:
  dx: 0.01
  viscosity: 1.0e-4
  wall_row_quality: 0.6
  blocks:
    - box: {min: [0.0, 0.0], max: [1.5, 0.4]}
walls:
  - polyline: [[0.0, 0.8], [0.0, 0.0], [1.5, 0.0], [1.5, 0.8]]
bodies:
  - name: box
    shape: {box: {width: 0.3, height: 0.2}}
    density: 150
    position: [0.75, 0.45]
    model: rigid
coupling: {scheme: implicit, relaxation: added_mass}
