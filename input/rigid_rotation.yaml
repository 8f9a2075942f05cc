# Rigid rotation in vacuum (paper case 2): the same cube driven to omega_z = 2 pi rad/s over
# 2 s (angular acceleration pi rad/s^2), then free: one turn per second. Shows: the particle
# 0.05 m from the centre keeps its radius (the body does not deform) and turns 72 deg per 0.2 s.
title: rigid rotation in vacuum
dimension: 3
spacing: 0.01
time: {end: 5.0, dt_max: 1.0e-3, output_interval: 0.1}
gravity: [0, 0, 0]
domain: {min: [-0.2, -0.2, -0.2], max: [0.2, 0.2, 0.2]}
bodies:
  - name: cube
    shape: box
    center: [0, 0, 0]
    size: [0.11, 0.11, 0.11]
    density: 600
    motion: prescribed
    schedule:
      - {until: 2.0, angular_acceleration: [0, 0, 3.141592653589793]}
output: {directory: out/rigid_rotation}
