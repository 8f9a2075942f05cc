#!/usr/bin/env python3
"""The same scene on 1 and on 2 ranks gives the same answer (to the tolerances of the issue).

usage: check_ranks_agree.py WORKDIR CASE
CASE dam_break:   the 2D dam break's surge front (mean x of the five leading particles on the
                 floor: a single particle jitters by about l0, 1 % of the front) and total
                 kinetic energy at t = 0.2 s agree within 0.2 % (measured: front < 0.00001 %,
                 kinetic energy 0.0002 %; positions at most 1.1e-5 m apart, 0.0016 l0);
CASE dam_break_paper: the same under mps.scheme: paper, the plain MPS, within 1 % (measured:
                 front 0.078 %, kinetic energy 0.76 %: the paper's pressure noise amplifies
                 round-off from 1e-13 m at 0.06 s to 7e-5 m at 0.1 s);
CASE floating:   the 2D floating body's settled height (mean over t >= 1.5 s) within 0.5 %;
CASE hydrostatic: the 2D tank's time-averaged probe pressures (t >= 0.3 s) within 0.1 %, under
                 the default numerics (surface particles are PPE rows of the extrapolated
                 free-surface pressure, numbered across ranks); both runs must also read within
                 2 % of rho g (H - z). Under mps.scheme: paper the 0.15 m probe read +1.7 % and
                 with the corrected gradient but P = 0 on the surface particles 3.6 % low (the
                 rho g l0/2 offset, docs/numerics.md "The free-surface pressure");
CASE hydrostatic_paper: the probe pressures within 0.1 % under mps.scheme: paper.
The runs differ only in the order of floating-point sums (halo, reductions, the PPE's
distribution), so any larger difference is a bug in the parallel plumbing. Runs tsunagi
itself ($TSUNAGI_EXE).
"""
import os
import shutil
import subprocess
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(__file__))
import tsunagi_results as tr

work, case = sys.argv[1], sys.argv[2]
root = os.path.join(os.path.dirname(__file__), "..", "..", "input")
exe = os.environ.get("TSUNAGI_EXE", "tsunagi")
scenes = {"dam_break": ("dam_break_2d.yaml", ["time.end=0.2"]),
          "dam_break_paper": ("dam_break_2d.yaml", ["time.end=0.2", "mps.scheme=paper"]),
          "floating": ("floating_body_2d.yaml", ["time.end=2.5", "time.dt_max=2e-3", "output.particles=false"]),
          "hydrostatic": ("hydrostatic_2d.yaml", ["time.dt_max=2e-3", "output.particles=false"]),
          "hydrostatic_paper": ("hydrostatic_2d.yaml", ["output.particles=false", "mps.scheme=paper"])}
# floating and hydrostatic run at dt_max = 2e-3 s, twice their scenes' step, to halve CI time:
# what is compared is the two rank counts (measured 0.040 % and 0.0001 %). The paper's hydrostatic keeps
# 1e-3 s: its still water heats up, and at 2e-3 s the ranks differed by 0.053 % against the 0.1 %
# tolerance (at 1e-3 s 0.089 % with the forward/backward Gauss-Seidel smoother of the PPE's AMG,
# 0.009 % with the symmetric one: docs/performance.md, "Smoother").
scene, sets = scenes[case]
tolerance = 0.002 if case == "dam_break" else 0.01  # the dam break's front and kinetic energy
outs = {}
ok = True
for ranks in (1, 2):
    out = os.path.join(work, f"{case}_np{ranks}")
    shutil.rmtree(out, ignore_errors=True)
    cmd = ["mpirun", "-n", str(ranks), "--oversubscribe", exe, os.path.join(root, scene), "--output", out]
    for kv in sets:
        cmd += ["--set", kv]
    r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    ok &= tr.check(r.returncode == 0, f"{scene} on {ranks} rank(s) completed")
    outs[ranks] = out


def rel(a, b):
    return abs(a - b) / max(abs(a), abs(b), 1e-300)


if case.startswith("dam_break"):
    vals = {}
    for n, out in outs.items():
        t, f = tr.particle_files(out)[-1]
        p = tr.load_particles(f, ("position", "kind"))
        pos = p["position"][p["kind"] == 0]
        floor = np.sort(pos[pos[:, 2] < 3 * tr.summary(out)["spacing_m"], 0])
        front = float(np.mean(floor[-5:]))  # the five leading particles: one alone jitters by ~l0
        d = tr.read_csv(os.path.join(out, "diagnostics.csv"))
        vals[n] = (t, front, d["kinetic_fluid"][-1])
        print(f"  {n} rank(s): t = {t:.4f} s, front x = {front:.5f} m, kinetic energy {d['kinetic_fluid'][-1]:.5f} J")
    ok &= tr.check(abs(vals[1][0] - vals[2][0]) < 1e-12, "same output time")
    for k, what in ((1, "surge front"), (2, "kinetic energy")):
        ok &= tr.check(rel(vals[1][k], vals[2][k]) < tolerance,
                       f"{what} within {100 * tolerance:g} % ({100 * rel(vals[1][k], vals[2][k]):.5f} %)")
elif case == "floating":
    z = {}
    for n, out in outs.items():
        b = tr.read_csv(os.path.join(out, "bodies.csv"))
        z[n] = float(np.mean(b["z"][b["time"] >= 1.5]))
        print(f"  {n} rank(s): settled height {z[n]:.6f} m")
    ok &= tr.check(rel(z[1], z[2]) < 0.005, f"settled heights within 0.5 % ({100 * rel(z[1], z[2]):.4f} %)")
elif case.startswith("hydrostatic"):
    depth = 0.3  # m, the scene's water
    for name, z in (("p_bottom", 0.05), ("p_mid", 0.15)):
        v = {}
        for n, out in outs.items():
            pr = tr.read_csv(os.path.join(out, "probes.csv"))
            v[n] = float(np.mean(pr[name][pr["time"] >= 0.3]))
        print(f"  {name}: {v[1]:.3f} Pa on 1 rank, {v[2]:.3f} Pa on 2 ranks")
        ok &= tr.check(rel(v[1], v[2]) < 0.001, f"{name} within 0.1 % ({100 * rel(v[1], v[2]):.4f} %)")
        if case == "hydrostatic":
            exact = 1000 * 9.81 * (depth - z)
            for n in (1, 2):
                err = (v[n] - exact) / exact
                ok &= tr.check(abs(err) < 0.02, f"{name} on {n} rank(s) within 2 % of rho g (H - z) = {exact:.1f} Pa "
                                                f"({100 * err:+.2f} %)")
sys.exit(0 if ok else 1)
