# A wave gauge narrower than the particle spacing sees only particle noise.
dimension: 2
spacing: 0.01
time: {end: 0.003}
geometry:
  - {type: fluid, min: [0, 0], max: [0.1, 0.05]}
probes:
  - {name: g, type: wave_gauge, x: 0.05, still_level: 0.05, width: 0.002}
