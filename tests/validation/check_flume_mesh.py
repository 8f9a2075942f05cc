#!/usr/bin/env python3
"""The paper's flume from meshes gives the box flume's particles and loads (runs tsunagi itself).

usage: check_flume_mesh.py WORKDIR [--box SCENE] [--mesh SCENE] [--mesh-set KEY=VALUE ...]

input/flume_2d_mesh.yaml is input/flume_2d.yaml with the seawall and apron (a solid box) and
the structure (a fixed box body) read from closed meshes (scripts/make_flume_meshes.py) and cut
by the plane y = 0. Nothing but the particles reaches the solver from a geometry item or a body
(a body's mass, centre of mass and inertia come from its particles), so two scenes that generate
the same particles run the same steps: the loads of any run of the mesh flume are the box
flume's own, byte for byte, within any run-to-run spread. This checks that premise, and then
that it holds through a run whose structure carries a load:
1. The particle files at t = 0 of the two scenes hold the same particles, every field equal
   (id, kind, position, body membership, rank, velocity, pressure, number density, free-surface
   flag; sorted by id), at the scenes' l0 = 0.01 m (the paper's) and at 0.02 m (the box flume's
   only coarser spacing: its solid box's faces must be multiples of l0) on 1 and 2 ranks, and
   at 0.005 m (the archived study's, docs/flume.md) on 2. These are the spacings at which the
   structure's faces fall differently on the lattice: its top z = 0.495 m is a row of lattice
   points at 0.01 m, its back x = 14.55 m a column at 0.02 m, and at 0.005 m the box is
   lattice-aligned; the box body leaves the points on its far faces out (half-open), and the
   mesh, drawn 1 um short there (scripts/make_flume_meshes.py says why), must too.
   Exact: the lattice points are the same numbers and the mesh's inside test is exact, so any
   difference is a different particle, not round-off.
2. What 1. implies, on a run: a short run at l0 = 0.01 m on 2 ranks with water on the apron,
   so the structure is wet from the start (the fluid box --set to x [13.6, 14.6] m, z [0, 0.5] m: a 0.5 m basin in front of
   the seawall spilling over a 4 cm layer on the apron; the wave takes seconds to arrive, a
   dry structure would only compare zeros), 0.1 s, about 100 steps: bodies.csv (the
   structure's force and moment) and probes.csv byte-identical, diagnostics.csv too but for
   its wall-time column. The structure's largest |fz| is printed (11.0 N/m): a load, not
   zeros.
Tolerance: none, everything exact (see 1.). It fails when it should (measured): --mesh-set
"bodies.0.translate=[14.495, 0.46]", the mesh structure half a spacing of 0.01 m upstream,
fails 1. at 0.01 and 0.005 m and the byte comparisons of 2.; half a spacing downstream,
[14.505, 0.46], fails 1. at 0.02 and 0.005 m and passes at 0.01 m and 2., where that mesh
holds the box's lattice points (a shift that moves no particle changes no load);
--mesh-set "geometry.2.translate=[13.99, 0]", the seawall a spacing upstream, fails every
check but the load's. The structure's mesh at its full 0.035 m, not 1 um short (--mesh-set
bodies.0.file=FULL.obj), fails 1. at 0.01 m (20 particles against 15) and 0.02 m (6 against 4),
passes at 0.005 m (where the box is lattice-aligned), and fails 2.: its largest |fz| is
16.1 N/m against 11.0.
"""
import argparse
import glob
import os
import shutil
import subprocess
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(__file__))
import tsunagi_results as tr

root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
ap = argparse.ArgumentParser()
ap.add_argument("work")
ap.add_argument("--box", default=os.path.join(root, "input", "flume_2d.yaml"))
ap.add_argument("--mesh", default=os.path.join(root, "input", "flume_2d_mesh.yaml"))
ap.add_argument("--mesh-set", action="append", default=[], help="a --set for the mesh scene's runs only")
args = ap.parse_args()
shutil.rmtree(args.work, ignore_errors=True)
os.makedirs(args.work)
exe = os.environ.get("TSUNAGI_EXE", "tsunagi")
FIELDS = ("id", "kind", "position", "body", "rank", "velocity", "pressure", "number_density", "free_surface")
STRUCTURE = 0  # the body index of the structure


def tsunagi(scene, out, ranks, sets):
    extra = args.mesh_set if scene == args.mesh else []
    cmd = ["mpirun", "-n", str(ranks), "--oversubscribe", exe, scene, "--output", out]
    for kv in list(sets) + extra:
        cmd += ["--set", kv]
    r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    ok = tr.check(r.returncode == 0, f"{os.path.basename(scene)} ran, {ranks} rank(s), {' '.join(sets + extra)}")
    if not ok:
        print(r.stdout[-2000:])
    return ok


def particles_at_start(out):
    t, f = tr.particle_files(out)[0]
    assert t == 0.0, f"{f}: the first particle file is at t = {t}"
    p = tr.load_particles(f, FIELDS)
    order = np.argsort(p["id"])
    return {k: v[order] for k, v in p.items()}


def same(a, b, fields):
    """The fields that differ between two id-sorted particle sets."""
    if len(a["id"]) != len(b["id"]):
        return [f"count {len(a['id'])} against {len(b['id'])}"]
    return [f for f in fields if not np.array_equal(a[f], b[f])]


ok = True
# 1. the particles at t = 0
for l0, ranks in ((0.01, 1), (0.01, 2), (0.02, 1), (0.02, 2), (0.005, 2)):
    runs = {}
    for name, scene in (("box", args.box), ("mesh", args.mesh)):
        out = os.path.join(args.work, f"start_{name}_l0_{l0}_np{ranks}")
        ok &= tsunagi(scene, out, ranks, [f"spacing={l0}", "time.end=0.001"])
        runs[name] = (out, particles_at_start(out))
    (out_a, a), (out_b, b) = runs["box"], runs["mesh"]
    rigid = [int(np.sum((p["body"] == STRUCTURE) & (p["kind"] == 3))) for p in (a, b)]
    differ = same(a, b, FIELDS)
    passed = tr.check(not differ and rigid[0] > 0,
                      f"l0 = {l0} m, {ranks} rank(s): the same {len(a['id'])} particles at t = 0, every field "
                      f"equal (the structure {rigid[0]} and {rigid[1]} particles)"
                      + (f"; differ: {', '.join(differ)}" if differ else ""))
    ok &= passed
    if passed:  # the particle files and checkpoints of 0.005 m are 50 MB a run
        for out in (out_a, out_b):
            for f in glob.glob(os.path.join(out, "*.h5")):
                os.remove(f)

# 2. a short run with the structure wet
wet = ["spacing=0.01", "geometry.1.min=[13.6, 0]", "geometry.1.max=[14.6, 0.5]", "time.end=0.1",
       "time.output_interval=0.1", "output.particles=false"]
outs = {}
for name, scene in (("box", args.box), ("mesh", args.mesh)):
    outs[name] = os.path.join(args.work, f"wet_{name}")
    ok &= tsunagi(scene, outs[name], 2, wet)
read = lambda name, f: open(os.path.join(outs[name], f), "rb").read()
for f in ("bodies.csv", "probes.csv"):
    ok &= tr.check(read("box", f) == read("mesh", f), f"the wet run's {f} byte-identical")
drop_wall = lambda text: [",".join(c for i, c in enumerate(l.split(",")) if i != 1) for l in text.decode().splitlines()]
ok &= tr.check(drop_wall(read("box", "diagnostics.csv")) == drop_wall(read("mesh", "diagnostics.csv")),
               "the wet run's diagnostics.csv identical but for wall_time_s")
b = tr.read_csv(os.path.join(outs["mesh"], "bodies.csv"))
fz = np.abs(b["fz"])
ok &= tr.check(len(b["time"]) > 50 and fz.max() > 1.0,
               f"the structure carries a load: {len(b['time'])} rows, largest |fz| {fz.max():.3f} N/m, "
               f"largest |fx| {np.abs(b['fx']).max():.3f} N/m")
sys.exit(0 if ok else 1)
