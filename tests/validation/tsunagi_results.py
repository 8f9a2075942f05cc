"""Reading tsunagi outputs (particle files, CSVs, summary.json) for validation checks."""
import csv
import functools
import glob
import json
import math
import os

import h5py
import numpy as np


def particle_files(outdir):
    files = sorted(glob.glob(os.path.join(outdir, "particles_*.h5")))
    out = []
    for f in files:
        with h5py.File(f, "r") as h:
            out.append((float(h.attrs["time"]), f))
    return out


def load_particles(path, fields=("position", "kind")):
    with h5py.File(path, "r") as h:
        return {k: h[k][...] for k in fields}


def read_csv(path):
    """A CSV as columns; an archived PATH.gz is read when PATH itself is not there."""
    if not os.path.exists(path) and os.path.exists(path + ".gz"):
        import gzip
        with gzip.open(path + ".gz", "rt") as f:
            rows = list(csv.DictReader(f))
    else:
        with open(path) as f:
            rows = list(csv.DictReader(f))
    cols = {}
    for r in rows:
        for k, v in r.items():
            cols.setdefault(k, []).append(v)
    def num(v):
        try:
            return float(v)
        except ValueError:
            return v
    return {k: np.array([num(x) for x in v]) if all(isinstance(num(x), float) for x in v) else v
            for k, v in cols.items()}


def summary(outdir):
    with open(os.path.join(outdir, "summary.json")) as f:
        return json.load(f)


def reference_table(path):
    rows = [l for l in open(path) if l.strip() and not l.startswith("#")]
    header = rows[0].strip().split(",")
    data = np.array([[float(x) for x in r.split(",")] for r in rows[1:]])
    return {h: data[:, i] for i, h in enumerate(header)}


def check(ok, message):
    print(("PASS " if ok else "FAIL ") + message)
    return bool(ok)


# ---------------------------------------------------------------------------------------
# The checkers' computations, shared by tests/validation/check_*.py (which print the report
# and set the exit code) and scripts/validate (which sweeps resolutions and rank counts).
# Each returns a dict with "error" (the case's headline error, relative unless stated),
# "tolerance", and "report": the checker's output in order, a list of (ok, text) where ok is
# None for an information line and True/False for a PASS/FAIL check.


def replay(report):
    """Print a report as the checkers do; True if every check passed."""
    ok = True
    for flag, text in report:
        if flag is None:
            print(text)
        else:
            ok &= check(flag, text)
    return ok


def passed(report):
    return all(flag for flag, _ in report if flag is not None)


def parse_probes(spec):
    """'NAME:Z,NAME:Z' -> [(name, z)]."""
    out = []
    for item in spec.split(","):
        name, z = item.split(":")
        out.append((name, float(z)))
    return out


def held_body_force(outdir, still_level, start=0.3, rho=1000.0, g=9.81):
    """A fixed body in still water (check_buoyancy.py): rho g V_sub from the body's particles
    (each fills an l0 cell) below `still_level`, the mean F_z and F_x from bodies.csv over
    t >= start, and the 0.1 s means of F_z. Returns a dict of those."""
    s = summary(outdir)
    l0, dim = s["spacing_m"], s["dimension"]
    p = load_particles(particle_files(outdir)[0][1], ("position", "kind"))
    body = p["position"][p["kind"] == 3]
    axes = [0, 2] if dim == 2 else [0, 1, 2]
    ext = {k: (body[:, k].min() - 0.5 * l0, body[:, k].max() + 0.5 * l0) for k in axes}
    plan = float(np.prod([ext[k][1] - ext[k][0] for k in axes[:-1]]))
    submerged = max(0.0, min(still_level, ext[2][1]) - ext[2][0])
    b = read_csv(os.path.join(outdir, "bodies.csv"))
    late = b["time"] >= start
    t, f = b["time"][late], b["fz"][late]
    edges = np.arange(start, t[-1] + 1e-9, 0.1) if t.size else np.array([])
    windows = [(t >= a) & (t < a + 0.1) for a in edges[:-1]]
    return {"plan": plan, "submerged": submerged, "theory": rho * g * plan * submerged,
            "fz": float(np.mean(f)), "fx": float(np.mean(b["fx"][late])),
            "means": [float(np.mean(f[w])) for w in windows if w.any()], "status": s["status"]}


def hydrostatic(outdir, depth, probes, start=0.3, tolerance=0.03, rho=1000.0, g=9.81, gauge="level"):
    """Time-averaged probe pressures against rho g (H - z); error = max |relative error|."""
    if isinstance(probes, str):
        probes = parse_probes(probes)
    s = summary(outdir)
    pr = read_csv(os.path.join(outdir, "probes.csv"))
    late = pr["time"] >= start
    report = [(s["status"] == "completed", "run completed")]
    errors, rows = [], []
    for name, z in probes:
        theory = rho * g * (depth - z)
        sim = float(np.mean(pr[name][late]))
        err = (sim - theory) / theory
        errors.append(abs(err))
        rows.append({"name": name, "z": z, "simulated": sim, "theory": theory, "error": err})
        report.append((None, f"  {name}: z = {z} m, simulated {sim:.1f} Pa, rho g (H - z) = {theory:.1f} Pa, error {100 * err:+.2f} %"))
        report.append((abs(err) <= tolerance, f"{name} within {tolerance:.0%} of hydrostatic"))
    level = None
    if gauge in pr:
        level = float(np.nanmean(pr[gauge][late]))
        # One particle layer: the gauge counts particles around its line, and in the narrow 3D
        # tank the surface dips in the middle by up to about 0.7 l0 (near-wall effects).
        report.append((abs(level - depth) < s["spacing_m"], f"water level {level:.4f} m within l0 of {depth} m"))
    d = read_csv(os.path.join(outdir, "diagnostics.csv"))
    mass = rho * d["fluid_volume"][-1]
    rms_speed = math.sqrt(2 * float(np.max(d["kinetic_fluid"])) / mass)
    report.append((rms_speed < 0.10 * math.sqrt(g * depth),
                   f"fluid near rest: max RMS speed {rms_speed:.4f} m/s = "
                   f"{100 * rms_speed / math.sqrt(g * depth):.1f} % of sqrt(g H) (limit 10 %)"))
    report.append((s["particles_removed"] == 0, "no particle lost"))
    report.append((None, f"max probe error {100 * max(errors):.2f} %"))
    return {"error": max(errors), "tolerance": tolerance, "probes": rows, "level": level,
            "rms_speed": rms_speed, "report": report}


def dam_break_front(outdir, a=0.146, g=9.81, vertical=2):
    """Surge front (T, Z) from the particle files: Z = (max x of fluid within 3 l0 of the
    floor + l0/2) / a, T = t sqrt(2 g / a)."""
    l0 = summary(outdir)["spacing_m"]
    T, Z = [], []
    for t, f in particle_files(outdir):
        p = load_particles(f)
        fluid = p["kind"] == 0
        pos = p["position"][fluid]
        near_floor = pos[:, vertical] < 3 * l0
        if not near_floor.any():
            continue
        T.append(t * math.sqrt(2 * g / a))
        Z.append((pos[near_floor, 0].max() + 0.5 * l0) / a)
    return np.array(T), np.array(Z)


def dam_break(outdir, a=0.146, g=9.81, tolerance=0.10, vertical=2, reference=None):
    """RMS relative front error against Martin & Moyce over 0.8 <= T <= 3.3, with the best
    time shift 0 <= dT <= 0.3; error = shifted RMS, also "unshifted" and "shift"."""
    if reference is None:
        reference = os.path.join(os.path.dirname(os.path.abspath(__file__)), "martin_moyce_1952.csv")
    ref = reference_table(reference)
    s = summary(outdir)
    T, Z = dam_break_front(outdir, a, g, vertical)
    window = (ref["T"] >= 0.8) & (ref["T"] <= 3.3)

    def rms_error(shift):
        zs = np.interp(ref["T"][window] - shift, T, Z)
        rel = (zs - ref["Z"][window]) / ref["Z"][window]
        return float(np.sqrt(np.mean(rel ** 2))), zs

    unshifted, _ = rms_error(0.0)
    shifts = np.linspace(0.0, 0.3, 61)
    best = min(shifts, key=lambda d: rms_error(d)[0])
    rms, zs = rms_error(best)
    report = []
    for tt, zr, z in zip(ref["T"][window], ref["Z"][window], zs):
        report.append((None, f"  T = {tt:4.2f}  Z_ref = {zr:4.2f}  Z_sim(T - {best:.3f}) = {z:5.3f}"))
    report.append((None, f"RMS relative error {unshifted:.4f} without shift; {rms:.4f} with the best shift dT = {best:.3f} "
                         f"(tolerance {tolerance}) over 0.8 <= T <= 3.3"))
    report.append((rms <= tolerance, f"dam break surge front within {tolerance:.0%} RMS of Martin & Moyce"))
    report.append((s["status"] == "completed", "run completed"))
    return {"error": rms, "tolerance": tolerance, "unshifted": unshifted, "shift": float(best),
            "T": T, "Z": Z, "report": report}


def _row_at(t, column, time):
    i = int(np.argmin(abs(t - time)))
    assert abs(t[i] - time) < 1e-9, f"no row at t = {time}"
    return column[i]


RIGID_TRANSLATION_TOLERANCE = 1e-6  # relative
RIGID_ROTATION_TOLERANCE = 1e-6     # rad


def rigid_translation(outdir):
    """Paper case 1: displacement and speed at t = 2 and 5 s; error = max relative error."""
    b = read_csv(os.path.join(outdir, "bodies.csv"))
    t = b["time"]
    report = [(summary(outdir)["status"] == "completed", "run completed")]
    at = lambda name, time: _row_at(t, b[name], time)
    x0, y0, z0 = b["x"][0], b["y"][0], b["z"][0]
    worst = 0.0
    for time, dx, v in ((2.0, 2.0, 2.0), (5.0, 8.0, 2.0)):
        ex = (at("x", time) - x0 - dx) / dx
        ev = (at("vx", time) - v) / v
        worst = max(worst, abs(ex), abs(ev))
        report.append((None, f"  t = {time}: x - x0 = {at('x', time) - x0:.12f} m (theory {dx}), vx = {at('vx', time):.12f} m/s"))
        report.append((abs(ex) < RIGID_TRANSLATION_TOLERANCE and abs(ev) < RIGID_TRANSLATION_TOLERANCE,
                       f"t = {time} s: displacement and speed within 1e-6 relative"))
    drift = max(np.max(abs(b["y"] - y0)), np.max(abs(b["z"] - z0)), np.max(abs(b["vy"])), np.max(abs(b["vz"])))
    report.append((drift < 1e-12, f"no motion in y and z (max {drift:.1e})"))
    return {"error": float(worst), "tolerance": RIGID_TRANSLATION_TOLERANCE, "drift": float(drift), "report": report}


def rigid_rotation(outdir):
    """Paper case 2: angle from the quaternion against theory at every output; error = max
    angle error [rad] ("relative": divided by the angle turned at the end)."""
    b = read_csv(os.path.join(outdir, "bodies.csv"))
    t = b["time"]
    report = [(summary(outdir)["status"] == "completed", "run completed")]
    at = lambda name, time: _row_at(t, b[name], time)
    alpha, t1 = math.pi, 2.0
    theory = np.where(t <= t1, 0.5 * alpha * t ** 2, 0.5 * alpha * t1 ** 2 + alpha * t1 * (t - t1))
    angle = 2 * np.arctan2(b["qz"], b["qw"])
    diff = np.angle(np.exp(1j * (angle - theory)))
    report.append((None, f"  max angle error {np.max(abs(diff)):.2e} rad; omega_z at 5 s = {at('wz', 5.0):.12f} rad/s"))
    report.append((np.max(abs(diff)) < RIGID_ROTATION_TOLERANCE, "rotation angle within 1e-6 rad of theory at every output"))
    report.append((abs(at("wz", 5.0) - 2 * math.pi) < 1e-9, "free rotation at 2 pi rad/s"))
    files = particle_files(outdir)
    p0 = load_particles(files[0][1], ("position", "id"))
    centre0 = np.array([b["x"][0], b["y"][0], b["z"][0]])
    arm0 = p0["position"] - centre0
    k = int(np.argmin(np.linalg.norm(arm0 - np.array([0.05, 0, 0]), axis=1)))
    pid = p0["id"][k]
    report.append((np.linalg.norm(arm0[k] - [0.05, 0, 0]) < 1e-12, "a particle sits at (0.05, 0, 0) from the centre"))
    worst, xs = 0.0, []
    for time, f in files:
        p = load_particles(f, ("position", "id"))
        x = p["position"][p["id"] == pid][0]
        i = int(np.argmin(abs(t - time)))
        r = np.linalg.norm(x - [b["x"][i], b["y"][i], b["z"][i]])
        worst = max(worst, abs(r - 0.05))
        xs.append(x[0] - b["x"][i])
    report.append((None, f"  radius error max {worst:.2e} m; x - x_c in [{min(xs):.4f}, {max(xs):.4f}] m"))
    report.append((worst < 1e-9, "particle keeps its radius to 1e-9 m (the body does not deform)"))
    report.append((min(xs) > -0.05 - 1e-9 and max(xs) < 0.05 + 1e-9, "x of the particle stays within +-0.05 m"))
    max_diff = float(np.max(abs(diff)))
    return {"error": max_diff, "tolerance": RIGID_ROTATION_TOLERANCE, "relative": max_diff / float(theory[-1]),
            "radius_error": float(worst), "report": report}


def floating(outdir, tolerance=0.02, settle_from=1.5, fluid_density=1000.0, offset_l0=None, shape="box"):
    """Settled centre height against Archimedes with the water-level rise (reference from the
    particles at t = 0); error = |simulated - theory| / theory ("signed_error" keeps the sign);
    "offset_l0" is simulated - theory in spacings, checked against `offset_l0` when given.
    shape "sphere" (3D): the body is a sphere of its particles' volume V_p = N l0^3, radius
    R = (3 V_p / 4 pi)^(1/3); its draft d solves the cap fraction d^2 (3R - d) / (4 R^3) =
    rho_b / rho_w, the water level rises by rho_b / rho_w V_p over the tank's plan, and the
    centre is h - d + R (at 500 kg/m^3 the level itself)."""
    s = summary(outdir)
    l0, dim = s["spacing_m"], s["dimension"]
    t0, f0 = particle_files(outdir)[0]
    p = load_particles(f0, ("position", "kind", "body"))
    pos, kind = p["position"], p["kind"]
    fluid, body = pos[kind == 0], pos[kind == 3]
    axes = [0, 2] if dim == 2 else [0, 1, 2]
    horiz = axes[:-1]
    vol = l0 ** dim
    V_w = len(fluid) * vol
    lo = {k: body[:, k].min() - 0.5 * l0 for k in axes}
    hi = {k: body[:, k].max() + 0.5 * l0 for k in axes}
    H_b = hi[2] - lo[2]
    # Plan areas from the particle lattice: body footprint and the wet region (fluid and body
    # columns at the water surface level).
    A_b = np.prod([hi[k] - lo[k] for k in horiz])
    wet = np.vstack([fluid, body])
    A_t = np.prod([wet[:, k].max() - wet[:, k].min() + l0 for k in horiz])
    b = read_csv(os.path.join(outdir, "bodies.csv"))
    rho_b = next(iter(s["bodies"].values()))["density"]
    if shape == "sphere":
        V_p = len(body) * vol
        R = (3 * V_p / (4 * np.pi)) ** (1 / 3)
        frac = rho_b / fluid_density
        a, c = 0.0, 2 * R  # bisection on the cap fraction, monotone in d
        for _ in range(80):
            m = 0.5 * (a + c)
            a, c = (m, c) if m * m * (3 * R - m) / (4 * R ** 3) < frac else (a, m)
        d = 0.5 * (a + c)
        h = (V_w + frac * V_p) / A_t
        theory = h - d + R
        H_b = 2 * R
    else:
        d = rho_b / fluid_density * H_b
        h = (V_w + A_b * d) / A_t
        theory = h - d + 0.5 * H_b
    t = b["time"]
    z = b["z"]
    settled = z[t >= settle_from]
    sim = float(np.mean(settled))
    err = (sim - theory) / theory
    report = [
        (None, f"rho_b = {rho_b:.0f} kg/m^3, l0 = {l0} m, H_b = {H_b:.4f} m, water {V_w:.6g} m^{dim}, "
               f"tank plan {A_t:.5g}, body plan {A_b:.5g}"),
        (None, f"theory centre {theory:.5f} m (water level {h:.5f} m, draft {d:.5f} m); simulated {sim:.5f} m "
               f"(mean over t >= {settle_from} s, std {np.std(settled):.2e}); error {100 * err:+.3f} %"),
        (abs(err) <= tolerance, f"settled height within {tolerance:.1%} of Archimedes"),
        (s["status"] == "completed", "run completed"),
    ]
    offset = (sim - theory) / l0
    if offset_l0 is not None:
        report.insert(2, (None, f"offset from Archimedes {offset:+.3f} l0"))
        report.insert(4, (abs(offset) <= offset_l0, f"settled height within {offset_l0} l0 of Archimedes"))
    return {"error": abs(err), "signed_error": err, "tolerance": tolerance, "theory": theory, "simulated": sim,
            "density": rho_b, "offset_l0": offset, "report": report}


def moving_average(t, v, window, centred=False):
    """Average over `window` seconds of a record sampled every step: trailing over
    (t_i - window, t_i] (the paper's 0.05 s pressure averages), or centred over
    [t_i - window/2, t_i + window/2] (to locate a crest). A window of time, not of samples:
    the solver's step shrinks where the flow is fast (at the flume's impact by 40 %), so a
    fixed number of samples would average over less time exactly there. Each sample weighs the
    step that led to it, t_i - t_(i-1), as the solver's own probe windows do; near the ends of
    the record the centred window holds what there is."""
    t = np.asarray(t, dtype=float)
    v = np.asarray(v, dtype=float)
    if len(t) < 2:
        return v.copy()
    w = np.diff(t, prepend=t[0] - (t[1] - t[0]))
    cw = np.concatenate(([0.0], np.cumsum(w)))
    cvw = np.concatenate(([0.0], np.cumsum(v * w)))
    eps = 1e-12 * max(1.0, abs(float(t[-1])))
    if centred:
        lo = np.searchsorted(t, t - 0.5 * window - eps, side="left")
        hi = np.searchsorted(t, t + 0.5 * window + eps, side="right")
    else:
        lo = np.searchsorted(t, t - window + eps, side="right")
        hi = np.arange(1, len(t) + 1)
    return (cvw[hi] - cvw[lo]) / (cw[hi] - cw[lo])


@functools.lru_cache(maxsize=None)
def _solver_windows(outdir):
    """{probe name: the solver's averaging window in s} from the run's scene (0: none); parsed
    once per run, as the loads, the incident runs and the plots all ask for it."""
    import yaml
    scene = yaml.safe_load(scene_text(outdir) or "{}") or {}
    return {spec["name"]: float(spec.get("window", 0.0) or 0.0)
            for spec in scene.get("probes") or [] if isinstance(spec, dict) and "name" in spec}


def probe_average(outdir, probes, name, window):
    """The `window` s trailing average of probe `name` of a run: as probes.csv holds it when the
    scene already has the solver average that probe over the same window (`window:` of a
    pressure probe), else averaged here. Another solver window is an error, not a silent
    average of an average."""
    solver_window = _solver_windows(outdir).get(name, 0.0)
    if solver_window == 0.0:
        return moving_average(probes["time"], probes[name], window)
    if abs(solver_window - window) <= 1e-9:
        return np.asarray(probes[name], dtype=float)
    raise ValueError(f"{outdir}: probe {name} is averaged by the solver over {solver_window} s, "
                     f"not the {window} s asked for")


def _fit_sech2(t, eta, t_guess, kappa_guess, halfwidth):
    """Least-squares fit eta ~ A sech^2(kappa (t - tc)) to the record within one crest
    half-width of the guess: a grid over tc and kappa, A linear. Returns (A, tc, kappa).
    The fit averages the particle noise of the volume gauge (about 10 % of H at h/l0 = 30)
    over the whole crest instead of taking one noisy sample as the crest."""
    m = np.abs(t - t_guess) <= halfwidth
    ts, es = t[m], eta[m]
    best = (-1.0, t_guess, kappa_guess, np.inf)
    for tc in np.linspace(t_guess - 0.3 * halfwidth, t_guess + 0.3 * halfwidth, 121):
        for kap in np.linspace(0.5 * kappa_guess, 1.5 * kappa_guess, 101):
            s = 1.0 / np.cosh(kap * (ts - tc)) ** 2
            a = float(np.dot(s, es) / np.dot(s, s))
            r = float(np.sum((es - a * s) ** 2))
            if r < best[3]:
                best = (a, tc, kap, r)
    return best[:3]


def fit_crest(t, eta, kappa_guess, halfwidth):
    """The crest of one gauge record: the sech^2 fit (_fit_sech2) around the maximum of its
    centred 0.1 s moving average. Returns (A, tc, kappa, the moving average)."""
    smooth = moving_average(t, eta, 0.1, centred=True)
    return (*_fit_sech2(t, eta, t[int(np.argmax(smooth))], kappa_guess, halfwidth), smooth)


def solitary_wave(outdir, height=0.048, depth=0.45, gauges=(("gauge_2m", 2.0), ("gauge_4m", 4.0)), g=9.81,
                  crest_tolerance=0.05, celerity_tolerance=0.03, trailing_tolerance=0.10):
    """The wave of a piston wave maker at two or more wave gauges (issue #6's criteria):
    crest height at the first gauge within 5 % of H; celerity between the first and the last
    gauge within 3 % of sqrt(g (h + H)); trailing oscillation at the first gauge below 10 % of H.
    Crest height and time come from a sech^2 fit over one theoretical half-width (the time
    sech^2 takes to fall to 1/4) around the smoothed maximum; the trailing oscillation is the
    largest |eta| of a 0.1 s moving average from two half-widths after the crest to the end
    of the record. The celerity between the first and each intermediate gauge is reported, not
    checked: a crest time is uncertain by a fixed few hundredths of a second, so the longest
    baseline measures the celerity best. error = |crest - H| / H, the headline; all are reported."""
    H, h = height, depth
    pr = read_csv(os.path.join(outdir, "probes.csv"))
    t = pr["time"]
    c = math.sqrt(g * (h + H))
    k = math.sqrt(3 * H / (4 * h ** 3))
    halfwidth = 1.32 / (k * c)  # s: sech^2 falls to 1/4 at k x = 1.32
    fits = []
    for name, x in gauges:
        eta = pr[name]
        a, tc, kap, smooth = fit_crest(t, eta, k * c, halfwidth)
        fits.append({"name": name, "x": x, "crest": a, "time": tc, "kappa": kap, "raw_max": float(eta.max()),
                     "smooth": smooth})
    if len(fits) < 2:
        raise ValueError("solitary_wave needs at least two gauges for the celerity")
    f1, f2 = fits[0], fits[-1]

    def celerity_between(a, b):
        return (b["x"] - a["x"]) / (b["time"] - a["time"])

    celerity = celerity_between(f1, f2)
    celerity_errors = {f["name"]: (celerity_between(f1, f) - c) / c for f in fits[1:]}
    after = t > f1["time"] + 2 * halfwidth
    tail = f1["smooth"][after & (t <= t[-1] - 0.05)]  # the last 0.05 s: a half-empty centred window
    trailing = float(np.max(np.abs(tail))) if tail.size else float("nan")
    crest_err = (f1["crest"] - H) / H
    cel_err = (celerity - c) / c
    report = [(None, f"target H = {H} m on h = {h} m: c = sqrt(g (h + H)) = {c:.4f} m/s, half-width {halfwidth:.3f} s")]
    for f in fits:
        report.append((None, f"  {f['name']} (x = {f['x']} m): fitted crest {f['crest']:.5f} m "
                             f"({100 * (f['crest'] - H) / H:+.1f} % of H) at t = {f['time']:.4f} s, width "
                             f"{f['kappa'] / (k * c):.3f} of theory; largest sample {f['raw_max']:.5f} m"))
    for f in fits[1:-1]:
        report.append((None, f"  celerity {f1['name']} to {f['name']} {celerity_between(f1, f):.4f} m/s "
                             f"({100 * celerity_errors[f['name']]:+.1f} %; reported, not checked)"))
    report.append((None, f"  celerity {f1['name']} to {f2['name']} {celerity:.4f} m/s ({100 * cel_err:+.1f} %); "
                         f"trailing |eta| (0.1 s average) "
                         f"max {trailing:.5f} m ({100 * trailing / H:.1f} % of H) over t > {f1['time'] + 2 * halfwidth:.2f} s"))
    report += [(abs(crest_err) <= crest_tolerance, f"crest at the first gauge within {crest_tolerance:.0%} of H"),
               (abs(cel_err) <= celerity_tolerance,
                f"celerity from {f1['name']} to {f2['name']} within {celerity_tolerance:.0%} of sqrt(g (h + H))"),
               (trailing <= trailing_tolerance * H, f"trailing oscillation below {trailing_tolerance:.0%} of H"),
               (summary(outdir)["status"] == "completed", "run completed")]
    return {"error": abs(crest_err), "signed_error": crest_err, "tolerance": crest_tolerance,
            "celerity_error": cel_err,
            "celerity_errors": celerity_errors,
            "trailing": trailing / H, "crest": f1["crest"], "report": report}



SYNOLAKIS_1987 = os.path.join(os.path.dirname(os.path.abspath(__file__)), "synolakis1987_runup.csv")


def runup_reference(h_over_d, cot_beta=19.85, table=SYNOLAKIS_1987, window=0.05):
    """The maximum run-up R/d of a solitary wave of H/d on a plane beach of slope 1/cot_beta.
    Non-breaking (H/d <= 0.045 on the 1:19.85 beach): Synolakis' (1987) run-up law
    R/d = 2.831 sqrt(cot beta) (H/d)^(5/4). Breaking: his laboratory data (1:19.85 beach only),
    a least-squares line through the points within `window` of H/d, evaluated at H/d. Returns
    (R/d, what, scatter): scatter is the rms of the points about the line (the data's own)."""
    if h_over_d <= 0.045:
        return 2.831 * math.sqrt(cot_beta) * h_over_d ** 1.25, "Synolakis' run-up law 2.831 sqrt(cot beta) (H/d)^(5/4)", 0.0
    if abs(cot_beta - 19.85) > 1e-9:
        raise ValueError("the laboratory data are for the 1:19.85 beach only")
    ref = reference_table(table)
    x, y = ref["H_over_d"], ref["R_over_d"]
    near = np.abs(x - h_over_d) <= window
    if near.sum() < 3:
        raise ValueError(f"fewer than 3 laboratory points within {window} of H/d = {h_over_d}")
    slope, icept = np.polyfit(x[near], y[near], 1)
    scatter = float(np.sqrt(np.mean((y[near] - (slope * x[near] + icept)) ** 2)))
    return (float(slope * h_over_d + icept),
            f"Synolakis (1987) laboratory data, a line through the {int(near.sum())} points with "
            f"|H/d - {h_over_d}| <= {window}", scatter)


def runup(outdir, height, depth, cot_beta=19.85, probe="runup", tolerance=0.10, still_until=None, regression=None):
    """Maximum run-up of a solitary wave on a plane beach against runup_reference(): the largest
    value of the run-up probe (the highest fluid particle touching the beach with at least two
    fluid neighbours, plus l0/2, above still water; docs/scene.md, probes) over the run.
    error = (R - R_ref) / R_ref, signed; the check is |error| <= tolerance. With still_until, the
    largest reading before that time (before the wave reaches the beach) is reported: what the
    shoreline's particles alone make of still water, the measure's floor. With regression =
    (R/d expected, band), a regression guard: R/d must lie within the band of the value this
    resolution was measured to give, and the reference is reported, not checked."""
    pr = read_csv(os.path.join(outdir, "probes.csv"))
    t, r = pr["time"], pr[probe]
    ok = ~np.isnan(r)
    if not ok.any():
        raise ValueError(f"probe '{probe}' never saw water on the beach")
    i = int(np.nanargmax(r))
    R = float(r[i])
    ref, what, scatter = runup_reference(height / depth, cot_beta)
    err = (R / depth - ref) / ref
    summ = summary(outdir)
    still = float("nan")
    if still_until is not None and (ok & (t < still_until)).any():
        still = float(np.nanmax(r[t < still_until]))
    report = [(None, f"H/d = {height / depth:.4g} (H = {height} m, d = {depth} m), beach 1:{cot_beta}"),
              (None, f"  reference R/d = {ref:.4f}: {what}" + (f" (their rms scatter about it {scatter:.3f})" if scatter else "")),
              (None, f"  measured maximum run-up R = {R:.5f} m, R/d = {R / depth:.4f} at t = {t[i]:.3f} s "
                     f"(probe '{probe}', {len(t)} samples); error {100 * err:+.1f} %"),
              (None, f"  still water before t = {still_until} s reads up to {still:.5f} m ({still / depth:.4f} d)"
                     if still_until is not None else "  (still-water reading not asked)"),
              (abs(err) <= tolerance if regression is None else None,
               f"maximum run-up within {tolerance:.0%} of the reference" if regression is None else
               f"  (against the reference: {100 * err:+.1f} %, reported, not checked: a regression run)"),
              (summ["status"] == "completed", "run completed")]
    if regression is not None:
        expect, band = regression
        report.insert(-1, (abs(R / depth - expect) <= band,
                           f"R/d within {band} of {expect}, what this resolution was measured to give (regression)"))
    return {"error": abs(err), "signed_error": err, "tolerance": tolerance, "R": R, "R_over_d": R / depth,
            "reference_R_over_d": ref, "time_of_max": float(t[i]), "still_water_reading": still, "report": report}

def scene_text(outdir):
    """The scene text a run stored in its particle files (with its --set overrides applied), or
    in scene.yaml where only a run's small results were kept (scripts/flume_study --archive)."""
    for _, f in particle_files(outdir)[:1]:
        with h5py.File(f, "r") as h:
            text = h.attrs["scene"]
            return text.decode() if isinstance(text, bytes) else str(text)
    path = os.path.join(outdir, "scene.yaml")
    if os.path.exists(path):
        with open(path) as f:
            return f.read()
    return ""


def scene_value(outdir, pattern, default=float("nan")):
    """A number from the run's scene text (regex group 1)."""
    import re
    m = re.search(pattern, scene_text(outdir))
    return float(m.group(1)) if m else default


def _load_bounds(eta, hb, B, rho, g):
    """(hydrostatic, Asakura) horizontal forces of an inundation depth eta on a structure of
    height hb and width B."""
    f_h = rho * g * (0.5 * eta ** 2 if eta <= hb else eta * hb - 0.5 * hb ** 2) * B
    f_a = rho * g * (3 * eta * hb - 0.5 * hb ** 2 if 3 * eta >= hb else 0.5 * (3 * eta) ** 2) * B
    return f_h, f_a


def flume_loads(outdirs, structure_height=0.035, width=None, rho=1000.0, g=9.81, window=0.05,
                pressure="p_front", inundation="gauge_apron", body="structure", incident=None):
    """Issue #6's load criteria over runs of the paper flume with different wave heights H:
    the peak gauge pressure grows monotonically with H; the peak horizontal force on the
    structure lies between the hydrostatic estimate and Asakura's. With eta the peak
    inundation depth in front of the structure, h_b its height and B its width:
      hydrostatic  F_h = rho g eta^2 B / 2               (eta <= h_b; rho g (eta h_b - h_b^2/2) B above)
      Asakura      F_A = rho g (3 eta h_b - h_b^2 / 2) B (3 eta >= h_b; rho g (3 eta)^2 B / 2 below)
    Pressure, force and inundation depth are all `window` (0.05 s) trailing averages, as the
    paper reports its gauge pressure; B = 1 m in 2D (forces per metre), the slab width in 3D.

    incident: runs of the same waves without the structure (any order; matched by H). Asakura
    et al. (2000) define eta as the inundation depth of the passing flow, measured where the
    structure would stand but without it; with the structure the depth in front of it also
    holds the water that piles up once the flow overtops it. With incident runs the force
    criterion uses their peak depth at the same gauge, and the depth with the structure is
    reported beside it; without them, the depth with the structure is all there is."""
    incident_eta = {}
    for d in incident or []:
        pr = read_csv(os.path.join(d, "probes.csv"))
        H = scene_value(d, r"height:\s*([0-9.eE+-]+)")
        incident_eta[round(H, 6)] = (float(np.max(probe_average(d, pr, inundation, window))), d)
    rows = []
    for outdir in outdirs:
        s = summary(outdir)
        H = scene_value(outdir, r"height:\s*([0-9.eE+-]+)")
        pr = read_csv(os.path.join(outdir, "probes.csv"))
        bd = read_csv(os.path.join(outdir, "bodies.csv"))
        sel = np.array([b == body for b in bd["body"]])
        tb, fx = bd["time"][sel], bd["fx"][sel]
        B = width if width is not None else (1.0 if s.get("dimension") == 2 else float("nan"))
        p_avg = probe_average(outdir, pr, pressure, window)
        eta_avg = probe_average(outdir, pr, inundation, window)
        f_avg = moving_average(tb, fx, window)
        eta = float(np.max(eta_avg))
        hb = structure_height
        f_h, f_a = _load_bounds(eta, hb, B, rho, g)
        i = int(np.argmax(f_avg))
        row = {"outdir": outdir, "H": H, "status": s.get("status"), "p_peak": float(np.max(p_avg)),
               "p_peak_time": float(pr["time"][int(np.argmax(p_avg))]), "eta": eta, "f_peak": float(f_avg[i]),
               "f_peak_time": float(tb[i]), "f_raw_peak": float(np.max(fx)), "f_hydrostatic": f_h,
               "f_asakura": f_a, "width": B, "particles": s.get("particles_start"), "wall": s.get("wall_time_total_s", s.get("wall_time_s")),
               "ranks": s.get("ranks"), "spacing": s.get("spacing_m")}
        if incident is not None:
            if round(H, 6) not in incident_eta:
                raise ValueError(f"no incident run (without the structure) for H = {H} m among {list(incident)}")
            eta_i, d = incident_eta[round(H, 6)]
            row["eta_incident"], row["incident_outdir"] = eta_i, d
            row["f_hydrostatic_incident"], row["f_asakura_incident"] = _load_bounds(eta_i, hb, B, rho, g)
        rows.append(row)
    rows.sort(key=lambda r: r["H"])
    report = [(None, f"structure height h_b = {structure_height} m; {window} s averages of pressure, force and "
                     f"inundation depth")]
    for r in rows:
        report.append((None, f"  H = {100 * r['H']:.1f} cm: peak pressure {r['p_peak']:.1f} Pa at {r['p_peak_time']:.2f} s; "
                             f"peak force {r['f_peak']:.2f} N/m at {r['f_peak_time']:.2f} s (raw 1000 Hz peak "
                             f"{r['f_raw_peak']:.2f})"))
        if "eta_incident" in r:
            report.append((None, f"    incident inundation depth (no structure) {100 * r['eta_incident']:.2f} cm: "
                                 f"hydrostatic {r['f_hydrostatic_incident']:.2f}, Asakura {r['f_asakura_incident']:.2f}"))
        report.append((None, f"    depth in front of the structure {100 * r['eta']:.2f} cm: hydrostatic "
                             f"{r['f_hydrostatic']:.2f}, Asakura {r['f_asakura']:.2f}"
                             + (" (reported, not the criterion: it includes the water piled up after overtopping)"
                                if "eta_incident" in r else "")))
    peaks = [r["p_peak"] for r in rows]
    report.append((len(rows) >= 2 and all(b > a for a, b in zip(peaks, peaks[1:])),
                   "peak gauge pressure grows monotonically with H"))
    for r in rows:
        if "eta_incident" in r:
            report.append((r["f_hydrostatic_incident"] <= r["f_peak"] <= r["f_asakura_incident"],
                           f"H = {100 * r['H']:.1f} cm: peak force between the hydrostatic and Asakura estimates "
                           f"of the incident inundation depth"))
        else:
            report.append((r["f_hydrostatic"] <= r["f_peak"] <= r["f_asakura"],
                           f"H = {100 * r['H']:.1f} cm: peak force between the hydrostatic and Asakura estimates "
                           f"of the depth in front of the structure (no incident run given)"))
        report.append((r["status"] == "completed", f"H = {100 * r['H']:.1f} cm: run completed"))
        if "incident_outdir" in r:
            report.append((summary(r["incident_outdir"])["status"] == "completed",
                           f"H = {100 * r['H']:.1f} cm: incident run completed"))
    return {"rows": rows, "report": report}
