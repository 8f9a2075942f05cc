#!/usr/bin/python3
"""The paper's Fig. 9 for flume runs: wave gauges, gauge pressure, and peak pressure against H.

usage: scripts/plot_flume.py OUTDIR [OUTDIR...] [-o PNG]
Each OUTDIR is a run of input/flume_2d.yaml (or flume_3d_slab.yaml) with one wave height
(--set wave_makers.0.height=...). Reads probes.csv (wave gauges: columns starting with
"gauge"; pressure probes: the others, already averaged over their window, 0.05 s in the
flume scenes) and the wave height from the scene text stored in the particle files or from
summary.json's title. Panels: surface elevation at every gauge; pressure at every pressure
probe; peak pressure against H (one point per run, sorted by H), which the paper shows to grow
monotonically with H.
"""
import argparse
import glob
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from tsunagi_plots import run_labels  # noqa: E402


def wave_height(outdir):
    """The wave maker's target H from the scene text stored in the run's files."""
    import h5py
    for f in sorted(glob.glob(os.path.join(outdir, "particles_*.h5")))[:1]:
        with h5py.File(f, "r") as h:
            text = h.attrs["scene"]
            text = text.decode() if isinstance(text, bytes) else str(text)
            m = re.search(r"height:\s*([0-9.eE+-]+)", text)
            if m:
                return float(m.group(1))
    return float("nan")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("outdirs", nargs="+", metavar="OUTDIR")
    ap.add_argument("-o", "--output")
    args = ap.parse_args(argv)
    labels = run_labels(args.outdirs)
    fig, (ax_g, ax_p, ax_h) = plt.subplots(3, 1, figsize=(10, 11))
    peaks = []
    for outdir, label in zip(args.outdirs, labels):
        path = os.path.join(outdir, "probes.csv")
        if not os.path.exists(path):
            print(f"note: {outdir} has no probes.csv, skipped")
            continue
        data = np.genfromtxt(path, delimiter=",", names=True)
        t = data["time"]
        H = wave_height(outdir)
        for name in data.dtype.names[1:]:
            if name.startswith("gauge"):
                ax_g.plot(t, 100 * data[name], label=f"{label}: {name}")
            else:
                ax_p.plot(t, data[name], label=f"{label}: {name}")
                peaks.append((H, float(np.nanmax(data[name])), label))
    ax_g.set_ylabel("surface elevation [cm]")
    ax_g.set_xlabel("t [s]")
    ax_g.legend(fontsize="small")
    ax_p.set_ylabel("pressure (window average) [Pa]")
    ax_p.set_xlabel("t [s]")
    if ax_p.lines:
        ax_p.legend(fontsize="small")
    if peaks:
        peaks.sort()
        ax_h.plot([100 * p[0] for p in peaks], [p[1] for p in peaks], "o-")
    ax_h.set_xlabel("incident wave height H [cm]")
    ax_h.set_ylabel("peak pressure [Pa]")
    ax_h.set_title("peak gauge pressure against H (paper Fig. 9)")
    fig.tight_layout()
    out = args.output or os.path.join(args.outdirs[0], "flume.png")
    fig.savefig(out, dpi=100)
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
