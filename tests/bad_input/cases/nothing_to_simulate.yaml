# No geometry and no bodies.
dimension: 2
spacing: 0.01
time: {end: 0.003}
