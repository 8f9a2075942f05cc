#!/usr/bin/python3
"""Particles coloured by the rank that owns them (the decomposition), for 2D runs.

usage: plot_decomposition.py OUTDIR [-o PNG] [--files 0,-1]
Reads particle files (the `rank` field) and draws fluid and wall particles in the x-z plane,
one panel per chosen file.
"""
import argparse
import glob
import os

import h5py
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

ap = argparse.ArgumentParser()
ap.add_argument("outdir")
ap.add_argument("-o", "--output", default=None)
ap.add_argument("--files", default="0,-1")
args = ap.parse_args()
files = sorted(glob.glob(os.path.join(args.outdir, "particles_*.h5")))
picks = [files[int(k)] for k in args.files.split(",")]
fig, axes = plt.subplots(1, len(picks), figsize=(6 * len(picks), 4), squeeze=False)
for ax, f in zip(axes[0], picks):
    with h5py.File(f, "r") as h:
        x, z = h["position"][:, 0], h["position"][:, 2]
        rank, kind, t = h["rank"][...], h["kind"][...], float(h.attrs["time"])
    cmap = plt.get_cmap("tab10")
    for r in np.unique(rank):
        m = (rank == r) & (kind != 2)
        ax.scatter(x[m], z[m], s=1.5, color=cmap(int(r) % 10), label=f"rank {r}")
        m = (rank == r) & (kind == 2)
        ax.scatter(x[m], z[m], s=1.5, color=cmap(int(r) % 10), alpha=0.3)
    ax.set_aspect("equal")
    ax.set_title(f"t = {t:.2f} s")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("z [m]")
    ax.legend(markerscale=6, loc="upper right")
fig.suptitle("particles by owning rank (voxel blocks partitioned by METIS; dummy layers faded)")
fig.tight_layout()
out = args.output or os.path.join(args.outdir, "decomposition.png")
fig.savefig(out, dpi=110)
print(out)
