#!/usr/bin/env python3
"""A full disk during a 2-rank run (simulated with a small tmpfs).

usage: check_write_failure.py WORKDIR
The output directory is a 2 MiB tmpfs (mounted by this test; CI runs as root) that fills up
after a few particle files. Expected: exit code 4 (I/O error), a message saying the file
system is full and naming the directory, every earlier particle file intact and readable, no
half-written file (no .tmp) where a finished one belongs, particles.xmf listing only complete
files, and summary.json with status "failed" and reason "io_error" (it is small and still fits:
the summary is the one thing written after the failure). Runs tsunagi itself ($TSUNAGI_EXE).
"""
import glob
import os
import shutil
import subprocess
import sys

import h5py

sys.path.insert(0, os.path.dirname(__file__))
import tsunagi_results as tr

work = sys.argv[1]
mnt = os.path.join(work, "full_disk")
subprocess.call(["umount", mnt], stderr=subprocess.DEVNULL)
shutil.rmtree(work, ignore_errors=True)
os.makedirs(mnt)
if subprocess.call(["mount", "-t", "tmpfs", "-o", "size=2m", "tmpfs", mnt]) != 0:
    print("FAIL cannot mount a tmpfs to simulate a full disk (the test needs root)")
    sys.exit(1)
try:
    exe = os.environ.get("TSUNAGI_EXE", "tsunagi")
    scene = os.path.join(os.path.dirname(__file__), "..", "..", "input", "hydrostatic_2d.yaml")
    r = subprocess.run(["mpirun", "-n", "2", "--oversubscribe", exe, scene, "--output", mnt,
                        "--set", "time.end=0.3", "--set", "time.output_interval=0.01"],
                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    print(r.stdout[-700:])
    ok = tr.check(r.returncode == 4, f"exit code 4 (I/O error), got {r.returncode}")
    ok &= tr.check("not enough space" in r.stdout and mnt in r.stdout, "the message says the disk is full and names it")
    ok &= tr.check(r.stdout.count("tsunagi: error") == 1, "the message is printed once")
    files = sorted(glob.glob(os.path.join(mnt, "particles_*.h5")))
    ok &= tr.check(len(files) >= 2, f"{len(files)} particle files were written before the disk filled")
    for name in files:
        with h5py.File(name, "r") as h:
            ok &= tr.check(h["position"].shape[0] == 1578, f"{os.path.basename(name)} is complete and readable")
    ok &= tr.check(not glob.glob(os.path.join(mnt, "*.tmp")), "no temporary file was left")
    xmf = open(os.path.join(mnt, "particles.xmf")).read()
    ok &= tr.check(xmf.count("<Grid Name=") - 1 == len(files) or xmf.count(".h5:/position") == len(files),
                   "particles.xmf lists exactly the complete files")
    s = tr.summary(mnt)
    ok &= tr.check(s["status"] == "failed" and s["reason"] == "io_error", f"summary.json: {s['status']}, {s['reason']}")
finally:
    subprocess.call(["umount", mnt])
sys.exit(0 if ok else 1)
