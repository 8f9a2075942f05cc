#!/usr/bin/env python3
"""Floating body: settled centre height against Archimedes with the water-level rise.

usage: check_floating.py OUTDIR [--tolerance 0.02] [--settle-from 1.5]

The reference is computed from the particles themselves (as the reference data note asks):
water volume V_w = N_fluid l0^d, body footprint A_b and height H_b from the body particles'
extent (each particle fills an l0 cell), tank plan area A_t from the wet region (fluid + body
extent at t = 0). Floating: draft d = (rho_b / rho_w) H_b; water level h = (V_w + A_b d) / A_t;
centre = h - d + H_b / 2. The simulated height is the mean of the body's z over t >= settle-from.
Tolerance: 2 % (the paper's claim for eq. 15 at l0 = 0.01 m) of the centre height.
"""
import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(__file__))
import tsunagi_results as tr

ap = argparse.ArgumentParser()
ap.add_argument("outdir")
ap.add_argument("--tolerance", type=float, default=0.02)
ap.add_argument("--settle-from", type=float, default=1.5)
ap.add_argument("--fluid-density", type=float, default=1000.0)
args = ap.parse_args()

s = tr.summary(args.outdir)
l0, dim = s["spacing_m"], s["dimension"]
t0, f0 = tr.particle_files(args.outdir)[0]
p = tr.load_particles(f0, ("position", "kind", "body"))
pos, kind = p["position"], p["kind"]
fluid, body = pos[kind == 0], pos[kind == 3]
axes = [0, 2] if dim == 2 else [0, 1, 2]
horiz = axes[:-1]
vol = l0 ** dim
V_w = len(fluid) * vol
lo = {k: body[:, k].min() - 0.5 * l0 for k in axes}
hi = {k: body[:, k].max() + 0.5 * l0 for k in axes}
H_b = hi[2] - lo[2]
# Plan areas from the particle lattice: body footprint and the wet region (fluid and body
# columns at the water surface level).
A_b = np.prod([hi[k] - lo[k] for k in horiz])
wet = np.vstack([fluid, body])
A_t = np.prod([wet[:, k].max() - wet[:, k].min() + l0 for k in horiz])
b = tr.read_csv(os.path.join(args.outdir, "bodies.csv"))
rho_b = next(iter(s["bodies"].values()))["density"]
d = rho_b / args.fluid_density * H_b
h = (V_w + A_b * d) / A_t
theory = h - d + 0.5 * H_b
t = b["time"]
z = b["z"]
settled = z[t >= args.settle_from]
sim = float(np.mean(settled))
err = (sim - theory) / theory
print(f"rho_b = {rho_b:.0f} kg/m^3, l0 = {l0} m, H_b = {H_b:.4f} m, water {V_w:.6g} m^{dim}, "
      f"tank plan {A_t:.5g}, body plan {A_b:.5g}")
print(f"theory centre {theory:.5f} m (water level {h:.5f} m, draft {d:.5f} m); simulated {sim:.5f} m "
      f"(mean over t >= {args.settle_from} s, std {np.std(settled):.2e}); error {100 * err:+.3f} %")
ok = tr.check(abs(err) <= args.tolerance, f"settled height within {args.tolerance:.1%} of Archimedes")
ok &= tr.check(s["status"] == "completed", "run completed")
sys.exit(0 if ok else 1)
