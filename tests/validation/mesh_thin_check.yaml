# --check of a solid mesh thinner than the spacing (validation.mesh_thin_check): the bad-input
# corpus's 20 mm cube at scale 0.0003, a 6 mm cube between the lattice points of l0 = 10 mm,
# holds none: the run and --check warn, naming the file, its smallest extent and the spacing.
dimension: 3
spacing: 0.01
time: {end: 0.004}
geometry:
  - {type: tank,  min: [0, 0, 0], max: [0.1, 0.06, 0.1]}
  - {type: fluid, min: [0, 0, 0], max: [0.1, 0.06, 0.05]}
  - {type: solid, shape: mesh, file: ../bad_input/cases/mesh_box_mm.stl, scale: 0.0003, translate: [0.0655, 0.0255, 0.0655]}
