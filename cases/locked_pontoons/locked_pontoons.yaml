name: locked_pontoons
description: >
  Two pontoons joined by a locked hinge move like the single body they form (issue #4;
  references.md section 7: a multi-body breakwater with locked hinges must reproduce the
  single-body result). Two 0.15 m x 0.2 m pontoons of 500 kg/m3 (draft 0.10 m) with a
  0.10 m wide gap of water between them (5 particle spacings), joined by a `lock` at deck
  level; the pair is released at rest with its centre of mass 0.015 m above the
  still-water level and heeled 0.1 rad, in the 1.5 m x 0.4 m tank of the heave and roll
  decays, all motions free, for 4 s (about six heave and five roll periods). Its twin
  cases/locked_pontoons/single_body.yaml is one rigid body of the same outline - the two
  hulls joined by a deck above the water - with the pair's mass (30 kg/m) and inertia
  about the centre of mass (2 [15 (0.15^2 + 0.2^2)/12 + 15 x 0.125^2] = 0.625 kg m^2/m),
  released the same way. Hydrostatics: heave stiffness rho g 0.3 = 2943 N/m/m, GM = KB +
  BM - KG = 0.05 + 0.175 - 0.10 = 0.125 m; without added mass the heave period is 0.63 s
  and the roll period 0.82 s. Compared in tests/regression/test_moorings_joints.cpp: heave
  of the pair's centre of mass and its roll within 10 % of the single body's motion range.
  The fluid settings are those of the bodies in waves (wall particles behind the hull
  surface, density relaxation, the flumes' numerical viscosity): with the default surface
  layout both runs broke down beside the hulls' bottom corners after 0.8 s
  (docs/validation.md). Why a gap of water and not two touching boxes: touching hulls put
  the wall particles of both on the same face (coincident particles), and a slot narrower
  than a particle spacing stays dry, is open to the water below and leaves its opening
  unresolved (tried: a 0.01 m slot lost 3 % of the buoyancy and gave pressure spikes
  under the slot after 0.9 s).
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
# Pontoon centres c -/+ R(0.1) (0.125, 0), lock at c + R(0.1) (0, 0.08), c = (0.75, 0.415).
bodies:
  - name: port
    shape: {box: {width: 0.15, height: 0.2}}
    density: 500
    position: [0.6256244793402468, 0.4025208229191465]
    angle: 0.1
    model: rigid
  - name: starboard
    shape: {box: {width: 0.15, height: 0.2}}
    density: 500
    position: [0.8743755206597532, 0.4274791770808535]
    angle: 0.1
    model: rigid
joints:
  - {type: lock, bodies: [port, starboard], point: [0.7420133266682537, 0.49460033322224206]}
coupling: {scheme: implicit, relaxation: added_mass}
