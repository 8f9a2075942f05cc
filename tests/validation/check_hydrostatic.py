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
import os
import sys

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

r = tr.hydrostatic(args.outdir, args.depth, args.probes, start=args.start, tolerance=args.tolerance,
                   rho=args.rho, g=args.g, gauge=args.gauge)
sys.exit(0 if tr.replay(r["report"]) else 1)
