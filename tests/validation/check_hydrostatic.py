#!/usr/bin/env python3
"""Hydrostatic tank: time-averaged probe pressures against rho g (h - z).

usage: check_hydrostatic.py OUTDIR --depth H --probes NAME:Z[,NAME:Z...] [--from 0.3]
       [--tolerance 0.03]
The still-water depth H is the scene's (the level gauge is checked against it too). The
pressures are averaged over t >= from (after the start-up transient). Tolerance 3 % of the
local hydrostatic pressure: MPS pressures carry particle-disorder noise of a few percent at
l0 = h/30 (measured: 1-2 % mean deviation at l0 = 0.01 m; docs/validation.md shows how it
falls with l0). The fluid must stay near rest and no particle may be lost: the RMS speed must
stay below 10 % of sqrt(g H). Measured: about 5 % in a tank with vertical side walls (a known
limitation, docs/numerics.md "Spurious velocities near vertical walls"; with periodic sides the
same column stays below 1 %). A blow-up or a leak through a wall fails this check at once.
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
ap.add_argument("--depth", type=float, required=True)
ap.add_argument("--probes", required=True)
ap.add_argument("--gauge", default="level")
ap.add_argument("--start", type=float, default=0.3)
ap.add_argument("--tolerance", type=float, default=0.03)
ap.add_argument("--rho", type=float, default=1000.0)
ap.add_argument("--g", type=float, default=9.81)
args = ap.parse_args()

s = tr.summary(args.outdir)
pr = tr.read_csv(os.path.join(args.outdir, "probes.csv"))
late = pr["time"] >= args.start
ok = tr.check(s["status"] == "completed", "run completed")
errors = []
for item in args.probes.split(","):
    name, z = item.split(":")
    z = float(z)
    theory = args.rho * args.g * (args.depth - z)
    sim = float(np.mean(pr[name][late]))
    err = (sim - theory) / theory
    errors.append(abs(err))
    print(f"  {name}: z = {z} m, simulated {sim:.1f} Pa, rho g (H - z) = {theory:.1f} Pa, error {100 * err:+.2f} %")
    ok &= tr.check(abs(err) <= args.tolerance, f"{name} within {args.tolerance:.0%} of hydrostatic")
if args.gauge in pr:
    level = float(np.nanmean(pr[args.gauge][late]))
    ok &= tr.check(abs(level - args.depth) < 0.5 * s["spacing_m"], f"water level {level:.4f} m within l0/2 of {args.depth} m")
d = tr.read_csv(os.path.join(args.outdir, "diagnostics.csv"))
mass = args.rho * d["fluid_volume"][-1]
rms_speed = math.sqrt(2 * float(np.max(d["kinetic_fluid"])) / mass)
ok &= tr.check(rms_speed < 0.10 * math.sqrt(args.g * args.depth),
               f"fluid near rest: max RMS speed {rms_speed:.4f} m/s = "
               f"{100 * rms_speed / math.sqrt(args.g * args.depth):.1f} % of sqrt(g H) (limit 10 %)")
ok &= tr.check(s["particles_removed"] == 0, "no particle lost")
print(f"max probe error {100 * max(errors):.2f} %")
sys.exit(0 if ok else 1)
