#!/usr/bin/env python3
"""Write docs/stability.md from the outputs of `ctest -L stability`. Runs nothing.

usage: report.py [RUNS] [-o OUT.md]
RUNS: the ctest run directory (default build/tests/stability/runs of this repository), with
NAME/ (the run's outputs), NAME.log (its stdout and stderr) and NAME.check (the checker's
report) per case. OUT.md: default docs/stability.md. Regenerate with

    ctest --test-dir build -L stability; /usr/bin/python3 tests/stability/report.py

The numbers come from the outputs; the analysis ("why") is this file's text, written for the
outcome recorded in EXPECTED: when a run's outcome differs, the row says so.
"""
import argparse
import csv
import json
import math
import os
import re
import sys

ROOT = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))

# name -> (recorded outcome, why). {placeholders} are filled from the run's numbers.
CASES = {
    "light_body": ("completed",
        "eq. 15's force does not depend on the body's density (a 50 kg/m^3 body feels the buoyancy "
        "of water), so the half-submerged body is thrown up hard, falls back and bobs about "
        "Archimedes' height ({body_light}); its draft, 3 mm, is under l0, which limits how "
        "exactly it can settle. The energy gain stays inside the bound: the fluid's volume floats "
        "with its number-density error (mean up to {eps_pct} %)."),
    "heavy_body": ("completed",
        "the floor's wall particles are in the PPE and in eq. 15, so the fluid squeezed out under "
        "the body and the wall particles take the pressure that carries its weight: it comes to "
        "rest ({body_steel}) and never reaches the floor's particles. The jet squeezed out from "
        "under it is the fastest fluid ({max_speed} m/s)."),
    "submerged_bodies": ("completed",
        "with fluid on every side, eq. 15's sum over the body is a closed surface integral of "
        "P n: the net force is buoyancy minus weight, so the 500 kg/m^3 body rises ({body_riser}) "
        "and the 2000 kg/m^3 one sinks ({body_sinker}) and rests on the floor."),
    "closed_box": ("completed",
        "no particle is on the free surface, so the PPE fixes only the pressure's gradient; the "
        "scene fixes the level with fluid.pressure_reference (2 kPa at 5 l0 under the lid). Under "
        "the default numerics the box keeps still (largest fluid speed {max_speed} m/s) and its "
        "pressure is hydrostatic about the reference within 1 % over 5 s "
        "(validation.closed_box_hydrostatic); the paper's plain MPS blows up (closed_box_paper)."),
    "closed_box_paper": ("breakdown",
        "the same box under `mps.scheme: paper`: fluid particles accumulate in the row under the "
        "lid, the kinetic energy grows exponentially (e-folding about 0.1 s) and a particle is "
        "finally shot through the lid at its corner, with the pressure level fixed or not (below)."),
    "violent_dam_break": ("completed",
        "the column hits the near wall at about 2.8 m/s, runs up it and falls back as a sheet: "
        "impact pressures, compression (mean |n - n0|/n0 up to {eps_pct} %) and splashes over "
        "the wall top. Collisions and the projection keep it bounded; the energy only falls "
        "(final {e_final} E0)."),
    "box_drop": ("completed",
        "the body's 5 m/s enters the Courant limit from the first step, the entry brakes it "
        "({body_box}) and it bobs back up. The splash throws {removed} particles over the side "
        "walls and out of the domain (counted, legitimate); none passes into the side walls, which "
        "a particle aimed between two wall particles would without the fluid-wall collision "
        "distance of 0.75 l0 (docs/numerics.md, One step)."),
    "courant_limit": ("completed",
        "C = 1 allows steps in which particles move a whole spacing per step (post-step Courant "
        "number up to {post_courant}); the acceleration limit (0.1 sqrt(l0/g) = 3.2 ms) keeps the "
        "first steps sane, and under the default numerics the falling column, its impact on the "
        "wall and the run-up stay bounded (the extrapolated surface pressure or collisions from "
        "0.9 l0 alone are enough for that). At l0 = 0.01 m that limit, not C, sets the largest "
        "steps; at finer spacings C = 1 breaks down (courant_limit_fine, below). The paper's plain "
        "MPS breaks down (courant_limit_paper)."),
    "courant_limit_fine": ("completed",
        "the same dam break at l0 = 4 mm and C = 0.4, where the Courant limit sets the step "
        "(post-step Courant number {post_courant}): the largest C measured stable at every spacing "
        "(below, Large Courant numbers). C = 0.5 completes or breaks down (0.21 s) with the "
        "solver's rounding, C = 0.8 and 1 break down at 0.21 s."),
    "courant_limit_paper": ("breakdown",
        "the same run under `mps.scheme: paper`: as the column falls the velocity Courant limit "
        "lets particles close in on each other faster than the pressure can push back, and the "
        "run breaks down when the front hits the wall (below). Caught by the velocity "
        "check with a clear message."),
    "dt_beyond_limit": ("completed",
        "the limiter takes 0.1 sqrt(l0 / g) = 3.2 ms at rest instead of the 0.1 s asked for, then "
        "follows the falling column (post-step Courant number {post_courant})."),
    "dt_beyond_limit_still": ("completed",
        "still water 0.3 m deep with dt_max = 0.1 s: the acceleration limit dt <= 0.1 sqrt(l0/g) "
        "(3.2 ms) caps the step (the velocity Courant limit alone allowed 14 ms, which threw "
        "80 particles out and raised the energy to 2.5 E0); energy {e_max} E0 at most, "
        "{removed} particles removed, max speed {max_speed} m/s."),
    "spray": ("completed",
        "an isolated particle has no neighbour: it is on the surface (P = 0) and has no PPE row, "
        "so it falls ballistically and the matrix never becomes singular; on landing it joins "
        "the surface."),
    "body_at_wall": ("completed",
        "body particles one spacing from wall particles: eq. 15 between them gives the contact "
        "pressure, the fluid leaves the gap, and the body floats ({body_box}) without "
        "entering the wall."),
}
# Variants: a case run from another case's scene with --set (tests/stability/CMakeLists.txt).
SCENES = {"closed_box_paper": "closed_box", "courant_limit_paper": "courant_limit", "courant_limit_fine": "courant_limit"}
VARIANT_OF = {"closed_box_paper": "`--set mps.scheme=paper`", "courant_limit_paper": "`--set mps.scheme=paper`",
              "courant_limit_fine": "`--set spacing=0.004 --set time.courant=0.4 --set output.diagnostics_every_step=true`"}
DIAGNOSTICS = ("diagnostics_hydrostatic_2d", "diagnostics_dam_break_2d")


def read_diagnostics(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return {k: [float(r[k]) for r in rows] for k in rows[0]} if rows else {}


def scene_stresses(path):
    try:
        header = []
        for line in open(path):
            if not line.startswith("#"):
                break
            header.append(line[1:].strip())
    except OSError:
        return ""
    text = " ".join(header)
    m = re.search(r"Stresses: (.*?\.)(?=\s+(?:[A-Z]|[23]D\b)|\s*$)", text)
    return m.group(1) if m else ""


def parse_check(path):
    if not os.path.exists(path):
        return None
    lines = open(path, errors="replace").read().splitlines()
    out = {"pass": 0, "fail": [], "pending": [], "pending_case": False, "lines": lines}
    for line in lines:
        if line.startswith("PASS"):
            out["pass"] += 1
        elif line.startswith("FAIL"):
            out["fail"].append(line[5:])
        elif line.startswith("PENDING case"):
            out["pending_case"] = True
        elif line.startswith("PENDING"):
            out["pending"].append(line)
    return out


def numbers(runs, name):
    d = os.path.join(runs, name)
    s = json.load(open(os.path.join(d, "summary.json")))
    diag = read_diagnostics(os.path.join(d, "diagnostics.csv"))
    l0 = s["spacing_m"]
    late = [i for i, st in enumerate(diag["step"]) if st > 0]
    E0 = diag["energy_total"][0]
    W = [a + b for a, b in zip(diag["wave_maker_work"], diag["prescribed_work"])]
    ratio = [(e - w) / E0 for e, w in zip(diag["energy_total"], W)]
    speeds = [diag["max_courant"][i] * l0 / diag["dt"][i] for i in late if diag["dt"][i] > 0]
    n = {
        "summary": s,
        "mass": diag["fluid_volume_error"][-1],
        "removed": int(diag["particles_removed"][-1]),
        "e_max": f"{max(ratio):.3f}",
        "e_final": f"{ratio[-1]:.3f}",
        "max_speed": f"{max(speeds):.3g}" if speeds else "-",
        "dt_min": min(diag["dt"][i] for i in late) if late else math.nan,
        "dt_max": max(diag["dt"][i] for i in late) if late else math.nan,
        "ppe_max": s["ppe_iterations"]["max"],
        "post_courant": f"{max(diag['max_courant'][i] for i in late):.2f}" if late else "-",
        "eps_pct": f"{100 * max(diag['compressibility_mean'][i] for i in late):.1f}" if late else "-",
        "diag": diag,
    }
    bodies_csv = os.path.join(d, "bodies.csv")
    if os.path.exists(bodies_csv):
        rows = list(csv.DictReader(open(bodies_csv)))
        for body in s.get("bodies", {}):
            zs = [(float(r["time"]), float(r["z"])) for r in rows if r["body"] == body]
            lo = min(zs, key=lambda p: p[1])
            n[f"body_{body}"] = (f"centre z {zs[0][1]:.3f} -> {zs[-1][1]:.3f} m, lowest {lo[1]:.3f} m at "
                                 f"{lo[0]:.2f} s")
    return n


def outcome(name, s, chk):
    if s["status"] == "failed":
        m = re.search(r"step (\d+), t = ([-+0-9.eE]+) s", s.get("message", ""))
        when = f" at t = {float(m.group(2)):.3g} s (step {m.group(1)})" if m else ""
        text = f"**breakdown** `{s['reason']}`{when}, exit 5, last good output kept"
        kind = "breakdown"
    else:
        text = "completed"
        kind = "completed"
    if chk is None:
        text += "; not checked (see the log)"
    elif chk["fail"]:
        text += "; **checks FAIL**: " + "; ".join(chk["fail"][:2])
        kind = "failed"
    elif chk["pending_case"]:
        keys = sorted({re.match(r"PENDING \[(\w+)\]", p).group(1) for p in chk["pending"] if p.startswith("PENDING [")})
        text += f"; **defect** (pending test): {', '.join(keys)} fail"
        kind = "pending"
    else:
        text += f"; all {chk['pass']} checks pass"
    return kind, text


def fmt_mass(n):
    if n["removed"]:
        return f"{n['mass']:+.1e} ({n['removed']} left the domain)"
    return f"{n['mass']:.0f}"


def main(argv=None):
    ap = argparse.ArgumentParser()
    ap.add_argument("runs", nargs="?", default=os.path.join(ROOT, "build", "tests", "stability", "runs"))
    ap.add_argument("-o", "--output", default=os.path.join(ROOT, "docs", "stability.md"))
    args = ap.parse_args(argv)
    runs = args.runs

    rows, details = [], {}
    for name, (expected, why) in CASES.items():
        scene = f"input/stability/{SCENES.get(name, name)}.yaml"
        stresses = scene_stresses(os.path.join(ROOT, scene))
        if name in VARIANT_OF:
            stresses = f"{SCENES[name]} with {VARIANT_OF[name]}: {stresses}"
        if not os.path.exists(os.path.join(runs, name, "summary.json")):
            rows.append(f"| [{name}](../{scene}) | {stresses} | not run | | | | | | |")
            continue
        n = numbers(runs, name)
        chk = parse_check(os.path.join(runs, name + ".check"))
        kind, text = outcome(name, n["summary"], chk)
        why_text = why.format(**{k: v for k, v in n.items() if isinstance(v, (str, int))})
        if kind != expected:
            why_text = (f"**the outcome ({kind}) differs from the one this analysis was written for "
                        f"({expected}): re-examine and update tests/stability/report.py.** ") + why_text
        dt = f"{n['dt_min']:.2g} – {n['dt_max']:.2g}" if not math.isnan(n["dt_min"]) else "no output after t = 0"
        rows.append(f"| [{name}](../{scene}) | {stresses} | {text} | {fmt_mass(n)} | {n['e_max']} ({n['e_final']}) | "
                    f"{n['max_speed']} | {dt} | {n['ppe_max']} | {why_text} |")
        details[name] = (n, chk)

    out = []
    w = out.append
    w("# Stability: stiff and extreme cases")
    w("")
    w("Generated by `tests/stability/report.py` from the outputs of the stability tests; regenerate with")
    w("")
    w("    ctest --test-dir build -L stability; /usr/bin/python3 tests/stability/report.py")
    w("")
    w("(it runs nothing: it reads `build/tests/stability/runs`). Each case is a scene in "
      "[`input/stability/`](../input/stability) (its first lines say what it shows) and a ctest test "
      "`stability.NAME` (label `stability`, [tests/stability/CMakeLists.txt](../tests/stability/CMakeLists.txt)). "
      "A run must either reach its end time with its invariants kept, or stop with a clear diagnostic "
      "(what, where, when, in stderr and in `summary.json`'s `message`), exit code 5 and its last good "
      "output kept. [`check_stability.py`](../tests/stability/check_stability.py) checks it; its "
      "docstring states every check and bound:")
    w("")
    w("- **mass**: the particles are the mass; the fluid volume error must be exactly "
      "−(particles that left the domain)/N, and none may leave unless the test allows it;")
    w("- **energy**: `E(t) ≤ E0 + W(t) + δ` at every output (E = kinetic + potential of fluid and bodies, "
      "W = wave-maker and prescribed work), δ = (ε_max + 0.01)·PE_rel: the fluid's volume floats with its "
      "mean number-density error ε (≤ ε·PE_rel of potential energy, PE_rel = the fluid's initial potential "
      "energy above its floor) and the known spurious wall velocities (≤ 10 % of √(gH)) carry ≤ 1 % of "
      "PE_rel; the scheme itself only dissipates;")
    w("- **no NaN**, no fluid particle inside a wall, PPE relative residual below ten times the solver's tolerance (`-ppe_ksp_rtol`), and the case's body "
      "checks; with `--courant` the time step rule, every step.")
    w("")
    w("Columns: *mass error* = final fluid volume error; *E/E0* = largest (E − W)/E0 over the outputs "
      "(final in brackets); *max speed* = the largest fluid speed at an output; *dt* = the range of the "
      "steps at the outputs (every step for the `dt_*` cases), s; *PPE* = the most iterations of any solve.")
    w("")
    w("| case | what it stresses | outcome | mass error | E/E0 max (final) | max speed m/s | dt s | PPE it. | why |")
    w("|---|---|---|---|---|---|---|---|---|")
    out.extend(rows)
    w("")

    # Diagnostics tests.
    w("## The run's own error record")
    w("")
    w("[`check_diagnostics.py`](../tests/stability/check_diagnostics.py) (tests `stability.diagnostics_*`) "
      "checks `diagnostics.csv` and `summary.json`'s `diagnostics` block on two runs, each bound stated "
      "and justified in its docstring.")
    w("")
    for name in DIAGNOSTICS:
        p = os.path.join(runs, name, "summary.json")
        if not os.path.exists(p):
            w(f"- `{name}`: not run.")
            continue
        n = numbers(runs, name)
        chk = parse_check(os.path.join(runs, name + ".check"))
        d = n["diag"]
        E0 = d["energy_total"][0]
        late = [i for i, st in enumerate(d["step"]) if st > 0]
        status = "not checked" if chk is None else ("**FAIL**: " + "; ".join(chk["fail"]) if chk["fail"]
                                                   else f"all {chk['pass']} checks pass")
        if name.endswith("hydrostatic_2d"):
            dev = max(abs(e - E0) for e in d["energy_total"])
            ke = max(d["kinetic_fluid"])
            w(f"- **hydrostatic tank** (`input/hydrostatic_2d.yaml`, 0.5 s, 2 ranks): {status}. "
              f"|E − E0| ≤ {100 * dev / E0:.2f} % of E0 (bound 1 %), kinetic energy ≤ {100 * ke / d['potential_fluid'][0]:.3f} % "
              f"of the potential (bound 1 %), compressibility mean ≤ {n['eps_pct']} % (bound 2 %), volume error 0, "
              f"PPE {int(min(d['ppe_iterations'][i] for i in late))}–{int(max(d['ppe_iterations'][i] for i in late))} "
              f"iterations, relative residual ≤ {max(d['ppe_relative_residual'][i] for i in late):.1e}.")
        else:
            w(f"- **dam break** (`input/dam_break_2d.yaml`, first 0.2 s, 2 ranks): {status}. "
              f"PE {d['potential_fluid'][0]:.1f} → {d['potential_fluid'][-1]:.1f} J, KE 0 → {d['kinetic_fluid'][-1]:.1f} J, "
              f"both monotone; E never above E0 (largest E − E0 = {max(e - E0 for e in d['energy_total']):+.3g} J, "
              f"bound 0.2 % of E0), final E = {d['energy_total'][-1] / E0:.3f} E0.")
        if chk:
            for line in chk["pending"]:
                w(f"  - {line.replace('PENDING (reported, not failing) ', 'reported, not failing: ')}")
    w("")
    w(DEFECTS)
    text = "\n".join(out) + "\n"
    os.makedirs(os.path.dirname(os.path.abspath(args.output)), exist_ok=True)
    tmp = args.output + ".tmp"
    with open(tmp, "w") as f:
        f.write(text)
    os.replace(tmp, args.output)
    print(f"wrote {args.output} ({len(rows)} cases from {runs})")
    return 0


DEFECTS = r"""## Limits of the paper's plain MPS

The two breakdowns above are `mps.scheme: paper`'s; the default numerics complete both cases.

- **A closed box** (`closed_box_paper`): without a free surface the PPE fixes only the pressure's
  gradient, and the scene fixes its level with `fluid.pressure_reference`
  ([numerics.md](numerics.md#water-without-a-free-surface)). Under the paper's operators fluid
  particles collect in the row under the lid (number density 11 % above n0), the kinetic energy
  grows with an e-folding time of about 0.1 s, largest at the top corners, and a particle is shot
  through the lid at a corner: with the level fixed or not, at a PPE tolerance of 1e-12, at
  dt = 0.5 ms and without the clamping of negative pressures alike. Without gravity the box stays
  at rest. The corrected gradient alone, or shifting alone, completes the run.
- **`time.courant: 1`** (`courant_limit_paper`): steps in which a particle moves a whole spacing
  let the falling column's particles pile into each other and the wall faster than the pressure
  answers. The extrapolated surface pressure alone, or collisions from 0.9 l0 alone, completes the
  run. Under `mps.scheme: paper` keep `time.courant` at or below 0.25.
- **Energy in still water**: in the hydrostatic tank the total energy departs from E0 by 0.19 %
  in 0.5 s under the default numerics, and by 0.36 % in 0.5 s and 1.9 % in 1 s under the paper's
  (the column's volume grows with the particle disorder: mean |n − n0|/n0 1.2 % at 0.5 s); the
  energy bound above allows for it.

## Large Courant numbers

`time.courant` accepts up to 1, and `courant_limit` completes at 1 because at l0 = 0.01 m the
acceleration limit `0.1 √(l0/g)` keeps the post-step Courant number below 0.8. At finer spacings
the Courant limit itself sets the step, and the default numerics break down above C = 0.4 to 0.5.
The 2D dam break of input/dam_break_2d.yaml (column a = 0.146 m, 0.6 s, 1 rank):

| l0 | C = 0.4 | 0.5 | 0.6 | 0.8 | 1.0 |
|---|---|---|---|---|---|
| a / 20 (7.3 mm) | completes | completes | completes | completes | completes (acceleration limit: post-step C 0.79) |
| a / 40 (3.65 mm) | completes | completes | breaks down, 0.21 s | breaks down, 0.21 s | breaks down, 0.08 s |
| a / 50 (2.92 mm) | completes | completes | breaks down, 0.17 s | breaks down, 0.15 s | breaks down, 0.07 s |
| courant_limit's tank, 4 mm | completes (`courant_limit_fine`) | completes; breaks down at 0.213 s under the 2D coarsening below | completes | breaks down, 0.21 s | breaks down, 0.21 s |

At 0.5 to 0.6 the outcome is a matter of rounding: the 4 mm tank at C = 0.5 completes under the
default solver options and breaks down at 0.213 s under BoomerAMG's 2D coarsening
(`-ppe_pc_hypre_boomeramg_agg_nl 0 -ppe_pc_hypre_boomeramg_strong_threshold 0.25`), which
completes at 0.45, at 0.6 and at `-ppe_ksp_rtol 1e-10`: a solution different within the PPE's
tolerance tips a run at the edge either way. 0.4 completes at every spacing measured (the
a / 20 to a / 50 rows at 0.4 were run under the 2D coarsening; at 0.5 they complete under both).

The breakdowns are the particle shifting's: its displacement `A re |u| dt ∇C` is an explicit
diffusion of the positions whose coefficient grows with the step. At a / 40 and C = 0.7 the run
completes without shifting or at half its `A`; at a / 50 and C = 1 it breaks down without shifting
too, at the impact on the far wall. Capping the travel `|u| dt` in the coefficient at 0.2 l0 let
C = 0.6 complete at a / 40 but not 0.8, and changed runs at C = 0.2 (a particle's corrected velocity
can exceed the predicted one the limit bounds): not kept. Accuracy goes first anyway: above
C = 0.3 the flow runs ahead of itself (numerics.md, "Time step"). A scene above 0.3 gets a
warning, above 0.4 (0.25 under the plain gradient) one that says it may break down.
"""

if __name__ == "__main__":
    sys.exit(main())
