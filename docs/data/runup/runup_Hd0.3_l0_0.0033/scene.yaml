# Run-up of a solitary wave on a 1:19.85 plane beach, 2D: Synolakis (1987), J. Fluid Mech. 185,
# 523-545, the NTHMP benchmark "single wave on a simple beach" (laboratory data:
# tests/validation/synolakis1987_runup.csv). The breaking case H/d = 0.3 on d = 0.2 m.
# The beach is a terrain (shape: terrain) from the bed profile beside this file: flat from
# behind the paddle to the toe at x = 3.0 m, 2.4 wave half-lengths (L/2 = arccosh(sqrt 20) /
# sqrt(3 H / 4 d^3) = 1.26 m) before it, then 1:19.85 up to z = 0.38 m. The still shoreline
# is at x = 6.97 m. The wave comes from Goring's piston law (stroke sqrt(16 H d / 3) = 0.25 m).
# The run-up probe reports the highest fluid particle touching the beach above still water
# (docs/scene.md, probes); tests/validation/check_runup.py takes its maximum over the run. The
# crest passes the gauge at x = 1.74 m (the benchmark's X1, L/2 before the toe) at t = 2.13 s;
# in the laboratory's time t* = (t - 2.13 s) sqrt(g/d) the tongue is still climbing at t* = 30
# (t = 6.4 s, z = 0.31 d): the run ends at t = 10 s, t* = 55.
# l0 = d/20 here; the ladder and the results: docs/validation.md, "Run-up on a plane beach".
title: solitary wave run-up on a 1:19.85 beach (d = 0.2 m, H/d = 0.3)
dimension: 2
spacing: 0.01
time: {end: 10.0, dt_max: 1.0e-3, output_interval: 0.5, probe_interval: 0.01}
fluid: {density: 1000, viscosity: 1.0e-6}
gravity: [0, -9.81]
geometry:
  - {type: solid, shape: terrain, file: runup_beach_1_19.85.csv}
  - {type: fluid, min: [0, 0], max: [7.0, 0.2]}     # the terrain cuts the beach out of it
wave_makers:
  - name: piston
    law: solitary
    height: 0.06           # H, m
    depth: 0.2             # d, m
    paddle: {min: [-0.09, 0], max: [0, 0.4]}
probes:
  - {name: runup, type: runup, still_level: 0.2, from: 3.0}
  - {name: gauge_toe, type: wave_gauge, x: 1.74, still_level: 0.2, width: 0.05}   # L/2 before the toe
  # The laboratory's free-surface profiles (docs/data/runup/synolakis1987_profiles_Hd0.3.csv) are
  # eta(x) at t* = 15, 20, 25, 30: gauges every d/2 from x/d = -7 (on the beach) to 19 offshore,
  # x/d from the still shoreline, each on the bed beneath it (on dry beach a gauge reads the bed).
  - {name: eta_-7.0, type: wave_gauge, x: 8.3700, bed: 0.27053, still_level: 0.2, width: 0.02}
  - {name: eta_-6.5, type: wave_gauge, x: 8.2700, bed: 0.26549, still_level: 0.2, width: 0.02}
  - {name: eta_-6.0, type: wave_gauge, x: 8.1700, bed: 0.26045, still_level: 0.2, width: 0.02}
  - {name: eta_-5.5, type: wave_gauge, x: 8.0700, bed: 0.25542, still_level: 0.2, width: 0.02}
  - {name: eta_-5.0, type: wave_gauge, x: 7.9700, bed: 0.25038, still_level: 0.2, width: 0.02}
  - {name: eta_-4.5, type: wave_gauge, x: 7.8700, bed: 0.24534, still_level: 0.2, width: 0.02}
  - {name: eta_-4.0, type: wave_gauge, x: 7.7700, bed: 0.24030, still_level: 0.2, width: 0.02}
  - {name: eta_-3.5, type: wave_gauge, x: 7.6700, bed: 0.23526, still_level: 0.2, width: 0.02}
  - {name: eta_-3.0, type: wave_gauge, x: 7.5700, bed: 0.23023, still_level: 0.2, width: 0.02}
  - {name: eta_-2.5, type: wave_gauge, x: 7.4700, bed: 0.22519, still_level: 0.2, width: 0.02}
  - {name: eta_-2.0, type: wave_gauge, x: 7.3700, bed: 0.22015, still_level: 0.2, width: 0.02}
  - {name: eta_-1.5, type: wave_gauge, x: 7.2700, bed: 0.21511, still_level: 0.2, width: 0.02}
  - {name: eta_-1.0, type: wave_gauge, x: 7.1700, bed: 0.21008, still_level: 0.2, width: 0.02}
  - {name: eta_-0.5, type: wave_gauge, x: 7.0700, bed: 0.20504, still_level: 0.2, width: 0.02}
  - {name: eta_+0.0, type: wave_gauge, x: 6.9700, bed: 0.20000, still_level: 0.2, width: 0.02}
  - {name: eta_+0.5, type: wave_gauge, x: 6.8700, bed: 0.19496, still_level: 0.2, width: 0.02}
  - {name: eta_+1.0, type: wave_gauge, x: 6.7700, bed: 0.18992, still_level: 0.2, width: 0.02}
  - {name: eta_+1.5, type: wave_gauge, x: 6.6700, bed: 0.18489, still_level: 0.2, width: 0.02}
  - {name: eta_+2.0, type: wave_gauge, x: 6.5700, bed: 0.17985, still_level: 0.2, width: 0.02}
  - {name: eta_+2.5, type: wave_gauge, x: 6.4700, bed: 0.17481, still_level: 0.2, width: 0.02}
  - {name: eta_+3.0, type: wave_gauge, x: 6.3700, bed: 0.16977, still_level: 0.2, width: 0.02}
  - {name: eta_+3.5, type: wave_gauge, x: 6.2700, bed: 0.16474, still_level: 0.2, width: 0.02}
  - {name: eta_+4.0, type: wave_gauge, x: 6.1700, bed: 0.15970, still_level: 0.2, width: 0.02}
  - {name: eta_+4.5, type: wave_gauge, x: 6.0700, bed: 0.15466, still_level: 0.2, width: 0.02}
  - {name: eta_+5.0, type: wave_gauge, x: 5.9700, bed: 0.14962, still_level: 0.2, width: 0.02}
  - {name: eta_+5.5, type: wave_gauge, x: 5.8700, bed: 0.14458, still_level: 0.2, width: 0.02}
  - {name: eta_+6.0, type: wave_gauge, x: 5.7700, bed: 0.13955, still_level: 0.2, width: 0.02}
  - {name: eta_+6.5, type: wave_gauge, x: 5.6700, bed: 0.13451, still_level: 0.2, width: 0.02}
  - {name: eta_+7.0, type: wave_gauge, x: 5.5700, bed: 0.12947, still_level: 0.2, width: 0.02}
  - {name: eta_+7.5, type: wave_gauge, x: 5.4700, bed: 0.12443, still_level: 0.2, width: 0.02}
  - {name: eta_+8.0, type: wave_gauge, x: 5.3700, bed: 0.11940, still_level: 0.2, width: 0.02}
  - {name: eta_+8.5, type: wave_gauge, x: 5.2700, bed: 0.11436, still_level: 0.2, width: 0.02}
  - {name: eta_+9.0, type: wave_gauge, x: 5.1700, bed: 0.10932, still_level: 0.2, width: 0.02}
  - {name: eta_+9.5, type: wave_gauge, x: 5.0700, bed: 0.10428, still_level: 0.2, width: 0.02}
  - {name: eta_+10.0, type: wave_gauge, x: 4.9700, bed: 0.09924, still_level: 0.2, width: 0.02}
  - {name: eta_+10.5, type: wave_gauge, x: 4.8700, bed: 0.09421, still_level: 0.2, width: 0.02}
  - {name: eta_+11.0, type: wave_gauge, x: 4.7700, bed: 0.08917, still_level: 0.2, width: 0.02}
  - {name: eta_+11.5, type: wave_gauge, x: 4.6700, bed: 0.08413, still_level: 0.2, width: 0.02}
  - {name: eta_+12.0, type: wave_gauge, x: 4.5700, bed: 0.07909, still_level: 0.2, width: 0.02}
  - {name: eta_+12.5, type: wave_gauge, x: 4.4700, bed: 0.07406, still_level: 0.2, width: 0.02}
  - {name: eta_+13.0, type: wave_gauge, x: 4.3700, bed: 0.06902, still_level: 0.2, width: 0.02}
  - {name: eta_+13.5, type: wave_gauge, x: 4.2700, bed: 0.06398, still_level: 0.2, width: 0.02}
  - {name: eta_+14.0, type: wave_gauge, x: 4.1700, bed: 0.05894, still_level: 0.2, width: 0.02}
  - {name: eta_+14.5, type: wave_gauge, x: 4.0700, bed: 0.05390, still_level: 0.2, width: 0.02}
  - {name: eta_+15.0, type: wave_gauge, x: 3.9700, bed: 0.04887, still_level: 0.2, width: 0.02}
  - {name: eta_+15.5, type: wave_gauge, x: 3.8700, bed: 0.04383, still_level: 0.2, width: 0.02}
  - {name: eta_+16.0, type: wave_gauge, x: 3.7700, bed: 0.03879, still_level: 0.2, width: 0.02}
  - {name: eta_+16.5, type: wave_gauge, x: 3.6700, bed: 0.03375, still_level: 0.2, width: 0.02}
  - {name: eta_+17.0, type: wave_gauge, x: 3.5700, bed: 0.02872, still_level: 0.2, width: 0.02}
  - {name: eta_+17.5, type: wave_gauge, x: 3.4700, bed: 0.02368, still_level: 0.2, width: 0.02}
  - {name: eta_+18.0, type: wave_gauge, x: 3.3700, bed: 0.01864, still_level: 0.2, width: 0.02}
  - {name: eta_+18.5, type: wave_gauge, x: 3.2700, bed: 0.01360, still_level: 0.2, width: 0.02}
  - {name: eta_+19.0, type: wave_gauge, x: 3.1700, bed: 0.00856, still_level: 0.2, width: 0.02}
output: {directory: out/runup_2d, particles: false}
