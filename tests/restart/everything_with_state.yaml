name: everything_with_state
description: >
  Checkpoint/restart test scene (tests/regression/test_restart.cpp, kill_restart.py): one of
  everything that carries state from step to step, coarse and short. Two free pontoons
  joined by a hinge with a rotational spring and damper, one held by a lumped-mass chain
  (its nodes), the other by a tension-only spring; a prescribed cylinder with a Bullet
  stand-in; a piston paddle (its particles are re-indexed by every reorder) and a relaxation
  absorber; a gauge, a world probe and a body probe. Not a validation case.
time: {end: 0.4, output_interval: 0.02, dt_max: 2.0e-3}
fluid:
  dx: 0.04
  still_water_level: 0.4
  blocks:
    - box: {min: [-0.2, 0.0], max: [3.0, 0.4]}
walls:
  - polyline: [[-0.2, 0.8], [-0.2, 0.0], [3.0, 0.0], [3.0, 0.8]]
bodies:
  - {name: a, shape: {box: {width: 0.32, height: 0.16}}, density: 500, position: [1.1, 0.4]}
  - {name: b, shape: {box: {width: 0.32, height: 0.16}}, density: 500, position: [1.7, 0.4]}
  - name: post
    shape: {circle: {radius: 0.06}}
    density: 1000
    model: prescribed
    position: [2.4, 0.2]
    motion: {y: {amplitude: 0.02, period: 0.8}}
joints:
  - {type: hinge, bodies: [a, b], point: [1.4, 0.42], stiffness: 2.0, damping: 0.5}
moorings:
  - {name: chain, type: lumped, body: a, fairlead: [-0.16, -0.08], anchor: [0.6, 0.0], length: 0.8,
     EA: 2.9e3, mass_per_length: 0.06, diameter: 0.004, cdn: 1.6, cdt: 0.05, segments: 8}
  - {name: spring, type: spring, body: b, fairlead: [0.16, -0.08], anchor: [2.1, 0.0], stiffness: 20.0,
     length: 0.4, tension_only: true}
waves:
  maker: {type: piston, x: 0.0, height: 0.04, period: 1.0, depth: 0.4, theory: linear, ramp: 1.0}
  absorber: {type: relaxation, from: 2.2, to: 3.0}
gauges:
  - {name: g1, x: 0.8}
probes:
  - {name: p1, point: [2.8, 0.1]}
  - {name: pa, body: a, point: [0.0, -0.09]}
output:
  checkpoint_interval: 0.1
