# A table wave maker whose file does not exist.
dimension: 2
spacing: 0.01
time: {end: 0.003}
geometry:
  - {type: tank,  min: [0, 0], max: [0.5, 0.2]}
  - {type: fluid, min: [0, 0], max: [0.5, 0.1]}
wave_makers:
  - name: paddle
    paddle: {min: [0.02, 0], max: [0.05, 0.2]}
    law: table
    file: no_such_paddle_table.csv
