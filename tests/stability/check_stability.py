#!/usr/bin/env python3
"""Stability case: a run either completes with its invariants kept, or stops cleanly.

usage: check_stability.py OUTDIR --expect completed|breakdown [--reason REASON] [--log FILE]
       [--allow-removed N] [--courant C] [--body-checks NAME:CHECK[=ARG] ...]
       [--rho 1000] [--g 9.81] [--pending KEY[,KEY...]:NOTE]

--expect completed (exit code 0 was checked by run_case.py):
  * [completed] status "completed", simulated time = end time, a particle file at the end;
  * [finite] no NaN/Inf: every diagnostics.csv value and the last particle file are finite;
  * [mass] the fluid volume error is exactly -removed / N_fluid at every output (particles are
    the mass: one is lost only by leaving the domain, which is counted) and the particle count
    adds up; [removed] at most --allow-removed particles left the domain (default 0);
  * [wall_leak] no fluid particle got into a wall: at every output no fluid centre lies l0/4
    or more deep inside the solid region (the union of the wall and dummy particles' cells of
    side l0; a particle pressed against a wall or resting on a wall top is at most on its
    face). Valid for walls on the lattice (tanks, solids; not moving paddles);
  * [energy] bounded: at every output E(t) <= E0 + W(t) + delta, E = kinetic + potential of
    fluid and bodies (energy_total), W = wave-maker + prescribed work. The scheme dissipates
    (viscosity, collisions e = 0.2, the projection), so without errors E only falls. Two
    known, bounded errors may raise it: (1) the pseudo-compressible fluid's volume floats with
    its mean number-density error eps (diagnostics' compressibility_mean); a volume change eps
    lifts the centre of mass by at most eps (z_c - z_floor), i.e. raises the potential energy
    by eps PE_rel, with PE_rel = rho g V (z_c - z_floor) the fluid's initial potential energy
    above its floor (the lowest fluid particle's face at t = 0); (2) the spurious velocities
    near vertical walls (docs/numerics.md) of up to 10 % of sqrt(g H) carry a kinetic energy of
    1/2 M (0.1)^2 g H = 1 % of M g H/2 = 1 % of PE_rel. Hence
    delta = (eps_max + 0.01) PE_rel, eps_max = the largest compressibility_mean after t = 0
    (capped at 0.05, the compressibility warning level). A blow-up or a wall leak gains
    energy by orders more;
  * [ppe] the PPE converged at every output: relative residual below ten times the solver's
    tolerance (summary.json's ppe_iterations.rtol, -ppe_ksp_rtol; a row reports the last solve
    only) and iterations < 500 (ppe_ksp_max_it);
  * with --courant C (and output.diagnostics_every_step: true, one row per step):
    [dt_ceiling] every dt <= sqrt(C l0 / g), the limiter's value at rest: a dt_max beyond the
    limit is never taken; [dt_rule] every dt <= the limit (u + g dt) dt = C l0 solved for the
    fluid's largest speed u after the previous step (the limiter's own rule, 1e-6 relative);
    [post_courant] no particle moved more than l0 in a step: post-step Courant number <= 1.
--expect breakdown (exit code 5 was checked by run_case.py):
  * status "failed", a breakdown reason (non_finite, velocity_blowup, ppe_diverged,
    all_fluid_lost; --reason requires one), a message that says what (particle id and kind,
    or the solver's reason), where (rank and position) and when (step and time);
  * --log: the captured stderr says "numerical breakdown: MESSAGE" and where the last good
    output is kept;
  * the last good output is kept: summary.json, at least one particle file, every particle
    file and every diagnostics row finite and not later than the breakdown, particles.xmf
    naming the last file, no temporary file left.
Body checks [body] (bodies.csv and the particle files; H_b = the body's height from its
particles at t = 0):
  NAME:floor_rest=Z   rests on the floor at height Z: final centre within 3 l0 of Z + H_b/2,
                      final |vz| < 0.05 m/s, and its lowest face never below Z - l0/2 (it did
                      not go through the floor). "Within a few l0": the floor's pressure
                      holds the body up at a gap of a fraction of l0 (eq. 15 with walls).
  NAME:rises / NAME:sinks   the final centre is more than 2 l0 above / below the initial one.
  NAME:above=Z        its lowest face stays above Z at every output (e.g. never reached the floor).
  NAME:resurfaces     stopped and pushed back: the final centre is more than 2 l0 above its
                      lowest, and not more than 2 l0 above its start (not launched).
  NAME:floats         floats: final centre within 3 l0 of Archimedes' (draft rho_b/rho H_b,
                      water level raised by the draft's volume; from the particles at t = 0 as
                      in check_floating.py). 3 l0: the light and wall cases settle within
                      0.4 l0, but they are still oscillating at the end of these short runs.
  NAME:inside=XMIN,XMAX,ZMIN   at every output all its particle centres satisfy XMIN <= x <=
                      XMAX and z >= ZMIN: no body face went more than l0/2 into a wall.
--pending KEYS:NOTE: the case shows a known, reported defect in the checks KEYS (the names in
brackets above): while one of them fails (and every other check passes) it prints PENDING and
exits 77 (ctest: skipped); once they all pass it FAILS, so that the mark is removed (the
bad_input corpus's convention). Any other failing check fails the test as usual.
"""
import argparse
import glob
import math
import os
import re
import sys

import h5py
import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "validation"))
import tsunagi_results as tr  # noqa: E402

COLUMNS = ("time,wall_time_s,step,dt,compressibility_mean,compressibility_max,divergence_rms,ppe_iterations,"
           "ppe_relative_residual,fluid_volume,fluid_volume_error,kinetic_fluid,potential_fluid,kinetic_bodies,"
           "potential_bodies,energy_total,wave_maker_work,prescribed_work,min_distance_over_l0,max_courant,"
           "particles_removed,imbalance,ghost_fraction").split(",")
BREAKDOWNS = ("non_finite", "velocity_blowup", "ppe_diverged", "all_fluid_lost")
SKIP = 77


def parse_args(argv=None):
    ap = argparse.ArgumentParser()
    ap.add_argument("outdir")
    ap.add_argument("--expect", choices=("completed", "breakdown"), required=True)
    ap.add_argument("--reason", choices=BREAKDOWNS)
    ap.add_argument("--log")
    ap.add_argument("--allow-removed", type=int, default=0)
    ap.add_argument("--courant", type=float)
    ap.add_argument("--body-checks", nargs="*", default=[])
    ap.add_argument("--rho", type=float, default=1000.0)
    ap.add_argument("--g", type=float, default=9.81)
    ap.add_argument("--pending")
    return ap.parse_args(argv)


class Report:
    def __init__(self):
        self.lines = []  # (ok or None, text, key)

    def info(self, text):
        self.lines.append((None, text, ""))

    def check(self, ok, text, key="general"):
        self.lines.append((bool(ok), text, key))
        return bool(ok)

    def failed_keys(self):
        return {k for ok, _, k in self.lines if ok is False}


def load_diagnostics(outdir):
    with open(os.path.join(outdir, "diagnostics.csv")) as f:
        header = f.readline().strip().split(",")
        rows = [line.strip().split(",") for line in f if line.strip()]
    data = {h: np.array([float(r[i]) if i < len(r) else math.nan for r in rows]) for i, h in enumerate(header)}
    return header, data


def particle_arrays(path, fields=("position", "velocity", "pressure", "kind", "body")):
    with h5py.File(path, "r") as h:
        out = {k: h[k][...] for k in fields if k in h}
        out["time"] = float(h.attrs["time"])
        out["dimension"] = int(h.attrs["dimension"]) if "dimension" in h.attrs else 3
    return out


def finite_file(path):
    p = particle_arrays(path, ("position", "velocity", "pressure"))
    return all(np.all(np.isfinite(p[k])) for k in ("position", "velocity", "pressure"))


def fluid_in_walls(p, l0):
    """Indices of fluid particles whose centre lies l0/4 or more inside the union of the wall
    and dummy particles' cells (side l0, centred on the particles, which sit on the lattice)."""
    axes = [0, 2] if p["dimension"] == 2 else [0, 1, 2]
    solid = p["position"][(p["kind"] == 1) | (p["kind"] == 2)][:, axes]
    fluid_idx = np.where(p["kind"] == 0)[0]
    if solid.size == 0 or fluid_idx.size == 0:
        return np.array([], dtype=int)
    cells = np.floor(solid / l0 + 1e-6).astype(np.int64)  # centres at (i + 1/2) l0: cell i
    base = cells.min(axis=0) - 4
    span = cells.max(axis=0) - base + 8

    def code(c):
        c = c - base
        out = np.zeros(c.shape[0], dtype=np.int64)
        for a in range(c.shape[1]):
            out = out * span[a] + c[:, a]
        return out, np.all((c >= 0) & (c < span), axis=1)

    solid_codes = np.unique(code(cells)[0])
    fluid = p["position"][fluid_idx][:, axes]
    deep = np.ones(len(fluid), dtype=bool)
    for offset in np.ndindex(*([3] * len(axes))):
        q = fluid + (np.array(offset) - 1) * 0.25 * l0
        inside = np.zeros(len(q), dtype=bool)
        # A point on a cell face belongs to both cells: try both sides within a tolerance.
        for side in np.ndindex(*([2] * len(axes))):
            c = np.floor(q / l0 + (np.array(side) - 0.5) * 2e-9).astype(np.int64)
            k, valid = code(c)
            inside |= valid & np.isin(k, solid_codes)
        deep &= inside
    return fluid_idx[deep]


def body_index(summary, name):
    names = list(summary.get("bodies", {}).keys())
    return names.index(name) if name in names else None


def check_completed(args, rep, s, header, d, files):
    l0, dim = s["spacing_m"], s["dimension"]
    rep.check(s["status"] == "completed" and s["reason"] == "none",
              f"run completed (status {s['status']}, reason {s['reason']})", "completed")
    rep.check(abs(s["simulated_time"] - s["end_time"]) < 1e-9,
              f"reached the end time {s['end_time']} s (t = {s['simulated_time']:.6g} s)", "completed")
    rep.check(files and abs(files[-1][0] - s["end_time"]) < 1e-9, "a particle file at the end time", "completed")
    bad = [h for h in header if not np.all(np.isfinite(d[h]))]
    rep.check(not bad, "every diagnostics.csv value finite" + (f" (not: {', '.join(bad)})" if bad else ""), "finite")
    rep.check(files and finite_file(files[-1][1]), "last particle file: positions, velocities, pressures finite", "finite")

    # Mass.
    p0 = particle_arrays(files[0][1], ("position", "kind"))
    n0 = int(np.sum(p0["kind"] == 0))
    removed = int(d["particles_removed"][-1])
    rep.info(f"  fluid particles at t = 0: {n0}; particles removed (left the domain): {removed}; "
             f"final fluid volume error {d['fluid_volume_error'][-1]:+.3e}")
    consistent = np.all(np.abs(d["fluid_volume_error"] * n0 + d["particles_removed"]) < 0.5)
    rep.check(consistent, "fluid volume error = -(particles removed) / N_fluid at every output "
                          "(no particle lost uncounted)", "mass")
    rep.check(s["particles_end"] + s["particles_removed"] == s["particles_start"],
              f"particle count: {s['particles_end']} at the end + {s['particles_removed']} removed = "
              f"{s['particles_start']} at the start", "mass")
    rep.check(removed <= args.allow_removed, f"{removed} particles left the domain (allowed {args.allow_removed})",
              "removed")

    # Fluid inside walls.
    leaks = []
    for t, f in files:
        p = particle_arrays(f, ("position", "kind", "id"))
        idx = fluid_in_walls(p, l0)
        if idx.size:
            leaks.append((t, idx.size, p["id"][idx[0]], p["position"][idx[0]]))
    if leaks:
        t, n, pid, x = leaks[0]
        rep.info(f"  fluid inside a wall at {len(leaks)} of {len(files)} outputs, first at t = {t:.4g} s: {n} "
                 f"particle(s), e.g. id {pid} at ({x[0]:.4f}, {x[1]:.4f}, {x[2]:.4f}) m")
    rep.check(not leaks, "no fluid particle inside a wall at any output", "wall_leak")

    # Energy.
    late = d["step"] > 0
    eps = float(min(0.05, np.max(d["compressibility_mean"][late]))) if late.any() else 0.0
    z = p0["position"][p0["kind"] == 0][:, 2]
    z_floor = float(z.min()) - 0.5 * l0
    pe_rel = args.rho * args.g * n0 * l0 ** dim * (float(z.mean()) - z_floor)
    delta = (eps + 0.01) * pe_rel
    E0 = d["energy_total"][0]
    W = d["wave_maker_work"] + d["prescribed_work"]
    excess = d["energy_total"] - E0 - W
    k = int(np.argmax(excess))
    rep.info(f"  energy: E0 = {E0:.5g} J, max E = {np.max(d['energy_total']):.5g} J, final {d['energy_total'][-1]:.5g} J; "
             f"largest E - E0 - W = {excess[k]:+.4g} J at t = {d['time'][k]:.4g} s; bound delta = "
             f"(eps_max {eps:.4f} + 0.01) x PE_rel {pe_rel:.4g} J = {delta:.4g} J")
    rep.check(np.all(excess <= delta), "energy bounded: E(t) <= E0 + W(t) + delta at every output", "energy")

    # PPE.
    res = d["ppe_relative_residual"][late]
    limit = 10 * s["ppe_iterations"]["rtol"]
    rep.check(np.all(res < limit), f"PPE relative residual < {limit:.0e} (10 x the solver's rtol) at every output "
              f"(max {np.max(res) if res.size else 0:.2e})", "ppe")
    rep.check(np.all(d["ppe_iterations"][late] < 500) and s["ppe_iterations"]["max"] < 500,
              f"PPE iterations below the limit 500 (max {s['ppe_iterations']['max']})", "ppe")

    if args.courant is not None:
        check_time_step(args, rep, s, d)


def check_time_step(args, rep, s, d):
    l0, C, g = s["spacing_m"], args.courant, args.g
    steps = d["step"]
    late = steps > 0
    per_step = late.sum() == s["steps"] and np.all(np.diff(steps) == 1)
    rep.check(per_step, f"one diagnostics row per step ({int(late.sum())} rows, {s['steps']} steps): "
                        "output.diagnostics_every_step is on", "dt_rule")
    dt = d["dt"][late]
    ceiling = math.sqrt(C * l0 / g)
    rep.info(f"  dt in [{dt.min():.3e}, {dt.max():.3e}] s; the limiter's ceiling sqrt(C l0 / g) = {ceiling:.3e} s "
             f"(C = {C})")
    rep.check(np.all(dt <= ceiling * (1 + 1e-9)), "every dt at or below the Courant ceiling sqrt(C l0 / g): "
                                                    "dt_max beyond the limit was never taken", "dt_ceiling")
    safe_dt = np.where(d["dt"] > 0, d["dt"], 1.0)
    speed = np.where(d["dt"] > 0, d["max_courant"] * l0 / safe_dt, 0.0)
    u = speed[:-1]
    limit = (-u + np.sqrt(u * u + 4 * g * C * l0)) / (2 * g)
    ratio = d["dt"][1:] / limit
    rep.check(per_step and np.all(ratio <= 1 + 1e-6),
              f"every dt within (u + g dt) dt <= C l0 for the speed after the previous step "
              f"(largest dt / limit {np.max(ratio):.4f})", "dt_rule")
    cmax = d["max_courant"][late]
    j = int(np.argmax(cmax))
    rep.check(cmax[j] <= 1.0, f"post-step Courant number <= 1 at every step (max {cmax[j]:.3f} at step "
                              f"{int(steps[late][j])}, t = {d['time'][late][j]:.4g} s)", "post_courant")


def check_breakdown(args, rep, s, header, d, files):
    outdir = args.outdir
    rep.check(s["status"] == "failed", f"status failed (got {s['status']})", "breakdown")
    want = (args.reason,) if args.reason else BREAKDOWNS
    rep.check(s["reason"] in want, f"breakdown reason '{s['reason']}' (expected {' or '.join(want)})", "breakdown")
    msg = s.get("message", "")
    rep.info(f"  message: {msg}")
    when = re.search(r"step (\d+), t = ([-+0-9.eE]+) s", msg)
    rep.check(when, "the message says when (step and time)", "breakdown")
    if s["reason"] in ("non_finite", "velocity_blowup"):
        rep.check(re.search(r"particle (\d+) \((fluid|wall|dummy|rigid)\) on rank (\d+)", msg),
                  "the message says what (particle id, kind) and on which rank", "breakdown")
        rep.check(re.search(r"at \(([^)]*)\) m", msg), "the message says where (position)", "breakdown")
    t_break = float(when.group(2)) if when else s["simulated_time"]
    # The message prints the time to 6 significant digits: agree to half its last digit.
    printed = when.group(2) if when else "0"
    decimals = len(printed.split(".")[1]) if "." in printed and "e" not in printed.lower() else 6
    rep.check(abs(s["simulated_time"] - t_break) <= 0.5 * 10.0 ** -decimals + 1e-12,
              f"summary.json simulated_time {s['simulated_time']:.6g} s is the breakdown time", "breakdown")
    if args.log:
        log = open(args.log, errors="replace").read()
        rep.check(f"numerical breakdown: {msg}" in log, "stderr: 'numerical breakdown: MESSAGE'", "breakdown")
        rep.check("the last good output is kept in" in log, "stderr says where the last good output is kept",
                  "breakdown")
    rep.check(len(files) >= 1, f"last good output kept: {len(files)} particle files", "last_output")
    bad = [os.path.basename(f) for t, f in files if not finite_file(f) or t > t_break + 1e-12]
    rep.check(files and not bad, "every particle file finite and written before the breakdown" +
              (f" (not: {', '.join(bad)})" if bad else ""), "last_output")
    if files:
        rep.info(f"  last good particle file {os.path.basename(files[-1][1])} at t = {files[-1][0]:.4g} s")
        xmf = os.path.join(outdir, "particles.xmf")
        rep.check(os.path.exists(xmf) and os.path.basename(files[-1][1]) in open(xmf).read(),
                  "particles.xmf lists the last good particle file", "last_output")
    finite = all(np.all(np.isfinite(d[h])) for h in header)
    rep.check(finite and np.all(d["time"] <= t_break + 1e-12),
              f"diagnostics.csv: {len(d['time'])} rows, all finite, none after the breakdown", "last_output")
    tmp = glob.glob(os.path.join(outdir, "*.tmp"))
    rep.check(not tmp, "no temporary file left" + (f" ({', '.join(map(os.path.basename, tmp))})" if tmp else ""),
              "last_output")


def body_checks(args, rep, s, files):
    if not args.body_checks:
        return
    l0 = s["spacing_m"]
    b = tr.read_csv(os.path.join(args.outdir, "bodies.csv"))
    snaps = [particle_arrays(f, ("position", "kind", "body")) for _, f in files]
    for spec in args.body_checks:
        name, _, rest = spec.partition(":")
        check, _, arg = rest.partition("=")
        bi = body_index(s, name)
        if not rep.check(bi is not None, f"body '{name}' exists", "body"):
            continue
        rows = np.array([n == name for n in b["body"]])
        z, vz = b["z"][rows], b["vz"][rows]
        mine = [p["position"][(p["kind"] == 3) & (p["body"] == bi)] for p in snaps]
        first = mine[0]
        H = first[:, 2].max() - first[:, 2].min() + l0
        if check == "floor_rest":
            floor = float(arg)
            lowest = min(m[:, 2].min() for m in mine) - 0.5 * l0
            rep.info(f"  {name}: final centre z = {z[-1]:.5f} m, floor + H_b/2 = {floor + H / 2:.5f} m "
                     f"(difference {(z[-1] - floor - H / 2) / l0:+.2f} l0), final vz = {vz[-1]:+.4f} m/s, "
                     f"lowest face {lowest:.5f} m")
            rep.check(abs(z[-1] - floor - H / 2) <= 3 * l0,
                      f"{name} rests on the floor: centre within 3 l0 of floor + H_b/2", "body")
            rep.check(abs(vz[-1]) < 0.05, f"{name} at rest at the end (|vz| < 0.05 m/s)", "body")
            rep.check(lowest >= floor - 0.5 * l0, f"{name} never went through the floor (lowest face >= floor - l0/2)",
                      "body")
        elif check in ("rises", "sinks"):
            dz = z[-1] - z[0]
            sign = 1 if check == "rises" else -1
            rep.info(f"  {name}: centre z {z[0]:.4f} -> {z[-1]:.4f} m ({dz / l0:+.1f} l0)")
            rep.check(sign * dz > 2 * l0, f"{name} {check} (by more than 2 l0)", "body")
        elif check == "above":
            level = float(arg)
            lowest = min(m[:, 2].min() for m in mine) - 0.5 * l0
            rep.info(f"  {name}: lowest face over the run {lowest:.5f} m (limit {level} m)")
            rep.check(lowest >= level, f"{name} stayed above z = {level} m (lowest face)", "body")
        elif check == "resurfaces":
            k = int(np.argmin(z))
            rep.info(f"  {name}: centre z {z[0]:.4f} m at the start, lowest {z[k]:.4f} m at t = "
                     f"{b['time'][rows][k]:.4g} s, final {z[-1]:.4f} m (vz {vz[-1]:+.3f} m/s)")
            rep.check(z[-1] - z[k] > 2 * l0 and z[-1] <= z[0] + 2 * l0,
                      f"{name} was stopped and pushed back up (final centre more than 2 l0 above its lowest), "
                      f"not launched (not above its start + 2 l0)", "body")
        elif check == "floats":
            rho_b = s["bodies"][name]["density"]
            width = first[:, 0].max() - first[:, 0].min() + l0
            p0 = snaps[0]
            fluid = p0["position"][p0["kind"] == 0]
            wet = np.vstack([fluid, first])
            A_t = wet[:, 0].max() - wet[:, 0].min() + l0
            V_w = len(fluid) * l0 ** s["dimension"]
            draft = rho_b / args.rho * H
            h = (V_w + width * draft) / A_t
            theory = h - draft + 0.5 * H
            rep.info(f"  {name}: final centre z = {z[-1]:.5f} m, Archimedes {theory:.5f} m (water level {h:.4f} m, "
                     f"draft {draft:.4f} m), difference {(z[-1] - theory) / l0:+.2f} l0")
            rep.check(abs(z[-1] - theory) <= 3 * l0, f"{name} floats: centre within 3 l0 of Archimedes", "body")
        elif check == "inside":
            xmin, xmax, zmin = (float(v) for v in arg.split(","))
            lo_x = min(m[:, 0].min() for m in mine)
            hi_x = max(m[:, 0].max() for m in mine)
            lo_z = min(m[:, 2].min() for m in mine)
            rep.info(f"  {name}: particle centres x in [{lo_x:.5f}, {hi_x:.5f}] m, z >= {lo_z:.5f} m over "
                     f"{len(mine)} outputs")
            rep.check(lo_x >= xmin - 1e-12 and hi_x <= xmax + 1e-12 and lo_z >= zmin - 1e-12,
                      f"{name} stayed out of the walls (centres in x [{xmin}, {xmax}], z >= {zmin})", "body")
        else:
            rep.check(False, f"unknown body check '{check}' in '{spec}'", "usage")


def main(argv=None):
    args = parse_args(argv)
    rep = Report()
    outdir = args.outdir
    if rep.check(os.path.exists(os.path.join(outdir, "summary.json")), "summary.json written", "files"):
        s = tr.summary(outdir)
        header, d = load_diagnostics(outdir)
        missing = [c for c in COLUMNS if c not in header]
        rep.check(not missing, f"diagnostics.csv has all {len(COLUMNS)} columns" +
                  (f" (missing {missing})" if missing else ""), "files")
        files = tr.particle_files(outdir)
        if args.expect == "completed":
            check_completed(args, rep, s, header, d, files)
        else:
            check_breakdown(args, rep, s, header, d, files)
        body_checks(args, rep, s, files)
        late = d["step"] > 0
        if late.any():
            dt = d["dt"][late]
            speed = d["max_courant"][late] * s["spacing_m"] / dt
            rep.info(f"  steps {s['steps']}, dt in [{dt.min():.3e}, {dt.max():.3e}] s, largest fluid speed "
                     f"{np.max(speed):.3g} m/s, PPE iterations max {s['ppe_iterations']['max']}, "
                     f"wall {s['wall_time_s']:.1f} s")
    return finish(args, rep)


def finish(args, rep):
    keys, note = set(), ""
    if args.pending:
        k, _, note = args.pending.partition(":")
        keys = set(k.split(","))
    failed = rep.failed_keys()
    for ok, text, key in rep.lines:
        if ok is None:
            print(text)
        elif not ok and key in keys:
            print(f"PENDING [{key}] {text}")
        else:
            tr.check(ok, text)
    if failed - keys:
        return 1
    if keys:
        if failed & keys:
            print(f"PENDING case (known defect, reported in docs/stability.md): {note}")
            return SKIP
        print(f"FAIL the pending checks {sorted(keys)} pass now: remove --pending from this test "
              f"and update docs/stability.md ({note})")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
