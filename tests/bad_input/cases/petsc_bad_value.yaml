# A petsc: option whose value PETSc cannot parse. PETSc reads it only in KSPSetFromOptions;
# today that ends in "internal error" + MPI_ABORT (exit 70) instead of a scene error.
dimension: 2
spacing: 0.01
time: {end: 0.003}
geometry:
  - {type: tank,  min: [0, 0], max: [0.12, 0.12]}
  - {type: fluid, min: [0, 0], max: [0.12, 0.06]}
petsc:
  ppe_ksp_rtol: abc
