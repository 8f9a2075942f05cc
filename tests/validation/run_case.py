#!/usr/bin/env python3
"""Run one scene with mpirun, then its checker.

usage: run_case.py --ranks N --scene SCENE --out DIR [--set K=V ...] -- CHECKER [ARGS...]
The output directory is emptied first. `{out}` in the checker arguments becomes DIR.
The executable comes from $TSUNAGI_EXE (set by ctest).
"""
import argparse
import os
import shutil
import subprocess
import sys

ap = argparse.ArgumentParser()
ap.add_argument("--ranks", type=int, default=1)
ap.add_argument("--scene", required=True)
ap.add_argument("--out", required=True)
ap.add_argument("--set", action="append", default=[])
ap.add_argument("--expect-exit", type=int, default=0)
ap.add_argument("rest", nargs=argparse.REMAINDER)
args = ap.parse_args()
checker = args.rest[1:] if args.rest and args.rest[0] == "--" else args.rest

exe = os.environ.get("TSUNAGI_EXE", "tsunagi")
shutil.rmtree(args.out, ignore_errors=True)
cmd = ["mpirun", "-n", str(args.ranks), "--oversubscribe", exe, args.scene, "--output", args.out]
for kv in args.set:
    cmd += ["--set", kv]
print("+", " ".join(cmd), flush=True)
rc = subprocess.call(cmd)
if rc != args.expect_exit:
    print(f"FAIL tsunagi exited with {rc}, expected {args.expect_exit}")
    sys.exit(1)
if checker:
    checker = [c.replace("{out}", args.out) for c in checker]
    print("+", " ".join(checker), flush=True)
    sys.exit(subprocess.call([sys.executable] + checker))
