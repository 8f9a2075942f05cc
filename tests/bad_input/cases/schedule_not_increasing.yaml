# Schedule times must increase.
dimension: 2
spacing: 0.01
time: {end: 0.003}
geometry:
  - {type: tank,  min: [0, 0], max: [0.12, 0.12]}
  - {type: fluid, min: [0, 0], max: [0.12, 0.06]}
bodies:
  - name: block
    center: [0.06, 0.09]
    size: [0.02, 0.02]
    density: 500
    motion: prescribed
    schedule:
      - {until: 0.002, velocity: [0, 0, -0.1]}
      - {until: 0.001, velocity: [0, 0, 0]}
