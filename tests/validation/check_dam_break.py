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
import os
import sys

sys.path.insert(0, os.path.dirname(__file__))
import tsunagi_results as tr

ap = argparse.ArgumentParser()
ap.add_argument("outdir")
ap.add_argument("--a", type=float, default=0.146)
ap.add_argument("--g", type=float, default=9.81)
ap.add_argument("--tolerance", type=float, default=0.10)
ap.add_argument("--vertical", type=int, default=2, help="index of the vertical axis in position")
args = ap.parse_args()

r = tr.dam_break(args.outdir, a=args.a, g=args.g, tolerance=args.tolerance, vertical=args.vertical)
sys.exit(0 if tr.replay(r["report"]) else 1)
