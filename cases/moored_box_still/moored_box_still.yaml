name: moored_box_still
description: >
  Mooring lines against the elastic catenary (issue #4; references.md section 5; method.md
  eqs. 24-30). The moored box of references.md section 5 (0.4 m x 0.2 m, DualSPHysics'
  MoorDyn example) held fixed at its draft (0.10 m, centre on the still-water level) in
  0.45 m of still water, with the example's line (unstretched length 0.45 m,
  EA = 2.9e3 N/m, 0.0607 kg/m/m, diameter 3.656 mm, Cdn = 1.6, Cdt = 0.05) on each side:
  a quasi-static `catenary` on the left and a dynamic `lumped` line of 20 segments on the
  right, each from a fairlead at (-/+0.2, -0.1) in the body frame to an anchor on the
  floor 0.2 m further out. Span X = 0.2 m, height Z = 0.35 m, chord 0.403 m < L: the line
  is slack, about 0.045 m of it rests on the seabed. Analytic (Irvine 1981, Jonkman 2007,
  frictionless seabed): submerged weight w = (0.0607 - 1000 pi 0.003656^2/4) 9.81 =
  0.4925 N/m/m; H = 0.02899 N/m, V = 0.19926 N/m, fairlead tension 0.20136 N/m, anchor
  tension H. The lumped line starts straight along the chord, falls onto the floor and
  settles, damped by its drag and 80 % of critical axial damping (2 x 0.8 l0 sqrt(EA m)
  = 0.4776 N s/m); 20 s is 15 pendulum periods 2 pi sqrt(L/g). Compared in
  tests/regression/test_moorings_joints.cpp: catenary within 2 % at every output time,
  lumped line's mean over the last second within 5 %.
time: {end: 20.0, cfl: 0.2, dt_max: 5.0e-3, output_interval: 0.1}
fluid:
  dx: 0.05
  still_water_level: 0.45
  blocks:
    - box: {min: [0.0, 0.0], max: [1.2, 0.45]}
walls:
  - polyline: [[0.0, 0.75], [0.0, 0.0], [1.2, 0.0], [1.2, 0.75]]
bodies:
  - name: box
    shape: {box: {width: 0.4, height: 0.2}}
    density: 500
    position: [0.6, 0.45]
    model: fixed
moorings:
  - {name: catenary, type: catenary, body: box, fairlead: [-0.2, -0.1], anchor: [0.2, 0.0],
     length: 0.45, EA: 2.9e3, mass_per_length: 0.0607, diameter: 3.656e-3, seabed: true}
  - {name: lumped, type: lumped, body: box, fairlead: [0.2, -0.1], anchor: [1.0, 0.0],
     length: 0.45, EA: 2.9e3, mass_per_length: 0.0607, diameter: 3.656e-3, seabed: true,
     cdn: 1.6, cdt: 0.05, can: 1.0, axial_damping: 0.4776, segments: 20}
