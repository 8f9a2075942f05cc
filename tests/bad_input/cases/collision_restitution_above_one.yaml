# A coefficient of restitution above 1 makes every collision add energy (missing validation:
# only a negative value is rejected today).
dimension: 2
spacing: 0.01
time: {end: 0.003}
mps: {collision_restitution: 1.5}
geometry:
  - {type: tank,  min: [0, 0], max: [0.12, 0.12]}
  - {type: fluid, min: [0, 0], max: [0.12, 0.06]}
