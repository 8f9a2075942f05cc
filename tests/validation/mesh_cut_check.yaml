# --check of a 2D scene's mesh cuts (validation.mesh_cut_check): the bad-input corpus's 20 mm
# cube at scale 0.0006, a 12 mm square in the plane y = 0.006 m (its mid-plane), holds 1
# particle of l0 = 10 mm as a body, 1e-4 m^2 against the cut's 1.44e-4 m^2: --check prints both
# and warns. The same cube at scale 0.0003 as a solid, a 6 mm square between the lattice's
# columns and rows, holds no lattice point: the run and --check warn with its extent.
dimension: 2
spacing: 0.01
time: {end: 0.004}
geometry:
  - {type: tank,  min: [0, 0], max: [0.1, 0.1]}
  - {type: fluid, min: [0, 0], max: [0.1, 0.05]}
  - {type: solid, shape: mesh, file: ../bad_input/cases/mesh_box_mm.stl, scale: 0.0003, translate: [0.0655, 0.0655]}
bodies:
  - {name: cube, shape: mesh, file: ../bad_input/cases/mesh_box_mm.stl, scale: 0.0006, translate: [0.04, 0.06],
     density: 500}
