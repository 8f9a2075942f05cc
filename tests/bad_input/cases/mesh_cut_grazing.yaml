# A 2D scene cuts a solid mesh (the 20 mm cube, y [0, 0.02] m) along its face y = 0: no area.
dimension: 2
spacing: 0.01
time: {end: 0.003}
geometry:
  - {type: tank,  min: [0, 0], max: [0.1, 0.1]}
  - {type: fluid, min: [0, 0], max: [0.1, 0.05]}
  - {type: solid, shape: mesh, file: mesh_box_mm.stl, scale: 0.001, cut_y: 0}
