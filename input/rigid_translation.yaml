# Rigid translation in vacuum (paper case 1): a cube of edge 0.11 m, 600 kg/m^3, pushed with
# 1.0 m/s^2 along +x for 2 s, then free. Shows: 2.0 m travelled at 2.0 m/s at t = 2 s,
# 8.0 m at t = 5 s, no motion in y and z. No fluid: the scene builds no fluid stages.
title: rigid translation in vacuum
dimension: 3
spacing: 0.01
time: {end: 5.0, dt_max: 1.0e-3, output_interval: 0.1}
gravity: [0, 0, 0]
domain: {min: [-0.2, -0.2, -0.2], max: [8.4, 0.2, 0.2]}
bodies:
  - name: cube
    shape: box
    center: [0, 0, 0]
    size: [0.11, 0.11, 0.11]
    density: 600
    motion: prescribed
    schedule:
      - {until: 2.0, acceleration: [1.0, 0, 0]}   # then free
output: {directory: out/rigid_translation, particles: false}
