#!/usr/bin/env python3
"""Rigid-body kinematics in vacuum (paper cases 1 and 2).

usage: check_rigid.py translation OUTDIR   |   check_rigid.py rotation OUTDIR
translation: 1.0 m/s^2 along +x for 2 s, then free: displacement 2.0 m and speed 2.0 m/s at
  t = 2 s, 8.0 m at t = 5 s. Tolerance 1e-6 relative: the trapezoidal position update is exact
  for piecewise-constant loads, so only round-off remains; y and z must not move (1e-12 m).
rotation: omega_z driven to 2 pi rad/s over 2 s, then free: angle 0.5 pi t^2 up to 2 s, then
  2 pi per second. Angle from the quaternion within 1e-6 rad; the particle 0.05 m from the
  centre keeps its radius to 1e-9 m in every particle file.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(__file__))
import tsunagi_results as tr

mode, outdir = sys.argv[1], sys.argv[2]
if mode == "translation":
    r = tr.rigid_translation(outdir)
elif mode == "rotation":
    r = tr.rigid_rotation(outdir)
else:
    sys.exit("mode must be translation or rotation")
sys.exit(0 if tr.replay(r["report"]) else 1)
