#!/usr/bin/env python3
"""ParaView opens a real run's particles.xmf (the default scene, a few steps, 2 ranks).

usage: check_paraview.py OUTDIR
Expected values come from the run itself: one time step per particle file, each with the
particle count of summary.json (no particle leaves in a few steps), and the fields the
particle files hold. The reading is done by ParaView's own XDMFReader under /usr/bin/pvpython
(tests/mpi/xdmf_paraview_check.py).
"""
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(__file__))
import tsunagi_results as tr

out = sys.argv[1]
s = tr.summary(out)
files = tr.particle_files(out)
n = s["particles_end"]
fields = "velocity,pressure,number_density,free_surface,kind,body,id,rank"
env = {k: v for k, v in os.environ.items() if not k.startswith(("OMPI_", "PMIX_"))}
check = os.path.join(os.path.dirname(__file__), "..", "mpi", "xdmf_paraview_check.py")
rc = subprocess.call(["/usr/bin/pvpython", check, out, str(len(files)), ",".join([str(n)] * len(files)), fields], env=env)
ok = tr.check(rc == 0, f"ParaView's XDMFReader reads {len(files)} time steps of {n} points with {fields}")
ok &= tr.check(s["status"] == "completed", "run completed")
sys.exit(0 if ok else 1)
