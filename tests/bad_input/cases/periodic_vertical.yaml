# The vertical direction cannot be periodic.
dimension: 2
spacing: 0.01
time: {end: 0.003}
domain: {min: [0, -0.1], max: [0.2, 0.3], periodic: [false, true]}
geometry:
  - {type: fluid, min: [0, 0], max: [0.2, 0.05]}
