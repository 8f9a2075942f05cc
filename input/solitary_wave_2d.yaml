# Solitary wave from a piston wave maker, 2D, in a short flume (the CI check of the wave
# maker): still depth 0.2 m, target height 0.06 m, gauges at 2.0 m and 3.0 m from the paddle.
# Shows: the crest at the 2.0 m gauge is within 5 % of H, the celerity between the gauges
# within 3 % of sqrt(g (h + H)), and the trailing oscillation below 10 % of H.
title: solitary wave, short 2D flume
dimension: 2
spacing: 0.01
time: {end: 4.0, dt_max: 1.0e-3, output_interval: 0.1, probe_interval: 0.005}
fluid: {density: 1000, viscosity: 1.0e-6}
gravity: [0, -9.81]
geometry:
  - {type: tank,  min: [-0.6, 0], max: [4.5, 0.4]}
  - {type: fluid, min: [0, 0], max: [4.5, 0.2]}
wave_makers:
  - name: piston
    law: solitary
    height: 0.06           # H, m
    depth: 0.2             # h, m
    paddle: {min: [-0.05, 0], max: [0, 0.4]}   # moves along +x
probes:
  - {name: gauge_2m, type: wave_gauge, x: 2.0, still_level: 0.2}
  - {name: gauge_3m, type: wave_gauge, x: 3.0, still_level: 0.2}
output: {directory: out/solitary_wave_2d, particles: false}
