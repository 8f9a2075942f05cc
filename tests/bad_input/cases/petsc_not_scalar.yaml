# A petsc: option must be a single value.
dimension: 2
spacing: 0.01
time: {end: 0.003}
geometry:
  - {type: fluid, min: [0, 0], max: [0.1, 0.05]}
petsc:
  ppe_ksp_rtol: [1e-8, 1e-10]
