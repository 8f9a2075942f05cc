# The default scene (./scripts/run.sh with no argument): a 3D dam break that hits a floating
# box. A water column 0.2 m long, 0.3 m high and as wide as the tank (0.2 m) collapses onto a
# 3 cm layer of still water on which a 8 cm box of density 400 kg/m^3 floats; the surge picks
# the box up and throws it against the far wall. 47,940 particles, l0 = 1 cm; a few
# minutes on 2 ranks. Open out/default/particles.xmf in ParaView; bodies.csv has the box's
# trajectory and the load the water puts on it.
title: dam break with a floating box (3D)
dimension: 3
spacing: 0.01
time:
  end: 1.0
  dt_max: 1.0e-3
  output_interval: 0.02
fluid: {density: 1000, viscosity: 1.0e-6}
gravity: [0, 0, -9.81]
geometry:
  - {type: tank,  min: [0, 0, 0], max: [0.8, 0.2, 0.4]}
  - {type: fluid, min: [0, 0, 0], max: [0.2, 0.2, 0.3]}
  - {type: fluid, min: [0.2, 0, 0], max: [0.8, 0.2, 0.03]}
bodies:
  - {name: box, shape: box, center: [0.5, 0.1, 0.04], size: [0.08, 0.08, 0.04], density: 400, motion: free}
probes:
  - {name: p_far_wall, type: pressure, position: [0.795, 0.1, 0.02], window: 0.01}
  - {name: gauge_mid, type: wave_gauge, x: 0.4, y: 0.1}
output: {directory: out/default}
