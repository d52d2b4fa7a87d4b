name: submerged_heaving_circle
description: >
  The smallest reproduction of the moving-body defect (docs/validation.md, "Moving bodies",
  Session 8): a fully submerged circle, R = 0.08 m, centre 0.2 m deep in 0.4 m of water,
  prescribed heave y = 0.2 + 0.025 sin(2 pi t) m in a 4 m tank with relaxation absorbers at
  both ends. No corners, no water line at the body, a symmetric flow. Analytic: the
  horizontal load is zero by symmetry; averaged over a period the vertical load is the
  buoyancy rho g pi R^2 = 197.2 N/m (the mean second-order force is about rho (A omega)^2 R
  = 2 N/m, 1 %); its oscillating part is the added-mass force, m_a A omega^2 with
  m_a = rho pi R^2 = 20.1 kg/m in unbounded fluid (the floor and the surface, 1.5 R away,
  change it). The fluid settings are those of a moving body that keeps its contact
  (docs/validation.md, "Moving bodies", Session 9): wall particles dx/2 behind the surface,
  where they continue the fluid lattice (fluid.wall_layout), density relaxation, which that
  layout makes neutral in still water, and the wave flumes' numerical viscosity. With the
  defaults the fluid loses contact with the circle and the run stops at t = 1.86 s.
time: {end: 4.0, output_interval: 0.02}
fluid:
  dx: 0.02
  wall_layout: behind
  density_relaxation: 0.01
  viscosity: 3.0e-4
  blocks:
    - box: {min: [0.0, 0.0], max: [4.0, 0.4]}
walls:
  - polyline: [[0.0, 0.7], [0.0, 0.0], [4.0, 0.0], [4.0, 0.7]]
bodies:
  - name: circle
    shape: {circle: {radius: 0.08}}
    density: 1000
    position: [2.0, 0.2]
    model: prescribed
    motion:
      y: {amplitude: 0.025, period: 1.0}
waves:
  absorber:
    - {type: relaxation, from: 0.0, to: 1.2}
    - {type: relaxation, from: 2.8, to: 4.0}
