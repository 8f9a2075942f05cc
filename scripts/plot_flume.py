#!/usr/bin/python3
"""The paper's Fig. 9 for flume runs: wave gauges, gauge pressure and force, peaks against H.

usage: scripts/plot_flume.py OUTDIR [OUTDIR...] [-o PNG] [--structure-height 0.035] [--width B]
                             [--incident DIR [DIR...]]
Each OUTDIR is a run of input/flume_2d.yaml (or flume_3d_slab.yaml with --width = its slab
width) with one wave height (--set wave_makers.0.height=...). Reads probes.csv (wave gauges:
columns starting with "gauge"; the pressure probe p_front) and bodies.csv (the force on the
fixed structure), and the wave height from the scene text stored in the particle files.
Panels: surface elevation at the gauges in the flume; inundation depth on the apron; gauge
pressure and horizontal force (0.05 s averages, as the paper reports its pressure); peak
pressure against H, which the paper shows to grow monotonically; peak force against H between
the hydrostatic and Asakura estimates (tests/validation/tsunagi_results.py, flume_loads), of
the incident inundation depth when --incident gives the runs without the structure.
"""
import argparse
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(HERE, "..", "tests", "validation"))
import tsunagi_results as tr  # noqa: E402


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("outdirs", nargs="+", metavar="OUTDIR")
    ap.add_argument("-o", "--output")
    ap.add_argument("--structure-height", type=float, default=0.035)
    ap.add_argument("--width", type=float)
    ap.add_argument("--incident", nargs="+", metavar="DIR", help="the same waves without the structure")
    args = ap.parse_args(argv)
    loads = tr.flume_loads(args.outdirs, structure_height=args.structure_height, width=args.width,
                           incident=args.incident)
    rows = loads["rows"]
    fig, axs = plt.subplots(3, 2, figsize=(13, 11))
    (ax_g, ax_a), (ax_p, ax_f), (ax_ph, ax_fh) = axs
    for n, r in enumerate(rows):
        label = f"H = {100 * r['H']:.1f} cm"
        pr = tr.read_csv(os.path.join(r["outdir"], "probes.csv"))
        t = pr["time"]
        # The gauges the criteria read: crest at 2 m, celerity to 8 m; and the one at the seawall.
        for name, style in (("gauge_2m", "-"), ("gauge_8m", ":"), ("gauge_wall", "--")):
            if name in pr:
                ax_g.plot(t, 100 * pr[name], style, lw=0.8, color=f"C{n}", label=f"{label}, {name}")
        if "gauge_apron" in pr:
            ax_a.plot(t, 100 * tr.probe_average(r["outdir"], pr, "gauge_apron", 0.05), label=label)
        if "incident_outdir" in r:
            pi = tr.read_csv(os.path.join(r["incident_outdir"], "probes.csv"))
            ax_a.plot(pi["time"], 100 * tr.probe_average(r["incident_outdir"], pi, "gauge_apron", 0.05), ":",
                      color=ax_a.lines[-1].get_color(), label=f"{label}, without the structure")
        line, = ax_p.plot(t, tr.probe_average(r["outdir"], pr, "p_front", 0.05), label=label)
        bd = tr.read_csv(os.path.join(r["outdir"], "bodies.csv"))
        sel = np.array([b == "structure" for b in bd["body"]])
        ax_f.plot(bd["time"][sel], tr.moving_average(bd["time"][sel], bd["fx"][sel], 0.05), color=line.get_color(),
                  label=label)
    ax_g.set(xlabel="t [s]", ylabel="surface elevation [cm]", title="wave gauges in the flume")
    ax_a.set(xlabel="t [s]", ylabel="depth [cm]", title="inundation depth 5 cm in front of the structure (0.05 s avg.)")
    ax_p.set(xlabel="t [s]", ylabel="pressure [Pa]", title="gauge pressure on the front face (0.05 s avg.)")
    unit = "N/m" if rows and rows[0]["width"] == 1.0 else "N"
    ax_f.set(xlabel="t [s]", ylabel=f"force F_x [{unit}]", title="horizontal force on the structure (0.05 s avg.)")
    Hs = [100 * r["H"] for r in rows]
    ax_ph.plot(Hs, [r["p_peak"] for r in rows], "o-", label="tsunagi, peak of the 0.05 s average")
    ax_ph.set(xlabel="incident wave height H [cm]", ylabel="peak pressure [Pa]",
              title="peak gauge pressure against H (paper Fig. 9)")
    ax_fh.plot(Hs, [r["f_peak"] for r in rows], "o-", label="tsunagi, peak")
    suffix = "_incident" if all("eta_incident" in r for r in rows) else ""
    ax_fh.plot(Hs, [r["f_hydrostatic" + suffix] for r in rows], "v--", label="hydrostatic over h_b: rho g eta^2 B / 2 (eta < h_b), rho g (eta h_b - h_b^2/2) B")
    ax_fh.plot(Hs, [r["f_asakura" + suffix] for r in rows], "^--", label="Asakura rho g (3 eta h_b - h_b^2/2) B")
    ax_fh.set(xlabel="incident wave height H [cm]", ylabel=f"peak force [{unit}]",
              title="peak force against H, eta = " + ("incident inundation depth (no structure)" if suffix
                                                     else "simulated inundation depth"))
    for ax in axs.flat:
        ax.grid(alpha=0.3)
        if ax.lines:
            ax.legend(fontsize="x-small")
    fig.tight_layout()
    out = args.output or os.path.join(args.outdirs[0], "flume.png")
    fig.savefig(out, dpi=90)
    print(f"wrote {out}")
    tr.replay(loads["report"])


if __name__ == "__main__":
    main()
