name: dam_break
description: >
  Dam break on the OpenFOAM damBreak tutorial geometry (references.md section 3): water
  column 0.1461 m x 0.292 m (a/dx = 40) in a 0.584 m tank with a 0.024 m x 0.048 m floor
  obstacle at x = 0.292 m. References: interFoam on the tutorial's no-slip walls (front for
  t <= 0.12 s, column height for t <= 0.4 s) and interFoam with free-slip walls, the same
  flow without the no-slip wall's hold on the receding contact line at the left wall
  (docs/validation.md, "The column at the left wall"); Martin & Moyce (1952) plotted beside
  them.
time: {end: 0.4, cfl: 0.2, dt_max: 5.0e-4, output_interval: 0.02}
fluid:
  dx: 0.0036525
  viscosity: 1.0e-6
  solver: {method: bicgstab, preconditioner: jacobi, tolerance: 1.0e-6, max_iterations: 2000}
  blocks:
    - box: {min: [0.0, 0.0], max: [0.1461, 0.292]}
walls:
  - polyline: [[0.0, 0.584], [0.0, 0.0], [0.292, 0.0], [0.292, 0.048], [0.316, 0.048],
               [0.316, 0.0], [0.584, 0.0], [0.584, 0.584]]
reference:
  - name: front_vs_interfoam
    quantity: front
    file: reference/openfoam_interfoam_dambreak_tutorial.csv
    time_column: time
    value_column: front_x
    t_max: 0.12
    tolerance: 0.05
  - name: column_vs_interfoam
    quantity: column_height
    file: reference/openfoam_interfoam_dambreak_tutorial.csv
    time_column: time
    value_column: column_height
    t_max: 0.4
    tolerance: 0.03
  - name: front_vs_interfoam_free_slip
    quantity: front
    file: reference/openfoam_interfoam_free_slip.csv
    time_column: time
    value_column: front_x
    t_max: 0.12
    tolerance: 0.05
  - name: column_vs_interfoam_free_slip
    quantity: column_height
    file: reference/openfoam_interfoam_free_slip.csv
    time_column: time
    value_column: column_height
    t_max: 0.4
    tolerance: 0.03
