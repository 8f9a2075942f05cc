# The paper's flume (input/flume_2d.yaml) rebuilt from meshes: the seawall and apron (one
# block) and the structure are closed surfaces, input/meshes/flume_seawall.obj and
# input/meshes/flume_structure.obj (written by scripts/make_flume_meshes.py: profiles in x-z
# extruded over y [-0.05, 0.05] m), cut by the plane y = 0 (cut_y's default, their mid-plane) and
# placed with translate; everything else is input/flume_2d.yaml's (its comment says what the
# flume is). Checked against the box flume: tests/validation/check_flume_mesh.py
# (validation.flume_mesh_is_the_box_flume) finds the same particles, id for id, at l0 = 0.005,
# 0.01 and 0.02 m on 1 and 2 ranks, and a byte-identical bodies.csv from a run with the
# structure wet, so the loads are the box flume's. The structure's mesh is 1 um short on its
# back and top faces, which reproduces the box body's half-open [min, max) (the script says why);
# a shape of one's own (a recurved crest) goes in as its own profile. --check warns that the
# structure's particles hold 14 % less area than its cut at l0 = 0.01 m: it is 3.5 l0 high and
# has 3 rows of particles, in the box flume as here.
title: solitary wave on a seawall (paper flume, 2D, seawall and structure from meshes)
dimension: 2
spacing: 0.01
time: {end: 10.0, dt_max: 1.0e-3, output_interval: 0.1, probe_interval: 0.001, bodies_interval: 0.001}
fluid: {density: 1000, viscosity: 1.0e-6}
gravity: [0, -9.81]
geometry:
  - {type: tank,  min: [-0.6, 0], max: [16.0, 0.8]}
  - {type: fluid, min: [0, 0], max: [14.0, 0.45]}
  - {type: solid, shape: mesh, file: meshes/flume_seawall.obj, translate: [14.0, 0]}   # seawall and apron (land)
wave_makers:
  - {name: piston, law: solitary, height: 0.030, depth: 0.45, paddle: {min: [-0.05, 0], max: [0, 0.8]}}
bodies:
  - {name: structure, shape: mesh, file: meshes/flume_structure.obj, translate: [14.5, 0.46],
     density: 2300, motion: fixed}   # x [14.5, 14.55), z [0.46, 0.495) m
probes:
  - {name: p_front, type: pressure, position: [14.5, 0.47], window: 0.05}
  - {name: gauge_2m, type: wave_gauge, x: 2.0, still_level: 0.45, width: 0.1}
  - {name: gauge_4m, type: wave_gauge, x: 4.0, still_level: 0.45, width: 0.1}
  - {name: gauge_8m, type: wave_gauge, x: 8.0, still_level: 0.45, width: 0.1}     # the celerity's second gauge
  - {name: gauge_wall, type: wave_gauge, x: 13.9, still_level: 0.45}
  - {name: gauge_apron, type: wave_gauge, x: 14.45, bed: 0.46, still_level: 0.46}   # inundation depth 5 cm in front of the structure
output: {directory: out/flume_2d_mesh}
# Hour-long runs: a checkpoint every 20 min of wall time (the last two kept); resume a stopped
# run with --restart latest.
checkpoint: {every_wall_seconds: 1200, keep: 2}
