# petsc: keys are option names without the leading '-'. With it, main.cpp sets
# "--ppe_ksp_rtol", which PETSc accepts and never uses (missing validation).
dimension: 2
spacing: 0.01
time: {end: 0.003}
geometry:
  - {type: tank,  min: [0, 0], max: [0.12, 0.12]}
  - {type: fluid, min: [0, 0], max: [0.12, 0.06]}
petsc:
  -ppe_ksp_rtol: 1e-10
