#!/usr/bin/env python3
"""Dam break vs Martin & Moyce (1952), n^2 = 2.

usage: check_dam_break.py OUTDIR [--a 0.146] [--tolerance 0.10]
Surge front Z = x_front / a, with x_front the largest x of fluid particles within 3 l0 of
the floor; T = t sqrt(2 g / a). Compared with the reference for 0.8 <= T <= 3.3 by the
RMS of the relative error. Tolerance 10 % RMS (the issue's criterion). The experiment's time
origin lags an instantaneous release (the gate takes time to open), so, as the reference file
says is usual, a best-fit time shift |dT| <= 0.3 is allowed; the shift and the unshifted
error are reported too.
"""
import argparse
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(__file__))
import tsunagi_results as tr

ap = argparse.ArgumentParser()
ap.add_argument("outdir")
ap.add_argument("--a", type=float, default=0.146)
ap.add_argument("--g", type=float, default=9.81)
ap.add_argument("--tolerance", type=float, default=0.10)
ap.add_argument("--vertical", type=int, default=2, help="index of the vertical axis in position")
args = ap.parse_args()

ref = tr.reference_table(os.path.join(os.path.dirname(__file__), "martin_moyce_1952.csv"))
s = tr.summary(args.outdir)
l0 = s["spacing_m"]
T, Z = [], []
for t, f in tr.particle_files(args.outdir):
    p = tr.load_particles(f)
    fluid = p["kind"] == 0
    pos = p["position"][fluid]
    near_floor = pos[:, args.vertical] < 3 * l0
    if not near_floor.any():
        continue
    T.append(t * math.sqrt(2 * args.g / args.a))
    Z.append((pos[near_floor, 0].max() + 0.5 * l0) / args.a)
T, Z = np.array(T), np.array(Z)
window = (ref["T"] >= 0.8) & (ref["T"] <= 3.3)
def rms_error(shift):
    zs = np.interp(ref["T"][window] - shift, T, Z)
    rel = (zs - ref["Z"][window]) / ref["Z"][window]
    return float(np.sqrt(np.mean(rel ** 2))), zs

unshifted, _ = rms_error(0.0)
shifts = np.linspace(0.0, 0.3, 61)
best = min(shifts, key=lambda d: rms_error(d)[0])
rms, zs = rms_error(best)
for tt, zr, z in zip(ref["T"][window], ref["Z"][window], zs):
    print(f"  T = {tt:4.2f}  Z_ref = {zr:4.2f}  Z_sim(T - {best:.3f}) = {z:5.3f}")
print(f"RMS relative error {unshifted:.4f} without shift; {rms:.4f} with the best shift dT = {best:.3f} "
      f"(tolerance {args.tolerance}) over 0.8 <= T <= 3.3")
ok = tr.check(rms <= args.tolerance, f"dam break surge front within {args.tolerance:.0%} RMS of Martin & Moyce")
ok &= tr.check(s["status"] == "completed", "run completed")
sys.exit(0 if ok else 1)
