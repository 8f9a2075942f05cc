title: paper flume without the structure (incident inundation depth)
dimension: 2
spacing: 0.005
time:
  end: 9.9
  dt_max: 0.001
  output_interval: 0.25
  probe_interval: 0.001
  bodies_interval: 0.001
fluid:
  density: 1000
  viscosity: 1.0e-6
gravity: [0, -9.81]
mps:
  gradient_correction: true
  shifting: 2
  surface_pressure: extrapolated
  collision_distance: 0.9
geometry:
  - type: tank
    min: [-0.6, 0]
    max: [16.0, 0.8]
  - type: fluid
    min: [0, 0]
    max: [14.0, 0.45]
  - type: solid
    min: [14.0, 0]
    max: [16.0, 0.46]
wave_makers:
  - name: piston
    law: solitary
    height: 0.048
    depth: 0.45
    paddle:
      min: [-0.05, 0]
      max: [0, 0.8]
probes:
  - name: p_front
    type: pressure
    position: [14.5, 0.47]
    window: 0.05
  - name: gauge_2m
    type: wave_gauge
    x: 2.0
    still_level: 0.45
    width: 0.1
  - name: gauge_4m
    type: wave_gauge
    x: 4.0
    still_level: 0.45
    width: 0.1
  - name: gauge_8m
    type: wave_gauge
    x: 8.0
    still_level: 0.45
    width: 0.1
  - name: gauge_wall
    type: wave_gauge
    x: 13.9
    still_level: 0.45
  - name: gauge_apron
    type: wave_gauge
    x: 14.45
    bed: 0.46
    still_level: 0.46
output:
  directory: out/flume_2d
checkpoint:
  every_wall_seconds: 1200
  keep: 2
