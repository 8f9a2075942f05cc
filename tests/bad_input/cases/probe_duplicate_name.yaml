# Two probes with the same name.
dimension: 2
spacing: 0.01
time: {end: 0.003}
geometry:
  - {type: tank,  min: [0, 0], max: [0.12, 0.12]}
  - {type: fluid, min: [0, 0], max: [0.12, 0.06]}
probes:
  - {name: p, type: pressure, position: [0.06, 0.02]}
  - {name: p, type: wave_gauge, x: 0.06}
