#!/usr/bin/python3
"""A run's own accuracy record (diagnostics.csv) against wall time and simulated time.

usage: scripts/plot_diagnostics.py OUTDIR [OUTDIR...] [-o PNG]

Two columns of panels: left against wall-clock time, right against simulated time. Rows:
compressibility error |n - n0| / n0 of the interior fluid (mean solid, max dashed), RMS
velocity divergence, fluid volume error, energy of fluid + bodies normalised by the initial
total (total and potential; kinetic in its own row; total minus the work of wave makers and
prescribed motions dotted when there is such work), PPE iterations, maximum Courant number
and minimum particle distance / l0. Several runs (e.g. two resolutions) go side by side, the
legend naming each by its directory, l0 and rank count (from summary.json).
The t = 0 row is written before the first step: its compressibility, divergence, PPE,
Courant and distance entries are not measurements and are left out.
Default PNG: diagnostics.png in the first OUTDIR.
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


def read_diagnostics(path):
    with open(path) as f:
        rows = [r for r in csv.reader(f) if r]
    header = rows[0]
    data = np.array([[float(x) for x in r] for r in rows[1:]], dtype=float).reshape(-1, len(header))
    return {h: data[:, i] for i, h in enumerate(header)}


def _energy(d, key):
    e0 = d["energy_total"][0] if len(d["energy_total"]) else 0.0
    scale = e0 if abs(e0) > 1e-12 else 1.0
    return d[key] / scale


def _has_work(d):
    return any(k in d and np.abs(d[k]).max() > 0 for k in ("wave_maker_work", "prescribed_work"))


def _energy_net(d):
    e0 = d["energy_total"][0] if len(d["energy_total"]) else 0.0
    scale = e0 if abs(e0) > 1e-12 else 1.0
    zero = np.zeros_like(d["energy_total"])
    work = d.get("wave_maker_work", zero) + d.get("prescribed_work", zero)
    return (d["energy_total"] - work) / scale


# (row title, y label, log scale, [(column or function, line style, quantity)], measured only:
# leave out the t = 0 row)
PANELS = [
    ("compressibility error", "|n - n0| / n0 [%]", True,
     [(lambda d: 100 * d["compressibility_mean"], "-", "mean"), (lambda d: 100 * d["compressibility_max"], "--", "max")], True),
    ("velocity divergence", "RMS div u [1/s]", True, [("divergence_rms", "-", "")], True),
    ("fluid volume error", "V / V0 - 1 [%]", False, [(lambda d: 100 * d["fluid_volume_error"], "-", "")], False),
    ("energy, fluid + bodies", "E / E0", False,
     [(lambda d: _energy(d, "energy_total"), "-", "total"), (lambda d: _energy(d, "potential_fluid") + _energy(d, "potential_bodies"), "--", "potential"),
      ("__net__", ":", "total - work in")], False),
    ("kinetic energy, fluid + bodies", "E_kin / E0", False,
     [(lambda d: _energy(d, "kinetic_fluid") + _energy(d, "kinetic_bodies"), "-", "")], False),
    ("PPE iterations", "iterations", False, [("ppe_iterations", "-", "")], True),
    ("max Courant number", "max |u| dt / l0", False, [("max_courant", "-", "")], True),
    ("min particle distance", "min r_ij / l0", False, [("min_distance_over_l0", "-", "")], True),
]


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("outdirs", nargs="+", metavar="OUTDIR")
    ap.add_argument("-o", "--output", help="PNG to write (default OUTDIR/diagnostics.png of the first run)")
    ap.add_argument("--title", help="figure title")
    args = ap.parse_args(argv)

    labels = run_labels(args.outdirs)
    runs = []
    for outdir, label in zip(args.outdirs, labels):
        path = os.path.join(outdir, "diagnostics.csv")
        if not os.path.exists(path):
            print(f"plot_diagnostics: {outdir}: no diagnostics.csv; skipped", file=sys.stderr)
            continue
        d = read_diagnostics(path)
        if len(d["time"]) == 0:
            print(f"plot_diagnostics: {outdir}: diagnostics.csv has no rows; skipped", file=sys.stderr)
            continue
        runs.append((label, d))
    if not runs:
        print("plot_diagnostics: no diagnostics.csv in any OUTDIR; nothing to plot", file=sys.stderr)
        return 1

    nrows = len(PANELS)
    fig, axes = plt.subplots(nrows, 2, figsize=(13, 2.6 * nrows + 1), squeeze=False)
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    any_work = any(_has_work(d) for _, d in runs)
    any_e0_zero = any(abs(d["energy_total"][0]) <= 1e-12 for _, d in runs)
    for r, (title, ylabel, log, curves, measured_only) in enumerate(PANELS):
        curves = [cv for cv in curves if cv[0] != "__net__" or any_work]
        for c, xkey in enumerate(("wall_time_s", "time")):
            ax = axes[r, c]
            for k, (label, d) in enumerate(runs):
                mask = d["step"] > 0 if measured_only else np.ones(len(d["time"]), bool)
                for col, style, _ in curves:
                    if col == "__net__":
                        if not _has_work(d):
                            continue
                        y = _energy_net(d)
                    else:
                        y = col(d) if callable(col) else d[col]
                    x, y = d[xkey][mask], y[mask]
                    if log:
                        y = np.where(y > 0, y, np.nan)
                    ax.plot(x, y, style, color=colours[k % len(colours)], lw=1.1)
            if log:
                ax.set_yscale("log")
            ax.set_ylabel(ylabel)
            ax.set_title(title, fontsize="medium")
            ax.grid(alpha=0.3, which="both" if log else "major")
            if c == 1 and len(curves) > 1:  # which line style is which quantity
                ax.legend(handles=[plt.Line2D([], [], color="k", ls=style, label=s) for _, style, s in curves],
                          fontsize="x-small", loc="best")
        axes[r, 0].set_xlabel("wall time [s]")
        axes[r, 1].set_xlabel("simulated time [s]")
    handles = [plt.Line2D([], [], color=colours[k % len(colours)], label=label) for k, (label, _) in enumerate(runs)]
    title = args.title or "run diagnostics: against wall time (left) and simulated time (right)"
    if any_e0_zero:
        title += "\n(initial energy 0 for some run: its energies are in J, not normalised)"
    place_header(fig, title, handles)
    out = args.output or os.path.join(args.outdirs[0], "diagnostics.png")
    fig.savefig(out, dpi=100)
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
