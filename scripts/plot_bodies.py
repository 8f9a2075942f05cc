#!/usr/bin/python3
"""Rigid-body trajectories of one or more tsunagi runs.

usage: scripts/plot_bodies.py OUTDIR [OUTDIR...] [-o PNG]

Reads OUTDIR/bodies.csv (and summary.json for the label) and plots against time, one line per
body per run: the centre x, the centre z (the vertical axis; 2D runs are x-z), the rotation
angle from the quaternion and the fluid force fz. The angle is the signed rotation about the
axis the body turns about most (y in 2D), 2 atan2(q_axis, q_w), unwrapped, in degrees.
Runs without bodies.csv are skipped with a note. Default PNG: bodies.png in the first OUTDIR.
"""
import argparse
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from tsunagi_plots import place_header, run_labels, summary  # noqa: E402


def read_bodies(path):
    """{body name: {column: array}} from bodies.csv."""
    out = {}
    with open(path) as f:
        for row in csv.DictReader(f):
            body = out.setdefault(row["body"], {})
            for k, v in row.items():
                if k != "body":
                    body.setdefault(k, []).append(float(v))
    return {name: {k: np.array(v) for k, v in cols.items()} for name, cols in out.items()}


def rotation_angle(b):
    """Signed angle [deg] about the dominant rotation axis, unwrapped; and the axis name."""
    q = {k: b["q" + k] for k in ("w", "x", "y", "z")}
    axis = max("xyz", key=lambda k: float(np.max(np.abs(q[k]))) if len(q[k]) else 0.0)
    angle = np.unwrap(2 * np.arctan2(q[axis], q["w"]))
    return np.degrees(angle), axis


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("outdirs", nargs="+", metavar="OUTDIR")
    ap.add_argument("-o", "--output", help="PNG to write (default OUTDIR/bodies.png of the first run)")
    ap.add_argument("--title", help="figure title")
    args = ap.parse_args(argv)

    fig, axes = plt.subplots(2, 2, figsize=(12, 8), sharex=True)
    ax_x, ax_z, ax_a, ax_f = axes.ravel()
    labels = run_labels(args.outdirs)
    styles = ["-", "--", ":", "-."]
    drawn, axes_used = 0, set()
    for k, (outdir, label) in enumerate(zip(args.outdirs, labels)):
        path = os.path.join(outdir, "bodies.csv")
        if not os.path.exists(path):
            print(f"plot_bodies: {outdir}: no bodies.csv (a run without bodies?); skipped", file=sys.stderr)
            continue
        bodies = read_bodies(path)
        for name, b in bodies.items():
            t = b["time"]
            kw = {"ls": styles[k % len(styles)], "label": f"{label}: {name}"}
            ax_x.plot(t, b["x"], **kw)
            ax_z.plot(t, b["z"], **kw)
            angle, axis = rotation_angle(b)
            axes_used.add(axis)
            ax_a.plot(t, angle, **kw)
            ax_f.plot(t, b["fz"], **kw)
            drawn += 1
    if drawn == 0:
        print("plot_bodies: no bodies.csv with rows in any OUTDIR; nothing to plot", file=sys.stderr)
        return 1
    ax_x.set_ylabel("centre x [m]")
    ax_z.set_ylabel("centre z [m]")
    ax_a.set_ylabel(f"rotation about {'/'.join(sorted(axes_used))} [deg]")
    ax_f.set_ylabel("fluid force fz [N]" + (" (per m in 2D)" if any(summary(d).get("dimension") == 2 for d in args.outdirs) else ""))
    for ax in axes.ravel():
        ax.grid(alpha=0.3)
    for ax in axes[-1]:
        ax.set_xlabel("time [s]")
    handles, _ = ax_x.get_legend_handles_labels()
    place_header(fig, args.title or "body trajectories", handles)
    out = args.output or os.path.join(args.outdirs[0], "bodies.png")
    fig.savefig(out, dpi=110)
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
