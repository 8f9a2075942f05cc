#!/usr/bin/env python3
"""A body held still in still water feels its buoyancy (paper eq. 15, docs/numerics.md).

usage: check_buoyancy.py OUTDIR --still-level H [--start 0.3] [--tolerance 0.01] [--steady 0.03]
The body is fixed; its submerged volume is computed from its particles' extent (each fills an
l0 cell) below the still level H. Archimedes: F_z = rho g V_sub. The simulated vertical fluid
force from bodies.csv is averaged over t >= start. Tolerance 1 % at l0 = h_sub / 10: the
zero-pressure level of MPS sits at the centres of the top particles, l0/2 below the
volume-based still level, which costs 3.5 % at l0 = 0.01 m (measured). The horizontal force
must vanish to 1 % of F_z (the set-up is symmetric). Under the flume's fluid options (the CI
test) the mean depends on the time step more than on l0 (docs/validation_3d.md, "The repaired
test"): -0.15 to -0.28 % at the scene's dt = 1e-3 s, +4.6 % at 2e-3 s, -2.1 % at 5e-4 s.
Still water must stay still: the force's 0.1 s means over t >= start must each lie within
`steady` (3 %) of the buoyancy's value from their overall mean. Plain MPS water heats up and
its force drifts by 10-20 % over a second (docs/validation_3d.md, "The buoyancy test measures a
transient"); with the flume's fluid options the 0.1 s means depart from it by 1-2 %.
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(__file__))
import tsunagi_results as tr

ap = argparse.ArgumentParser()
ap.add_argument("outdir")
ap.add_argument("--still-level", type=float, required=True)
ap.add_argument("--start", type=float, default=0.3)
ap.add_argument("--tolerance", type=float, default=0.01)
ap.add_argument("--steady", type=float, default=0.03)
ap.add_argument("--rho", type=float, default=1000.0)
ap.add_argument("--g", type=float, default=9.81)
args = ap.parse_args()
r = tr.held_body_force(args.outdir, args.still_level, args.start, args.rho, args.g)
plan, submerged, theory, fz, fx, means = (r[k] for k in ("plan", "submerged", "theory", "fz", "fx", "means"))
err = (fz - theory) / theory
print(f"body plan {plan:.4g}, submerged depth {submerged:.4f} m: rho g V_sub = {theory:.3f} N; "
      f"simulated F_z = {fz:.3f} N ({100 * err:+.2f} %), F_x = {fx:.3f} N")
drift = max((abs(m - fz) for m in means), default=float("nan"))
print(f"0.1 s means of F_z from t = {args.start} s: " + " ".join(f"{m:.1f}" for m in means) +
      f" N; largest departure from the mean {drift:.2f} N ({100 * drift / theory:.2f} % of the buoyancy)")
ok = tr.check(abs(err) <= args.tolerance, f"vertical force within {args.tolerance:.0%} of the buoyancy")
ok &= tr.check(len(means) >= 5 and drift <= args.steady * theory,
               f"the force is steady: five or more 0.1 s means, each within {args.steady:.0%} of the buoyancy from their mean")
ok &= tr.check(abs(fx) <= 0.01 * theory, "no net horizontal force")
ok &= tr.check(r["status"] == "completed", "run completed")
sys.exit(0 if ok else 1)
