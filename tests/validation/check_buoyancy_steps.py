#!/usr/bin/env python3
"""A fixed body's still-water force converges with the time step (issue #31, item 5) under
mps.body_face_correction: input/buoyancy_2d.yaml at l0 = 0.005 m (a draft of 10 l0), 1 rank,
run to t = 3.3 s at dt = 2e-3, 1e-3 and 5e-4 s (the force in bodies.csv every step), the mean
F_z over 0.3-3.3 s of each against rho g V_sub.

usage: check_buoyancy_steps.py OUTDIR   (runs $TSUNAGI_EXE three times, about 3 min on 1 core)

Criteria: the three means within 1 % of the buoyancy of each other (the issue's; measured 0.29
points: +1.10 / +0.81 / +0.91 %, against 6.9 points, +3.76 / -0.75 / -3.17 %, without the
correction), and each within 2 % of the buoyancy: what is left is the face's first-order
spatial error, about 0.35 l0 / h_sub at most (3.5 % at a draft of 10 l0; measured +0.8 to +1.1 %).
The 3.3 s mean, not the 1.3 s of validation.buoyancy_fixed_body_2d: the force's 0.1 s means
wander by +-1.5 N (1.5 %), which a 1 s mean resolves to about 0.5 %, the size of the spread
being checked (docs/validation_3d.md, the buoyancy test).
"""
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(__file__))
import tsunagi_results as tr

out = sys.argv[1]
exe = os.environ.get("TSUNAGI_EXE", "tsunagi")
scene = os.path.join(os.path.dirname(__file__), "..", "..", "input", "buoyancy_2d.yaml")
means = {}
ok = True
for dt in (2e-3, 1e-3, 5e-4):
    d = os.path.join(out, f"dt_{dt:g}")
    cmd = ["mpirun", "-n", "1", "--oversubscribe", exe, scene, "--output", d, "--set", "spacing=0.005",
           "--set", "time.end=3.3", "--set", f"time.dt_max={dt!r}", "--set", f"time.bodies_interval={dt!r}",
           "--set", "time.output_interval=3.3", "--set", "mps.body_face_correction=true"]
    print("+", " ".join(cmd), flush=True)
    if subprocess.call(cmd, stdout=subprocess.DEVNULL) != 0:
        ok &= tr.check(False, f"dt = {dt:g} s: the run completes")
        continue
    r = tr.held_body_force(d, still_level=0.15, start=0.3)
    means[dt] = (r["fz"] - r["theory"]) / r["theory"]
    print(f"dt = {dt:g} s: F_z = {r['fz']:.3f} N against rho g V_sub = {r['theory']:.3f} N ({100 * means[dt]:+.2f} %)")
    ok &= tr.check(abs(means[dt]) <= 0.02, f"dt = {dt:g} s: the mean within 2 % of the buoyancy")
if len(means) == 3:
    spread = max(means.values()) - min(means.values())
    ok &= tr.check(spread <= 0.01, f"the three means within 1 % of the buoyancy of each other "
                                   f"(spread {100 * spread:.2f} points)")
sys.exit(0 if ok else 1)
