#!/usr/bin/python3
"""Run-up from particle files, as the run-up probe measures it: at each output, the highest fluid
particle at X >= 3 m that touches the bed (a wall or dummy particle within 1.5 l0) and has at
least two fluid neighbours within re = 2.1 l0, plus l0/2, above still water (Z = 0.2 m).

usage: runup_from_particles.py OUTDIR L0 [--aligned] [--csv FILE]

--aligned: the run is make_scene.py's, in the frame turned by atan(1/19.85); positions are
turned back to the laboratory's frame first. Prints R/d and when; --csv writes t, R/d per output.
"""
import argparse, glob, math
import h5py
import numpy as np
from scipy.spatial import cKDTree

ap = argparse.ArgumentParser()
ap.add_argument("outdir")
ap.add_argument("l0", type=float)
ap.add_argument("--aligned", action="store_true")
ap.add_argument("--csv")
a = ap.parse_args()
beta = math.atan(1 / 19.85)
c, s = math.cos(beta), math.sin(beta)
rows = []
for fn in sorted(glob.glob(a.outdir + "/particles_*.h5")):
    h = h5py.File(fn, "r")
    x = h["position"][:][:, [0, 2]]
    kind = h["kind"][:]
    if a.aligned:
        x = np.c_[x[:, 0] * c - x[:, 1] * s, x[:, 0] * s + x[:, 1] * c]
    fluid = kind == 0
    cand = np.where(fluid & (x[:, 0] >= 3.0))[0]
    if len(cand):
        dist, _ = cKDTree(x[np.isin(kind, (1, 2))]).query(x[cand])
        cand = cand[dist < 1.5 * a.l0]
    if len(cand):
        tree = cKDTree(x[fluid])
        cand = cand[np.array([len(tree.query_ball_point(x[i], 2.1 * a.l0)) - 1 for i in cand]) >= 2]
    r = (x[cand, 1].max() + a.l0 / 2 - 0.2) / 0.2 if len(cand) else float("nan")
    rows.append((float(h.attrs["time"]), r))
t, r = np.array(rows).T
i = int(np.nanargmax(r))
print(f"{a.outdir}: R/d = {r[i]:.3f} at t = {t[i]:.2f} s")
if a.csv:
    np.savetxt(a.csv, np.c_[t, r], fmt="%.3f", delimiter=",", header="t_s,R_over_d", comments="")
