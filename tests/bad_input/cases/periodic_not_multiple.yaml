# A periodic length (0.205 m) that is not a whole number of spacings (0.01 m).
dimension: 2
spacing: 0.01
time: {end: 0.003}
domain: {min: [0, -0.1], max: [0.205, 0.3], periodic: [true, false]}
geometry:
  - {type: solid, min: [0, -0.03], max: [0.205, 0]}
  - {type: fluid, min: [0, 0], max: [0.205, 0.05]}
