#!/usr/bin/python3
"""Probe time series of one or more tsunagi runs.

usage: scripts/plot_probes.py OUTDIR [OUTDIR...] [-o PNG]

Reads OUTDIR/probes.csv (time + one column per probe). Pressure probes [Pa] and wave gauges
(free-surface height z [m]) go in separate panels, one line per probe per run. The probe
types come from the scene the run used (the `scene` attribute of the first particle file,
which includes --set overrides, else the scene file named in summary.json); without either,
a column with NaN values or a name like level/gauge/eta/wave is taken for a wave gauge.
Default PNG: probes.png in the first OUTDIR.
"""
import argparse
import csv
import glob
import json
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from tsunagi_plots import run_labels, summary  # noqa: E402


def read_probes(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    header, data = rows[0], np.array([[float(x) for x in r] for r in rows[1:] if r], dtype=float)
    if data.size == 0:
        data = np.zeros((0, len(header)))
    return {h: data[:, i] for i, h in enumerate(header)}


def scene_text(outdir):
    files = sorted(glob.glob(os.path.join(outdir, "particles_*.h5")))
    if files:
        try:
            import h5py
            with h5py.File(files[0], "r") as h:
                text = h.attrs.get("scene")
                if text is not None:
                    return text.decode() if isinstance(text, bytes) else str(text)
        except Exception:  # noqa: BLE001 - fall back to the scene file
            pass
    scene = summary(outdir).get("scene")
    if scene and os.path.exists(scene):
        with open(scene) as f:
            return f.read()
    return None


def probe_types(outdir, names, columns):
    """{name: 'pressure' | 'wave_gauge'}."""
    types = {}
    text = scene_text(outdir)
    if text:
        try:
            import yaml
            for p in (yaml.safe_load(text) or {}).get("probes", []) or []:
                if isinstance(p, dict) and "name" in p:
                    types[str(p["name"])] = str(p.get("type", "pressure"))
        except Exception:  # noqa: BLE001 - heuristics below
            pass
    for n in names:
        if n not in types:
            guess = re.search(r"level|gauge|eta|wave|elev", n, re.I) or np.isnan(columns[n]).any()
            types[n] = "wave_gauge" if guess else "pressure"
    return types


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("outdirs", nargs="+", metavar="OUTDIR")
    ap.add_argument("-o", "--output", help="PNG to write (default OUTDIR/probes.png of the first run)")
    ap.add_argument("--title", help="figure title")
    args = ap.parse_args(argv)

    labels = run_labels(args.outdirs)
    series = []  # (type, label, t, values)
    for outdir, label in zip(args.outdirs, labels):
        path = os.path.join(outdir, "probes.csv")
        if not os.path.exists(path):
            print(f"plot_probes: {outdir}: no probes.csv (a scene without probes?); skipped", file=sys.stderr)
            continue
        cols = read_probes(path)
        names = [n for n in cols if n != "time"]
        types = probe_types(outdir, names, cols)
        for n in names:
            series.append((types[n], f"{label}: {n}", cols["time"], cols[n]))
    if not series:
        print("plot_probes: no probes.csv with probes in any OUTDIR; nothing to plot", file=sys.stderr)
        return 1
    kinds = [k for k in ("pressure", "wave_gauge") if any(s[0] == k for s in series)]
    fig, axes = plt.subplots(len(kinds), 1, figsize=(11, 4 * len(kinds) + 0.5), sharex=True, squeeze=False)
    for ax, kind in zip(axes[:, 0], kinds):
        for k, (typ, label, t, v) in enumerate(s for s in series if s[0] == kind):
            ax.plot(t, v, label=label, lw=1.2)
        ax.set_ylabel("pressure [Pa]" if kind == "pressure" else "free-surface level z [m]")
        ax.set_title("pressure probes" if kind == "pressure" else "wave gauges", fontsize="medium")
        ax.grid(alpha=0.3)
        ax.legend(fontsize="small", ncol=2)
    axes[-1, 0].set_xlabel("time [s]")
    fig.suptitle(args.title or "probes")
    fig.tight_layout()
    out = args.output or os.path.join(args.outdirs[0], "probes.png")
    fig.savefig(out, dpi=110)
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
