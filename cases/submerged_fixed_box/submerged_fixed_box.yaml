name: submerged_fixed_box
description: >
  A fixed 0.2 m x 0.1 m box held at mid-depth in still water (references.md section 1):
  the pressure load is the displaced weight, rho g A = 196.2 N/m upward, with no moment.
time: {end: 0.5, output_interval: 0.1}
fluid:
  dx: 0.01
  solver: {tolerance: 1.0e-6}
  blocks:
    - box: {min: [0.0, 0.0], max: [1.0, 0.4]}
walls:
  - polyline: [[0.0, 0.6], [0.0, 0.0], [1.0, 0.0], [1.0, 0.6]]
bodies:
  - {name: box, shape: {box: {width: 0.2, height: 0.1}}, density: 500, position: [0.5, 0.2], model: fixed}
coupling: {scheme: explicit}
