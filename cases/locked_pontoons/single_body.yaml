name: single_body
description: >
  The single rigid body that the two locked pontoons of
  cases/locked_pontoons/locked_pontoons.yaml form: their two 0.15 m x 0.2 m hulls, 0.10 m
  of water between them, joined by a deck 0.04 m thick whose underside is 0.06 m above the
  water line (dry throughout), with the pair's mass 30 kg/m and inertia 0.625 kg m^2/m
  about the centre of mass, released at rest at (0.75, 0.415) heeled 0.1 rad in the same
  tank with the same fluid settings, all motions free, for 4 s. The reference of the
  locked pair (tests/regression/test_moorings_joints.cpp).
time: {end: 4.0, output_interval: 0.02}
fluid:
  dx: 0.02
  viscosity: 3.0e-4
  wall_layout: behind
  density_relaxation: 0.01
  blocks:
    - box: {min: [0.0, 0.0], max: [1.5, 0.4]}
walls:
  - polyline: [[0.0, 0.7], [0.0, 0.0], [1.5, 0.0], [1.5, 0.7]]
bodies:
  - name: hull
    # Body frame: origin at the centre of mass (the pair's), counter-clockwise.
    shape: {polygon: [[-0.2, -0.1], [-0.05, -0.1], [-0.05, 0.06], [0.05, 0.06], [0.05, -0.1],
                      [0.2, -0.1], [0.2, 0.1], [-0.2, 0.1]]}
    mass: 30.0
    inertia: 0.625
    position: [0.75, 0.415]
    angle: 0.1
    model: rigid
coupling: {scheme: implicit, relaxation: added_mass}
