# Unknown number-density kernel name.
dimension: 2
spacing: 0.01
time: {end: 0.003}
mps: {density_kernel: cubic}
geometry:
  - {type: fluid, min: [0, 0], max: [0.1, 0.05]}
