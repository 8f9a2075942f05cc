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
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(__file__))
import tsunagi_results as tr

mode, outdir = sys.argv[1], sys.argv[2]
b = tr.read_csv(os.path.join(outdir, "bodies.csv"))
t = b["time"]
ok = tr.check(tr.summary(outdir)["status"] == "completed", "run completed")


def at(name, time):
    i = int(np.argmin(abs(t - time)))
    assert abs(t[i] - time) < 1e-9, f"no row at t = {time}"
    return b[name][i]


if mode == "translation":
    x0, y0, z0 = b["x"][0], b["y"][0], b["z"][0]
    for time, dx, v in ((2.0, 2.0, 2.0), (5.0, 8.0, 2.0)):
        ex = (at("x", time) - x0 - dx) / dx
        ev = (at("vx", time) - v) / v
        print(f"  t = {time}: x - x0 = {at('x', time) - x0:.12f} m (theory {dx}), vx = {at('vx', time):.12f} m/s")
        ok &= tr.check(abs(ex) < 1e-6 and abs(ev) < 1e-6, f"t = {time} s: displacement and speed within 1e-6 relative")
    drift = max(np.max(abs(b["y"] - y0)), np.max(abs(b["z"] - z0)), np.max(abs(b["vy"])), np.max(abs(b["vz"])))
    ok &= tr.check(drift < 1e-12, f"no motion in y and z (max {drift:.1e})")
elif mode == "rotation":
    alpha, t1 = math.pi, 2.0
    theory = np.where(t <= t1, 0.5 * alpha * t ** 2, 0.5 * alpha * t1 ** 2 + alpha * t1 * (t - t1))
    angle = 2 * np.arctan2(b["qz"], b["qw"])
    diff = np.angle(np.exp(1j * (angle - theory)))
    print(f"  max angle error {np.max(abs(diff)):.2e} rad; omega_z at 5 s = {at('wz', 5.0):.12f} rad/s")
    ok &= tr.check(np.max(abs(diff)) < 1e-6, "rotation angle within 1e-6 rad of theory at every output")
    ok &= tr.check(abs(at("wz", 5.0) - 2 * math.pi) < 1e-9, "free rotation at 2 pi rad/s")
    files = tr.particle_files(outdir)
    p0 = tr.load_particles(files[0][1], ("position", "id"))
    centre0 = np.array([b["x"][0], b["y"][0], b["z"][0]])
    arm0 = p0["position"] - centre0
    k = int(np.argmin(np.linalg.norm(arm0 - np.array([0.05, 0, 0]), axis=1)))
    pid = p0["id"][k]
    ok &= tr.check(np.linalg.norm(arm0[k] - [0.05, 0, 0]) < 1e-12, "a particle sits at (0.05, 0, 0) from the centre")
    worst, xs = 0.0, []
    for time, f in files:
        p = tr.load_particles(f, ("position", "id"))
        x = p["position"][p["id"] == pid][0]
        i = int(np.argmin(abs(t - time)))
        r = np.linalg.norm(x - [b["x"][i], b["y"][i], b["z"][i]])
        worst = max(worst, abs(r - 0.05))
        xs.append(x[0] - b["x"][i])
    print(f"  radius error max {worst:.2e} m; x - x_c in [{min(xs):.4f}, {max(xs):.4f}] m")
    ok &= tr.check(worst < 1e-9, "particle keeps its radius to 1e-9 m (the body does not deform)")
    ok &= tr.check(min(xs) > -0.05 - 1e-9 and max(xs) < 0.05 + 1e-9, "x of the particle stays within +-0.05 m")
else:
    sys.exit("mode must be translation or rotation")
sys.exit(0 if ok else 1)
