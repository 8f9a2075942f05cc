#!/usr/bin/env python3
"""The last steps before time.end carry no load spike.

usage: check_last_step.py OUTDIR [--window 0.01] [--tolerance 0.02]
OUTDIR: input/buoyancy_2d.yaml (a block held still in still water) run to an end time that is
not a whole number of steps (ctest: 0.10002 s at dt_max = 1e-3 s, bodies.csv every step). The
PPE weights its number-density source by 1/dt^2, so still water's pressure scales as dt^-2 for
a step after dt falls: a last step cut to the 20 us left read a vertical force of 22,647 N
against the 100 N of the steps before, and a last step halved still read 202 N. The steps
before the end are now evened out (docs/scene.md, time.dt_max). Checked: the last row's
vertical force within --tolerance (2 %) of the mean over the --window before it (measured
+0.17 %); the 2 % allow the one 5 % drop of the step that evening out costs (+3.7 % on the
force for that step, 20 steps before the end, back within 0.5 % five steps later).
"""
import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(__file__))
import tsunagi_results as tr

ap = argparse.ArgumentParser()
ap.add_argument("outdir")
ap.add_argument("--window", type=float, default=0.01)
ap.add_argument("--tolerance", type=float, default=0.02)
args = ap.parse_args()

cols = tr.read_csv(os.path.join(args.outdir, "bodies.csv"))
t = np.asarray(cols["time"], float)
force = np.asarray(cols["fz"], float)  # 2D scenes are (x, z): the vertical is z
end = t[-1]
before = (t >= end - args.window) & (t < end)
ok = tr.check(before.sum() >= 5, f"{before.sum()} bodies.csv rows in the {args.window} s before t = {end:g} s")
if ok:
    mean = force[before].mean()
    rel = (force[-1] - mean) / mean
    print(f"  vertical force: last row {force[-1]:.4f} N at t = {end:g} s, mean before {mean:.4f} N ({rel:+.2%})")
    ok &= tr.check(abs(rel) <= args.tolerance, f"last row within {args.tolerance:.0%} of the steps before it")
sys.exit(0 if ok else 1)
