# Wrong type: an item of a 2D point is not a number. The message must name the bad item
# (today it says "expected a list of 3 numbers, got a list of 2": see the report).
dimension: 2
spacing: 0.01
time: {end: 0.003}
geometry:
  - {type: fluid, min: [0, zero], max: [0.1, 0.05]}
