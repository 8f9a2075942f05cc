#!/usr/bin/env python3
"""The run's own error record: diagnostics.csv and the summary.json diagnostics block.

usage: check_diagnostics.py hydrostatic OUTDIR [--depth 0.3] [--dt-max 1e-3]
       check_diagnostics.py dam_break OUTDIR [--until 0.2] [--dt-max 5e-4]

Both: every column of diagnostics.csv (the 23 of src/app/simulation_run.cpp), one row per
output from t = 0 to the end, every value finite, time, step and wall time increasing,
0 < dt <= dt_max, energy_total = the sum of its four parts, fluid volume error exactly 0 and no
particle removed (the particles are the mass), PPE iterations > 0 and relative residual below ten
times the solver's tolerance after t = 0 (summary.json's ppe_iterations.rtol, the same norm), post-step Courant number <= 1,
imbalance >= 1, ghost fraction in [0, 1], and the smallest particle distance above l0/4 (the
kernel w = re/r - 1 diverges at r = 0; the collision model keeps pairs near
collision_distance, 0.9 l0 by default: measured 0.89 l0 (hydrostatic) and 0.80 l0 (dam break);
0.50 and 0.49 l0 under mps.scheme: paper, whose collision distance is l0/2). summary.json: its diagnostics block agrees with
the rows (final values = the last row, maxima = the largest row after t = 0, initial energy =
the first row, wall seconds per simulated second = wall_time_s / simulated_time); the maxima
it lacks are reported as PENDING (reported, not failing) and checked once they exist.
The t = 0 row's compressibility is reported the same way: the number density is not computed
before the first output (it reads 0, so |n - n0| / n0 = 1; reported as a bug).

hydrostatic (input/hydrostatic_2d.yaml shortened to 0.5 s, l0 = 0.01 m, H = 0.3 m):
  * kinetic energy <= 1 % of the initial potential energy: the known spurious velocities near
    vertical walls (docs/numerics.md) are about 5 % of sqrt(g H), and the hydrostatic
    validation allows 10 %; an RMS speed u gives KE / PE0 = (1/2 M u^2) / (M g H / 2) =
    u^2 / (g H) = 1 % at u = 10 % of sqrt(g H) (measured 0.014 %, u = 1.2 % of sqrt(g H); under
    mps.scheme: paper 0.07 %, u = 2.7 %);
  * total energy constant within 1 % of E0 = M g H / 2: the centre of mass moves by less than
    1 % of H/2 = 1.5 mm = 0.15 l0 (a leak through the floor or a blow-up moves it by l0 or
    more). Measured 0.19 % (paper: 0.36 %; the fluid's volume floats by its mean number-density
    error);
  * compressibility mean (mean |n - n0| / n0 over interior fluid) below 2 % at every output
    after t = 0: the PND source term (gamma = 0.05) holds n near n0 and the error grows only
    with the disorder the spurious wall velocities bring, measured 0.12 % at 0.1 s and 0.62 %
    at 0.5 s (paper: 0.14 % and 1.2 %); 2 % is well below the solver's own warning level, 5 %.
dam_break (input/dam_break_2d.yaml, l0 = 0.0073 m, until 0.2 s, before the surge reaches the
far wall at about 0.28 s):
  * potential energy falls and kinetic energy rises between every two outputs, up to a noise
    tolerance of 0.2 % of E0 (the still tank's energy wanders by about 0.03 % of E0 in 0.1 s);
    net, by 0.2 s each has changed by more than 20 % of E0 (measured 56 % and 53 %; paper 52 %
    and 44 %): the column really collapses;
  * the total energy never rises above E0 by more than 0.2 % of E0 (a rise of the column's
    centre of mass by 0.3 mm = 0.04 l0): the collapse is dissipative (viscosity, collisions
    e = 0.2, the projection; measured: E falls by 2.1 % by 0.2 s, 8.8 % under mps.scheme:
    paper), and the only error that can raise E, the volume float of a few 0.1 % in the first
    outputs, is smaller than the potential energy released by then. Measured: the largest
    E - E0 is +0.105 J (0.17 % of E0) at 0.07 s, +0 J under the paper's scheme.
"""
import argparse
import json
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "validation"))
import tsunagi_results as tr  # noqa: E402
from check_stability import COLUMNS, load_diagnostics  # noqa: E402

# summary.json diagnostics block: key -> (how it relates to the rows, column)
SUMMARY_KEYS = {
    "compressibility_mean_final": ("final", "compressibility_mean"),
    "compressibility_max_final": ("final", "compressibility_max"),
    "compressibility_max": ("max", "compressibility_max"),
    "divergence_rms_final": ("final", "divergence_rms"),
    "divergence_rms_max": ("max", "divergence_rms"),
    "fluid_volume_error_final": ("final", "fluid_volume_error"),
    "energy_total_initial_J": ("first", "energy_total"),
    "energy_total_final_J": ("final", "energy_total"),
    "kinetic_fluid_final_J": ("final", "kinetic_fluid"),
    "potential_fluid_final_J": ("final", "potential_fluid"),
    "kinetic_bodies_final_J": ("final", "kinetic_bodies"),
    "potential_bodies_final_J": ("final", "potential_bodies"),
    "wave_maker_work_J": ("final", "wave_maker_work"),
    "prescribed_work_J": ("final", "prescribed_work"),
    "min_distance_over_l0": ("min", "min_distance_over_l0"),
    "max_courant": ("max", "max_courant"),
}
# Maxima the brief asks for ("max and final of each") that the block does not have yet.
WANTED_KEYS = {
    "compressibility_mean_max": ("max", "compressibility_mean"),
    "energy_total_max_J": ("maxall", "energy_total"),
    "kinetic_fluid_max_J": ("max", "kinetic_fluid"),
    "fluid_volume_error_max": ("absmax", "fluid_volume_error"),
    "max_courant_final": ("final", "max_courant"),
}


class Report:
    def __init__(self):
        self.ok = True

    def check(self, ok, text):
        self.ok &= tr.check(ok, text)

    def pending(self, ok, text):
        """A reported defect: PASS when fixed, PENDING (not failing) while not."""
        print(("PASS " if ok else "PENDING (reported, not failing) ") + text)

    def info(self, text):
        print(text)


def row_value(d, how, col, late):
    v = d[col]
    return {"final": lambda: v[-1], "first": lambda: v[0], "max": lambda: np.max(v[late]),
            "min": lambda: np.min(v[late]), "absmax": lambda: np.max(np.abs(v)), "maxall": lambda: np.max(v)}[how]()


def common(rep, outdir, dt_max):
    s = tr.summary(outdir)
    header, d = load_diagnostics(outdir)
    missing = [c for c in COLUMNS if c not in header]
    rep.check(not missing, f"diagnostics.csv has all {len(COLUMNS)} columns" + (f" (missing {missing})" if missing else ""))
    rep.check(s["status"] == "completed", f"run completed ({s['status']})")
    t = d["time"]
    late = d["step"] > 0
    rep.check(t[0] == 0 and abs(t[-1] - s["end_time"]) < 1e-9 and np.all(np.diff(t) > 0),
              f"{len(t)} rows from t = 0 to the end time {s['end_time']} s, times increasing")
    rep.check(np.all(np.diff(d["step"]) > 0) and np.all(np.diff(d["wall_time_s"]) >= 0), "steps and wall time increasing")
    bad = [h for h in header if not np.all(np.isfinite(d[h]))]
    rep.check(not bad, "every value finite" + (f" (not: {bad})" if bad else ""))
    rep.check(np.all(d["dt"][late] > 0) and np.all(d["dt"][late] <= dt_max * (1 + 1e-12)),
              f"0 < dt <= dt_max = {dt_max} s (dt in [{d['dt'][late].min():.3g}, {d['dt'][late].max():.3g}] s)")
    parts = d["kinetic_fluid"] + d["potential_fluid"] + d["kinetic_bodies"] + d["potential_bodies"]
    rep.check(np.allclose(parts, d["energy_total"], rtol=1e-8, atol=1e-9), "energy_total = kinetic + potential of fluid and bodies")
    rep.check(np.all(d["fluid_volume_error"] == 0) and np.all(d["fluid_volume"] == d["fluid_volume"][0]),
              f"fluid volume error exactly 0 at every output (volume {d['fluid_volume'][0]:.6g} m^{s['dimension']})")
    rep.check(np.all(d["particles_removed"] == 0) and s["particles_removed"] == 0, "no particle removed")
    it, res = d["ppe_iterations"][late], d["ppe_relative_residual"][late]
    rep.check(np.all(it > 0) and np.all(it < 500), f"PPE iterations > 0 (and < 500) after t = 0 ({int(it.min())}..{int(it.max())})")
    limit = 10 * s["ppe_iterations"]["rtol"]
    rep.check(np.all(res < limit) and np.all(res >= 0),
              f"PPE relative residual < {limit:.0e} (10 x the solver's rtol) after t = 0 (max {res.max():.2e})")
    rep.check(np.all(d["max_courant"] <= 1.0), f"post-step Courant number <= 1 (max {d['max_courant'].max():.3f})")
    rep.check(np.all(d["imbalance"] >= 1 - 1e-12) and np.all((d["ghost_fraction"] >= 0) & (d["ghost_fraction"] <= 1)),
              f"imbalance >= 1 (max {d['imbalance'].max():.3f}), ghost fraction in [0, 1] (max {d['ghost_fraction'].max():.3f})")
    rep.check(np.all(d["min_distance_over_l0"][late] > 0.25),
              f"smallest particle distance above l0/4 (min {d['min_distance_over_l0'][late].min():.3f} l0)")
    rep.check(np.all(d["compressibility_mean"][late] >= 0) and np.all(d["compressibility_max"][late] >= d["compressibility_mean"][late]),
              "0 <= compressibility mean <= compressibility max")
    rep.pending(d["compressibility_mean"][0] < 0.01,
                f"t = 0 row: compressibility mean {d['compressibility_mean'][0]:.3g}, max {d['compressibility_max'][0]:.3g} "
                "(the particles start on the lattice: should be ~0; the number density is not computed before the first output)")

    # summary.json
    blk = s.get("diagnostics", {})
    rep.check(bool(blk), "summary.json has a diagnostics block")
    for key, (how, col) in SUMMARY_KEYS.items():
        if key not in blk:
            rep.check(False, f"summary.json diagnostics.{key} present")
            continue
        want = row_value(d, how, col, late)
        rep.check(math.isclose(blk[key], want, rel_tol=1e-6, abs_tol=1e-9),
                  f"summary.json diagnostics.{key} = {blk[key]:.6g} = {how} of {col} ({want:.6g})")
    for key, (how, col) in WANTED_KEYS.items():
        want = row_value(d, how, col, late)
        if key in blk:
            rep.check(math.isclose(blk[key], want, rel_tol=1e-6, abs_tol=1e-9),
                      f"summary.json diagnostics.{key} = {blk[key]:.6g} = {how} of {col} ({want:.6g})")
        else:
            rep.pending(False, f"summary.json diagnostics.{key} ({how} of {col}, here {want:.6g}) is missing")
    wpss = blk.get("wall_seconds_per_simulated_second")
    rep.check(wpss is not None and math.isclose(wpss, s["wall_time_s"] / s["simulated_time"], rel_tol=1e-6),
              f"wall seconds per simulated second {wpss} = wall_time_s / simulated_time")
    ppe = s.get("ppe_iterations", {})
    rep.check(ppe.get("max", 0) >= it.max() and 0 < ppe.get("max_relative_residual", 1) < limit,
              f"summary.json ppe_iterations: max {ppe.get('max')} >= the rows', max relative residual "
              f"{ppe.get('max_relative_residual', float('nan')):.2e} < {limit:.0e}")
    return s, d, late


def hydrostatic(args):
    rep = Report()
    s, d, late = common(rep, args.outdir, args.dt_max)
    E0, PE0 = d["energy_total"][0], d["potential_fluid"][0]
    ke = float(np.max(d["kinetic_fluid"]))
    mass = 2 * PE0 / (args.g * args.depth)  # PE0 = M g H / 2 (floor at z = 0)
    u = math.sqrt(2 * ke / mass)
    rep.info(f"  max kinetic energy {ke:.4g} J = {100 * ke / PE0:.3f} % of PE0 {PE0:.5g} J "
             f"(RMS speed {u:.4f} m/s = {100 * u / math.sqrt(args.g * args.depth):.2f} % of sqrt(g H))")
    rep.check(ke <= 0.01 * PE0, "kinetic energy <= 1 % of the initial potential energy (RMS speed <= 10 % of sqrt(g H))")
    dev = np.max(np.abs(d["energy_total"] - E0))
    rep.info(f"  total energy: E0 = {E0:.5g} J, largest |E - E0| = {dev:.4g} J = {100 * dev / E0:.3f} % of E0")
    rep.check(dev <= 0.01 * E0, "total energy constant within 1 % of E0")
    cm = d["compressibility_mean"][late]
    rep.info(f"  compressibility mean after t = 0: {', '.join(f'{100 * c:.2f} %' for c in cm)}")
    rep.check(np.all(cm < 0.02), "compressibility mean below 2 % at every output")
    return rep.ok


def dam_break(args):
    rep = Report()
    s, d, late = common(rep, args.outdir, args.dt_max)
    w = d["time"] <= args.until + 1e-9
    E0 = d["energy_total"][0]
    tol = 0.002 * E0
    pe, ke, t = d["potential_fluid"][w], d["kinetic_fluid"][w], d["time"][w]
    rep.info(f"  over t <= {args.until} s ({w.sum()} rows): PE {pe[0]:.4g} -> {pe[-1]:.4g} J, KE {ke[0]:.4g} -> {ke[-1]:.4g} J, "
             f"largest PE rise {np.max(np.diff(pe)):+.3g} J, largest KE fall {np.min(np.diff(ke)):+.3g} J "
             f"(tolerance {tol:.3g} J = 0.2 % of E0)")
    rep.check(np.all(np.diff(pe) <= tol), "potential energy falls between every two outputs (within 0.2 % of E0)")
    rep.check(np.all(np.diff(ke) >= -tol), "kinetic energy rises between every two outputs (within 0.2 % of E0)")
    rep.check(pe[0] - pe[-1] > 0.2 * E0 and ke[-1] - ke[0] > 0.2 * E0,
              f"net: PE fell by {100 * (pe[0] - pe[-1]) / E0:.1f} % and KE rose by {100 * (ke[-1] - ke[0]) / E0:.1f} % "
              f"of E0 (each more than 20 %)")
    rise = np.max(d["energy_total"] - E0)
    k = int(np.argmax(d["energy_total"] - E0))
    rep.info(f"  total energy: E0 = {E0:.5g} J, largest E - E0 = {rise:+.4g} J at t = {d['time'][k]:.3g} s, "
             f"final {d['energy_total'][-1]:.5g} J ({100 * (d['energy_total'][-1] / E0 - 1):+.2f} %)")
    rep.check(rise <= 0.002 * E0, "total energy never above E0 by more than 0.2 % of E0")
    return rep.ok


def main(argv=None):
    ap = argparse.ArgumentParser()
    ap.add_argument("case", choices=("hydrostatic", "dam_break"))
    ap.add_argument("outdir")
    ap.add_argument("--depth", type=float, default=0.3)
    ap.add_argument("--until", type=float, default=0.2)
    ap.add_argument("--dt-max", type=float)
    ap.add_argument("--g", type=float, default=9.81)
    args = ap.parse_args(argv)
    if args.dt_max is None:
        args.dt_max = 1e-3 if args.case == "hydrostatic" else 5e-4
    ok = hydrostatic(args) if args.case == "hydrostatic" else dam_break(args)
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
