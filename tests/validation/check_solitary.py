#!/usr/bin/env python3
"""The wave a piston wave maker generates: solitary wave height, celerity, trailing waves.

usage: check_solitary.py OUTDIR --height H --depth h --gauges NAME:X,NAME:X [--known-defect]
Criteria (the issue's): the crest at the first gauge (2.0 m from the paddle) within 5 % of the
target H; the celerity between the two gauges, from the times of their crests, within 3 % of
sqrt(g (h + H)); the trailing oscillation at the first gauge (|eta| more than 2 crest
half-widths after the crest, until the end) below 10 % of H. The crest is the maximum of the
gauge record after a 5-sample moving average (the volume gauge still carries particle noise of
about 0.1 l0); its time is refined by a parabola through the three samples around it.
--known-defect: the current solver is known to miss these criteria (issue: waves decay and
slow down at h/l0 = 20; docs/validation.md): the test then passes while the criteria fail,
and FAILS when they pass, so that the mark is removed when the defect is fixed.
"""
import argparse
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(__file__))
import tsunagi_results as tr

ap = argparse.ArgumentParser()
ap.add_argument("outdir")
ap.add_argument("--height", type=float, required=True)
ap.add_argument("--depth", type=float, required=True)
ap.add_argument("--gauges", required=True)
ap.add_argument("--g", type=float, default=9.81)
ap.add_argument("--known-defect", action="store_true")
args = ap.parse_args()
H, h = args.height, args.depth
pr = tr.read_csv(os.path.join(args.outdir, "probes.csv"))
t = pr["time"]
gauges = [(n, float(x)) for n, x in (item.split(":") for item in args.gauges.split(","))]


def crest(name):
    eta = np.convolve(pr[name], np.ones(5) / 5, mode="same")
    i = int(np.argmax(eta[2:-2])) + 2
    a, b, c = eta[i - 1], eta[i], eta[i + 1]
    denom = a - 2 * b + c
    shift = 0.5 * (a - c) / denom if denom != 0 else 0.0
    dt = t[i + 1] - t[i]
    return b - 0.25 * (a - c) * shift, t[i] + shift * dt, eta


(n1, x1), (n2, x2) = gauges
c1, t1, eta1 = crest(n1)
c2, t2, _ = crest(n2)
celerity = (x2 - x1) / (t2 - t1)
theory = math.sqrt(args.g * (h + H))
k = math.sqrt(3 * H / (4 * h ** 3))
halfwidth = 1.32 / (k * theory)  # sech^2 falls to 1/4 at k x = 1.32
trail = (t > t1 + 2 * halfwidth)
trailing = float(np.max(np.abs(eta1[trail][2:-2]))) if trail.sum() > 4 else float("nan")
print(f"target H = {H} m on h = {h} m: c = sqrt(g (h + H)) = {theory:.4f} m/s")
print(f"  {n1} (x = {x1} m): crest {c1:.5f} m at t = {t1:.4f} s ({100 * (c1 - H) / H:+.1f} % of H)")
print(f"  {n2} (x = {x2} m): crest {c2:.5f} m at t = {t2:.4f} s")
print(f"  celerity {celerity:.4f} m/s ({100 * (celerity - theory) / theory:+.1f} %); trailing |eta| max {trailing:.5f} m "
      f"({100 * trailing / H:.1f} % of H)")
checks = [(abs(c1 - H) / H <= 0.05, "crest at the first gauge within 5 % of H"),
          (abs(celerity - theory) / theory <= 0.03, "celerity within 3 % of sqrt(g (h + H))"),
          (trailing <= 0.10 * H, "trailing oscillation below 10 % of H")]
met = all(ok for ok, _ in checks)
if args.known_defect:
    for ok, text in checks:
        print(("PASS " if ok else "KNOWN DEFECT (not failing) ") + text)
    ok = tr.check(not met, "the known defect is still present (remove --known-defect when this fails)")
else:
    ok = True
    for good, text in checks:
        ok &= tr.check(good, text)
ok &= tr.check(tr.summary(args.outdir)["status"] == "completed", "run completed")
sys.exit(0 if ok else 1)
